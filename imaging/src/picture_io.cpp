// Reading pictures without libopencv_imgcodecs at startup (imaging/opencv_io.h):
// JPEG and PNG, the formats the platform's inputs come in, are decoded here with
// libjpeg and libpng exactly as OpenCV decodes them (the same libraries, the same
// settings: libjpeg's defaults with BGR output, 8-bit PNG rows as stored). Files
// these decoders do not take whole (EXIF orientation, CMYK, 16-bit, palettes,
// transparency, interlacing) go to OpenCV, after they have been decoded here once
// to check them; other formats go to OpenCV.
//
// A damaged JPEG or PNG is an error, never a picture: libjpeg's warnings (corrupt
// entropy data, a premature end, which it would fill with grey) and libpng's errors
// (a CRC mismatch, a truncated stream) name the file and what the library said.
#include "imaging/opencv_io.h"
#include "imaging/rgb555.h"

#include <jpeglib.h>
#include <png.h>

#include <unistd.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace imaging {

namespace {

// Only trivially destructible locals between setjmp and longjmp in these decoders:
// the picture lives in the caller's frame.

enum class outcome { decoded, not_ours, broken };

struct jpeg_error : jpeg_error_mgr {
    std::jmp_buf jump;
    char why[JMSG_LENGTH_MAX];
};

[[noreturn]] void jpeg_fail(j_common_ptr c) {
    auto* e = static_cast<jpeg_error*>(c->err);
    e->format_message(c, e->why);
    std::longjmp(e->jump, 1);
}
// msg_level -1 is a warning: corrupt data or a premature end, which libjpeg would
// paper over. Those end the decode as errors do; trace messages (>= 0) are ignored.
void jpeg_message(j_common_ptr c, int msg_level) {
    if (msg_level < 0) jpeg_fail(c);
}

bool is_exif(const jpeg_saved_marker_ptr m) {
    return m->marker == JPEG_APP0 + 1 && m->data_length >= 6 && std::memcmp(m->data, "Exif\0\0", 6) == 0;
}

// scale_denom 8 (a check, or a file OpenCV will decode): libjpeg decodes every coefficient (so damage is found)
// but reconstructs an eighth of the picture, several times faster than a full decode.
outcome decode_jpeg(std::FILE* f, cv::Mat& out, std::string& why, bool check_only) {
    jpeg_decompress_struct cinfo;
    jpeg_error err;
    cinfo.err = jpeg_std_error(&err);
    err.error_exit = jpeg_fail;
    err.emit_message = jpeg_message;
    err.why[0] = 0;
    if (setjmp(err.jump)) {
        jpeg_destroy_decompress(&cinfo);
        why = std::string("corrupt or truncated JPEG (libjpeg: ") + err.why + ")";
        return outcome::broken;
    }
    jpeg_create_decompress(&cinfo);
    jpeg_stdio_src(&cinfo, f);
    jpeg_save_markers(&cinfo, JPEG_APP0 + 1, 0xFFFF);
    jpeg_read_header(&cinfo, TRUE);
    // EXIF may rotate the picture (cv::imread applies it), and OpenCV converts CMYK itself.
    bool ours = cinfo.num_components == 1 || cinfo.num_components == 3;
    for (jpeg_saved_marker_ptr m = cinfo.marker_list; m; m = m->next) ours = ours && !is_exif(m);
    if (ours) cinfo.out_color_space = JCS_EXT_BGR;
    if (check_only || !ours) cinfo.scale_denom = 8;
    jpeg_start_decompress(&cinfo);
    const bool whole = ours && !check_only;
    // Not ours or only checked: every row into the same scratch row.
    out.create(whole ? int(cinfo.output_height) : 1, int(cinfo.output_width * cinfo.output_components), CV_8U);
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = out.ptr<uint8_t>(whole ? int(cinfo.output_scanline) : 0);
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_decompress(&cinfo);
    jpeg_destroy_decompress(&cinfo);
    if (!whole) return ours ? outcome::decoded : outcome::not_ours;
    out = out.reshape(3);
    return outcome::decoded;
}

struct png_error_text {
    char why[256];
};

[[noreturn]] void png_fail(png_structp p, png_const_charp msg) {
    auto* e = static_cast<png_error_text*>(png_get_error_ptr(p));
    std::snprintf(e->why, sizeof e->why, "%s", msg ? msg : "unknown error");
    png_longjmp(p, 1);
}
void png_quiet(png_structp, png_const_charp) {}  // warnings: benign (an odd ICC profile, a bad ancillary chunk)

outcome decode_png(std::FILE* f, cv::Mat& out, std::string& why, bool check_only) {
    png_error_text err{};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, png_fail, png_quiet);
    if (!png) return outcome::not_ours;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
        why = std::string("corrupt or truncated PNG (libpng: ") + err.why + ")";
        return outcome::broken;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    const int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
    // Palette PNGs too: harris-vp writes its few-colour frames so (png_deflate.h).
    const bool ours =
        depth == 8 && (type == PNG_COLOR_TYPE_RGB || type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_PALETTE) &&
        !png_get_valid(png, info, PNG_INFO_tRNS) && png_get_interlace_type(png, info) == PNG_INTERLACE_NONE;
    const bool whole = ours && !check_only;
    const int passes = png_set_interlace_handling(png);
    if (whole) {
        if (type == PNG_COLOR_TYPE_GRAY) png_set_gray_to_rgb(png);
        if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
        png_set_bgr(png);
    }
    png_read_update_info(png, info);
    const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    // Not ours or only checked: every row (of every pass) into the same scratch row.
    out.create(whole ? int(h) : 1, int(png_get_rowbytes(png, info)), CV_8U);
    for (int pass = 0; pass < passes; ++pass)
        for (png_uint_32 r = 0; r < h; ++r) png_read_row(png, out.ptr<uint8_t>(whole ? int(r) : 0), nullptr);
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    if (!whole) return ours ? outcome::decoded : outcome::not_ours;
    out = out.reshape(3, int(h));
    (void)w;
    return outcome::decoded;
}

