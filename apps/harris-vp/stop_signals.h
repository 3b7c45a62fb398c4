// SIGINT and SIGTERM end a run at the end of the current frame instead of killing
// it: the handler only notes the signal; the firmware's frame callback sees it and
// stops the simulation after the frame's outputs. A second one kills at once.
//
// A folder of harris-vp's own outside --out (Qt's runtime folder for --window) is removed
// however the process ends: at exit, at a quick exit (a fatal report), and when one of these
// signals kills it, before the run (the default action) or as the second during it.
#pragma once

#include <string>

namespace hvp::app {

void catch_stop_signals();
// The signal that asked the run to stop, 0 if none.
int stop_signal();

// Removes `dir` (an empty folder: rmdir, which a signal handler may call) when a signal kills
// the process, and from now on until the run catches its stop signals, a signal kills it.
// One folder; a later call replaces it.
void remove_when_killed(const std::string& dir);

}  // namespace hvp::app
