// harris-vp's SystemC report handler (apps/harris-vp/logging.cpp) in a simulation of
// its own: an error while the run goes on is one line and stops the run where it was,
// for main to exit with status 1 keeping what was finished; a fatal report, or an
// error before the run, is one line and status 1 at once, never an abort or a
// backtrace; SystemC's "stopped by user" notice is not shown.
#include "logging.h"

#include <gtest/gtest.h>
#include <systemc>

using namespace sc_core;

namespace {

hvp::app::options at(const std::string& level, bool quiet = false) {
    hvp::app::options o;
    o.log_level = level;
    o.quiet = quiet;
    return o;
}

// Runs the simulation with the handler for `o`; what it printed on standard error.
std::string run_with(const hvp::app::options& o) {
    hvp::app::install_report_handler(o);
    ::testing::internal::CaptureStderr();
    sc_start();
    return ::testing::internal::GetCapturedStderr();
}

struct failing_source : sc_module {
    bool went_on = false;
    SC_CTOR(failing_source) { SC_THREAD(run); }
    void run() {
        wait(2, SC_US);
        SC_REPORT_ERROR("hvp/ov7720", "top.sensor: video clip.avi: frame 7 could not be decoded; the sensor stops");
        wait(1, SC_US);
        went_on = true;
    }
};

}  // namespace

// Not printed by the handler: main prints the line with how many frames the run kept.
TEST(report_handler, an_error_during_the_run_is_kept_as_one_line_and_stops_it_there) {
    failing_source s("sensor");
    const std::string err = run_with(at("warning"));
    EXPECT_EQ(err, "");
    EXPECT_EQ(hvp::app::simulation_error_line(),
              "harris-vp: error: top.sensor: video clip.avi: frame 7 could not be decoded; the sensor stops");
    EXPECT_EQ(sc_time_stamp(), sc_time(2, SC_US));
    EXPECT_FALSE(s.went_on);
    EXPECT_EQ(hvp::app::simulation_error(),
              "top.sensor: video clip.avi: frame 7 could not be decoded; the sensor stops");
}

// main prints the kept line (with the frames the run kept) whatever the level: it must be in
// harris-vp's plain form when quiet, not the debug one.
TEST(report_handler, the_kept_error_line_is_in_the_plain_form_when_quiet) {
    failing_source s("sensor");
    run_with(at("debug", true));
    const std::string err = hvp::app::simulation_error_line();
    EXPECT_EQ(err.rfind("harris-vp: error: top.sensor: ", 0), 0u) << err;
    EXPECT_EQ(err.find("[", 0), std::string::npos) << err;  // --quiet: not the debug form
}

// Warnings that --quiet does not print are still counted, the first 20 kept word for word.
struct warning_source : sc_module {
    SC_CTOR(warning_source) { SC_THREAD(run); }
    void run() {
        for (int i = 0; i < 25; ++i) {
            wait(1, SC_US);
            SC_REPORT_WARNING("hvp/ddr2", ("top.ddr2: warning " + std::to_string(i)).c_str());
        }
    }
};

TEST(report_handler, warnings_are_counted_and_kept_even_when_quiet) {
    warning_source s("ddr2");
    EXPECT_EQ(run_with(at("warning", true)), "");
    const auto& w = hvp::app::warnings_raised();
    EXPECT_EQ(w.count, 25u);
    ASSERT_EQ(w.first.size(), 20u);
    EXPECT_EQ(w.first.front(), "top.ddr2: warning 0");
    EXPECT_EQ(w.first.back(), "top.ddr2: warning 19");
}

TEST(report_handler, at_debug_the_line_has_the_time_file_and_process) {
    failing_source s("sensor");
    run_with(at("debug"));
    const std::string err = hvp::app::simulation_error_line();
    EXPECT_EQ(err.rfind("harris-vp: error: 0.002000 ms: top.sensor: video clip.avi", 0), 0u) << err;
    EXPECT_NE(err.find("the sensor stops [tests/e2e/report_handler_test.cpp:"), std::string::npos) << err;
    EXPECT_NE(err.find(", process sensor.run]"), std::string::npos) << err;
}

TEST(report_handler, a_fatal_report_or_an_error_before_the_run_is_one_line_and_status_1) {
    ::testing::FLAGS_gtest_death_test_style = "threadsafe";
    EXPECT_EXIT(
        {
            hvp::app::install_report_handler(at("warning"));
            SC_REPORT_FATAL("hvp/device", "top.accel: register CTRL declared twice");
        },
        ::testing::ExitedWithCode(1), "^harris-vp: fatal: top.accel: register CTRL declared twice\n$");
    EXPECT_EXIT(
        {
            hvp::app::install_report_handler(at("error"));
            SC_REPORT_ERROR("hvp/bram", "top.br: widths and depth must be positive");
        },
        ::testing::ExitedWithCode(1), "^harris-vp: error: top.br: widths and depth must be positive\n$");
}

TEST(report_handler, sc_stop_is_not_announced_and_systemc_reports_keep_their_type) {
    struct stopper : sc_module {
        SC_CTOR(stopper) { SC_THREAD(run); }
        void run() {
            wait(1, SC_US);
            SC_REPORT_INFO("/OSCI/example", "its own words");
            sc_stop();
        }
    } s("stopper");
    const std::string err = run_with(at("info"));
    EXPECT_EQ(err, "harris-vp: info: /OSCI/example: its own words\n");
    EXPECT_TRUE(hvp::app::simulation_error().empty());
}
