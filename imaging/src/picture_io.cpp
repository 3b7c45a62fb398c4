// Reading pictures without libopencv_imgcodecs at startup (imaging/opencv_io.h):
// JPEG and PNG, the formats the platform's inputs come in, are decoded here with
// libjpeg and libpng exactly as OpenCV decodes them (the same libraries, the same
// settings: libjpeg's defaults with BGR output, 8-bit PNG rows as stored). Anything
// else, and any file these decoders do not take whole (EXIF orientation, CMYK,
// 16-bit, palettes, transparency, interlacing, a warning), goes to OpenCV.
#include "imaging/opencv_io.h"
#include "imaging/rgb555.h"

#include <jpeglib.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace imaging {

namespace {

// Only trivially destructible locals between setjmp and longjmp in these decoders:
// the picture lives in the caller's frame.

struct jpeg_error : jpeg_error_mgr {
    std::jmp_buf jump;
};

void jpeg_fail(j_common_ptr c) { std::longjmp(static_cast<jpeg_error*>(c->err)->jump, 1); }
void jpeg_quiet(j_common_ptr) {}

bool is_exif(const jpeg_saved_marker_ptr m) {
    return m->marker == JPEG_APP0 + 1 && m->data_length >= 6 && std::memcmp(m->data, "Exif\0\0", 6) == 0;
}

bool decode_jpeg(std::FILE* f, cv::Mat& out) {
    jpeg_decompress_struct cinfo;
    jpeg_error err;
    cinfo.err = jpeg_std_error(&err);
    err.error_exit = jpeg_fail;
    err.output_message = jpeg_quiet;
    if (setjmp(err.jump)) {
        jpeg_destroy_decompress(&cinfo);
        return false;
    }
    jpeg_create_decompress(&cinfo);
    jpeg_stdio_src(&cinfo, f);
    jpeg_save_markers(&cinfo, JPEG_APP0 + 1, 0xFFFF);
    jpeg_read_header(&cinfo, TRUE);
    // EXIF may rotate the picture (cv::imread applies it), and OpenCV converts CMYK itself.
    bool ours = cinfo.num_components == 1 || cinfo.num_components == 3;
    for (jpeg_saved_marker_ptr m = cinfo.marker_list; m; m = m->next) ours = ours && !is_exif(m);
    if (!ours) {
        jpeg_destroy_decompress(&cinfo);
        return false;
    }
    cinfo.out_color_space = JCS_EXT_BGR;
    jpeg_start_decompress(&cinfo);
    out.create(int(cinfo.output_height), int(cinfo.output_width), CV_8UC3);
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = out.ptr<uint8_t>(int(cinfo.output_scanline));
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_decompress(&cinfo);
    const bool clean = err.num_warnings == 0;  // corrupt data: let OpenCV decide what it shows
    jpeg_destroy_decompress(&cinfo);
    return clean;
}

void png_fail(png_structp p, png_const_charp) { png_longjmp(p, 1); }
void png_quiet(png_structp, png_const_charp) {}

bool decode_png(std::FILE* f, cv::Mat& out) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_fail, png_quiet);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
        return false;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    const int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
    if (depth != 8 || (type != PNG_COLOR_TYPE_RGB && type != PNG_COLOR_TYPE_GRAY) ||
        png_get_valid(png, info, PNG_INFO_tRNS) || png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    if (type == PNG_COLOR_TYPE_GRAY) png_set_gray_to_rgb(png);
    png_set_bgr(png);
    png_read_update_info(png, info);
    const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    out.create(int(h), int(w), CV_8UC3);
    for (png_uint_32 r = 0; r < h; ++r) png_read_row(png, out.ptr<uint8_t>(int(r)), nullptr);
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

// JPEG or PNG by its first bytes; false (out empty) when the file is neither or
// the decoder did not take it whole.
bool decode_here(const std::string& path, cv::Mat& out) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    unsigned char magic[8] = {};
    const std::size_t n = std::fread(magic, 1, sizeof magic, f);
    std::rewind(f);
    static const unsigned char png_magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    bool ok = false;
    if (n >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) ok = decode_jpeg(f, out);
    else if (n == 8 && std::memcmp(magic, png_magic, 8) == 0) ok = decode_png(f, out);
    std::fclose(f);
    if (!ok) out.release();
    return ok;
}

}  // namespace

cv::Mat decode_jpeg_png(const std::string& path) {
    cv::Mat m;
    decode_here(path, m);
    return m;
}

cv::Mat load_picture(const std::string& path) {
    if (!std::ifstream(path).good()) throw image_error(path + ": no such file or not readable");
    cv::Mat m;
    if (decode_here(path, m)) return m;
    m = opencv().read_picture(path);
    if (m.empty()) throw image_error(path + ": not a picture OpenCV can read");
    return m;
}

void save_picture(const std::string& path, const cv::Mat& picture) {
    std::string why;
    if (!opencv().write_picture(path, picture, why))
        throw image_error(path + ": cannot be written" + (why.empty() ? "" : " (" + why + ")"));
}

}  // namespace imaging
