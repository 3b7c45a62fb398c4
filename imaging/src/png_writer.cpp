#include "imaging/png_writer.h"
#include "imaging/rgb555.h"

#include <immintrin.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace imaging {

namespace {

void put32(uint8_t* p, uint32_t v) {
    p[0] = uint8_t(v >> 24);
    p[1] = uint8_t(v >> 16);
    p[2] = uint8_t(v >> 8);
    p[3] = uint8_t(v);
}

constexpr std::size_t max_stored_block = 65535;  // LEN of a stored deflate block is 16 bits

constexpr uint32_t adler_mod = 65521;
constexpr std::size_t adler_lanes = 32;
// Blocks of 32 bytes per reduction: the lane sums below stay far inside 32 bits
// (T < 32 x 255 x blocks^2 / 2 ~ 1.2e8 at 173 blocks; zlib's NMAX is 5552 bytes).
constexpr std::size_t adler_blocks = 5536 / adler_lanes;

// For n = 32 k bytes b[j][i]: s1 += sum b; s2 += n s1 + sum_j sum_i (n - 32 j - i) b[j][i]
// = n s1 + 32 sum_j S_j[i] - sum_i i S[i], with S_j the lane sums up to block j.
__attribute__((target_clones("avx2", "default")))
void adler_blocks_of_32(uint32_t& s1, uint32_t& s2, const uint8_t* p, std::size_t blocks) {
    uint32_t S[adler_lanes] = {}, T[adler_lanes] = {};
    for (std::size_t j = 0; j < blocks; ++j, p += adler_lanes)
        for (std::size_t i = 0; i < adler_lanes; ++i) {
            S[i] += p[i];
            T[i] += S[i];
        }
    uint64_t sum = 0, weighted = 0, lanes = 0;
    for (std::size_t i = 0; i < adler_lanes; ++i) {
        sum += S[i];
        weighted += uint64_t(i) * S[i];
        lanes += T[i];
    }
    const uint64_t n = uint64_t(blocks) * adler_lanes;
    s2 = uint32_t((s2 + n * s1 + adler_lanes * lanes - weighted) % adler_mod);
    s1 = uint32_t((s1 + sum) % adler_mod);
}

// The PNG of a w x h picture of `ch` 8-bit channels (1 grey, 3 RGB, 4 RGBA) whose
// row r, in PNG channel order, fill(r, dst) writes to dst.
template <class Fill>
void encode(std::size_t w, std::size_t h, int ch, Fill fill, std::vector<uint8_t>& out) {
    const std::size_t line = 1 + w * ch;  // filter byte, then the pixels
    const std::size_t raw = line * h;
    const std::size_t blocks = (raw + max_stored_block - 1) / max_stored_block;
    const std::size_t zlen = 2 + raw + 5 * blocks + 4;  // header, data, block headers, Adler-32

    static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    out.resize(8 + (12 + 13) + (12 + zlen) + 12);
    uint8_t* p = out.data();
    std::memcpy(p, signature, 8);
    p += 8;

    // IHDR: width, height, bit depth 8, colour type (0 grey, 2 RGB, 6 RGBA), deflate, filter 0, no interlace.
    put32(p, 13);
    std::memcpy(p + 4, "IHDR", 4);
    put32(p + 8, uint32_t(w));
    put32(p + 12, uint32_t(h));
    p[16] = 8;
    p[17] = ch == 1 ? 0 : ch == 3 ? 2 : 6;
    p[18] = p[19] = p[20] = 0;
    put32(p + 21, uint32_t(crc32(0, p + 4, 17)));
    p += 25;

    // IDAT: one zlib stream of stored blocks. Each row is made in a small buffer
    // (hot in the cache for the checksums) and copied into the stream, which jumps
    // over each block header's 5 bytes.
    put32(p, uint32_t(zlen));
    std::memcpy(p + 4, "IDAT", 4);
    uLong crc = crc32(0, p + 4, 4);
    uint8_t* z = p + 8;
    z[0] = 0x78;  // deflate, 32 KB window
    z[1] = 0x01;  // no preset dictionary, fastest; (0x78 << 8 | 0x01) % 31 == 0
    crc = crc32(crc, z, 2);
    z += 2;
    uint32_t adler = 1;
    std::size_t left_in_block = 0, left_total = raw;
    std::vector<uint8_t> row(line);
    row[0] = 0;  // filter type 0: none
    auto start_block = [&] {
        const std::size_t len = std::min(left_total, max_stored_block);
        z[0] = left_total == len ? 1 : 0;  // BFINAL, BTYPE 00
        z[1] = uint8_t(len);
        z[2] = uint8_t(len >> 8);
        z[3] = uint8_t(~len);
        z[4] = uint8_t(~len >> 8);
        crc = crc32(crc, z, 5);
        z += 5;
        left_in_block = len;
    };
    for (std::size_t r = 0; r < h; ++r) {
        if (left_in_block == 0) start_block();
        if (left_in_block >= line) {  // most rows: made in place, checksummed while in the cache
            z[0] = 0;
            fill(r, z + 1);
            adler = adler32_update(adler, z, line);
            crc = crc32_update(uint32_t(crc), z, line);
            z += line;
            left_in_block -= line;
            left_total -= line;
            continue;
        }
        fill(r, row.data() + 1);  // a row across two blocks
        adler = adler32_update(adler, row.data(), line);
        const uint8_t* src = row.data();
        std::size_t n = line;
        while (n > 0) {
            if (left_in_block == 0) start_block();
            const std::size_t k = std::min(n, left_in_block);
            std::memcpy(z, src, k);
            crc = crc32_update(uint32_t(crc), src, k);
            z += k;
            src += k;
            n -= k;
            left_in_block -= k;
            left_total -= k;
        }
    }
    put32(z, uint32_t(adler));
    crc = crc32(crc, z, 4);
    z += 4;
    put32(z, uint32_t(crc));
    z += 4;

    put32(z, 0);
    std::memcpy(z + 4, "IEND", 4);
    put32(z + 8, uint32_t(crc32(0, z + 4, 4)));
}

void write_file(const std::string& path, const std::vector<uint8_t>& png) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw image_error(path + ": cannot be written (" + std::strerror(errno) + ")");
    const bool wrote = std::fwrite(png.data(), 1, png.size(), f) == png.size();
    const int write_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!wrote || !closed)
        throw image_error(path + ": write failed (" + std::strerror(wrote ? errno : write_errno) + ")");
}

