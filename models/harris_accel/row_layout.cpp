#include "row_layout.h"

#include <cstring>
#include <initializer_list>

namespace hvp::layout {
namespace {

// Writes `bits` (<= 57) low bits of v at bit position pos of out; the bytes it
// touches beyond the value keep their other bits.
inline void put_bits(uint8_t* out, uint64_t pos, uint64_t v, unsigned bits) {
    uint8_t* p = out + pos / 8;
    const unsigned shift = pos % 8;
    const unsigned nbytes = (shift + bits + 7) / 8;
    uint64_t word = 0;
    std::memcpy(&word, p, nbytes);
    const uint64_t mask = ((uint64_t{1} << bits) - 1) << shift;
    word = (word & ~mask) | ((v << shift) & mask);
    std::memcpy(p, &word, nbytes);
}

inline uint64_t get_bits(const uint8_t* in, uint64_t pos, unsigned bits) {
    const uint8_t* p = in + pos / 8;
    const unsigned shift = pos % 8;
    const unsigned nbytes = (shift + bits + 7) / 8;
    uint64_t word = 0;
    std::memcpy(&word, p, nbytes);
    return (word >> shift) & ((uint64_t{1} << bits) - 1);
}

inline int32_t sign_extend15(uint64_t v) { return int32_t(v ^ 0x4000u) - 0x4000; }

}  // namespace

// Field pixels move eight bytes at a time: a value of at most 57 bits at any bit
// offset lies inside the 8 bytes from its first byte. The last pixels, whose 8-byte
// window would run past the field, take the exact-length path.
namespace {

inline uint64_t load8(const uint8_t* p) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    return w;
}
inline void store8(uint8_t* p, uint64_t w) { std::memcpy(p, &w, 8); }

template <unsigned Bits>
inline std::size_t fast_count(std::size_t n) {
    // pixel i is fast when its first byte + 8 <= field bytes
    const std::size_t bytes = (n * Bits + 7) / 8;
    std::size_t i = n;
    while (i > 0 && ((i - 1) * Bits) / 8 + 8 > bytes) --i;
    return i;
}

}  // namespace

void pack_raw(const uint16_t* px, std::size_t n, uint8_t* out) {
    std::memset(out, 0, packed_bytes(uint32_t(n), raw_bits));
    const std::size_t fast = fast_count<15>(n);
    for (std::size_t i = 0; i < fast; ++i) {
        const uint64_t pos = i * 15;
        uint8_t* p = out + pos / 8;
        store8(p, load8(p) | (uint64_t(px[i] & 0x7FFF) << (pos % 8)));
    }
    for (std::size_t i = fast; i < n; ++i) put_bits(out, i * 15, px[i] & 0x7FFF, 15);
}

void unpack_raw(const uint8_t* in, std::size_t n, uint16_t* px) {
    const std::size_t fast = fast_count<15>(n);
    for (std::size_t i = 0; i < fast; ++i) {
        const uint64_t pos = i * 15;
        px[i] = uint16_t((load8(in + pos / 8) >> (pos % 8)) & 0x7FFF);
    }
    for (std::size_t i = fast; i < n; ++i) px[i] = uint16_t(get_bits(in, i * 15, 15));
}

bool pack_sogp(const int32_t* xx, const int32_t* yy, const int32_t* xy, std::size_t n, uint8_t* out) {
    std::memset(out, 0, packed_bytes(uint32_t(n), sogp_bits));
    bool fits = true;
    const std::size_t fast = fast_count<45>(n);
    for (std::size_t i = 0; i < n; ++i) {
        fits &= xx[i] >= -16384 && xx[i] <= 16383 && yy[i] >= -16384 && yy[i] <= 16383 && xy[i] >= -16384 &&
                xy[i] <= 16383;
        const uint64_t word = (uint64_t(uint32_t(xx[i]) & 0x7FFF)) | (uint64_t(uint32_t(yy[i]) & 0x7FFF) << 15) |
                              (uint64_t(uint32_t(xy[i]) & 0x7FFF) << 30);
        const uint64_t pos = i * 45;
        if (i < fast) {
            uint8_t* p = out + pos / 8;
            store8(p, load8(p) | (word << (pos % 8)));
        } else {
            put_bits(out, pos, word, 45);
        }
    }
    return fits;
}

void unpack_sogp(const uint8_t* in, std::size_t n, int32_t* xx, int32_t* yy, int32_t* xy) {
    const std::size_t fast = fast_count<45>(n);
    for (std::size_t i = 0; i < n; ++i) {
        const uint64_t pos = i * 45;
        const uint64_t w = i < fast ? (load8(in + pos / 8) >> (pos % 8)) & ((uint64_t{1} << 45) - 1) : get_bits(in, pos, 45);
        xx[i] = sign_extend15(w & 0x7FFF);
        yy[i] = sign_extend15((w >> 15) & 0x7FFF);
        xy[i] = sign_extend15((w >> 30) & 0x7FFF);
    }
}

void pack_cm(const uint32_t* cm, std::size_t n, uint8_t* out) { std::memcpy(out, cm, n * 4); }
void unpack_cm(const uint8_t* in, std::size_t n, uint32_t* cm) { std::memcpy(cm, in, n * 4); }

}  // namespace hvp::layout
