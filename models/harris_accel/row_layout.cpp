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

void pack_raw(const uint16_t* px, std::size_t n, uint8_t* out) {
    std::memset(out, 0, packed_bytes(uint32_t(n), raw_bits));
    for (std::size_t i = 0; i < n; ++i) put_bits(out, i * 15, px[i] & 0x7FFF, 15);
}

void unpack_raw(const uint8_t* in, std::size_t n, uint16_t* px) {
    for (std::size_t i = 0; i < n; ++i) px[i] = uint16_t(get_bits(in, i * 15, 15));
}

bool pack_sogp(const int32_t* xx, const int32_t* yy, const int32_t* xy, std::size_t n, uint8_t* out) {
    std::memset(out, 0, packed_bytes(uint32_t(n), sogp_bits));
    bool fits = true;
    for (std::size_t i = 0; i < n; ++i) {
        for (int32_t v : {xx[i], yy[i], xy[i]}) fits &= v >= -16384 && v <= 16383;
        const uint64_t word = (uint64_t(uint32_t(xx[i]) & 0x7FFF)) | (uint64_t(uint32_t(yy[i]) & 0x7FFF) << 15) |
                              (uint64_t(uint32_t(xy[i]) & 0x7FFF) << 30);
        put_bits(out, i * 45, word, 45);
    }
    return fits;
}

void unpack_sogp(const uint8_t* in, std::size_t n, int32_t* xx, int32_t* yy, int32_t* xy) {
    for (std::size_t i = 0; i < n; ++i) {
        const uint64_t w = get_bits(in, i * 45, 45);
        xx[i] = sign_extend15(w & 0x7FFF);
        yy[i] = sign_extend15((w >> 15) & 0x7FFF);
        xy[i] = sign_extend15((w >> 30) & 0x7FFF);
    }
}

void pack_cm(const uint32_t* cm, std::size_t n, uint8_t* out) { std::memcpy(out, cm, n * 4); }
void unpack_cm(const uint8_t* in, std::size_t n, uint32_t* cm) { std::memcpy(cm, in, n * 4); }

}  // namespace hvp::layout
