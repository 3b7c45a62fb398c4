// A PNG writer built for speed rather than size: the pixels go out uncompressed,
// as zlib "stored" deflate blocks with filter type 0 on every row, so writing a
// 640x480 frame costs little more than copying it (libpng's deflate takes several
// milliseconds even at compression level 0). The files are larger (a 640x480 RGB
// frame is 922,218 bytes) but are ordinary PNGs: any viewer or decoder opens them.
#pragma once

#include "harris/pipeline.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace imaging {

// The PNG file for an 8-bit picture with 1 (grey), 3 (BGR) or 4 (BGRA) channels,
// into `out` (reused: no allocation once it is large enough); throws image_error
// for anything else.
void encode_png_stored(const cv::Mat& picture, std::vector<uint8_t>& out);
std::vector<uint8_t> encode_png_stored(const cv::Mat& picture);
// The PNG file of an RGB555 frame widened as to_bgr widens it (c5 << 3 | c5 >> 2),
// without making the BGR picture first.
void encode_png_stored(const harris::image555& frame, std::vector<uint8_t>& out);

// The Adler-32 checksum of zlib (adler32(adler, p, n) in zlib.h, start with 1), in
// a form the compiler vectorises: several times faster than zlib 1.2's loop.
uint32_t adler32_update(uint32_t adler, const uint8_t* p, std::size_t n);
// zlib's CRC-32 (crc32(crc, p, n), start with 0), folded with carry-less multiplies
// where the CPU has them (PCLMULQDQ), else zlib's.
uint32_t crc32_update(uint32_t crc, const uint8_t* p, std::size_t n);

// Writes the PNG to path; throws image_error naming the path (and the reason)
// when it cannot be written.
void write_png_fast(const std::string& path, const cv::Mat& picture);
void write_png_fast(const std::string& path, const harris::image555& frame);

}  // namespace imaging
