#include "system_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace hvp {
namespace {

using ojson = nlohmann::ordered_json;

ojson num(double v) {
    if (v == double(int64_t(v))) return int64_t(v);
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return std::stod(b);
}

struct spread {
    double min = 0, mean = 0, max = 0;
    unsigned n = 0;
    void add(double v) {
        min = n ? std::min(min, v) : v;
        max = n ? std::max(max, v) : v;
        mean = (mean * n + v) / (n + 1);
        ++n;
    }
    ojson json() const { return {{"min", num(min)}, {"mean", num(mean)}, {"max", num(max)}}; }
};

}  // namespace

void system_report::phase_started(uint64_t clock) {
    if (!in_frame_) current_.first_clock = clock;
    in_frame_ = true;
}

void system_report::phase_done(uint64_t clock, uint64_t pixels) {
    current_.last_clock = clock;
    current_.pixels += pixels;
}

void system_report::frame_done(const fw::frame_result& r) {
    current_.frame = r.frame;
    current_.captured_ns = r.captured_ns;
    current_.corners_ns = r.corners_ns;
    current_.firmware_dropped = r.sensor_frames_dropped;
    current_.overruns[0] = r.overruns[0];
    current_.overruns[1] = r.overruns[1];
    if (auto it = shown_ns_.find(r.frame); it != shown_ns_.end()) {
        current_.shown_ns = it->second;
        current_.shown = true;
        shown_ns_.erase(it);
    }
    frames_.push_back(current_);
    current_ = {};
    in_frame_ = false;
}

void system_report::picture_shown(uint64_t tag, uint64_t ns) {
    if (tag % 2 == 0) return;  // a frame is on the screen when its right image is
    const uint64_t f = tag / 2;
    for (auto& fr : frames_)
        if (fr.frame == f) {
            fr.shown_ns = ns;
            fr.shown = true;
            return;
        }
    shown_ns_[f] = ns;
}

uint32_t system_report::dropped_before(std::size_t i) const {
    if (i == 0 || sensor_frame_ms_ <= 0) return 0;
    const double gap_ms = double(frames_[i].captured_ns - frames_[i - 1].captured_ns) * 1e-6;
    return uint32_t(std::max(0.0, std::round(gap_ms / sensor_frame_ms_) - 1));
}

// Stereo frames a second once the board runs (the start-up before the first capture is not
// in it): the frames after the first over the longer of two spans, first capture to last and
// first frame's corners to last. At the board's entry alone a short pipelined run overstates
// it: its second image set lets the first two captures come a sensor frame apart however long
// the processing takes (2 frames at 10 MHz: 29.96 fps of captures, 4.94 of corners). At its
// exit alone a run keeping up with the sensors would show a hair above their rate, when the
// first frame's phases took a few clocks longer than the last's.
double system_report::fps() const {
    if (frames_.size() < 2) return std::nan("");  // a rate needs two frames: none is known
    const uint64_t captures = frames_.back().captured_ns - frames_.front().captured_ns;
    const uint64_t corners = frames_.back().corners_ns - frames_.front().corners_ns;
    const double span_s = double(std::max(captures, corners)) * 1e-9;
    return span_s > 0 ? double(frames_.size() - 1) / span_s : 0;
}

