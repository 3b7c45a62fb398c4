#include "row_layout.h"

#include <algorithm>
#include <cstring>
#include <initializer_list>

#if defined(__x86_64__) && defined(__GNUC__)
#define HVP_LAYOUT_AVX2 1
#include <immintrin.h>
#endif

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

namespace {

// Eight pixels of B bits are exactly B bytes, so a field is a run of such groups
// (then a tail). A group is assembled in 64-bit words with shifts known at compile
// time: no carried state from pixel to pixel, so the loops pipeline well.
template <unsigned B>
inline void pack8(const uint64_t* v, uint8_t* out) {
    constexpr unsigned full = B / 8, rest = B % 8;  // whole words, and the bytes after them
    uint64_t w[full + 1] = {};
#pragma GCC unroll 8
    for (unsigned j = 0; j < 8; ++j) {
        const unsigned bit = j * B, k = bit / 64, s = bit % 64;
        w[k] |= v[j] << s;
        if (s + B > 64) w[k + 1] |= v[j] >> (64 - s);
    }
    for (unsigned k = 0; k < full; ++k) std::memcpy(out + 8 * k, &w[k], 8);
    if (rest) {
        // The last `rest` bytes, written as the 8 bytes that end the group (the first
        // 8 - rest of them again, with the values they already have).
        const uint64_t tail = (w[full] << (8 * (8 - rest))) | (w[full - 1] >> (8 * rest));
        std::memcpy(out + B - 8, &tail, 8);
    }
}

template <unsigned B>
inline void unpack8(const uint8_t* in, uint64_t* v) {
    constexpr unsigned full = B / 8, rest = B % 8;
    uint64_t w[full + 1];
    for (unsigned k = 0; k < full; ++k) std::memcpy(&w[k], in + 8 * k, 8);
    w[full] = 0;
    if (rest) {  // the 8 bytes that end the group, shifted down to the last `rest`
        uint64_t t;
        std::memcpy(&t, in + B - 8, 8);
        w[full] = t >> (8 * (8 - rest));
    }
    constexpr uint64_t mask = (uint64_t{1} << B) - 1;
#pragma GCC unroll 8
    for (unsigned j = 0; j < 8; ++j) {
        const unsigned bit = j * B, k = bit / 64, s = bit % 64;
        uint64_t x = w[k] >> s;
        if (s + B > 64) x |= w[k + 1] << (64 - s);
        v[j] = x & mask;
    }
}

void portable_pack_raw(const uint16_t* px, std::size_t n, uint8_t* out) {
    const std::size_t groups = n / 8;
    uint64_t v[8];
    for (std::size_t g = 0; g < groups; ++g) {
        for (unsigned j = 0; j < 8; ++j) v[j] = px[g * 8 + j] & 0x7FFF;
        pack8<15>(v, out + g * 15);
    }
    bit_writer w(out + groups * 15);
    for (std::size_t i = groups * 8; i < n; ++i) w.put(px[i] & 0x7FFF, 15);
    w.flush();
}

void portable_unpack_raw(const uint8_t* in, std::size_t n, uint16_t* px) {
    const std::size_t groups = n / 8;
    uint64_t v[8];
    for (std::size_t g = 0; g < groups; ++g) {
        unpack8<15>(in + g * 15, v);
        for (unsigned j = 0; j < 8; ++j) px[g * 8 + j] = uint16_t(v[j]);
    }
    bit_reader r(in + groups * 15, packed_bytes(uint32_t(n), raw_bits) - groups * 15);
    for (std::size_t i = groups * 8; i < n; ++i) px[i] = uint16_t(r.get(15));
}

bool portable_pack_sogp(const int32_t* xx, const int32_t* yy, const int32_t* xy, std::size_t n, uint8_t* out) {
    // 15 signed bits: v + 16384 in 0..32767 (a vectorisable count of the misfits).
    uint32_t misfits = 0;
    for (std::size_t i = 0; i < n; ++i)
        misfits += (uint32_t(xx[i]) + 16384u > 32767u) + (uint32_t(yy[i]) + 16384u > 32767u) +
                   (uint32_t(xy[i]) + 16384u > 32767u);
    auto word = [&](std::size_t i) {
        return uint64_t(uint32_t(xx[i]) & 0x7FFF) | (uint64_t(uint32_t(yy[i]) & 0x7FFF) << 15) |
               (uint64_t(uint32_t(xy[i]) & 0x7FFF) << 30);
    };
    const std::size_t groups = n / 8;
    uint64_t v[8];
    for (std::size_t g = 0; g < groups; ++g) {
        for (unsigned j = 0; j < 8; ++j) v[j] = word(g * 8 + j);
        pack8<45>(v, out + g * 45);
    }
    bit_writer w(out + groups * 45);
    for (std::size_t i = groups * 8; i < n; ++i) {
        const uint64_t x = word(i);
        w.put(x & 0x3FFFFFFF, 30);
        w.put(x >> 30, 15);
    }
    w.flush();
    return misfits == 0;
}

void portable_unpack_sogp(const uint8_t* in, std::size_t n, int32_t* xx, int32_t* yy, int32_t* xy) {
    auto split = [&](std::size_t i, uint64_t x) {
        xx[i] = sign_extend15(x & 0x7FFF);
        yy[i] = sign_extend15((x >> 15) & 0x7FFF);
        xy[i] = sign_extend15((x >> 30) & 0x7FFF);
    };
    const std::size_t groups = n / 8;
    uint64_t v[8];
    for (std::size_t g = 0; g < groups; ++g) {
        unpack8<45>(in + g * 45, v);
        for (unsigned j = 0; j < 8; ++j) split(g * 8 + j, v[j]);
    }
    bit_reader r(in + groups * 45, packed_bytes(uint32_t(n), sogp_bits) - groups * 45);
    for (std::size_t i = groups * 8; i < n; ++i) {
        const uint64_t a = r.get(30);
        split(i, a | (r.get(15) << 30));
    }
}

}  // namespace

