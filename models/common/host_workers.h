// Host threads for a model's untimed arithmetic: plain C++ work that a model splits
// into independent parts while its SystemC process waits for all of them, so that a
// simulation on a machine with spare cores computes a phase faster. Nothing here is
// simulated: no SystemC call may be made from a part (the kernel is not thread-safe),
// and the parts must touch disjoint data, so that the result is the same however many
// threads there are and however the host schedules them.
//
//   host_workers w(2);               // this thread and one more
//   w.run(parts, [&](unsigned k) { ... part k of parts ... });
//
// The caller and the workers take the parts in order, each the next one not taken, so a
// thread the host is slow to run takes fewer. run() returns when every part has; an
// exception in a part is rethrown there, the lowest part's.
//
// Waking a sleeping thread costs 0.2 to 0.3 ms on a virtual machine (measured on the
// project's 2-core CI host: a futex wake of an idle vCPU), about what a phase's part
// takes. So a worker that finishes a part spins for `spin` before it sleeps (pausing,
// and yielding the core to any other runnable thread of the host), as the next run()
// of a simulation comes within that in the common case (the accelerator's phases are
// some 0.3 to 1 ms of host time apart); the caller spins the same way for the workers.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#ifdef __linux__
#include <sched.h>
#endif

namespace hvp {

class host_workers {
public:
    using clock = std::chrono::steady_clock;

    // `threads` counts the calling thread: 1 runs every part on the caller. No more than
    // the cores this process may run on (usable_cores()): a worker spinning on the core its
    // caller needs would halve the caller's speed.
    // `others_busy` (may be null) counts the program's other threads at work: worker i takes
    // parts only while a core is left for it beside the caller's and theirs (i + 1 < cores
    // - busy), else it sleeps until the next job, so that its parts cost them nothing.
    explicit host_workers(unsigned threads, const std::atomic<int>* others_busy = nullptr,
                          clock::duration spin = std::chrono::milliseconds(2))
        : cores_(usable_cores()),
          extra_(std::min(threads, cores_) > 1 ? std::min(threads, cores_) - 1 : 0),
          spin_(spin),
          others_busy_(others_busy) {}
    ~host_workers() {
        {
            std::lock_guard<std::mutex> l(m_);
            stop_.store(true);
        }
        start_.notify_all();
        for (auto& t : threads_) t.join();
    }
    host_workers(const host_workers&) = delete;
    host_workers& operator=(const host_workers&) = delete;

    unsigned threads() const { return extra_ + 1; }

    // The cores the process may run on (its CPU affinity), at least 1.
    static unsigned usable_cores() {
#ifdef __linux__
        cpu_set_t set;
        if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
        return std::max(1u, std::thread::hardware_concurrency());
    }

    static constexpr unsigned max_parts = 0xFFFFF;

    // Runs part(0) .. part(parts - 1), parts <= max_parts.
    void run(unsigned parts, const std::function<void(unsigned)>& part) {
        if (parts == 0) return;
        if (parts > max_parts) throw std::invalid_argument("host_workers: more than 2^20 - 1 parts");
        if (extra_ == 0 || parts == 1) {
            for (unsigned k = 0; k < parts; ++k) part(k);
            return;
        }
        while (slots_.size() < extra_) {
            slots_.emplace_back(new slot);
            threads_.emplace_back([this, i = unsigned(slots_.size() - 1)] { loop(i); });
        }
        std::vector<std::exception_ptr> failed(parts);
        // The job, then the claims: a worker that claims a part sees the job it belongs to.
        part_ = &part;
        failed_ = &failed;
        pending_.store(parts);
        claims_.store((++jobs_ << 40) | uint64_t(parts) << 20);
        for (auto& sl : slots_) sl->ticket.fetch_add(1);
        if (sleepers_.load() > 0) {
            std::lock_guard<std::mutex> l(m_);
            start_.notify_all();
        }
        take_parts();
        if (!spin_until([&] { return pending_.load() == 0; })) {
            std::unique_lock<std::mutex> l(m_);
            caller_waits_ = true;
            done_.wait(l, [&] { return pending_.load() == 0; });
            caller_waits_ = false;
        }
        for (auto& e : failed)
            if (e) std::rethrow_exception(e);
    }

private:
    struct slot {
        std::atomic<uint64_t> ticket{0};  // moves on with each job
    };

    // Parts are claimed in order by whichever thread is free: a worker the host has not
    // scheduled yet (its core busy with the picture reader or the PNG writer) leaves its
    // parts to the others, so that nobody waits for it.
    // A claim is one fetch_add on claims_, which holds the job's part count and the next
    // part (parts << 20 | next): a thread still looking at the job before gets a number
    // past that job's parts, and leaves, however late it comes.
    void take_parts() {
        for (;;) {
            const uint64_t c = claims_.fetch_add(1);
            const unsigned parts = unsigned(c >> 20 & 0xFFFFF), k = unsigned(c & 0xFFFFF);
            if (k >= parts) return;
            try {
                (*part_)(k);
            } catch (...) {
                (*failed_)[k] = std::current_exception();
            }
            if (pending_.fetch_sub(1) == 1) {
                std::lock_guard<std::mutex> l(m_);
                if (caller_waits_) done_.notify_all();
            }
        }
    }

    // Polls `ready` for up to spin_: true as soon as it holds.
    template <class F>
    bool spin_until(F ready) const {
        const clock::time_point end = clock::now() + spin_;
        for (unsigned n = 1;; ++n) {
            if (ready()) return true;
            if (n % 64 == 0) {
                if (clock::now() >= end) return ready();
                std::this_thread::yield();  // the core to whatever else the host has to run
            }
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        }
    }

    // Whether worker `index` has a core of its own now.
    bool core_free(unsigned index) const {
        return !others_busy_ || int(index) + 1 < int(cores_) - others_busy_->load(std::memory_order_relaxed);
    }

    void loop(unsigned index) {
        slot& s = *slots_[index];
        uint64_t seen = 0;
        for (;;) {
            const bool job = spin_until([&] { return s.ticket.load() != seen || stop_.load() || !core_free(index); });
            if (stop_.load()) return;
            if (!job || s.ticket.load() == seen) {  // spun out, or its core is wanted: sleep
                std::unique_lock<std::mutex> l(m_);
                sleepers_.fetch_add(1);
                start_.wait(l, [&] { return stop_.load() || s.ticket.load() != seen; });
                sleepers_.fetch_sub(1);
                if (stop_.load()) return;
            }
            seen = s.ticket.load();
            if (core_free(index)) take_parts();
        }
    }

    const unsigned cores_, extra_;
    const clock::duration spin_;
    const std::atomic<int>* const others_busy_;
    std::vector<std::unique_ptr<slot>> slots_;  // one a worker
    std::vector<std::thread> threads_;
    std::mutex m_;
    std::condition_variable start_, done_;
    // The job: written by run() before claims_ is set, read by a thread after it claims.
    const std::function<void(unsigned)>* part_ = nullptr;
    std::vector<std::exception_ptr>* failed_ = nullptr;
    uint64_t jobs_ = 0;  // the caller's own count (bits 40.. of claims_ tell the jobs apart)
    std::atomic<uint64_t> claims_{0};
    std::atomic<unsigned> pending_{0}, sleepers_{0};
    std::atomic<bool> stop_{false};  // set under m_, so that a sleeping worker sees it
    bool caller_waits_ = false;      // under m_
};

}  // namespace hvp
