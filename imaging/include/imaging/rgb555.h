// Conversions between OpenCV pictures and the accelerator's RGB555 frames.
#pragma once

#include "harris/pipeline.h"

#include <opencv2/core.hpp>

#include <stdexcept>
#include <string>

namespace imaging {

// A picture that cannot be had (missing, unreadable, wrong shape); what() names it.
class image_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// 8-bit BGR (or grey, or BGRA) picture to RGB555: each channel c8 >> 3, exactly.
harris::image555 to_rgb555(const cv::Mat& picture);

// RGB555 back to 8-bit BGR for viewing: c5 << 3 | c5 >> 2 (full range).
cv::Mat to_bgr(const harris::image555& frame);

// Reads any picture OpenCV reads, as 8-bit BGR, exactly as cv::imread(IMREAD_COLOR);
// throws image_error naming the path. JPEG and PNG are decoded without OpenCV's
// codecs (decode_jpeg_png), the rest through imaging::opencv() (opencv_io.h).
// A truncated or corrupt JPEG or PNG is an image_error (libjpeg's warnings and
// libpng's errors), never a partly grey picture.
cv::Mat load_picture(const std::string& path);
// The same, decoding a JPEG or PNG into `reuse`'s pixels when it has the picture's
// size and type (nobody else may hold them): a sequence's pictures then cost no
// fresh memory, whose first touch is a page fault each 4 KB.
cv::Mat load_picture(const std::string& path, cv::Mat reuse);
// The picture when the file is a JPEG or PNG that the built-in decoders take whole
// (no EXIF, not CMYK; 8-bit grey, RGB or palette PNG without transparency or
// interlacing), else empty: load_picture then asks OpenCV. Throws image_error
// when the file is a JPEG or PNG that is truncated or corrupt.
cv::Mat decode_jpeg_png(const std::string& path);
// Throws image_error naming the path when load_picture would: a JPEG or PNG is
// decoded but not reconstructed (libjpeg at 1/8 scale, libpng into one scratch row:
// every damaged byte is still found, at a fraction of load_picture's cost); any
// other format is read through OpenCV.
void check_picture(const std::string& path);

// Why a file cannot be written at path, or "" when it can: a folder in its place,
// no folder to hold it, a folder or file that cannot be written. Writes nothing
// (a probe folder is made and removed again). For programs that check their
// outputs before they start.
std::string why_not_writable(const std::string& path);
// Whether new files can be made in the folder dir.
bool can_create_in(const std::string& dir);

// Resizes to w x h with INTER_AREA when the size differs.
cv::Mat fit_to(const cv::Mat& picture, int w, int h);

// Each 2x2 block of an 8-bit picture (any channels, even width and height) as one
// pixel: per channel (a + b + c + d + 2) >> 2, the mean rounded half up. Exact
// integers, so the sensor model and harris-ref agree bit for bit.
cv::Mat average_2x2(const cv::Mat& picture);

// What an OV7720 in QVGA mode (COM7[6]) outputs for a picture: the picture as the
// sensor takes it (8-bit grey, BGR or BGRA as BGR), fitted to the 640x480 array
// (fit_to), each 2x2 block of the array averaged (average_2x2): 320x240 BGR.
// The OV7720 model does exactly this; `harris-ref --qvga` too.
cv::Mat qvga_view(const cv::Mat& picture);

}  // namespace imaging
