// libhvp_opencv_io.so: the OpenCV functions that need imgcodecs, videoio or highgui,
// behind imaging::opencv_io (see imaging/opencv_io.h). Loaded with dlopen only.
#include "imaging/opencv_io.h"

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

namespace {

cv::Mat read_picture(const std::string& path) {
    try {
        return cv::imread(path, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
        return cv::Mat();
    }
}

bool write_picture(const std::string& path, const cv::Mat& picture, std::string& why) {
    try {
        return cv::imwrite(path, picture);
    } catch (const cv::Exception& e) {
        why = e.msg;
        return false;
    }
}

class capture_reader : public imaging::video_reader {
public:
    bool open(const std::string& path) {
        // FFmpeg when OpenCV has it: deterministic, and it fails cleanly on a non-video,
        // where CAP_ANY would also try GStreamer and the image-sequence reader.
        const int api = cv::videoio_registry::hasBackend(cv::CAP_FFMPEG) ? cv::CAP_FFMPEG : cv::CAP_ANY;
        try {
            return cap_.open(path, api);
        } catch (const cv::Exception&) {
            return false;
        }
    }
    bool read(cv::Mat& frame) override {
        try {
            return cap_.read(frame) && !frame.empty();
        } catch (const cv::Exception&) {
            return false;
        }
    }

private:
    cv::VideoCapture cap_;
};

std::unique_ptr<imaging::video_reader> open_video(const std::string& path) {
    auto r = std::make_unique<capture_reader>();
    if (!r->open(path)) return nullptr;
    return r;
}

void show(const std::string& window, const cv::Mat& picture) {
    try {
        cv::imshow(window, picture);
        cv::waitKey(1);
    } catch (const cv::Exception&) {
        // No display: the frame is still saved and passed on; nothing to show it on.
    }
}

const imaging::opencv_io table{read_picture, write_picture, open_video, show};

}  // namespace

extern "C" __attribute__((visibility("default"))) const imaging::opencv_io* hvp_opencv_io_table() { return &table; }
