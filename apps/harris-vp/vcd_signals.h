// What harris-vp --trace adds to the VCD beside the interrupt lines: the accelerator's
// busy flag, phase and image and each of its modules' busy flags, the stereo matcher's, the CMOD's state,
// each camera's VSYNC and row count, and the DDR2's bandwidth and utilisation over
// windows of `record.window_us`, as signals that only the trace reads (no process
// waits on them, so no figure of the run changes). docs/observability.md lists them.
#pragma once

#include "run_observer.h"
#include "window_counters.h"

#include <systemc>

#include <cstdint>
#include <string>

namespace hvp {
class ml501_board;
}

namespace hvp::app {

// SystemC writes a VCD through a stream whose errors it never reports. After the trace file is
// closed, a write that failed shows as a file that reached the process's file-size limit, or a
// file system with no block left: then the trace lost its end. Why, or empty when neither holds.
std::string vcd_write_failure(const std::string& path);

class vcd_signals final : public run_observer {
public:
    vcd_signals(sc_core::sc_trace_file* tf, hvp::ml501_board& board, uint64_t window_ps);
    void phase_started(uint32_t phase, uint32_t image) override;
    void phase_done(const hvp::phase_stats& st) override;
    void stereo_started() override { stereo_busy_.write(true); }
    void stereo_done(const hvp::stereo_stats&) override { stereo_busy_.write(false); }
    // A capture or a frame-buffer copy begins at the firmware's step of that name (the
    // sequential firmware) or its work_begins (the pipelined one) and ends at the CMOD's done
    // hook. The two can run at once in the pipelined firmware: cmod_capturing and
    // cmod_blitting show each, cmod_state the copy first.
    void step(const std::string& name, bool begin) override;
    void work_begins(const std::string& name, uint32_t frame) override;
    void cmod_done(uint32_t done_bit) override;
    // What the bandwidth signals are made from: main makes it an observer of the DDR2 engine.
    hvp::ddr2_observer& ddr2_feed() { return feed_; }

    enum cmod_state : uint32_t { idle = 0, capturing = 1, blitting = 2 };

private:
    template <typename T>
    using signal = sc_core::sc_signal<T, sc_core::SC_MANY_WRITERS>;
    void sensor_output(unsigned camera, unsigned rows);
    void window_thread();
    void show_cmod_state(bool capture, bool blit);

    hvp::ml501_board& board_;
    signal<bool> accel_busy_, module_busy_[3], stereo_busy_;
    signal<uint32_t> accel_phase_, accel_image_, cmod_state_;
    signal<bool> cmod_capturing_, cmod_blitting_;
    bool capturing_ = false, blitting_ = false;  // what those signals are being set to
    signal<bool> vsync_[2];
    signal<uint32_t> camera_rows_[2];
    signal<double> ddr2_read_mb_s_, ddr2_write_mb_s_, ddr2_utilisation_;
    sc_core::sc_event vsync_end_[2];
    window_counters windows_;
    ddr2_window_feed feed_;
};

}  // namespace hvp::app
