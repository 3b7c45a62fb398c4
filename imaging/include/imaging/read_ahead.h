// A frame source that reads ahead: while the caller (the OV7720 model, on the
// simulation's thread) uses frame n, frame n + 1 is decoded on a thread of its own,
// so decoding a sequence's or a video's pictures (several milliseconds a JPEG) runs
// on the machine's other core instead of adding to the simulation's time.
//
// It gives exactly what the source it wraps gives, in any order asked: frame n + 1
// is only a guess, and a frame asked for that was not read ahead is read there and
// then. A frame that fails to read fails when it is asked for, with the wrapped
// source's message, not when it was read ahead (a sensor that never samples it never
// sees the failure); nothing is read past the last frame. The wrapped source is
// called from one thread at a time (the caller's or the reader's, never both), so it
// needs no locking of its own. Destroying the source waits for a picture being read
// and ends the thread.
#pragma once

#include "frame_source.h"

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace hvp {

class read_ahead_source : public frame_source {
public:
    explicit read_ahead_source(std::unique_ptr<frame_source> inner);
    ~read_ahead_source() override;
    read_ahead_source(const read_ahead_source&) = delete;
    read_ahead_source& operator=(const read_ahead_source&) = delete;

    uint64_t frame_count() const override { return inner_->frame_count(); }
    cv::Mat frame(uint64_t n) override;
    std::string describe() const override { return inner_->describe(); }
    uint64_t picture_id(uint64_t n) const override { return inner_->picture_id(n); }
    void check_frames(uint64_t n) const override { inner_->check_frames(n); }

    // How many frames asked for were ready (read ahead) and how many had to be read
    // when asked; for tests and benchmarks.
    uint64_t hits() const;
    uint64_t misses() const;

private:
    enum class state { idle, asked, reading, ready };
    void loop();

    std::unique_ptr<frame_source> inner_;
    mutable std::mutex m_;
    std::condition_variable changed_;
    state state_ = state::idle;
    uint64_t ahead_ = 0;  // the frame asked for, being read or ready
    cv::Mat picture_;     // when ready: frame ahead_, or failure_
    std::exception_ptr failure_;
    uint64_t hits_ = 0, misses_ = 0;
    bool stop_ = false;
    std::thread thread_;  // started with the first frame read ahead
};

}  // namespace hvp
