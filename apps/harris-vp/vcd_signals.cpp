#include "vcd_signals.h"

#include "hvp/hw/cmod_regs.h"
#include "ml501_board.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace hvp::app {

std::string vcd_write_failure(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return "the file is gone (" + std::string(std::strerror(errno)) + ")";
    struct rlimit limit {};
    if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        uint64_t(st.st_size) >= uint64_t(limit.rlim_cur))
        return "writing failed (File too large): the trace is incomplete";
    struct statvfs fs {};
    const std::string dir = std::filesystem::absolute(path).parent_path().string();
    if (::statvfs(dir.c_str(), &fs) == 0 && (::geteuid() == 0 ? fs.f_bfree : fs.f_bavail) == 0)
        return "writing failed (No space left on device): the trace is incomplete";
    return "";
}

namespace {
// VSYNC stays high for the frame's first 4 lines (the OV7725 frame timing figure;
// docs/camera-display.md): the sensor model sends only its rising edge.
constexpr unsigned vsync_lines = 4;
}  // namespace

vcd_signals::vcd_signals(sc_core::sc_trace_file* tf, hvp::ml501_board& board, uint64_t window_ps)
    : board_(board),
      accel_busy_("trace_accel_busy"),
      module_busy_{signal<bool>("trace_sogp_busy"), signal<bool>("trace_cm_busy"), signal<bool>("trace_nms_busy")},
      stereo_busy_("trace_stereo_busy"),
      accel_phase_("trace_accel_phase"),
      accel_image_("trace_accel_image"),
      cmod_state_("trace_cmod_state"),
      cmod_capturing_("trace_cmod_capturing"),
      cmod_blitting_("trace_cmod_blitting"),
      vsync_{signal<bool>("trace_vsync_left"), signal<bool>("trace_vsync_right")},
      camera_rows_{signal<uint32_t>("trace_rows_left"), signal<uint32_t>("trace_rows_right")},
      ddr2_read_mb_s_("trace_ddr2_read_mb_s"),
      ddr2_write_mb_s_("trace_ddr2_write_mb_s"),
      ddr2_utilisation_("trace_ddr2_utilisation"),
      windows_(window_ps),
      feed_(board.memory.engine(), windows_) {
    sc_trace(tf, accel_busy_, "accel_busy");
    sc_trace(tf, accel_phase_, "accel_phase");  // 0 SOGP, 1 CM, 2 NMS, 3 all three (dedicated)
    sc_trace(tf, accel_image_, "accel_image");  // 0 left, 1 right
    static const char* const module[3] = {"sogp_busy", "cm_busy", "nms_busy"};
    for (int m = 0; m < 3; ++m) sc_trace(tf, module_busy_[m], module[m]);
    sc_trace(tf, stereo_busy_, "stereo_busy");  // the stereo matcher, START to done
    sc_trace(tf, cmod_state_, "cmod_state");    // 0 idle, 1 capturing, 2 blitting (a copy first)
    sc_trace(tf, cmod_capturing_, "cmod_capturing");
    sc_trace(tf, cmod_blitting_, "cmod_blitting");
    static const char* const vsync[2] = {"vsync_left", "vsync_right"};
    static const char* const rows[2] = {"rows_left", "rows_right"};
    for (unsigned c = 0; c < 2; ++c) {
        sc_trace(tf, vsync_[c], vsync[c]);
        sc_trace(tf, camera_rows_[c], rows[c]);  // rows of the frame sent so far
    }
    sc_trace(tf, ddr2_read_mb_s_, "ddr2_read_mb_s");
    sc_trace(tf, ddr2_write_mb_s_, "ddr2_write_mb_s");
    sc_trace(tf, ddr2_utilisation_, "ddr2_utilisation");  // data clocks / clocks, 0..1
    // Methods and a thread that only read lines and write these signals.
    auto method = [](const sc_core::sc_event& e, const char* name, std::function<void()> fn) {
        sc_core::sc_spawn_options opts;
        opts.spawn_method();
        opts.dont_initialize();
        opts.set_sensitivity(&e);
        sc_core::sc_spawn(std::move(fn), name, &opts);
    };
    method(vsync_end_[0], "trace_vsync_left_end", [this] { vsync_[0].write(false); });
    method(vsync_end_[1], "trace_vsync_right_end", [this] { vsync_[1].write(false); });
    board.sensor_left.on_output([this](uint64_t, unsigned r) { sensor_output(0, r); });
    board.sensor_right.on_output([this](uint64_t, unsigned r) { sensor_output(1, r); });
    sc_core::sc_spawn([this] { window_thread(); }, "trace_ddr2_windows");
}

void vcd_signals::sensor_output(unsigned camera, unsigned rows) {
    camera_rows_[camera].write(rows);
    if (rows) return;
    vsync_[camera].write(true);
    hvp::ov7720& sensor = camera ? board_.sensor_right : board_.sensor_left;
    vsync_end_[camera].notify(sensor.line_time() * double(vsync_lines));
}

// At each window's end, the window that just ended (it is final then: window_counters.h).
void vcd_signals::window_thread() {
    const sc_core::sc_time window(double(windows_.window_ps()), sc_core::SC_PS);
    for (;;) {
        sc_core::wait(window);
        const uint64_t now = uint64_t(sc_core::sc_time_stamp().to_seconds() * 1e12 + 0.5);
        windows_.take_finished(now, [&](const counter_window& w) {
            ddr2_read_mb_s_.write(w.read_mb_s());
            ddr2_write_mb_s_.write(w.write_mb_s());
            ddr2_utilisation_.write(w.utilisation());
        });
    }
}

void vcd_signals::phase_started(uint32_t phase, uint32_t image) {
    accel_busy_.write(true);
    accel_phase_.write(phase);
    accel_image_.write(image);
    for (uint32_t m = 0; m < 3; ++m) module_busy_[m].write(phase == 3 || phase == m);
}

void vcd_signals::phase_done(const hvp::phase_stats&) {
    accel_busy_.write(false);
    for (auto& m : module_busy_) m.write(false);
}

void vcd_signals::step(const std::string& name, bool begin) {
    if (begin) work_begins(name, 0);  // the sequential firmware's capture and copies are its steps
}

void vcd_signals::work_begins(const std::string& name, uint32_t) {
    if (name == "capture") show_cmod_state(true, blitting_);
    if (name.rfind("blit ", 0) == 0) show_cmod_state(capturing_, true);
}

void vcd_signals::cmod_done(uint32_t done_bit) {
    if (done_bit == hvp::cmod_regs::STATUS_DONE_CAPTURE)
        show_cmod_state(false, blitting_);
    else
        show_cmod_state(capturing_, false);
}

void vcd_signals::show_cmod_state(bool capture, bool blit) {
    capturing_ = capture;
    blitting_ = blit;
    cmod_capturing_.write(capture);
    cmod_blitting_.write(blit);
    cmod_state_.write(blit ? blitting : capture ? capturing : idle);
}

}  // namespace hvp::app
