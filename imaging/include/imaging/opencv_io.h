// OpenCV's picture codecs, video reader and window, loaded only when asked for.
//
// libopencv_imgcodecs, _videoio and _highgui pull in some 240 shared libraries
// (GDAL, Qt, GStreamer, FFmpeg, ...); linking them costs every run of harris-vp
// about 140 ms in the dynamic linker before main(). So no program links them:
// they live in a small module, libhvp_opencv_io.so (built next to the programs),
// that is dlopen()ed the first time a picture format we do not decode ourselves
// (imaging::load_picture decodes JPEG and PNG with libjpeg and libpng), a video or
// a window is needed.
//
// The module is looked for at $HVP_OPENCV_IO (a file), next to the running
// program, then where the build put it.
#pragma once

#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace imaging {

// Frames of a video file, in order.
class video_reader {
public:
    virtual ~video_reader() = default;
    // The next frame (8-bit BGR); false at the end or when it cannot be decoded.
    virtual bool read(cv::Mat& frame) = 0;
};

// What the module offers. Functions report failure by their result, never by throwing.
struct opencv_io {
    // cv::imread(path, IMREAD_COLOR): empty when OpenCV cannot read it.
    cv::Mat (*read_picture)(const std::string& path);
    // cv::imwrite(path, picture); false when it fails, with OpenCV's reason in why if it gave one.
    bool (*write_picture)(const std::string& path, const cv::Mat& picture, std::string& why);
    // A reader of the video (FFmpeg when OpenCV has it), nullptr when it cannot be opened.
    std::unique_ptr<video_reader> (*open_video)(const std::string& path);
    // cv::imshow(window, picture) then cv::waitKey(1).
    void (*show)(const std::string& window, const cv::Mat& picture);
};

// The module, loaded on first use; throws image_error naming the module and the
// loader's reason when it cannot be loaded.
const opencv_io& opencv();

// Where the module was or would be loaded from (for messages).
std::string opencv_io_module_path();

}  // namespace imaging
