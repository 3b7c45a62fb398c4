// What harris-vp reports: the clocks of each phase split by mechanism, the DDR2's
// statistics, the corners, for the whole run (means per stereo frame over the
// frames completed, totals named as such) and for each frame (per_frame).
#pragma once

#include "harris_accel.h"
#include "hvp/fw/harris_job.h"
#include "resources.h"
#include "stereo_matcher.h"

#include <nlohmann/json.hpp>

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace hvp {

class run_report {
public:
    using counters = std::map<std::string, double>;

    run_report(double clock_mhz, accel_arch arch, unsigned width, unsigned height)
        : clock_mhz_(clock_mhz), ms_per_clock_(1e-3 / clock_mhz), arch_(arch), width_(width), height_(height) {}
    // The clock's period as simulated (whole picoseconds: 13,333 ps at 75 MHz), which turns
    // clocks into milliseconds, so that the report's times are the recording's and the timeline's.
    void set_clock_period_ps(double ps) { ms_per_clock_ = ps * 1e-9; }

    // Called by the board's hooks, in simulation order.
    void phase_started(uint64_t clock, const counters& ddr2_now);
    void phase_done(const phase_stats& st, uint64_t clock, const counters& ddr2_now);
    // The stereo matcher's run of the frame (issue 14): report.json's "stereo" section.
    void stereo_started(uint64_t clock) { stereo_pending_start_ = clock; }
    void stereo_done(const stereo_stats& st, uint64_t clock);
    // A stereo frame was shown; `clock` is the simulated clock it was done at.
    void frame_done(const fw::frame_result& r, uint64_t clock);
    void set_totals(const counters& ddr2_whole_run, double wall_seconds, uint64_t sim_clocks);
    // How the run ended: interrupted by a signal, or stopped by an error (its message).
    void set_ending(uint64_t frames_requested, bool interrupted, const std::string& error);
    // The run's warnings: how many, and the first lines (report.json's "warnings").
    void set_warnings(uint64_t count, std::vector<std::string> first) {
        warning_count_ = count;
        warnings_ = std::move(first);
    }
    // What the configured architecture occupies on the XC5VLX50 (report.json `resources`).
    void set_resources(const resource_estimate& e) { resources_ = e; }
    // report.json's "config" (each parameter: value and origin) and "provenance"
    // (version, git revision, inputs with their hashes), as the caller made them.
    void set_provenance(nlohmann::ordered_json config, nlohmann::ordered_json provenance) {
        config_ = std::move(config);
        provenance_ = std::move(provenance);
    }

    // report.json's `system` section and its table lines (system_report.h).
    void set_system(nlohmann::ordered_json system, std::string table_lines) {
        system_ = std::move(system);
        system_table_ = std::move(table_lines);
    }

    nlohmann::ordered_json json() const;
    // The same document as json().dump(2), printed frame by frame (what report.json holds).
    void write_json(std::ostream& out) const;
    std::string table() const;

    double total_cycles() const;  // mean per stereo frame, first phase start to last phase end
    unsigned frames() const { return unsigned(frames_.size()); }

private:
    struct phase_run {
        phase_stats st;
        uint64_t start = 0, end = 0;
    };
    struct frame_runs {
        std::vector<phase_run> phases;
        fw::frame_result corners;
        uint64_t start = 0, done = 0;  // clocks: the previous frame's end (0 for the first), shown
        bool matched = false;          // the stereo matcher ran (its figures below)
        stereo_stats stereo;
        uint64_t stereo_start = 0, stereo_end = 0;
    };
    // Sum over the frames' runs of one phase kind (0 SOGP, 1 CM, 2 NMS, 3 all), / frames.
    struct phase_sum {
        double cycles = 0, pixels = 0, drain = 0, initial_fill = 0, fill_wait = 0, mem_stall = 0, final_writes = 0;
        counters ddr2;
    };
    phase_sum sum_phase(uint32_t phase, const std::vector<frame_runs>& frames) const;
    nlohmann::ordered_json frame_json(const frame_runs& f) const;
    nlohmann::ordered_json summary_json() const;  // everything but per_frame
    nlohmann::ordered_json resources_json() const;
    nlohmann::ordered_json stereo_json() const;  // the matching phase, means per frame
    nlohmann::ordered_json stereo_frame_json(const frame_runs& f) const;
    std::string stereo_table() const;
    bool any_matching() const;

    double clock_mhz_;
    double ms_per_clock_;
    uint64_t warning_count_ = 0;
    std::vector<std::string> warnings_;
    accel_arch arch_;
    unsigned width_, height_;
    std::vector<frame_runs> frames_;  // compact: a long run keeps every frame's phases, not its corners
    frame_runs current_;
    // The DDR2's counters during each phase kind, summed over the completed frames as
    // they end (a map per phase of every frame grew a long run by ~11 KB a frame), and
    // those of the frame in progress, phase by phase: added in the order they happened.
    std::map<uint32_t, counters> ddr2_during_;
    std::vector<std::pair<uint32_t, counters>> ddr2_current_;
    uint64_t pending_start_ = 0, stereo_pending_start_ = 0;
    counters pending_ddr2_;
    counters ddr2_total_;
    double wall_seconds_ = 0;
    uint64_t sim_clocks_ = 0;
    uint64_t frames_requested_ = 0;
    bool interrupted_ = false;
    std::string error_;
    resource_estimate resources_;
    nlohmann::ordered_json config_, provenance_;
    nlohmann::ordered_json system_;
    std::string system_table_;
};

}  // namespace hvp
