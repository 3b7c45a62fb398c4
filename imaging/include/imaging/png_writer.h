// A PNG writer built for speed rather than size: the pixels go out uncompressed,
// as zlib "stored" deflate blocks with filter type 0 on every row, so writing a
// 640x480 frame costs little more than copying it (libpng's deflate takes several
// milliseconds even at compression level 0). The files are larger (a 640x480 BGR
// frame is 922,218 bytes) but are ordinary PNGs: any viewer or decoder opens them.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace imaging {

// The PNG file for an 8-bit picture with 1 (grey), 3 (BGR) or 4 (BGRA) channels;
// throws image_error for anything else.
std::vector<uint8_t> encode_png_stored(const cv::Mat& picture);

// Writes encode_png_stored(picture) to path; throws image_error naming the path
// (and the reason) when it cannot be written.
void write_png_fast(const std::string& path, const cv::Mat& picture);

}  // namespace imaging
