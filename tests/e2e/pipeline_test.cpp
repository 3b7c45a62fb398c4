// The pipelined firmware (fw.pipeline=overlap) as a 30 fps system, against the
// sequential one on the same inputs: report.json's `system` section (frame rate,
// drops, latencies), the corners frame by frame, and what capture traffic does to
// the phases, checked against the DDR2 model's own counters.
#include "test_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

using hvp::testing::scratch;
using hvp::testing::slurp;

const fs::path data_dir = "/usr/share/doc/opencv-doc/examples/data";

struct run_result {
    nlohmann::json report;
    std::string err;
    fs::path out;
};

// harris-vp on a sequence of distinct opencv-doc pairs (left0k/right0k), `frames` long.
run_result harris_vp(const std::string& name, const std::string& args, unsigned frames) {
    run_result r;
    r.out = scratch(name);
    std::string input[2];
    const char* side[2] = {"left", "right"};
    for (unsigned s = 0; s < 2; ++s) {
        const fs::path dir = scratch(name + "_" + side[s]);
        fs::create_directories(dir);
        for (unsigned f = 0; f < frames; ++f)
            fs::copy_file(data_dir / (std::string(side[s]) + "0" + std::to_string(f % 9 + 1) + ".jpg"),
                          dir / ("shot_" + std::to_string(f) + ".jpg"), fs::copy_options::overwrite_existing);
        input[s] = (dir / "shot_%d.jpg").string();
    }
    const auto res = hvp::testing::run_command("SC_COPYRIGHT_MESSAGE=DISABLE " + std::string(HARRIS_VP) + " " + args +
                                               " --frames " + std::to_string(frames) + " --left " + input[0] +
                                               " --right " + input[1] + " --save-frames none --out " + r.out.string());
    EXPECT_EQ(res.status, 0) << args << ": " << res.err;
    r.err = res.err;
    r.report = nlohmann::json::parse(slurp(r.out / "report.json"));
    return r;
}

class pipeline_test : public ::testing::Test {
protected:
    void SetUp() override {
        for (const char* f : {"left01.jpg", "right01.jpg", "left09.jpg"})
            if (!fs::exists(data_dir / f)) GTEST_SKIP() << "needs Debian's opencv-doc (scripts/setup.sh)";
    }
};

void expect_same_corners(const run_result& a, const run_result& b, unsigned frames) {
    for (unsigned f = 0; f < frames; ++f)
        for (const char* s : {"left", "right"}) {
            char dir[16];
            std::snprintf(dir, sizeof dir, "frame%04u", f);
            const fs::path csv = fs::path(dir) / ("corners_" + std::string(s) + ".csv");
            EXPECT_EQ(slurp(a.out / csv), slurp(b.out / csv)) << csv;
        }
}

// 18.5 ms of processing fits in a sensor frame: every sensor frame is taken, so the
// captures are exactly one sensor frame apart, and each frame's corners are the
// sequential firmware's (which modes_test checks against harris-ref).
TEST_F(pipeline_test, overlap_sustains_the_sensors_rate_with_no_drops_and_the_same_corners) {
    const unsigned n = 6;
    const run_result seq = harris_vp("seq", "", n), ovl = harris_vp("ovl", "--set fw.pipeline=overlap", n);
    const auto& s = ovl.report["system"];
    EXPECT_EQ(s["pipeline"], "overlap");
    EXPECT_EQ(s["frames_dropped"], 0);
    EXPECT_EQ(s["frames_dropped_by_firmware"], 0);
    EXPECT_EQ(s["camera_overruns"]["left"], 0);
    EXPECT_EQ(s["camera_overruns"]["right"], 0);
    EXPECT_NEAR(s["fps"].get<double>(), s["sensor_fps"].get<double>(), 1e-6 * s["sensor_fps"].get<double>());
    EXPECT_GT(s["sensor_fps"].get<double>(), 29.0);
    // The sequential board takes one sensor frame in three (10 fps).
    EXPECT_LT(seq.report["system"]["fps"].get<double>(), s["fps"].get<double>() / 2);
    EXPECT_GT(seq.report["system"]["frames_dropped"].get<int>(), 0);
    // Corners are read one processing time after the capture; the display shows the
    // frame later still, and within two sensor frames plus its two refreshes.
    const auto& lat = s["latency_ms"];
    EXPECT_GE(lat["capture_to_display"]["min"].get<double>(), lat["capture_to_corners"]["max"].get<double>());
    EXPECT_LT(lat["capture_to_corners"]["max"].get<double>(), 1000.0 / s["sensor_fps"].get<double>());
    EXPECT_EQ(s["per_frame"].size(), n);
    expect_same_corners(seq, ovl, n);
    EXPECT_EQ(ovl.err.find("overrun"), std::string::npos) << ovl.err;
}