void pack_cm(const uint32_t* cm, std::size_t n, uint8_t* out) { std::memcpy(out, cm, n * 4); }
void unpack_cm(const uint8_t* in, std::size_t n, uint32_t* cm) { std::memcpy(cm, in, n * 4); }

// The AVX2 codec. Every field is a stream of 15-bit values (SOGP: xx, yy, xy of pixel
// 0, then of pixel 1, ...), and eight 15-bit values are 15 bytes. Seen as eight 16-bit
// words l[0..7], those bytes hold bits j..14 of value j at the bottom of l[j] and its
// bits 0..j-1 at the top of l[j-1], so
//   value j << 1 = (l[j] << (j+1)) | (l[j-1] >> (15-j))   (16 bits, bit 0 = junk)
// and, back, with p[j] the values,
//   l[j] = (p[j] >> j) | (p[j+1] << (15-j)).
// AVX2 has no per-word variable shift, but a multiply by 2^k is one: the low half of
// the product (vpmullw) is the left shift, the high half (vpmulhuw) the right shift
// by 16-k, and one multiplier serves both halves of each formula. A 128-bit lane so
// holds 8 values; a 256-bit register two groups of 15 bytes, loaded and stored a lane
// at a time. Groups are handled 16 pixels at a time; the last full block goes through
// a small buffer (a lane's 16-byte access overruns its 15 bytes by one), the pixels
// after it through the portable code.
#if HVP_LAYOUT_AVX2
namespace {

#define HVP_AVX2 __attribute__((target("avx2")))

HVP_AVX2 inline __m256i load_lanes(const uint8_t* lo, const uint8_t* hi) {
    return _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(lo))),
                                   _mm_loadu_si128(reinterpret_cast<const __m128i*>(hi)), 1);
}

// Eight values a lane from their 15 bytes (the 16th ignored), shifted left by one.
HVP_AVX2 inline __m256i unpack15_shl1(__m256i l) {
    const __m256i m = _mm256_setr_epi16(2, 4, 8, 16, 32, 64, 128, 256, 2, 4, 8, 16, 32, 64, 128, 256);
    return _mm256_or_si256(_mm256_mullo_epi16(l, m), _mm256_mulhi_epu16(_mm256_bslli_epi128(l, 2), m));
}

