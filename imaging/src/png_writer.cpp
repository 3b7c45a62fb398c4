#include "imaging/png_writer.h"
#include "imaging/rgb555.h"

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

}  // namespace

std::vector<uint8_t> encode_png_stored(const cv::Mat& picture) {
    if (picture.empty()) throw image_error("empty picture");
    if (picture.depth() != CV_8U) throw image_error("picture is not 8 bits per channel");
    const int ch = picture.channels();
    if (ch != 1 && ch != 3 && ch != 4) throw image_error("picture has " + std::to_string(ch) + " channels");
    const std::size_t w = std::size_t(picture.cols), h = std::size_t(picture.rows);
    const std::size_t line = 1 + w * ch;  // filter byte, then the pixels
    const std::size_t raw = line * h;
    const std::size_t blocks = (raw + max_stored_block - 1) / max_stored_block;
    const std::size_t zlen = 2 + raw + 5 * blocks + 4;  // header, data, block headers, Adler-32

    static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<uint8_t> out(8 + (12 + 13) + (12 + zlen) + 12);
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

    // IDAT: one zlib stream of stored blocks. The rows are laid out in PNG order
    // (RGB) straight into the stream, jumping over each block header's 5 bytes.
    put32(p, uint32_t(zlen));
    std::memcpy(p + 4, "IDAT", 4);
    uint8_t* const idat = p + 4;
    uint8_t* z = p + 8;
    z[0] = 0x78;  // deflate, 32 KB window
    z[1] = 0x01;  // no preset dictionary, fastest; (0x78 << 8 | 0x01) % 31 == 0
    z += 2;
    uLong adler = adler32(0, nullptr, 0);
    std::size_t left_in_block = 0, left_total = raw;
    auto emit = [&](const uint8_t* src, std::size_t n) {  // copies n bytes of the raw stream
        while (n > 0) {
            if (left_in_block == 0) {
                const std::size_t len = std::min(left_total, max_stored_block);
                z[0] = left_total == len ? 1 : 0;  // BFINAL, BTYPE 00
                z[1] = uint8_t(len);
                z[2] = uint8_t(len >> 8);
                z[3] = uint8_t(~len);
                z[4] = uint8_t(~len >> 8);
                z += 5;
                left_in_block = len;
            }
            const std::size_t k = std::min(n, left_in_block);
            std::memcpy(z, src, k);
            z += k;
            src += k;
            n -= k;
            left_in_block -= k;
            left_total -= k;
        }
    };
    std::vector<uint8_t> row(line);
    row[0] = 0;  // filter type 0: none
    for (std::size_t r = 0; r < h; ++r) {
        const uint8_t* s = picture.ptr<uint8_t>(int(r));
        uint8_t* d = row.data() + 1;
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
        adler = adler32(adler, row.data(), uInt(line));
        emit(row.data(), line);
    }
    put32(z, uint32_t(adler));
    z += 4;
    put32(z, uint32_t(crc32(0, idat, uInt(z - idat))));
    z += 4;

    put32(z, 0);
    std::memcpy(z + 4, "IEND", 4);
    put32(z + 8, uint32_t(crc32(0, z + 4, 4)));
    z += 12;
    out.resize(std::size_t(z - out.data()));
    return out;
}

void write_png_fast(const std::string& path, const cv::Mat& picture) {
    const std::vector<uint8_t> png = encode_png_stored(picture);
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw image_error(path + ": cannot be written (" + std::strerror(errno) + ")");
    const bool wrote = std::fwrite(png.data(), 1, png.size(), f) == png.size();
    const int write_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!wrote || !closed)
        throw image_error(path + ": write failed (" + std::strerror(wrote ? errno : write_errno) + ")");
}

}  // namespace imaging
