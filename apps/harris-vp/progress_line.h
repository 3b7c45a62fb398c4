// A progress line on standard error for runs longer than a second, redrawn in
// place with \r: frames done of the total, simulated time, frames per second of
// wall time and the time left. Only when standard error is a terminal (a log file
// or a pipe gets no \r clutter) and not with --quiet. The second is the default of
// `after_seconds`; harris-vp takes another from HVP_PROGRESS_AFTER_S (the tests use 0,
// so that whether a line shows does not depend on how fast the machine runs frames).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace hvp::app {

class progress_line {
public:
    // enabled: --quiet was not given; the line is drawn only if stderr is a terminal too.
    progress_line(bool enabled, uint64_t total_frames, double after_seconds = 1.0);
    // HVP_PROGRESS_AFTER_S (1 when it is not set); false, with `problem` naming it, when it
    // is set to anything but a number of seconds >= 0.
    static bool after_seconds_from_environment(double& seconds, std::string& problem);
    // After each frame: frames done so far and the simulated time in ms.
    void frame_done(uint64_t done, double simulated_ms);
    // Clears the line (before the table or an error message is printed).
    void finish();

    // The line itself, for the given figures (no \r).
    static std::string format(uint64_t done, uint64_t total, double simulated_ms, double wall_seconds);

private:
    using clock = std::chrono::steady_clock;
    bool enabled_, drawn_ = false;
    uint64_t total_;
    double after_seconds_;
    clock::time_point start_, last_draw_;
};

}  // namespace hvp::app
