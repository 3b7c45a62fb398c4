#include "logging.h"

#include <systemc>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace hvp::app {
namespace {

using namespace sc_core;

bool debug_level = false;
std::string first_error, first_error_line;
// Every warning, shown or not (--quiet, --log-level error): report.json lists them.
constexpr std::size_t warnings_kept = 20;
warning_list warnings;

const char* severity_name(const sc_report& r) {
    switch (r.get_severity()) {
    case SC_INFO: return r.get_verbosity() >= SC_DEBUG ? "debug" : "info";
    case SC_WARNING: return "warning";
    case SC_ERROR: return "error";
    default: return "fatal";
    }
}

// One line: the models put their instance name first in their text ("ml501.sensor_left:
// ..."), under a message type "hvp/<kind>" that says nothing more; SystemC's own reports
// keep their type (it holds their id and what they are about).
std::string text_of(const sc_report& r) {
    const std::string type = r.get_msg_type(), msg = r.get_msg();
    std::string t = type.rfind("hvp/", 0) == 0 || type.empty() ? msg : msg.empty() ? type : type + ": " + msg;
    for (char& c : t)
        if (c == '\n' || c == '\r') c = ' ';
    return t;
}

std::string sim_time() {
    char b[48];
    std::snprintf(b, sizeof b, "%.6f ms: ", sc_time_stamp().to_seconds() * 1e3);
    return b;
}

// A source file as the project names it ("models/i2c/i2c_master.cpp"): __FILE__ is
// absolute, or relative to the build folder when ccache rewrote it ("../../platform/...").
// The project's root is where this file's own __FILE__ ends in apps/harris-vp/logging.cpp.
std::string project_path(std::string file) {
    static const std::string self = __FILE__, tail = "apps/harris-vp/logging.cpp";
    static const std::string root =
        self.size() > tail.size() && self.compare(self.size() - tail.size(), tail.size(), tail) == 0
            ? self.substr(0, self.size() - tail.size())
            : std::string();
    if (!root.empty() && root[0] == '/' && file.rfind(root, 0) == 0) file.erase(0, root.size());
    while (file.rfind("../", 0) == 0 || file.rfind("./", 0) == 0) file.erase(0, file.find('/') + 1);
    return file;
}

void handler(const sc_report& r, const sc_actions& actions) {
    // sc_stop's own notice; harris-vp says itself how a run ended.
    if (r.get_severity() == SC_INFO && std::string(r.get_msg()).find("Simulation stopped by user") != std::string::npos)
        return;
    if (r.get_severity() == SC_WARNING) {
        ++warnings.count;
        if (warnings.first.size() < warnings_kept) warnings.first.push_back(text_of(r));
    }
    // The first error while the run goes on is main's to print, with how the run ended, so
    // that a failed run says so in one line; any other report is printed as it comes.
    const bool deferred = r.get_severity() == SC_ERROR && sc_is_running() && first_error.empty();
    // A fatal report ends the process here, before main: the kept first error goes first.
    if (r.get_severity() == SC_FATAL && !first_error_line.empty()) std::cerr << first_error_line << "\n";
    if (actions & SC_DISPLAY) {
        std::string line = std::string("harris-vp: ") + severity_name(r) + ": ";
        if (debug_level) line += sim_time();
        line += text_of(r);
        if (debug_level) {
            line += " [" + project_path(r.get_file_name() ? r.get_file_name() : "") + ":" +
                    std::to_string(r.get_line_number());
            if (r.get_process_name() && *r.get_process_name()) line += std::string(", process ") + r.get_process_name();
            line += "]";
        }
        if (deferred)
            first_error_line = line;
        else
            std::cerr << line << "\n";
    }
    if (r.get_severity() == SC_FATAL || (r.get_severity() == SC_ERROR && !sc_is_running())) {
        std::cerr.flush();
        // Nothing has been written yet, or the model cannot go on: no destructors, no atexit,
        // but the at_quick_exit cleanup of harris-vp's own temporary folder (preflight.cpp).
        std::quick_exit(exit_failed);
    }
    if (r.get_severity() == SC_ERROR) {
        // The model that reported it carries on as far as this delta cycle; the run
        // stops there and main keeps the frames finished before it.
        if (first_error.empty()) first_error = text_of(r);
        sc_stop();
    }
}

}  // namespace

void install_report_handler(const options& o) {
    const std::string& level = o.quiet ? std::string("error") : o.log_level;
    debug_level = level == "debug";
    sc_report_handler::set_handler(handler);
    sc_report_handler::set_verbosity_level(debug_level ? SC_DEBUG : SC_MEDIUM);
    sc_report_handler::set_actions(SC_INFO, level == "info" || debug_level ? SC_DISPLAY : SC_DO_NOTHING);
    sc_report_handler::set_actions(SC_WARNING, level == "error" ? SC_DO_NOTHING : SC_DISPLAY);
    // Ours to handle: no SC_THROW (a report thrown out of a process ends in a SystemC
    // backtrace of the exception) and no SC_ABORT.
    sc_report_handler::set_actions(SC_ERROR, SC_DISPLAY);
    sc_report_handler::set_actions(SC_FATAL, SC_DISPLAY);
}

const std::string& simulation_error() { return first_error; }

const std::string& simulation_error_line() { return first_error_line; }

const warning_list& warnings_raised() { return warnings; }

}  // namespace hvp::app
