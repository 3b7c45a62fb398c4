#include "imaging/frame_writer.h"
#include "imaging/background_work.h"
#include "imaging/png_deflate.h"

#include <exception>

namespace imaging {

frame_writer::frame_writer(std::size_t max_queued, int level)
    : max_queued_(max_queued ? max_queued : 1), level_(level), thread_([this] { loop(); }) {}

frame_writer::~frame_writer() {
    {
        std::lock_guard<std::mutex> l(m_);
        stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
}

void frame_writer::write(std::string path, const harris::image555& frame) {
    harris::image555 copy;
    {
        std::lock_guard<std::mutex> l(m_);
        if (!spare_.empty()) {
            copy = std::move(spare_.back());
            spare_.pop_back();
        }
    }
    copy.width = frame.width;
    copy.height = frame.height;
    copy.pixels.assign(frame.pixels.begin(), frame.pixels.end());
    write(std::move(path), std::move(copy));
}

void frame_writer::write(std::string path, harris::image555&& frame) {
    std::unique_lock<std::mutex> l(m_);
    changed_.wait(l, [&] { return queue_.size() < max_queued_; });
    queue_.push_back(job{std::move(path), std::move(frame)});
    changed_.notify_all();
}

void frame_writer::drain() {
    // Only waits: an encoder of its own here would finish the last picture sooner, but its
    // fresh buffers (~450 pages, a fault each) cost about what the encoding saves.
    std::unique_lock<std::mutex> l(m_);
    changed_.wait(l, [&] { return queue_.empty() && busy_ == 0; });
}

std::string frame_writer::error() const {
    std::lock_guard<std::mutex> l(m_);
    return error_;
}

uint64_t frame_writer::written() const {
    std::lock_guard<std::mutex> l(m_);
    return written_;
}

void frame_writer::write_front(std::unique_lock<std::mutex>& l, png_deflate_encoder* enc,
                               const std::string& enc_failure) {
    job j = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    changed_.notify_all();  // room in the queue
    l.unlock();
    std::string why;
    if (enc) {
        try {
            const background_work_scope working;
            enc->write(j.path, j.frame);
        } catch (const std::exception& e) {
            why = e.what();
        }
    } else {
        why = j.path + ": not written (" + enc_failure + ")";
    }
    l.lock();
    if (spare_.size() < max_queued_ + 2) spare_.push_back(std::move(j.frame));
    --busy_;
    if (why.empty())
        ++written_;
    else if (error_.empty())
        error_ = why;
    changed_.notify_all();
}

void frame_writer::loop() {
    std::string failed;
    std::unique_ptr<png_deflate_encoder> enc;
    try {
        enc = std::make_unique<png_deflate_encoder>(level_);
    } catch (const std::exception& e) {
        failed = e.what();
    }
    std::unique_lock<std::mutex> l(m_);
    if (!failed.empty()) error_ = failed;
    for (;;) {
        changed_.wait(l, [&] { return stop_ || !queue_.empty(); });
        if (queue_.empty()) return;  // stop_, and everything written
        write_front(l, enc.get(), failed);
    }
}

}  // namespace imaging
