// Frame sources that read no file (memory_sources.h).
#include "imaging/memory_sources.h"

#include "imaging/scene.h"

#include <algorithm>

namespace hvp {

uint64_t limit_frames(uint64_t have, uint64_t max_frames, const std::string& what) {
    if (max_frames == 0) throw frame_source_error(what + ": zero frames requested");
    return std::min(have, max_frames);
}

namespace {

class still_source : public frame_source {
public:
    still_source(cv::Mat picture, std::string what, uint64_t max_frames)
        : picture_(std::move(picture)), what_(std::move(what)), count_(limit_frames(unlimited, max_frames, what_)) {}
    uint64_t frame_count() const override { return count_; }
    cv::Mat frame(uint64_t n) override {
        check_index(n);
        return picture_;
    }
    std::string describe() const override { return what_; }
    uint64_t picture_id(uint64_t) const override { return 0; }

private:
    cv::Mat picture_;
    std::string what_;
    uint64_t count_;
};

class memory_source : public frame_source {
public:
    memory_source(std::vector<cv::Mat> frames, std::string what) : frames_(std::move(frames)), what_(std::move(what)) {
        if (frames_.empty()) throw frame_source_error(what_ + ": zero frames requested");
        for (const auto& f : frames_)
            if (f.empty()) throw frame_source_error(what_ + ": an empty picture");
    }
    uint64_t frame_count() const override { return frames_.size(); }
    cv::Mat frame(uint64_t n) override {
        check_index(n);
        return frames_[n];
    }
    std::string describe() const override { return what_; }

private:
    std::vector<cv::Mat> frames_;
    std::string what_;
};

}  // namespace

std::unique_ptr<frame_source> make_still_source(cv::Mat picture, std::string what, uint64_t max_frames) {
    return std::make_unique<still_source>(std::move(picture), std::move(what), max_frames);
}

std::unique_ptr<frame_source> make_scene_source(stereo_view view, uint64_t max_frames) {
    const bool left = view == stereo_view::left;
    return make_still_source(imaging::make_textured_scene_view(left ? 0 : 1).bgr,
                             left ? "built-in scene (left view)" : "built-in scene (right view)", max_frames);
}

std::unique_ptr<frame_source> make_memory_source(std::vector<cv::Mat> frames, std::string name) {
    return std::make_unique<memory_source>(std::move(frames), std::move(name));
}

}  // namespace hvp