// One buffer per thread, kept: a frame's 900 KB is neither allocated nor zeroed again.
std::vector<uint8_t>& scratch() {
    static thread_local std::vector<uint8_t> buffer;
    return buffer;
}

// CRC-32 by folding (Intel, "Fast CRC Computation for Generic Polynomials Using
// PCLMULQDQ"; the constants of the bit-reflected CRC-32 as Linux's crc32-pclmul
// uses them): four 128-bit lanes fold 64 bytes at a time, then into one, then
// 16 bytes at a time. The 16 bytes left have the same CRC as all that was folded,
// which zlib computes, and zlib takes the tail. Needs n >= 64.
__attribute__((target("pclmul,sse4.1"))) __m128i fold(__m128i x, __m128i k, __m128i next) {
    return _mm_xor_si128(_mm_xor_si128(_mm_clmulepi64_si128(x, k, 0x00), _mm_clmulepi64_si128(x, k, 0x11)), next);
}

__attribute__((target("pclmul,sse4.1"))) uint32_t crc32_folded(uint32_t crc, const uint8_t* p, std::size_t n) {
    const __m128i k12 = _mm_set_epi64x(0x1c6e41596, 0x154442bd4);  // x^(512+-32) mod P, reflected
    const __m128i k34 = _mm_set_epi64x(0x0ccaa009e, 0x1751997d0);  // x^(128+-32) mod P, reflected
    auto load = [](const uint8_t* q) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(q)); };
    // zlib's crc32(c, M) is the raw CRC of M from state ~c, which is the raw CRC from
    // 0 of M with ~c XORed into its first four bytes.
    __m128i x0 = _mm_xor_si128(load(p), _mm_cvtsi32_si128(int(~crc))), x1 = load(p + 16), x2 = load(p + 32),
            x3 = load(p + 48);
    p += 64;
    n -= 64;
    for (; n >= 64; p += 64, n -= 64) {
        x0 = fold(x0, k12, load(p));
        x1 = fold(x1, k12, load(p + 16));
        x2 = fold(x2, k12, load(p + 32));
        x3 = fold(x3, k12, load(p + 48));
    }
    __m128i x = fold(fold(fold(x0, k34, x1), k34, x2), k34, x3);
    for (; n >= 16; p += 16, n -= 16) x = fold(x, k34, load(p));
    uint8_t rest[16];
    _mm_storeu_si128(reinterpret_cast<__m128i*>(rest), x);
    // The raw CRC from 0 of `rest`, as zlib gives it: crc32(~0, rest) = ~raw(0, rest).
    const uint32_t c = uint32_t(crc32(0xFFFFFFFFul, rest, 16));
    return uint32_t(crc32(c, p, uInt(n)));
}

