// Writes the displayed frames as compressed PNGs on a thread of its own, so that
// encoding (several milliseconds a picture, png_deflate.h) runs on the machine's
// other core instead of adding to the simulation's time.
//
// The queue is bounded: when the writer falls behind by max_queued pictures,
// write() waits, so a long run's memory stays flat. Failures do not throw on the
// writer's thread: the first one is kept for error().
#pragma once

#include "harris/pipeline.h"

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace imaging {

class png_deflate_encoder;

class frame_writer {
public:
    explicit frame_writer(std::size_t max_queued = 4, int level = 1);
    ~frame_writer();  // writes what is queued, then stops the thread
    frame_writer(const frame_writer&) = delete;
    frame_writer& operator=(const frame_writer&) = delete;

    // Queues the frame to be written to path as a PNG (the folder must exist). A frame
    // given by reference is copied into a picture buffer the writer has finished with
    // (no allocation, no fresh pages a frame).
    void write(std::string path, const harris::image555& frame);
    void write(std::string path, harris::image555&& frame);
    // Returns once every queued frame is written (or failed).
    void drain();
    // The first failure, naming the file; "" when every write succeeded.
    std::string error() const;
    uint64_t written() const;

private:
    struct job {
        std::string path;
        harris::image555 frame;
    };
    void loop();
    // Takes the front job (l held, queue not empty), writes it with l released.
    void write_front(std::unique_lock<std::mutex>& l, png_deflate_encoder* enc, const std::string& enc_failure);

    const std::size_t max_queued_;
    const int level_;
    mutable std::mutex m_;
    std::condition_variable changed_;
    std::deque<job> queue_;
    std::vector<harris::image555> spare_;  // written pictures' buffers, for the next copies
    unsigned busy_ = 0;                    // jobs being written by the writer thread
    bool stop_ = false;
    std::string error_;
    uint64_t written_ = 0;
    std::thread thread_;
};

}  // namespace imaging
