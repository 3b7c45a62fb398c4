// How harris-vp's messages reach the user: SystemC's reports (the models', the
// firmware's, SystemC's own), one line each on standard error in harris-vp's form,
//
//   harris-vp: warning: ml501.sensor_left: ...
//   harris-vp: debug: 1.234567 ms: ml501.controller: write 0x00000011 to 0x40000000 (harris_accel CTRL)
//   [platform/controller.cpp:70, process ml501.controller.thread]
//
// filtered by --log-level (error, warning, info, debug) and --quiet (errors only).
// The simulated time, source line and process are shown at debug only.
#pragma once

#include "options.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hvp::app {

// Sets SystemC's report handler, verbosity and actions for the options' level.
// An error while the simulation runs stops it (sc_stop) and is kept for
// simulation_error() (the first is not printed: simulation_error_line()); one before it runs, and any fatal report,
// ends the process with exit_failed once its line is printed.
void install_report_handler(const options& o);

// The first SC_ERROR reported while the simulation ran ("" when none): the run
// failed and harris-vp exits with exit_failed after keeping what it finished.
const std::string& simulation_error();
// That error's line as harris-vp prints it ("harris-vp: error: ml501.sensor_left: ..."), not
// printed by the handler: main prints it, with how many frames the run kept, as one line.
const std::string& simulation_error_line();

// The warnings reported so far, whether --quiet or --log-level let them be shown: how many,
// and the first few lines (as harris-vp prints them, without "harris-vp: warning: ").
struct warning_list {
    uint64_t count = 0;
    std::vector<std::string> first;
};
const warning_list& warnings_raised();

}  // namespace hvp::app
