// host_workers (models/common/host_workers.h): every part of every job runs exactly once,
// whatever the threads and however the jobs follow each other; a part's exception reaches
// the caller after the other parts ran; one thread runs the parts in order on the caller.
#include "host_workers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using std::chrono::milliseconds;

// Jobs back to back, as a simulation's phases come: each part counts itself once.
void expect_each_part_once(hvp::host_workers& w, unsigned parts, unsigned jobs) {
    for (unsigned j = 0; j < jobs; ++j) {
        std::vector<std::atomic<unsigned>> runs(parts);
        w.run(parts, [&](unsigned k) {
            ASSERT_LT(k, parts);
            runs[k].fetch_add(1);
        });
        for (unsigned k = 0; k < parts; ++k) ASSERT_EQ(runs[k].load(), 1u) << "job " << j << ", part " << k;
    }
}

TEST(host_workers, every_part_of_every_job_runs_once) {
    for (unsigned threads : {1u, 2u, 4u}) {
        hvp::host_workers w(threads);
        EXPECT_EQ(w.threads(), std::min(threads, hvp::host_workers::usable_cores()));
        for (unsigned parts : {1u, 2u, 3u, 7u, 64u}) {
            SCOPED_TRACE(std::to_string(threads) + " threads, " + std::to_string(parts) + " parts");
            expect_each_part_once(w, parts, 300);
        }
    }
}

// Workers that no longer spin (no spin at all, or a job after their spin ran out) sleep
// and are woken by the next job.
TEST(host_workers, sleeping_workers_wake_for_the_next_job) {
    hvp::host_workers no_spin(3, nullptr, milliseconds(0));
    expect_each_part_once(no_spin, 6, 300);
    hvp::host_workers short_spin(2, nullptr, milliseconds(1));
    for (int i = 0; i < 3; ++i) {
        std::this_thread::sleep_for(milliseconds(5));
        expect_each_part_once(short_spin, 4, 1);
    }
}

TEST(host_workers, no_more_threads_than_the_process_has_cores) {
    EXPECT_GE(hvp::host_workers::usable_cores(), 1u);
    EXPECT_EQ(hvp::host_workers(1000).threads(), hvp::host_workers::usable_cores());
    EXPECT_EQ(hvp::host_workers(0).threads(), 1u);
}

TEST(host_workers, the_parts_run_at_once_on_several_threads) {
    if (hvp::host_workers::usable_cores() < 2) GTEST_SKIP() << "one core: the workers are the caller";
    hvp::host_workers w(2, nullptr, milliseconds(0));
    // Part 1 waits until part 0 has started and part 0 until part 1 has: only two
    // threads at once finish this.
    std::atomic<int> started{0};
    std::vector<std::thread::id> ran(2);
    std::atomic<bool> both{true};
    w.run(2, [&](unsigned k) {
        ran[k] = std::this_thread::get_id();
        started.fetch_add(1);
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (started.load() < 2)
            if (std::chrono::steady_clock::now() > give_up) {
                both = false;  // the other part never started alongside
                return;
            } else {
                std::this_thread::yield();
            }
    });
    EXPECT_TRUE(both.load());
    EXPECT_NE(ran[0], ran[1]);
}

// While the program's other threads hold the cores beside the caller's, the workers take
// no part: the caller runs them all; once those threads are done, the workers help again.
TEST(host_workers, workers_leave_the_cores_the_programs_other_threads_use) {
    if (hvp::host_workers::usable_cores() != 2) GTEST_SKIP() << "written for two cores";
    std::atomic<int> busy{1};
    hvp::host_workers w(2, &busy);
    const std::thread::id caller = std::this_thread::get_id();
    for (int job = 0; job < 50; ++job) {
        std::atomic<unsigned> elsewhere{0};
        w.run(8, [&](unsigned) {
            if (std::this_thread::get_id() != caller) elsewhere.fetch_add(1);
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        });
        ASSERT_EQ(elsewhere.load(), 0u) << "job " << job;
    }
    busy = 0;
    unsigned helped = 0;
    for (int job = 0; job < 50 && !helped; ++job) {
        std::atomic<unsigned> elsewhere{0};
        w.run(8, [&](unsigned) {
            if (std::this_thread::get_id() != caller) elsewhere.fetch_add(1);
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        });
        helped += elsewhere.load();
    }
    EXPECT_GT(helped, 0u);
}

TEST(host_workers, one_thread_runs_the_parts_in_order_on_the_caller) {
    hvp::host_workers w(1);
    std::vector<unsigned> order;
    const std::thread::id caller = std::this_thread::get_id();
    w.run(5, [&](unsigned k) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        order.push_back(k);
    });
    EXPECT_EQ(order, (std::vector<unsigned>{0, 1, 2, 3, 4}));
}

TEST(host_workers, a_failing_part_is_reported_after_the_others_ran) {
    hvp::host_workers w(2);
    std::atomic<unsigned> done{0};
    try {
        w.run(6, [&](unsigned k) {
            if (k == 4 || k == 2) throw std::runtime_error("part " + std::to_string(k));
            done.fetch_add(1);
        });
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "part 2");  // the lowest failing part's
    }
    EXPECT_EQ(done.load(), 4u);
    expect_each_part_once(w, 6, 10);  // and the workers go on serving
}

TEST(host_workers, too_many_parts_are_refused) {
    hvp::host_workers w(2);
    EXPECT_THROW(w.run(hvp::host_workers::max_parts + 1, [](unsigned) {}), std::invalid_argument);
}

}  // namespace