bool has_pclmul() {
    static const bool yes = __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse4.1");
    return yes;
}

}  // namespace

uint32_t crc32_update(uint32_t crc, const uint8_t* p, std::size_t n) {
    if (n >= 64 && has_pclmul()) return crc32_folded(crc, p, n);
    return uint32_t(crc32(crc, p, uInt(n)));
}

uint32_t adler32_update(uint32_t adler, const uint8_t* p, std::size_t n) {
    uint32_t s1 = adler & 0xFFFF, s2 = adler >> 16;
    while (n >= adler_lanes) {
        const std::size_t blocks = std::min(n / adler_lanes, adler_blocks);
        adler_blocks_of_32(s1, s2, p, blocks);
        p += blocks * adler_lanes;
        n -= blocks * adler_lanes;
    }
    for (; n > 0; --n) {
        s1 = (s1 + *p++) % adler_mod;
        s2 = (s2 + s1) % adler_mod;
    }
    return s2 << 16 | s1;
}

void encode_png_stored(const cv::Mat& picture, std::vector<uint8_t>& out) {
    if (picture.empty()) throw image_error("empty picture");
    if (picture.depth() != CV_8U) throw image_error("picture is not 8 bits per channel");
    const int ch = picture.channels();
    if (ch != 1 && ch != 3 && ch != 4) throw image_error("picture has " + std::to_string(ch) + " channels");
    const std::size_t w = std::size_t(picture.cols);
    encode(w, std::size_t(picture.rows), ch, [&](std::size_t r, uint8_t* d) {
        const uint8_t* s = picture.ptr<uint8_t>(int(r));
        if (ch == 1) {
            std::memcpy(d, s, w);
        } else if (ch == 3) {
            for (std::size_t c = 0; c < w; ++c, s += 3, d += 3) {
                d[0] = s[2];
                d[1] = s[1];
                d[2] = s[0];
            }
        } else {
            for (std::size_t c = 0; c < w; ++c, s += 4, d += 4) {
                d[0] = s[2];
                d[1] = s[1];
                d[2] = s[0];
                d[3] = s[3];
            }
        }
    }, out);
}

std::vector<uint8_t> encode_png_stored(const cv::Mat& picture) {
    std::vector<uint8_t> out;
    encode_png_stored(picture, out);
    return out;
}

void encode_png_stored(const harris::image555& frame, std::vector<uint8_t>& out) {
    if (frame.width == 0 || frame.height == 0 || frame.pixels.size() != frame.width * frame.height)
        throw image_error("empty or inconsistent RGB555 frame");
    // Each RGB555 value's three widened bytes (c5 << 3 | c5 >> 2, as to_bgr) in PNG
    // order, R in the low byte: one load and one 4-byte store a pixel.
    static const std::vector<uint32_t> rgb = [] {
        std::vector<uint32_t> t(1u << 15);
        auto expand = [](unsigned c5) { return uint32_t((c5 << 3) | (c5 >> 2)); };
        for (unsigned p = 0; p < t.size(); ++p)
            t[p] = expand(harris::red5(harris::rgb555(p))) | expand(harris::green5(harris::rgb555(p))) << 8 |
                   expand(harris::blue5(harris::rgb555(p))) << 16;
        return t;
    }();
    const std::size_t w = frame.width;
    encode(w, frame.height, 3, [&](std::size_t r, uint8_t* d) {
        const harris::rgb555* s = &frame.pixels[r * w];
        for (std::size_t c = 0; c + 1 < w; ++c, d += 3) std::memcpy(d, &rgb[s[c] & 0x7FFF], 4);  // byte 4 is the next pixel's
        const uint32_t last = rgb[s[w - 1] & 0x7FFF];
        d[0] = uint8_t(last);
        d[1] = uint8_t(last >> 8);
        d[2] = uint8_t(last >> 16);
    }, out);
}

void write_png_fast(const std::string& path, const cv::Mat& picture) {
    encode_png_stored(picture, scratch());
    write_file(path, scratch());
}

void write_png_fast(const std::string& path, const harris::image555& frame) {
    encode_png_stored(frame, scratch());
    write_file(path, scratch());
}

}  // namespace imaging
