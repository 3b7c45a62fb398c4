// harris-vp's parameters: every knob of the board's configuration structs
// (board_config, accel_timing, the firmware's job_config) under a hierarchical
// name, its default read from the struct, and how a run's values go back into them.
// docs/parameters.md lists them.
#pragma once

#include "harris/stereo.h"
#include "param_registry.h"

#include <string>

namespace hvp {
struct board_config;
namespace fw {
struct job_config;
}
}  // namespace hvp

namespace hvp::app {

const config::registry& board_params();

// What is wrong with a combination of values each in its own range (a feeding BR
// count that is not whole rows, too few BRs for the dedicated architecture), as one
// line naming the parameter; "" when nothing is.
std::string combination_problem(const config::settings& s);

// "" or one line saying that fw.capture_timeout_us is shorter than a capture can take at
// the sensors' frame time (three frame times: the next VSYNC of both sensors, then a
// frame), so that a slower fw.clkrc or sensor.xclk_hz without a longer timeout is told
// before the run instead of a timeout after it. A warning, not a refusal: a short timeout
// is also how a firmware's timeout path is tried.
std::string capture_timeout_warning(const config::settings& s);

// The board and the firmware job as the settings say (frames are --frames', not a parameter).
void apply(const config::settings& s, board_config& board, fw::job_config& job);

// "" or one line naming a value its range allows but the board cannot take
// (accel.data_buffer_bits not a whole number of DDR2 bursts).
std::string board_problem(const config::settings& s);

// The stereo matcher's parameters (stereo.*): the algorithm's fields, the rig, and
// into the board and the firmware job (apply() calls apply_stereo()). stereo_problem()
// is "" or one line naming what the core refuses (an even window, min > max).
stereo::params stereo_params(const config::settings& s);
stereo::rig stereo_rig(const config::settings& s);
std::string stereo_problem(const config::settings& s);
// For a firmware failure that is one of its timeouts, " (NAME sets the limit)" naming the
// parameter that sets it; "" for any other failure (the firmware knows no parameter names).
std::string timeout_hint(const std::string& failure);
void apply_stereo(const config::settings& s, board_config& board, fw::job_config& job);

}  // namespace hvp::app