// At 50 MHz processing takes ~37 ms, more than a sensor frame: frames go by untaken.
// The firmware's count (the camera drivers' frame numbers) and the captures' times
// agree, and the rate is the sensors' over the frames taken and dropped.
TEST_F(pipeline_test, overlap_at_50_mhz_drops_frames_and_counts_them) {
    const unsigned n = 5;
    const run_result seq = harris_vp("seq50", "--clock-mhz 50", n),
                     ovl = harris_vp("ovl50", "--clock-mhz 50 --set fw.pipeline=overlap", n);
    const auto& s = ovl.report["system"];
    const int dropped = s["frames_dropped"].get<int>();
    EXPECT_GT(dropped, 0);
    EXPECT_EQ(s["frames_dropped_by_firmware"].get<int>(), dropped);
    const double expect_fps = s["sensor_fps"].get<double>() * (n - 1) / double(n - 1 + dropped);
    EXPECT_NEAR(s["fps"].get<double>(), expect_fps, 1e-6 * expect_fps);
    EXPECT_GT(s["fps"].get<double>(), seq.report["system"]["fps"].get<double>());
    expect_same_corners(seq, ovl, n);
}

// At 10 MHz a frame's processing (185 ms) is more than five sensor frames. The second image
// set still lets the first two captures come one sensor frame apart, so a rate of captures
// would give 30 fps over two frames; the board's rate is that of its corners, which a short
// run shows as a long one does.
TEST_F(pipeline_test, a_short_run_at_a_slow_clock_reports_the_rate_a_long_one_sustains) {
    const run_result two = harris_vp("slow2", "--clock-mhz 10 --set fw.pipeline=overlap", 2),
                     twelve = harris_vp("slow12", "--clock-mhz 10 --set fw.pipeline=overlap", 12);
    const auto& s = two.report["system"];
    const auto& f = s["per_frame"];
    ASSERT_EQ(f.size(), 2u);
    const double period_ms = 1000.0 / s["sensor_fps"].get<double>();
    // One sensor frame apart (their ends move by the DDR2's service of each capture's last
    // row, 55 us here), not the five or more the processing takes.
    const double captures_ms = f[1]["captured_ms"].get<double>() - f[0]["captured_ms"].get<double>();
    EXPECT_GT(captures_ms, 0.5 * period_ms);
    EXPECT_LT(captures_ms, 1.5 * period_ms);
    auto corners_ms = [](const nlohmann::json& fr) {
        return fr["captured_ms"].get<double>() + fr["capture_to_corners_ms"].get<double>();
    };
    const double fps = s["fps"].get<double>();
    EXPECT_NEAR(fps, 1000.0 / (corners_ms(f[1]) - corners_ms(f[0])), 1e-6 * fps);
    EXPECT_LT(fps, s["sensor_fps"].get<double>() / 5);
    // Within 1 % of twelve frames' (where the sensor frames dropped show), not six times it.
    EXPECT_NEAR(fps, twelve.report["system"]["fps"].get<double>(), 0.01 * fps);
    EXPECT_GT(twelve.report["system"]["frames_dropped"].get<int>(), 0);
}

// The right sensor's frames start 1.5 ms after the left's. A capture armed between the two
// starts has missed the left frame of that period; the CMOD must not pair the right image of
// that period with the left one of the next (33 ms later): it waits for the next period on
// both. Such a pair showed as a firmware count (the drivers' frame numbers) one more than the
// captures' times say. At these clocks some captures are armed in that window.
TEST_F(pipeline_test, both_images_of_a_frame_come_from_one_sensor_period_at_every_clock) {
    for (const char* mhz : {"30", "40", "60"}) {
        const run_result r =
            harris_vp(std::string("pair") + mhz, std::string("--clock-mhz ") + mhz + " --set fw.pipeline=overlap", 8);
        const auto& s = r.report["system"];
        EXPECT_GT(s["frames_dropped"].get<int>(), 0) << mhz << " MHz";
        EXPECT_EQ(s["frames_dropped_by_firmware"], s["frames_dropped"]) << mhz << " MHz";
    }
    // The sequential firmware arms each capture after the previous frame is shown, with the
    // drivers off in between: at 60 MHz some captures are armed in that window too. Its
    // firmware waits for each capture, so every capture ends a whole number of sensor frames
    // after the first (a pair of two periods ended 1.5 ms early).
    const run_result seq = harris_vp("pair_seq60", "--clock-mhz 60", 5);
    const auto& s = seq.report["system"];
    const double period_ms = 1000.0 / s["sensor_fps"].get<double>();
    const double first = s["per_frame"][0]["captured_ms"].get<double>();
    for (const auto& f : s["per_frame"]) {
        const double periods = (f["captured_ms"].get<double>() - first) / period_ms;
        EXPECT_NEAR(periods, std::round(periods), 1e-4) << "frame " << f["frame"];
    }
}

