#include "imaging/read_ahead.h"
#include "imaging/background_work.h"

#include <utility>

namespace hvp {

read_ahead_source::read_ahead_source(std::unique_ptr<frame_source> inner) : inner_(std::move(inner)) {}

read_ahead_source::~read_ahead_source() {
    {
        std::lock_guard<std::mutex> l(m_);
        stop_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
}

cv::Mat read_ahead_source::frame(uint64_t n) {
    check_index(n);
    cv::Mat picture;
    std::exception_ptr failure;
    bool have = false;
    {
        std::unique_lock<std::mutex> l(m_);
        if (state_ == state::asked && ahead_ != n) state_ = state::idle;  // not begun: not wanted
        // A read under way finishes first, whichever frame it is: the source is not shared.
        changed_.wait(l, [&] { return state_ != state::asked && state_ != state::reading; });
        if (state_ == state::ready && ahead_ == n) {
            picture = std::move(picture_);
            failure = std::exchange(failure_, nullptr);
            have = true;
            ++hits_;
        } else {
            ++misses_;
        }
        picture_.release();
        failure_ = nullptr;
        state_ = state::idle;
    }
    if (!have) {
        try {
            const imaging::background_work_scope working;
            picture = inner_->frame(n);
        } catch (...) {
            failure = std::current_exception();
        }
    }
    if (failure) std::rethrow_exception(failure);  // the sensor stops: nothing more to read
    if (n + 1 < frame_count()) {
        {
            std::lock_guard<std::mutex> l(m_);
            ahead_ = n + 1;
            state_ = state::asked;
        }
        if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
        changed_.notify_all();
    }
    return picture;
}

void read_ahead_source::loop() {
    std::unique_lock<std::mutex> l(m_);
    for (;;) {
        changed_.wait(l, [&] { return stop_ || state_ == state::asked; });
        if (stop_) return;
        state_ = state::reading;
        const uint64_t n = ahead_;
        l.unlock();
        cv::Mat picture;
        std::exception_ptr failure;
        try {
            const imaging::background_work_scope working;
            picture = inner_->frame(n);
        } catch (...) {
            failure = std::current_exception();
        }
        l.lock();
        picture_ = std::move(picture);
        failure_ = failure;
        state_ = state::ready;
        changed_.notify_all();
    }
}

uint64_t read_ahead_source::hits() const {
    std::lock_guard<std::mutex> l(m_);
    return hits_;
}

uint64_t read_ahead_source::misses() const {
    std::lock_guard<std::mutex> l(m_);
    return misses_;
}

}  // namespace hvp