// Eight 15-bit values a lane to their 15 bytes (bit 15 of each word is shifted out,
// so it need not be clear); the 16th byte is zero.
HVP_AVX2 inline __m256i pack15(__m256i p) {
    const __m256i m = _mm256_setr_epi16(short(0x8000), 0x4000, 0x2000, 0x1000, 0x800, 0x400, 0x200, 0x100,
                                        short(0x8000), 0x4000, 0x2000, 0x1000, 0x800, 0x400, 0x200, 0x100);
    return _mm256_or_si256(_mm256_mulhi_epu16(_mm256_slli_epi16(p, 1), m),
                           _mm256_mullo_epi16(_mm256_bsrli_epi128(p, 2), m));
}

// Stores lane 0 at `lo` and lane 1 at `hi`, 16 bytes each (the 16th byte is the
// next group's first and is written again after).
HVP_AVX2 inline void store_lanes(uint8_t* lo, uint8_t* hi, __m256i v) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(lo), _mm256_castsi256_si128(v));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(hi), _mm256_extracti128_si256(v, 1));
}

// Word shuffles as byte-shuffle controls (per lane) and the word blends that gather
// every third value: in eight consecutive values of a lane, positions {0,3,6},
// {1,4,7} and {2,5}.
#define HVP_WORDS(a, b, c, d, e, f, g, h)                                                                             \
    _mm256_setr_epi8(2 * a, 2 * a + 1, 2 * b, 2 * b + 1, 2 * c, 2 * c + 1, 2 * d, 2 * d + 1, 2 * e, 2 * e + 1, 2 * f, \
                     2 * f + 1, 2 * g, 2 * g + 1, 2 * h, 2 * h + 1, 2 * a, 2 * a + 1, 2 * b, 2 * b + 1, 2 * c,        \
                     2 * c + 1, 2 * d, 2 * d + 1, 2 * e, 2 * e + 1, 2 * f, 2 * f + 1, 2 * g, 2 * g + 1, 2 * h,        \
                     2 * h + 1)
constexpr int at036 = 0x49, at147 = 0x92, at25 = 0x24;

constexpr std::size_t raw_block = 16, raw_block_bytes = 30;  // pixels, bytes
constexpr std::size_t sogp_block = 16, sogp_block_bytes = 90;

HVP_AVX2 void unpack_raw_block(const uint8_t* in, uint16_t* px) {
    const __m256i v = _mm256_srli_epi16(unpack15_shl1(load_lanes(in, in + 15)), 1);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(px), v);
}

HVP_AVX2 void pack_raw_block(const uint16_t* px, uint8_t* out) {
    store_lanes(out, out + 15, pack15(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(px))));
}

// 16 words (lane 0 the first 8) to 16 int32.
HVP_AVX2 inline void widen(__m256i v, int32_t* out) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_cvtepi16_epi32(_mm256_castsi256_si128(v)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 8), _mm256_cvtepi16_epi32(_mm256_extracti128_si256(v, 1)));
}

// Lane 0 holds the 24 values of pixels 0..7 in a, b, c; lane 1 those of pixels 8..15.
HVP_AVX2 void unpack_sogp_block(const uint8_t* in, int32_t* xx, int32_t* yy, int32_t* xy) {
    const __m256i a = _mm256_srai_epi16(unpack15_shl1(load_lanes(in, in + 45)), 1);
    const __m256i b = _mm256_srai_epi16(unpack15_shl1(load_lanes(in + 15, in + 60)), 1);
    const __m256i c = _mm256_srai_epi16(unpack15_shl1(load_lanes(in + 30, in + 75)), 1);
    // xx are values 0, 3, 6 of a, 1, 4, 7 of b, 2, 5 of c; yy and xy the next ones.
    const __m256i x = _mm256_shuffle_epi8(_mm256_blend_epi16(_mm256_blend_epi16(a, b, at147), c, at25),
                                          HVP_WORDS(0, 3, 6, 1, 4, 7, 2, 5));
    const __m256i y = _mm256_shuffle_epi8(_mm256_blend_epi16(_mm256_blend_epi16(a, b, at25), c, at036),
                                          HVP_WORDS(1, 4, 7, 2, 5, 0, 3, 6));
    const __m256i z = _mm256_shuffle_epi8(_mm256_blend_epi16(_mm256_blend_epi16(a, b, at036), c, at147),
                                          HVP_WORDS(2, 5, 0, 3, 6, 1, 4, 7));
    widen(x, xx);
    widen(y, yy);
    widen(z, xy);
}