// Capture traffic slows a phase only through the DDR2: the pixels and drains stay,
// the extra clocks are memory waiting (the port stall and the BR fills), and they
// are no more than the extra time the DDR2 was busy during the phases.
TEST_F(pipeline_test, capture_traffic_slows_the_phases_by_what_the_ddr2_says) {
    const unsigned n = 4;
    const run_result seq = harris_vp("seq_i", "", n), ovl = harris_vp("ovl_i", "--set fw.pipeline=overlap", n);
    double extra_cycles = 0;
    for (unsigned f = 0; f < n; ++f)
        for (const char* p : {"sogp", "cm", "nms"}) {
            const auto& a = seq.report["per_frame"][f]["phases"][p];
            const auto& b = ovl.report["per_frame"][f]["phases"][p];
            EXPECT_EQ(a["pixels"], b["pixels"]) << f << " " << p;
            EXPECT_EQ(a["pipeline_drain"], b["pipeline_drain"]) << f << " " << p;
            const int64_t waits_a = a["ddr2_port_stall"].get<int64_t>() + a["br_fill_wait"].get<int64_t>() +
                                    a["initial_fill"].get<int64_t>() + a["final_writes"].get<int64_t>();
            const int64_t waits_b = b["ddr2_port_stall"].get<int64_t>() + b["br_fill_wait"].get<int64_t>() +
                                    b["initial_fill"].get<int64_t>() + b["final_writes"].get<int64_t>();
            const int64_t d = b["cycles"].get<int64_t>() - a["cycles"].get<int64_t>();
            // One phase may also come out a few clocks faster: it starts at another point
            // of the DDR2's refresh schedule than its sequential twin (a refresh it no
            // longer meets). Over the run the capture's traffic costs clocks (below).
            EXPECT_EQ(d, waits_b - waits_a) << f << " " << p;
            extra_cycles += double(d);
        }
    // The DDR2's busy clocks during the phases (means per frame), in system clocks.
    const auto& da = seq.report["ddr2"];
    const auto& db = ovl.report["ddr2"];
    const double memory_per_system = ovl.report["system"]["ddr2_use"].value("memory_clocks_per_system_clock", 0.0);
    ASSERT_GT(memory_per_system, 0);
    const double extra_busy = (db["busy_clocks"].get<double>() - da["busy_clocks"].get<double>()) / memory_per_system;
    EXPECT_GT(db["bytes_written"].get<double>(), da["bytes_written"].get<double>()) << "capture writes during phases";
    EXPECT_GT(extra_cycles, 0) << "the capture's writes share the DDR2 with the phases";
    EXPECT_LE(extra_cycles / n, extra_busy + 1e-9);
}

// A frame rate needs two frames: a one-frame run (the README's first command) has none, in
// report.json (null) and in the table, in both modes; from two frames on it is a number.
TEST(pipeline, a_single_frame_has_no_frame_rate_and_two_have_one) {
    for (const char* mode : {"sequential", "overlap"}) {
        const fs::path out = scratch(std::string("rate_") + mode);
        for (unsigned frames : {1u, 2u}) {
            const auto r = hvp::testing::run_command("SC_COPYRIGHT_MESSAGE=DISABLE " + std::string(HARRIS_VP) +
                                                     " --save-frames none --set fw.pipeline=" + mode + " --frames " +
                                                     std::to_string(frames) + " --out " + out.string());
            ASSERT_EQ(r.status, 0) << r.err;
            const auto fps = nlohmann::json::parse(slurp(out / "report.json"))["system"]["fps"];
            const std::string line = "system (fw.pipeline=" + std::string(mode) + "): ";
            if (frames == 1) {
                EXPECT_TRUE(fps.is_null()) << mode << ": " << fps;
                EXPECT_NE(r.out.find(line + "stereo fps from --frames 2 on, the sensors' 30.01, 0 dropped\n"),
                          std::string::npos)
                    << r.out;
            } else {
                ASSERT_TRUE(fps.is_number()) << mode;
                char want[64];
                std::snprintf(want, sizeof want, "%.2f stereo fps", fps.get<double>());
                EXPECT_GT(fps.get<double>(), 0) << mode;
                EXPECT_NE(r.out.find(line + want), std::string::npos) << r.out;
            }
        }
    }
}

}  // namespace
