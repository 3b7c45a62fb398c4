#include "row_layout.h"

#include <cstring>
#include <initializer_list>

namespace hvp::layout {
namespace {

inline int32_t sign_extend15(uint64_t v) { return int32_t(v ^ 0x4000u) - 0x4000; }

}  // namespace

// The fields stream through a 64-bit accumulator: a writer appends `bits` at a
// time and stores whole 32-bit words, a reader loads 32-bit words as it needs them,
// so a row costs a shift and an or a pixel. (Little-endian host, as the layout.)
namespace {

class bit_writer {
public:
    explicit bit_writer(uint8_t* out) : out_(out) {}
    inline void put(uint64_t v, unsigned bits) {  // bits <= 32
        acc_ |= v << n_;
        n_ += bits;
        if (n_ >= 32) {
            const uint32_t w = uint32_t(acc_);
            std::memcpy(out_, &w, 4);
            out_ += 4;
            acc_ >>= 32;
            n_ -= 32;
        }
    }
    void flush() {  // the last partial word, byte by byte (never past the field)
        for (; n_ > 0; n_ = n_ > 8 ? n_ - 8 : 0, acc_ >>= 8) *out_++ = uint8_t(acc_);
    }

private:
    uint8_t* out_;
    uint64_t acc_ = 0;
    unsigned n_ = 0;
};

class bit_reader {
public:
    bit_reader(const uint8_t* in, std::size_t bytes) : in_(in), end_(in + bytes) {}
    inline uint64_t get(unsigned bits) {  // bits <= 32
        if (n_ < bits) {
            uint64_t w = 0;
            const std::size_t left = std::size_t(end_ - in_);
            if (left >= 4) {
                uint32_t x;
                std::memcpy(&x, in_, 4);
                w = x;
                in_ += 4;
            } else {
                for (std::size_t i = 0; i < left; ++i) w |= uint64_t(in_[i]) << (8 * i);
                in_ = end_;
            }
            acc_ |= w << n_;
            n_ += 32;
        }
        const uint64_t v = acc_ & ((uint64_t{1} << bits) - 1);
        acc_ >>= bits;
        n_ -= bits;
        return v;
    }

private:
    const uint8_t* in_;
    const uint8_t* end_;
    uint64_t acc_ = 0;
    unsigned n_ = 0;
};

}  // namespace

void pack_raw(const uint16_t* px, std::size_t n, uint8_t* out) {
    bit_writer w(out);
    for (std::size_t i = 0; i < n; ++i) w.put(px[i] & 0x7FFF, 15);
    w.flush();
}

void unpack_raw(const uint8_t* in, std::size_t n, uint16_t* px) {
    bit_reader r(in, packed_bytes(uint32_t(n), raw_bits));
    for (std::size_t i = 0; i < n; ++i) px[i] = uint16_t(r.get(15));
}

bool pack_sogp(const int32_t* xx, const int32_t* yy, const int32_t* xy, std::size_t n, uint8_t* out) {
    bit_writer w(out);
    bool fits = true;
    for (std::size_t i = 0; i < n; ++i) {
        fits &= xx[i] >= -16384 && xx[i] <= 16383 && yy[i] >= -16384 && yy[i] <= 16383 && xy[i] >= -16384 &&
                xy[i] <= 16383;
        w.put((uint32_t(xx[i]) & 0x7FFF) | ((uint32_t(yy[i]) & 0x7FFF) << 15), 30);
        w.put(uint32_t(xy[i]) & 0x7FFF, 15);
    }
    w.flush();
    return fits;
}

void unpack_sogp(const uint8_t* in, std::size_t n, int32_t* xx, int32_t* yy, int32_t* xy) {
    bit_reader r(in, packed_bytes(uint32_t(n), sogp_bits));
    for (std::size_t i = 0; i < n; ++i) {
        const uint64_t a = r.get(30);
        xx[i] = sign_extend15(a & 0x7FFF);
        yy[i] = sign_extend15(a >> 15);
        xy[i] = sign_extend15(r.get(15));
    }
}

void pack_cm(const uint32_t* cm, std::size_t n, uint8_t* out) { std::memcpy(out, cm, n * 4); }
void unpack_cm(const uint8_t* in, std::size_t n, uint32_t* cm) { std::memcpy(cm, in, n * 4); }

}  // namespace hvp::layout