// The 16 values of a plane as words (lane 0 pixels 0..7), saturated to 16 signed
// bits: their low 15 bits are the value's when it fits 15 signed bits, and the word
// is outside those when it does not. `fit` collects word + 16384, which has bit 15
// set iff some value does not fit.
HVP_AVX2 inline __m256i plane_words(const int32_t* v, __m256i& fit) {
    const __m256i lo = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v));
    const __m256i hi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + 8));
    // packs works per lane (pixels 0-3, 8-11 | 4-7, 12-15): put back in order.
    const __m256i w = _mm256_permute4x64_epi64(_mm256_packs_epi32(lo, hi), 0xD8);
    fit = _mm256_or_si256(fit, _mm256_add_epi16(w, _mm256_set1_epi16(16384)));
    return w;
}

HVP_AVX2 void pack_sogp_block(const int32_t* xx, const int32_t* yy, const int32_t* xy, uint8_t* out, __m256i& fit) {
    // The inverse of unpack_sogp_block's gathering: each plane spread to its
    // positions, then the three blended.
    const __m256i x = _mm256_shuffle_epi8(plane_words(xx, fit), HVP_WORDS(0, 3, 6, 1, 4, 7, 2, 5));
    const __m256i y = _mm256_shuffle_epi8(plane_words(yy, fit), HVP_WORDS(5, 0, 3, 6, 1, 4, 7, 2));
    const __m256i z = _mm256_shuffle_epi8(plane_words(xy, fit), HVP_WORDS(2, 5, 0, 3, 6, 1, 4, 7));
    const __m256i a = pack15(_mm256_blend_epi16(_mm256_blend_epi16(x, y, at147), z, at25));
    const __m256i b = pack15(_mm256_blend_epi16(_mm256_blend_epi16(x, y, at25), z, at036));
    const __m256i c = pack15(_mm256_blend_epi16(_mm256_blend_epi16(x, y, at036), z, at147));
    // In address order, so that each store's 16th byte is rewritten by the next.
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_castsi256_si128(a));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 15), _mm256_castsi256_si128(b));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 30), _mm256_castsi256_si128(c));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 45), _mm256_extracti128_si256(a, 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 60), _mm256_extracti128_si256(b, 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 75), _mm256_extracti128_si256(c, 1));
}
#undef HVP_WORDS

// How many whole blocks fit, and how many of them can be accessed in place (the
// last one's 16-byte lane access would touch one byte past the field).
struct blocks {
    std::size_t total, in_place;
};
inline blocks blocks_of(std::size_t n, std::size_t block, std::size_t block_bytes, unsigned bits) {
    const std::size_t total = n / block, field = packed_bytes(uint32_t(n), bits);
    return {total, total > 0 && (total - 1) * block_bytes + block_bytes + 1 > field ? total - 1 : total};
}

HVP_AVX2 void avx2_unpack_raw(const uint8_t* in, std::size_t n, uint16_t* px) {
    const blocks b = blocks_of(n, raw_block, raw_block_bytes, raw_bits);
    for (std::size_t k = 0; k < b.in_place; ++k) unpack_raw_block(in + k * raw_block_bytes, px + k * raw_block);
    if (b.in_place < b.total) {
        uint8_t buf[raw_block_bytes + 1] = {};
        std::memcpy(buf, in + b.in_place * raw_block_bytes, raw_block_bytes);
        unpack_raw_block(buf, px + b.in_place * raw_block);
    }
    const std::size_t done = b.total * raw_block;
    if (done < n) portable_unpack_raw(in + b.total * raw_block_bytes, n - done, px + done);
}

