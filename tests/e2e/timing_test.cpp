// The platform's timing against the paper's measurements (Table II, section VI) and
// the predictions the paper makes. Simulated clocks are deterministic, so these are
// exact properties of the model, not wall-clock measurements.
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct phase_fig {
    double cycles, ms, occupancy_active, occupancy_total;
};
struct report {
    phase_fig phase[3];
    double total_cycles, total_ms;
};

nlohmann::json read_report(const fs::path& out) {
    try {
        return nlohmann::json::parse(hvp::testing::slurp(out / "report.json"));
    } catch (const nlohmann::json::exception& e) {
        ADD_FAILURE() << out / "report.json"
                      << ": " << e.what();
        return nlohmann::json::object();
    }
}

report run_vp(const std::string& args) {
    const fs::path out = hvp::testing::scratch("timing");
    fs::remove_all(out);
    const std::string cmd = std::string(HARRIS_VP) + " --quiet --out " + out.string() + " " + args + " 2>/dev/null";
    const int raw = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << cmd;
    const nlohmann::json j = read_report(out);
    report r{};
    const char* names[3] = {"sogp", "cm", "nms"};
    for (int p = 0; p < 3; ++p) {
        const auto& ph = j.value("phases", nlohmann::json::object()).value(names[p], nlohmann::json::object());
        EXPECT_TRUE(ph.contains("cycles") && ph.contains("ms") && ph.contains("occupancy_active") &&
                    ph.contains("occupancy_total"))
            << names[p];
        r.phase[p] = {ph.value("cycles", 0.0), ph.value("ms", 0.0), ph.value("occupancy_active", 0.0),
                      ph.value("occupancy_total", 0.0)};
    }
    r.total_cycles = j.value("total_cycles", 0.0);
    r.total_ms = j.value("total_ms", 0.0);
    return r;
}

// Table II: both images of a 640x480 stereo pair at 100 MHz.
TEST(timing, default_run_is_within_the_papers_table_ii) {
    const report r = run_vp("");
    const double paper_ms[3] = {6.24, 6.16, 6.17}, paper_occ[3] = {0.9798, 0.9924, 0.9864};
    for (int p = 0; p < 3; ++p) {
        EXPECT_NEAR(r.phase[p].ms, paper_ms[p], 0.03 * paper_ms[p]) << "phase " << p;
        EXPECT_NEAR(r.phase[p].occupancy_active, paper_occ[p], 0.01) << "phase " << p;
    }
    EXPECT_NEAR(r.total_cycles, 1856550, 0.02 * 1856550);
    // Occupancy over the whole run is about a third for each phase (32.92, 32.91, 32.77 %).
    EXPECT_NEAR(r.phase[0].occupancy_total, 0.3292, 0.01);
    EXPECT_NEAR(r.phase[1].occupancy_total, 0.3291, 0.01);
    EXPECT_NEAR(r.phase[2].occupancy_total, 0.3277, 0.01);
}

// A faster clock changes the time, not the clocks: only the DDR2's nanosecond
// timings, re-derived at the new clock, move them a little.
TEST(timing, a_faster_clock_shortens_the_time_not_the_clocks) {
    const report base = run_vp("");
    const report fast = run_vp("--clock-mhz 123");
    EXPECT_NEAR(fast.total_cycles, base.total_cycles, 0.005 * base.total_cycles);
    // Clocks of the period simulated: 1 / 123 MHz in whole picoseconds, 8,130 ps (the
    // nominal 8,130.08 would put the report 10 ppm off the recording and the timeline).
    EXPECT_NEAR(fast.total_ms, fast.total_cycles * 8130e-9, 1e-9 * fast.total_ms);
    EXPECT_NEAR(fast.total_ms, 15.10, 0.02 * 15.10);  // the paper's prediction at 123 MHz
}

// The paper's first option: separate BRs, the three modules at once, "3 times faster".
TEST(timing, dedicated_brs_take_about_a_third_of_the_clocks) {
    const report shared = run_vp("");
    const report dedicated = run_vp("--arch dedicated");
    const double ratio = dedicated.total_cycles / shared.total_cycles;
    EXPECT_GT(ratio, 0.30);
    EXPECT_LT(ratio, 0.37);
}

// The accurate mode moves every data buffer as its own transaction; the default
// fast mode must give exactly its clocks.
TEST(timing, the_fast_mode_gives_the_accurate_modes_clocks) {
    const report fast = run_vp("");
    const report accurate = run_vp("--accurate");
    EXPECT_EQ(fast.total_cycles, accurate.total_cycles);
    for (int p = 0; p < 3; ++p) EXPECT_EQ(fast.phase[p].cycles, accurate.phase[p].cycles) << p;
}

// A faster DDR2 grade (shorter nanosecond timings) can only shorten the fills and
// stalls; it never makes a phase slower.
TEST(timing, a_faster_ddr2_grade_never_slows_a_phase) {
    const report ddr400 = run_vp("");
    const report ddr800 = run_vp("--ddr2 DDR2-800");
    for (int p = 0; p < 3; ++p) EXPECT_LE(ddr800.phase[p].cycles, ddr400.phase[p].cycles) << p;
}

// Each phase's clocks are exactly the sum of its mechanisms in the breakdown.
TEST(timing, the_breakdown_accounts_for_every_clock_of_a_phase) {
    const fs::path out = hvp::testing::scratch("breakdown");
    fs::remove_all(out);
    ASSERT_EQ(std::system((std::string(HARRIS_VP) + " --quiet --out " + out.string()).c_str()), 0);
    const nlohmann::json j = read_report(out);
    const char* names[3] = {"sogp", "cm", "nms"};
    for (int p = 0; p < 3; ++p) {
        const auto& b = j.at("breakdown").at(names[p]);
        double sum = 0;
        for (const char* k :
             {"pixels", "pipeline_drain", "initial_fill", "br_fill_wait", "ddr2_port_stall", "final_writes"}) {
            sum += b.at(k).get<double>();
        }
        EXPECT_EQ(sum, j.at("phases").at(names[p]).at("cycles").get<double>()) << names[p];
        EXPECT_GT(b.at("pixels").get<double>(), 0) << names[p];
    }
}

}  // namespace
