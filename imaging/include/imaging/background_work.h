// How many of the program's background threads are working right now: the picture
// reader decoding the next picture, the PNG writer encoding one. The simulation's host
// threads (models/common/host_workers.h) read it to leave those threads their cores:
// on a 2-core machine a band of the accelerator's arithmetic on the second core while it
// decodes or encodes only delays both (docs/benchmarks.md).
#pragma once

#include <atomic>

namespace imaging {

// The count, one for the whole program.
inline std::atomic<int>& background_work() {
    static std::atomic<int> working{0};
    return working;
}

// Counts the current thread as working for its lifetime.
class background_work_scope {
public:
    background_work_scope() { background_work().fetch_add(1); }
    ~background_work_scope() { background_work().fetch_sub(1); }
    background_work_scope(const background_work_scope&) = delete;
    background_work_scope& operator=(const background_work_scope&) = delete;
};

}  // namespace imaging
