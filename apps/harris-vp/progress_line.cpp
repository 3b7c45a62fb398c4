#include "progress_line.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace hvp::app {

progress_line::progress_line(bool enabled, uint64_t total_frames, double after_seconds)
    : enabled_(enabled && ::isatty(STDERR_FILENO)),
      total_(total_frames),
      after_seconds_(after_seconds),
      start_(clock::now()) {}

bool progress_line::after_seconds_from_environment(double& seconds, std::string& problem) {
    seconds = 1.0;
    const char* v = std::getenv("HVP_PROGRESS_AFTER_S");
    if (!v || !*v) return true;  // empty is unset, as a shell's VAR= leaves it
    char* end = nullptr;
    const double s = std::strtod(v, &end);
    if (*end != 0 || !(s >= 0) || s == HUGE_VAL) {
        problem = std::string("HVP_PROGRESS_AFTER_S=") + v + " is not a number of seconds (0 or more)";
        return false;
    }
    seconds = s;
    return true;
}

std::string progress_line::format(uint64_t done, uint64_t total, double simulated_ms, double wall_seconds) {
    const double fps = wall_seconds > 0 ? double(done) / wall_seconds : 0;
    const double left = fps > 0 ? double(total - done) / fps : 0;
    char b[160];
    std::snprintf(b, sizeof b, "harris-vp: frame %llu of %llu, %.1f ms simulated, %.1f frames/s, %.0f s left",
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), simulated_ms, fps,
                  left);
    return b;
}

void progress_line::frame_done(uint64_t done, double simulated_ms) {
    if (!enabled_) return;
    const auto now = clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    if (wall < after_seconds_) return;  // short runs get no line
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
    std::fprintf(stderr, "\r%s\033[K", format(done, total_, simulated_ms, wall).c_str());
    std::fflush(stderr);
    drawn_ = true;
    last_draw_ = now;
}

void progress_line::finish() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
}

}  // namespace hvp::app
