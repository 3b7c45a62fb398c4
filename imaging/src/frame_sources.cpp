#include "imaging/frame_sources.h"

#include "imaging/opencv_io.h"
#include "imaging/read_ahead.h"
#include "imaging/rgb555.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <thread>

namespace hvp {
namespace fs = std::filesystem;

namespace {

cv::Mat load(const std::string& path, cv::Mat reuse = cv::Mat()) {
    try {
        return imaging::load_picture(path, std::move(reuse));
    } catch (const imaging::image_error& e) {
        throw frame_source_error(e.what());
    }
}

// The pictures a source handed out last, so that the next one is decoded into the
// pixels of one that nobody holds any more (the sensor drops each once converted):
// fresh memory would cost a page fault each 4 KB at every picture.
class picture_buffers {
public:
    // A buffer only this holds (or an empty one), to decode into; the picture decoded
    // is then kept in it by the caller.
    cv::Mat& spare() {
        for (cv::Mat& m : kept_)
            if (m.empty() || (m.u && __atomic_load_n(&m.u->refcount, __ATOMIC_ACQUIRE) == 1)) return m;
        cv::Mat& m = kept_[next_++ % kept_.size()];
        m.release();  // all held: whoever holds that one keeps it, the next picture is new
        return m;
    }

private:
    // One with the sensor, one read ahead, one being read.
    std::array<cv::Mat, 3> kept_;
    unsigned next_ = 0;
};

// A list of picture files, read when asked for (a long sequence need not fit in memory).
class file_list_source : public frame_source {
public:
    file_list_source(std::vector<std::string> files, std::string what, uint64_t max_frames)
        : files_(std::move(files)),
          what_(std::move(what)),
          count_(limit_frames(files_.size(), max_frames, what_)),
          first_(load(files_.front())) {}  // an unreadable first picture fails now, not mid-run
    uint64_t frame_count() const override { return count_; }
    cv::Mat frame(uint64_t n) override {
        check_index(n);
        if (n == 0 && !first_.empty()) return std::move(first_);  // read by the constructor: not read twice
        cv::Mat& into = buffers_.spare();
        into = load(files_[n], into);
        return into;
    }
    std::string describe() const override { return what_; }
    void check_frames(uint64_t n) const override {
        // Frame 0 was read whole by the constructor. The rest in two halves, the second on
        // a thread of its own (nothing else runs yet: the machine's other core is free);
        // the first damaged picture is the first half's if it has one.
        const uint64_t end = std::min(n, count_);
        if (end <= 1) return;
        const uint64_t mid = 1 + (end - 1) / 2;
        std::exception_ptr later;
        std::atomic<bool> stop{false};  // the first half failed: the second's answer is not needed
        std::thread second;
        if (mid < end) second = std::thread([&] { later = check_range(mid, end, &stop); });
        std::exception_ptr first = check_range(1, mid, nullptr);
        stop = bool(first);
        if (second.joinable()) second.join();
        if (first) std::rethrow_exception(first);
        if (later) std::rethrow_exception(later);
    }

private:
    // The first failure among frames [from, to), or none; gives up once *stop is set.
    std::exception_ptr check_range(uint64_t from, uint64_t to, const std::atomic<bool>* stop) const {
        for (uint64_t i = from; i < to && !(stop && *stop); ++i) {
            try {
                imaging::check_picture(files_[i]);
            } catch (const imaging::image_error& e) {
                return std::make_exception_ptr(
                    frame_source_error(what_ + ": frame " + std::to_string(i) + ": " + e.what()));
            } catch (...) {
                return std::current_exception();
            }
        }
        return nullptr;
    }