enum class kind { jpeg, png, other, unreadable };

kind sniff(std::FILE* f) {
    if (!f) return kind::unreadable;
    unsigned char magic[8] = {};
    const std::size_t n = std::fread(magic, 1, sizeof magic, f);
    std::rewind(f);
    static const unsigned char png_magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (n >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) return kind::jpeg;
    if (n == 8 && std::memcmp(magic, png_magic, 8) == 0) return kind::png;
    return kind::other;
}

// JPEG or PNG by its first bytes: decoded (whole, or only checked), not ours (out
// empty: another format, or one OpenCV must read), or broken (why says how).
outcome decode_here(const std::string& path, cv::Mat& out, std::string& why, bool check_only) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    outcome r = outcome::not_ours;
    switch (sniff(f)) {
    case kind::jpeg: r = decode_jpeg(f, out, why, check_only); break;
    case kind::png: r = decode_png(f, out, why, check_only); break;
    default: break;
    }
    if (f) std::fclose(f);
    if (r != outcome::decoded || check_only) out.release();
    return r;
}

void require_readable(const std::string& path) {
    if (!std::ifstream(path).good()) throw image_error(path + ": no such file or not readable");
}

}  // namespace

cv::Mat decode_jpeg_png(const std::string& path) {
    cv::Mat m;
    std::string why;
    if (decode_here(path, m, why, false) == outcome::broken) throw image_error(path + ": " + why);
    return m;
}

cv::Mat load_picture(const std::string& path) { return load_picture(path, cv::Mat()); }

cv::Mat load_picture(const std::string& path, cv::Mat reuse) {
    require_readable(path);
    // The decoders make a one-channel picture of 3 x width bytes a row, then view it as BGR.
    cv::Mat m = reuse.isContinuous() && reuse.channels() == 3 ? reuse.reshape(1) : cv::Mat();
    reuse.release();
    std::string why;
    switch (decode_here(path, m, why, false)) {
    case outcome::decoded: return m;
    case outcome::broken: throw image_error(path + ": " + why);
    case outcome::not_ours: break;
    }
    m = opencv().read_picture(path);
    if (m.empty()) throw image_error(path + ": not a picture OpenCV can read");
    return m;
}

void check_picture(const std::string& path) {
    require_readable(path);
    cv::Mat scratch;
    std::string why;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    const kind k = sniff(f);
    if (f) std::fclose(f);
    if (k == kind::other) {
        load_picture(path);  // a format only OpenCV reads: only reading it tells
        return;
    }
    if (decode_here(path, scratch, why, true) == outcome::broken) throw image_error(path + ": " + why);
}

namespace {

// OpenCV's exception text ("OpenCV(4.6.0) file:line: error: (-2:Unspecified error) WHY
// in function 'f'\n") down to WHY, on one line.
std::string opencv_reason(std::string why) {
    const auto e = why.find("error: (");
    if (e != std::string::npos && why.find(") ", e) != std::string::npos) why = why.substr(why.find(") ", e) + 2);
    const auto f = why.find(" in function ");
    if (f != std::string::npos) why.resize(f);
    for (char& c : why)
        if (c == '\n' || c == '\r') c = ' ';
    while (!why.empty() && why.back() == ' ') why.pop_back();
    return why;
}

}  // namespace

bool can_create_in(const std::string& dir) {
    // access(2) also says no on a read-only file system; the probe, made and removed
    // again, catches what it says yes to for root (/proc, where nothing can be made).
    if (::access(dir.c_str(), W_OK | X_OK) != 0) return false;
    std::string probe = dir + "/.harris-vp-probe-XXXXXX";
    if (!::mkdtemp(probe.data())) return false;
    ::rmdir(probe.c_str());
    return true;
}

std::string why_not_writable(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) return "is a folder";
    if (fs::exists(path, ec)) return ::access(path.c_str(), W_OK) == 0 ? "" : "file cannot be written";
    const fs::path dir = fs::absolute(path).parent_path();
    if (!fs::is_directory(dir, ec)) return "no folder " + dir.string() + " to write it in";
    if (!can_create_in(dir.string())) return "cannot be created (" + dir.string() + " cannot be written)";
    return "";
}

void save_picture(const std::string& path, const cv::Mat& picture) {
    std::string why;
    if (opencv().write_picture(path, picture, why)) return;
    why = opencv_reason(why);
    throw image_error(path + ": cannot be written" + (why.empty() ? "" : " (" + why + ")"));
}

}  // namespace imaging