HVP_AVX2 void avx2_pack_raw(const uint16_t* px, std::size_t n, uint8_t* out) {
    const blocks b = blocks_of(n, raw_block, raw_block_bytes, raw_bits);
    for (std::size_t k = 0; k < b.in_place; ++k) pack_raw_block(px + k * raw_block, out + k * raw_block_bytes);
    if (b.in_place < b.total) {
        uint8_t buf[raw_block_bytes + 1];
        pack_raw_block(px + b.in_place * raw_block, buf);
        std::memcpy(out + b.in_place * raw_block_bytes, buf, raw_block_bytes);
    }
    const std::size_t done = b.total * raw_block;
    if (done < n) portable_pack_raw(px + done, n - done, out + b.total * raw_block_bytes);
}

HVP_AVX2 void avx2_unpack_sogp(const uint8_t* in, std::size_t n, int32_t* xx, int32_t* yy, int32_t* xy) {
    const blocks b = blocks_of(n, sogp_block, sogp_block_bytes, sogp_bits);
    for (std::size_t k = 0; k < b.in_place; ++k) {
        const std::size_t i = k * sogp_block;
        unpack_sogp_block(in + k * sogp_block_bytes, xx + i, yy + i, xy + i);
    }
    if (b.in_place < b.total) {
        const std::size_t i = b.in_place * sogp_block;
        uint8_t buf[sogp_block_bytes + 1] = {};
        std::memcpy(buf, in + b.in_place * sogp_block_bytes, sogp_block_bytes);
        unpack_sogp_block(buf, xx + i, yy + i, xy + i);
    }
    const std::size_t done = b.total * sogp_block;
    if (done < n) portable_unpack_sogp(in + b.total * sogp_block_bytes, n - done, xx + done, yy + done, xy + done);
}

HVP_AVX2 bool avx2_pack_sogp(const int32_t* xx, const int32_t* yy, const int32_t* xy, std::size_t n, uint8_t* out) {
    const blocks b = blocks_of(n, sogp_block, sogp_block_bytes, sogp_bits);
    __m256i fit = _mm256_setzero_si256();
    for (std::size_t k = 0; k < b.in_place; ++k) {
        const std::size_t i = k * sogp_block;
        pack_sogp_block(xx + i, yy + i, xy + i, out + k * sogp_block_bytes, fit);
    }
    if (b.in_place < b.total) {
        const std::size_t i = b.in_place * sogp_block;
        uint8_t buf[sogp_block_bytes + 1];
        pack_sogp_block(xx + i, yy + i, xy + i, buf, fit);
        std::memcpy(out + b.in_place * sogp_block_bytes, buf, sogp_block_bytes);
    }
    // A misfit was packed saturated: the row again with the portable code, which
    // keeps the low 15 bits (a row with a misfit is an error of the design, rare).
    if (!_mm256_testz_si256(fit, _mm256_set1_epi16(short(0x8000)))) return portable_pack_sogp(xx, yy, xy, n, out);
    const std::size_t done = b.total * sogp_block;
    return done == n || portable_pack_sogp(xx + done, yy + done, xy + done, n - done, out + b.total * sogp_block_bytes);
}
#undef HVP_AVX2

}  // namespace
#endif

const codec& portable_codec() {
    static const codec c{portable_pack_raw, portable_unpack_raw, portable_pack_sogp, portable_unpack_sogp};
    return c;
}

const codec* avx2_codec() {
#if HVP_LAYOUT_AVX2
    static const codec c{avx2_pack_raw, avx2_unpack_raw, avx2_pack_sogp, avx2_unpack_sogp};
    static const bool has = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
    return has ? &c : nullptr;
#else
    return nullptr;
#endif
}

namespace {
const codec& active() {
    static const codec& c = avx2_codec() ? *avx2_codec() : portable_codec();
    return c;
}
}  // namespace

void pack_raw(const uint16_t* rgb555, std::size_t n, uint8_t* out) { active().pack_raw(rgb555, n, out); }
void unpack_raw(const uint8_t* in, std::size_t n, uint16_t* rgb555) { active().unpack_raw(in, n, rgb555); }
bool pack_sogp(const int32_t* xx, const int32_t* yy, const int32_t* xy, std::size_t n, uint8_t* out) {
    return active().pack_sogp(xx, yy, xy, n, out);
}
void unpack_sogp(const uint8_t* in, std::size_t n, int32_t* xx, int32_t* yy, int32_t* xy) {
    active().unpack_sogp(in, n, xx, yy, xy);
}

}  // namespace hvp::layout