ojson system_report::json() const {
    ojson j;
    j["pipeline"] = pipeline_;
    j["sensor_fps"] = num(sensor_frame_ms_ > 0 ? 1000.0 / sensor_frame_ms_ : 0);
    const double rate = fps();
    j["fps"] = std::isnan(rate) ? ojson(nullptr) : num(rate);
    uint64_t dropped = 0, fw_dropped = 0, overruns[2] = {0, 0};
    spread to_corners, to_display, processing_ms, occupancy;
    ojson per_frame = ojson::array();
    for (std::size_t i = 0; i < frames_.size(); ++i) {
        const frame& f = frames_[i];
        const uint32_t d = dropped_before(i);
        dropped += d;
        fw_dropped += f.firmware_dropped;
        overruns[0] += f.overruns[0];
        overruns[1] += f.overruns[1];
        const double c2c = double(f.corners_ns - f.captured_ns) * 1e-6;
        to_corners.add(c2c);
        const uint64_t clocks = f.last_clock - f.first_clock;
        processing_ms.add(double(clocks) / clock_mhz_ / 1000);
        const double occ = clocks ? double(f.pixels) / double(clocks) : 0;
        occupancy.add(occ);
        ojson e = {{"frame", f.frame},
                   {"captured_ms", num(double(f.captured_ns) * 1e-6)},
                   {"capture_to_corners_ms", num(c2c)}};
        if (f.shown) {
            const double c2d = double(f.shown_ns - f.captured_ns) * 1e-6;
            to_display.add(c2d);
            e["capture_to_display_ms"] = num(c2d);
        }
        e["processing_clocks"] = clocks;
        e["occupancy"] = num(occ);
        e["sensor_frames_dropped_before"] = d;
        per_frame.push_back(e);
    }
    j["frames_dropped"] = dropped;
    // The pipelined firmware's own count, from the camera drivers' frame numbers.
    if (pipeline_ == "overlap") j["frames_dropped_by_firmware"] = fw_dropped;
    // Frames whose pictures never reached the DVI: the pipelined firmware shows the
    // newest frame when the display is free (docs/platform.md).
    j["frames_not_shown"] =
        uint64_t(std::count_if(frames_.begin(), frames_.end(), [](const frame& f) { return !f.shown; }));
    j["camera_overruns"] = {{"left", overruns[0]}, {"right", overruns[1]}};
    j["latency_ms"] = {{"capture_to_corners", to_corners.json()}, {"capture_to_display", to_display.json()}};
    j["processing"] = {{"ms", processing_ms.json()}, {"occupancy", occupancy.json()}};
    const double run_s = double(use_.run_ns) * 1e-9;
    const double peak = use_.peak_bytes_per_clock * use_.memory_clock_mhz * 1e6;  // bytes a second
    auto initiator = [&](uint64_t bytes) {
        return ojson{{"bytes", bytes},
                     {"mb_per_s", num(run_s > 0 ? double(bytes) / run_s / 1e6 : 0)},
                     {"share_of_peak", num(run_s > 0 && peak > 0 ? double(bytes) / (peak * run_s) : 0)}};
    };
    j["ddr2_use"] = {{"cmod_capture", initiator(use_.capture_bytes)},
                     {"cmod_blit", initiator(use_.blit_bytes)},
                     {"accelerator", initiator(use_.accel_bytes)},
                     {"display", initiator(use_.display_bytes)},
                     {"controller", initiator(use_.controller_bytes)}};
    if (use_.stereo) j["ddr2_use"]["stereo_matcher"] = initiator(use_.stereo_bytes);
    j["ddr2_use"].update(ojson{
        {"memory_clocks_per_system_clock", num(use_.memory_clock_mhz / clock_mhz_)},
        {"busy",
         num(run_s > 0 && use_.memory_clock_mhz > 0 ? use_.busy_clocks / (use_.memory_clock_mhz * 1e6 * run_s) : 0)}});
    // 1: every capture row was written before the next arrived; more: the DDR2 kept the
    // capture waiting (rows a CMOD without a row queue would have lost).
    j["cmod_row_queue_max"] = use_.cmod_row_queue_max;
    j["per_frame"] = per_frame;
    return j;
}

std::string system_report::table() const {
    const ojson j = json();
    std::ostringstream o;
    char line[256];
    auto mmm = [](const ojson& s) {
        char b[96];
        std::snprintf(b, sizeof b, "%.2f/%.2f/%.2f", s["min"].get<double>(), s["mean"].get<double>(),
                      s["max"].get<double>());
        return std::string(b);
    };
    char rate[40] = "stereo fps from --frames 2 on,";  // one frame: no rate to give (the default run)
    if (!j["fps"].is_null()) std::snprintf(rate, sizeof rate, "%.2f stereo fps of", j["fps"].get<double>());
    std::snprintf(line, sizeof line, "system (fw.pipeline=%s): %s the sensors' %.2f, %llu dropped\n", pipeline_.c_str(),
                  rate, j["sensor_fps"].get<double>(), (unsigned long long)j["frames_dropped"].get<uint64_t>());
    o << line;
    std::snprintf(line, sizeof line, "latency ms (min/mean/max): capture to corners %s, capture to display %s\n",
                  mmm(j["latency_ms"]["capture_to_corners"]).c_str(),
                  mmm(j["latency_ms"]["capture_to_display"]).c_str());
    o << line;
    const auto& u = j["ddr2_use"];
    char stereo_part[48] = "";
    if (u.contains("stereo_matcher"))
        std::snprintf(stereo_part, sizeof stereo_part, ", stereo matcher %.1f %%",
                      100 * u["stereo_matcher"]["share_of_peak"].get<double>());
    std::snprintf(
        line, sizeof line,
        "DDR2 use (of peak): capture %.1f %%, blit %.1f %%, accelerator %.1f %%, display %.1f %%, "
        "controller %.2f %%%s; busy %.1f %%\n",
        100 * u["cmod_capture"]["share_of_peak"].get<double>(), 100 * u["cmod_blit"]["share_of_peak"].get<double>(),
        100 * u["accelerator"]["share_of_peak"].get<double>(), 100 * u["display"]["share_of_peak"].get<double>(),
        100 * u["controller"]["share_of_peak"].get<double>(), stereo_part, 100 * u["busy"].get<double>());
    o << line;
    return o.str();
}

}  // namespace hvp
