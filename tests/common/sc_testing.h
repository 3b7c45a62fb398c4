// Helpers for GoogleTest suites that run a SystemC simulation.
//
// Each test runs in its own process (gtest_discover_tests), so each may elaborate
// a fresh design. Typical use, after VCML's test benches:
//
//   TEST(ddr2, row_hit) {
//       my_bench bench("bench");          // modules under test + an initiator socket
//       hvp::testing::run([&] { ... b_transport calls, EXPECTs ... });
//   }
//
// run() spawns the body as an SC_THREAD, runs the simulation to the end and fails
// the test if the body never finished. A report handler turns every SystemC
// warning or error into a test failure unless the test expects it (expect_reports).
#pragma once

#include <gtest/gtest.h>
#include <systemc>

#include <functional>
#include <string>
#include <vector>

namespace hvp::testing {

// Warnings and errors raised so far (message type + message), cleared by take_reports().
std::vector<std::string>& reports();
inline std::vector<std::string> take_reports() {
    auto r = reports();
    reports().clear();
    return r;
}
// True when some report so far contains `text`.
bool reported(const std::string& text);

// While an expect_reports object lives, warnings are recorded, not failures.
class expect_reports {
public:
    expect_reports();
    ~expect_reports();
};

// Runs `body` in an SC_THREAD until it returns (or `limit` of simulated time passes).
void run(std::function<void()> body, sc_core::sc_time limit = sc_core::sc_time(10, sc_core::SC_SEC));

}  // namespace hvp::testing
