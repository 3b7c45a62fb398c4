// The firmware on the virtual board: its error paths end the run with a message
// that says where, and its steps leave the board in the state they promise.
#include "hvp/fw/harris_job.h"
#include "hvp/hw/memory_map.h"
#include "imaging/memory_sources.h"
#include "ml501_board.h"
#include "sc_testing.h"

#include "hvp/hw/cmod_regs.h"

#include <memory>

using namespace sc_core;

namespace {

struct run_result {
    bool finished;
    std::string failure;
};

// Runs `program` on a board built with `cfg`; the scene on both sensors.
run_result run_board(hvp::board_config cfg, std::function<void(hvp::fw::hal&)> program) {
    hvp::ml501_board board("ml501", cfg, hvp::make_scene_source(hvp::stereo_view::left),
                           hvp::make_scene_source(hvp::stereo_view::right), std::move(program));
    sc_start(sc_time(5, SC_SEC));
    return {board.cpu.finished(), board.cpu.failure()};
}

TEST(firmware, missing_left_sensor_is_reported_by_name) {
    hvp::board_config cfg;
    cfg.fit_left_sensor = false;
    const auto r = run_board(cfg, [](hvp::fw::hal& h) { hvp::fw::harris_job(h, {}).bring_up(); });
    ASSERT_TRUE(r.finished);
    EXPECT_NE(r.failure.find("left sensor missing"), std::string::npos) << r.failure;
    EXPECT_NE(r.failure.find("0x21"), std::string::npos) << r.failure;
}

TEST(firmware, missing_dvi_encoder_is_reported_by_name) {
    hvp::board_config cfg;
    cfg.fit_dvi_encoder = false;
    const auto r = run_board(cfg, [](hvp::fw::hal& h) { hvp::fw::harris_job(h, {}).bring_up(); });
    EXPECT_NE(r.failure.find("DVI encoder missing: no answer at I2C address 0x76"), std::string::npos) << r.failure;
}

TEST(firmware, missing_right_sensor_is_reported_by_name) {
    hvp::board_config cfg;
    cfg.fit_right_sensor = false;
    const auto r = run_board(cfg, [](hvp::fw::hal& h) { hvp::fw::harris_job(h, {}).bring_up(); });
    EXPECT_NE(r.failure.find("right sensor missing"), std::string::npos) << r.failure;
}

TEST(firmware, an_accelerator_error_stops_the_run_naming_the_phase) {
    hvp::testing::expect_reports expect;  // the accelerator warns about the bad size
    hvp::fw::job_config job;
    job.width = 900;  // wider than the feeding BRs
    const auto r = run_board({}, [&](hvp::fw::hal& h) {
        hvp::fw::harris_job j(h, job);
        hvp::fw::frame_result out;
        j.detect(out);
    });
    EXPECT_NE(r.failure.find("frame 0, SOGP phase on the left image: accelerator error: bad image size"),
              std::string::npos)
        << r.failure;
    EXPECT_TRUE(hvp::testing::reported("bad image size"));
}

// A firmware set up for the other architecture stops at bring-up, before it probes the
// sensors, naming both; both ways round (one board a process).
std::string mismatch_failure(hvp::accel_arch built, bool fw_dedicated) {
    hvp::board_config cfg;
    cfg.arch = built;
    hvp::fw::job_config job;
    job.dedicated = fw_dedicated;
    const auto r = run_board(cfg, [&](hvp::fw::hal& h) { hvp::fw::harris_job(h, job).bring_up(); });
    EXPECT_TRUE(r.finished);
    return r.failure;
}

TEST(firmware, a_dedicated_accelerator_under_a_shared_firmware_stops_the_bring_up) {
    EXPECT_NE(mismatch_failure(hvp::accel_arch::dedicated, false)
                  .find("Harris accelerator: CONFIG says it was built with the dedicated architecture, the firmware "
                        "is set up for the shared one"),
              std::string::npos);
}

TEST(firmware, a_shared_accelerator_under_a_dedicated_firmware_stops_the_bring_up) {
    EXPECT_NE(mismatch_failure(hvp::accel_arch::shared, true)
                  .find("Harris accelerator: CONFIG says it was built with the shared architecture, the firmware "
                        "is set up for the dedicated one"),
              std::string::npos);
}

TEST(firmware, a_capture_that_does_not_finish_in_time_times_out) {
    hvp::fw::job_config job;
    job.capture_timeout_us = 1000;  // a VGA frame takes tens of milliseconds
    const auto r = run_board({}, [&](hvp::fw::hal& h) {
        hvp::fw::harris_job j(h, job);
        j.bring_up();
        j.capture(4);
    });
    EXPECT_NE(r.failure.find("frame 4: stereo capture: timed out after 1000 us"), std::string::npos) << r.failure;
}

TEST(firmware, an_unmapped_address_is_a_bus_error_with_its_address) {
    hvp::testing::expect_reports expect;  // the bus warns
    const auto r = run_board({}, [](hvp::fw::hal& h) { h.read32(0x60000000); });
    EXPECT_NE(r.failure.find("bus read of 4 bytes at 0x60000000 failed"), std::string::npos) << r.failure;
    EXPECT_TRUE(hvp::testing::reported("0x60000000"));
}

TEST(firmware, capture_puts_both_images_into_ddr2_in_the_row_layout) {
    uint32_t rows_left = 0, rows_right = 0;
    const auto r = run_board({}, [&](hvp::fw::hal& h) {
        hvp::fw::harris_job j(h, {});
        j.bring_up();
        j.capture();
        rows_left = h.read32(hvp::board::cmod.base + hvp::cmod_regs::ROWS_LEFT);
        rows_right = h.read32(hvp::board::cmod.base + hvp::cmod_regs::ROWS_RIGHT);
    });
    EXPECT_EQ(r.failure, "");
    EXPECT_EQ(rows_left, 480u);
    EXPECT_EQ(rows_right, 480u);
}

TEST(firmware, a_qvga_capture_takes_240_rows_of_320_pixels_from_each_sensor) {
    hvp::fw::job_config job;
    job.qvga = true;
    job.width = 320;
    job.height = 240;
    uint32_t rows[2] = {0, 0};
    const auto r = run_board({}, [&](hvp::fw::hal& h) {
        hvp::fw::harris_job j(h, job);
        j.bring_up();
        j.capture();
        rows[0] = h.read32(hvp::board::cmod.base + hvp::cmod_regs::ROWS_LEFT);
        rows[1] = h.read32(hvp::board::cmod.base + hvp::cmod_regs::ROWS_RIGHT);
    });
    EXPECT_EQ(r.failure, "");
    EXPECT_EQ(rows[0], 240u);
    EXPECT_EQ(rows[1], 240u);
}

TEST(firmware, an_image_size_the_sensors_do_not_send_is_a_capture_error) {
    hvp::testing::expect_reports expect;  // the CMOD warns, naming the camera
    hvp::fw::job_config job;              // sensors left at VGA, the CMOD told 320x240
    job.width = 320;
    job.height = 240;
    const auto r = run_board({}, [&](hvp::fw::hal& h) {
        hvp::fw::harris_job j(h, job);
        j.bring_up();
        j.capture();
    });
    EXPECT_NE(r.failure.find("frame 0: stereo capture failed"), std::string::npos) << r.failure;
    EXPECT_TRUE(hvp::testing::reported("camera's rows are 640 pixels, WIDTH is 320"));
}

}  // namespace