    std::vector<std::string> files_;
    std::string what_;
    uint64_t count_;
    cv::Mat first_;  // frame 0 until it is asked for
    picture_buffers buffers_;
};

class video_source : public frame_source {
public:
    video_source(const std::string& path, uint64_t max_frames) : path_(path), what_("video " + path) {
        if (!std::ifstream(path).good()) throw frame_source_error(path + ": no such file or not readable");
        open();
        // Count by decoding: CAP_PROP_FRAME_COUNT is an estimate for some containers,
        // and the frame count is a contract (asking past the end is an error). Only as far
        // as the frames asked for (and the first, which says it is a video at all): a long video
        // is not decoded to its end before a short run.
        uint64_t n = 0;
        cv::Mat m;
        while ((n == 0 || n < max_frames) && cap_->read(m)) ++n;
        if (n == 0) throw frame_source_error(path + ": not a video OpenCV can read (no frame decoded)");
        count_ = limit_frames(n, max_frames, what_);
        open();
    }
    uint64_t frame_count() const override { return count_; }
    cv::Mat frame(uint64_t n) override {
        check_index(n);
        if (n + 1 == next_ && !last_.empty()) return last_;
        if (n < next_) open();  // going back: decode again from the start
        cv::Mat m;
        while (next_ <= n) {
            if (!cap_->read(m))
                throw frame_source_error(what_ + ": frame " + std::to_string(next_) + " could not be decoded");
            ++next_;
        }
        last_ = m.clone();
        return last_;
    }
    std::string describe() const override { return what_; }

private:
    void open() {
        cap_.reset();
        // OpenCV's video reader lives in a module loaded on first use (imaging/opencv_io.h).
        const imaging::opencv_io* io = nullptr;
        try {
            io = &imaging::opencv();
        } catch (const imaging::image_error& e) {
            throw frame_source_error(path_ + ": " + e.what());
        }
        cap_ = io->open_video(path_);
        if (!cap_) throw frame_source_error(path_ + ": not a video OpenCV can read");
        next_ = 0;
        last_.release();
    }
    std::string path_, what_;
    std::unique_ptr<imaging::video_reader> cap_;
    uint64_t count_ = 0, next_ = 0;
    cv::Mat last_;
};

bool is_picture_name(const fs::path& p) {
    static const char* exts[] = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".ppm", ".pgm", ".pnm", ".webp"};
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return std::find(std::begin(exts), std::end(exts), e) != std::end(exts);
}

bool is_video_name(const std::string& path) {
    static const char* exts[] = {".avi", ".mp4", ".mkv", ".mov", ".mjpeg", ".mjpg", ".webm", ".mpg", ".mpeg", ".m4v"};
    std::string e = fs::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return std::find(std::begin(exts), std::end(exts), e) != std::end(exts);
}

std::string numbered(const std::string& pattern, long i) {
    std::vector<char> buf(pattern.size() + 32);
    std::snprintf(buf.data(), buf.size(), pattern.c_str(), i);
    return buf.data();
}

}  // namespace

std::unique_ptr<frame_source> make_picture_source(const std::string& path, uint64_t max_frames) {
    return make_still_source(load(path), "picture " + path, max_frames);
}

std::unique_ptr<frame_source> make_sequence_source(const std::string& pattern, uint64_t max_frames) {
    // Exactly one integer conversion (%d, %04d, ...) and no other '%': the pattern goes to snprintf.
    const auto pct = pattern.find('%');
    const auto d = pattern.find_first_of("di", pct);
    if (pct == std::string::npos || d == std::string::npos || pattern.find('%', d) != std::string::npos ||
        pattern.find_first_not_of("0123456789", pct + 1) != d)
        throw frame_source_error(pattern +
                                 ": a sequence pattern needs exactly one %d-style number (e.g. img_%04d.png)");
    long first = fs::exists(numbered(pattern, 0)) ? 0 : 1;
    std::vector<std::string> files;
    for (long i = first; fs::exists(numbered(pattern, i)); ++i) files.push_back(numbered(pattern, i));
    if (files.empty()) throw frame_source_error(pattern + ": no picture numbered 0 or 1 (empty sequence)");
    return std::make_unique<read_ahead_source>(
        std::make_unique<file_list_source>(std::move(files), "sequence " + pattern, max_frames));
}

std::unique_ptr<frame_source> make_folder_source(const std::string& dir, uint64_t max_frames) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw frame_source_error(dir + ": no such folder");
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_regular_file() && is_picture_name(e.path())) files.push_back(e.path().string());
    if (ec) throw frame_source_error(dir + ": folder cannot be read (" + ec.message() + ")");
    if (files.empty()) throw frame_source_error(dir + ": empty folder (no picture files in it)");
    std::sort(files.begin(), files.end());
    return std::make_unique<read_ahead_source>(
        std::make_unique<file_list_source>(std::move(files), "folder " + dir, max_frames));
}

std::unique_ptr<frame_source> make_video_source(const std::string& path, uint64_t max_frames) {
    return std::make_unique<read_ahead_source>(std::make_unique<video_source>(path, max_frames));
}

std::unique_ptr<frame_source> open_frame_source(const std::string& spec, uint64_t max_frames) {
    if (spec == "scene:left" || spec == "scene") return make_scene_source(stereo_view::left, max_frames);
    if (spec == "scene:right") return make_scene_source(stereo_view::right, max_frames);
    if (spec.empty()) throw frame_source_error("empty frame source name");
    std::error_code ec;
    if (fs::is_directory(spec, ec)) return make_folder_source(spec, max_frames);
    if (spec.find('%') != std::string::npos) return make_sequence_source(spec, max_frames);
    if (is_video_name(spec)) return make_video_source(spec, max_frames);
    return make_picture_source(spec, max_frames);
}

}  // namespace hvp
