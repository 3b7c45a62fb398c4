// report.json's `system` section and its lines of the table: the board as a frame-rate
// system (issue 13). Sustained stereo frames a second, the latencies from a stereo
// frame's capture to its corners and to its right image on the DVI, the sensor frames
// dropped, the DDR2's use by initiator and each frame's processing, for either
// firmware mode (fw.pipeline). Fed by the board's hooks in simulation order.
#pragma once

#include "hvp/fw/harris_job.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hvp {

class system_report {
public:
    // What each initiator moved through the DDR2 over the run, and the DDR2's own count.
    struct ddr2_use {
        uint64_t capture_bytes = 0, blit_bytes = 0, accel_bytes = 0, display_bytes = 0, controller_bytes = 0;
        bool stereo = false;  // the matcher ran (stereo.enable): its reads are reported too
        uint64_t stereo_bytes = 0;
        double busy_clocks = 0;            // the DDR2's busy memory clocks over the run
        double memory_clock_mhz = 0;       // the DDR2's clock
        double peak_bytes_per_clock = 16;  // a 64-bit bus, two beats a clock
        uint64_t run_ns = 0;               // the run's simulated time
        uint64_t cmod_row_queue_max = 0;   // camera rows the CMOD held at once for their DDR2 writes
    };

    // `clock_mhz`: the clock as simulated (1e6 / its period in ps).
    system_report(std::string pipeline, double clock_mhz) : pipeline_(std::move(pipeline)), clock_mhz_(clock_mhz) {}

    void phase_started(uint64_t clock);
    void phase_done(uint64_t clock, uint64_t pixels);
    // A stereo frame's corners were read (the firmware's on_frame).
    void frame_done(const fw::frame_result& r);
    // The DVI encoder took picture `tag` (frame x 2 + side) at simulated time `ns`.
    void picture_shown(uint64_t tag, uint64_t ns);
    void set_ddr2_use(const ddr2_use& u) { use_ = u; }
    // The sensors' frame time as the firmware configured them (CLKRC), at the run's end.
    void set_sensor_frame_ms(double ms) { sensor_frame_ms_ = ms; }

    nlohmann::ordered_json json() const;
    std::string table() const;

private:
    struct frame {
        uint32_t frame = 0;
        uint64_t captured_ns = 0, corners_ns = 0, shown_ns = 0;
        uint32_t firmware_dropped = 0, overruns[2] = {0, 0};
        uint64_t first_clock = 0, last_clock = 0, pixels = 0;
        bool shown = false;
    };
    // Sensor frames that went by untaken before frame i: from the captures' times.
    uint32_t dropped_before(std::size_t i) const;
    double fps() const;

    std::string pipeline_;
    double clock_mhz_, sensor_frame_ms_ = 0;
    std::vector<frame> frames_;
    frame current_;
    bool in_frame_ = false;
    std::map<uint64_t, uint64_t> shown_ns_;  // right pictures shown before their frame_done
    ddr2_use use_;
};

}  // namespace hvp
