#include "options.h"

#include "board_params.h"
#include "build_info.h"
#include "ddr2_grades.h"

#include <boost/program_options.hpp>
#include <sysc/kernel/sc_ver.h>
#include <tlm_core/tlm_2/tlm_version.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <vector>

namespace po = boost::program_options;

namespace hvp::app {

void usage_error(const std::string& msg) {
    std::cerr << "harris-vp: " << msg << "\n";
    std::exit(exit_usage);
}

namespace {

// Numbers are read as text and converted here, so that a message shows what the
// user wrote ("--frames -1", not 18446744073709551615 or 0.000000) and nothing but
// plain decimal digits passes ("-1", "1e3", "0x10", " 5" are refused).
uint64_t whole_number(const std::string& option, const std::string& text, uint64_t lo, uint64_t hi) {
    const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        usage_error("--" + option + " " + text + " is not a whole number in " + range);
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
    if (errno == ERANGE || v < lo || v > hi) usage_error("--" + option + " " + text + " is outside " + range);
    return v;
}

double real_number(const std::string& option, const std::string& text, double lo, double hi) {
    const std::string range = std::to_string(int64_t(lo)) + ".." + std::to_string(int64_t(hi));
    // Digits with at most one decimal point: no sign, exponent, hex, inf or nan.
    const auto dot = text.find('.');
    const bool plain = !text.empty() && text != "." && text.find_first_not_of("0123456789.") == std::string::npos &&
                       (dot == std::string::npos || text.find('.', dot + 1) == std::string::npos);
    if (!plain) usage_error("--" + option + " " + text + " is not a decimal number in " + range);
    const double v = std::strtod(text.c_str(), nullptr);
    if (!(v >= lo && v <= hi)) usage_error("--" + option + " " + text + " is outside " + range);
    return v;
}

save_policy save_frames(const std::string& text) {
    save_policy p;
    if (text == "all")
        p.what = save_policy::kind::all;
    else if (text == "last")
        p.what = save_policy::kind::last;
    else if (text == "none")
        p.what = save_policy::kind::none;
    else if (text.rfind("every=", 0) == 0 && text.size() > 6 &&
             text.find_first_not_of("0123456789", 6) == std::string::npos) {
        p.what = save_policy::kind::every;
        errno = 0;
        p.every = std::strtoull(text.c_str() + 6, nullptr, 10);
        if (errno == ERANGE || p.every < 1)
            usage_error("--save-frames " + text + ": N must be a whole number from 1 up");
    } else {
        usage_error("--save-frames " + text + " is not all, last, none or every=N (N a whole number >= 1)");
    }
    return p;
}

std::string grade_list() {
    std::string s;
    for (const auto& g : hvp::ddr2_grades()) s += (s.empty() ? "" : ", ") + std::string(g.speed);
    return s;
}

const config::param_def& param(const char* name) { return *board_params().find(name); }

// --config FILE, then each --set NAME=VALUE in order (a later one of a name wins), then
// the shorthands. A shorthand and a --set of the same parameter are refused: which one
// was meant is not clear, and boost's variables_map does not keep their order.
std::shared_ptr<config::settings> read_params(const po::variables_map& vm, const std::string& file,
                                              const std::vector<std::string>& sets) {
    auto s = std::make_shared<config::settings>(board_params());
    if (vm.count("config")) try {
            s->load_file(file);
        } catch (const config::param_error& e) {
            usage_error("--config " + file + ": " + e.what());
        }
    std::set<std::string> given;
    for (const auto& a : sets) {
        const auto eq = a.find('=');
        if (eq == std::string::npos || eq == 0) usage_error("--set " + a + " is not NAME=VALUE");
        try {
            s->set_text(a.substr(0, eq), a.substr(eq + 1), config::origin::command_line);
        } catch (const config::param_error& e) {
            usage_error("--set " + std::string(e.what()));
        }
        given.insert(a.substr(0, eq));
    }
    auto shorthand = [&](const char* option, const char* name, const nlohmann::json& v) {
        if (given.count(name)) usage_error("--" + std::string(option) + " and --set " + name + " both set " + name);
        s->set_json(name, v, config::origin::command_line);
    };
    auto given_option = [&](const char* o) { return vm.count(o) && !vm[o].defaulted(); };
    if (given_option("threshold")) {
        const auto& d = param("fw.threshold");
        shorthand("threshold", "fw.threshold",
                  whole_number("threshold", vm["threshold"].as<std::string>(), uint64_t(d.lo), uint64_t(d.hi)));
    }
    if (given_option("clock-mhz")) {
        const auto& d = param("board.clock_mhz");
        shorthand("clock-mhz", "board.clock_mhz",
                  real_number("clock-mhz", vm["clock-mhz"].as<std::string>(), d.lo, d.hi));
    }
    if (given_option("arch")) {
        const std::string a = vm["arch"].as<std::string>();
        if (a != "shared" && a != "dedicated") usage_error("--arch " + a + " is neither shared nor dedicated");
        shorthand("arch", "accel.arch", a);
    }
    if (given_option("ddr2")) {
        const std::string g = vm["ddr2"].as<std::string>();
        const hvp::ddr2_grade* grade = hvp::find_ddr2_grade(g);
        if (!grade) usage_error("--ddr2 " + g + " is not a speed grade: " + grade_list());
        shorthand("ddr2", "ddr2.grade", std::string(grade->speed));  // as the table spells it
    }
    if (given_option("accurate")) shorthand("accurate", "accel.per_buffer_writes", true);
    if (const std::string why = combination_problem(*s); !why.empty()) usage_error(why);  // board_params.h
    return s;
}

}  // namespace

options parse_options(int argc, char** argv) {
    options o;
    // The shorthands' defaults are their parameters'.
    o.arch = param("accel.arch").default_value.get<std::string>();
    o.ddr2 = param("ddr2.grade").default_value.get<std::string>();
    std::string frames = std::to_string(o.frames), threshold = config::value_text(param("fw.threshold").default_value),
                clock = config::value_text(param("board.clock_mhz").default_value), save = "all", config_file;
    std::vector<std::string> positional, sets;
    std::string list_params;  // "", "text" or "json"
    po::options_description d(
        "Usage: harris-vp [options]\n\n"
        "Runs the virtual ML501 board: two OV7720 sensors, DDR2 behind the MIG, the Harris\n"
        "corner accelerator and the CH7301C DVI output, driven by the controller firmware.\n"
        "With no options: one stereo frame of the built-in synthetic scene.\n\nOptions");
    d.add_options()("help,h", "show this help and exit")("version", "show which build this is and exit")(
        "left", po::value(&o.left)->default_value(o.left),
        "left sensor's input: picture, pattern (img_%03d.png), folder, video, or scene:left")(
        "right", po::value(&o.right)->default_value(o.right),
        "right sensor's input (as --left; scene:right by default)")("frames", po::value(&frames)->default_value(frames),
                                                                    "stereo frames to capture and process (1..100000)")(
        "out", po::value(&o.out)->default_value(o.out),
        "output folder: created if missing; one that is not empty must be a harris-vp output (it holds "
        ".harris-vp-outputs)")("force", po::bool_switch(&o.force),
                               "write into a non-empty --out that is not a harris-vp output")(
        "save-frames", po::value(&save)->default_value(save),
        "which frames' pictures are written: all, last, none or every=N (frames 0, N, 2N, ...); CSVs always")(
        "threshold", po::value(&threshold)->default_value(threshold), "CM threshold (0..4294967295)")(
        "clock-mhz", po::value(&clock)->default_value(clock), "system clock in MHz (10..500)")(
        "arch", po::value(&o.arch)->default_value(o.arch),
        "shared (the paper's second option) or dedicated (separate BRs, modules at once)")(
        "ddr2", po::value(&o.ddr2)->default_value(o.ddr2),
        ("DDR2 speed grade: " + grade_list() + " (any case)").c_str())(
        "trace", po::value(&o.trace),
        "write a VCD trace of the interrupt lines and the accelerator's and CMOD's state to FILE (name ending in "
        ".vcd)")("timeline", po::value(&o.timeline),
                 "write the run's timeline to FILE as Chrome trace-event JSON (ui.perfetto.dev, chrome://tracing)")(
        "timeline-rows", po::bool_switch(&o.timeline_rows),
        "with --timeline: a slice for each of the accelerator's rows too (about 0.5 MB a frame)")(
        "record", po::value(&o.record),
        "record the run into FILE as an SQLite database: bus transactions, DDR2 commands, steps, phases, rows, "
        "interrupts, windowed counters (docs/observability.md)")(
        "log-level", po::value(&o.log_level)->default_value(o.log_level),
        "error, warning, info or debug (debug adds every register access and I2C transfer, with simulated time)")(
        "accurate", po::bool_switch(&o.accurate),
        "accurate mode: every output data buffer (accel.data_buffer_bits, 256 by default) is its own DDR2 "
        "transaction (same clocks at BL4, slower)")("window", po::bool_switch(&o.window),
                                                    "also show each DVI frame in a window")(
        "quiet", po::bool_switch(&o.quiet),
        "print nothing but errors (no table, no warnings, whatever --log-level says)")(
        "set", po::value(&sets)->composing(),
        "NAME=VALUE: set a parameter (repeatable; --list-params names them; docs/parameters.md)")(
        "config", po::value(&config_file),
        "FILE.json: parameters from a JSON object, flat {\"board.clock_mhz\": 50} or nested; --set and the "
        "shorthands win")("list-params", po::value(&list_params)->implicit_value("text"),
                          "list every parameter (name, type, default, range, what it does, source) and exit; "
                          "--list-params=json as a JSON array, for programs");
    po::options_description hidden;
    hidden.add_options()("positional", po::value(&positional));
    po::options_description all;
    all.add(d).add(hidden);
    po::positional_options_description pos;
    pos.add("positional", -1);
    po::variables_map vm;
    try {
        po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
        if (vm.count("help")) {
            std::cout << d
                      << "\nOutputs in the --out folder: frameNNNN/left.png and right.png (as the DVI showed\n"
                         "them), frameNNNN/corners_left.csv and corners_right.csv (row,col), report.json.\n"
                         "Exit status: 0 done, 1 the firmware or the simulation stopped with an error, 2 bad input.\n";
            std::exit(0);
        }
        if (vm.count("version")) {
            // What a bug report needs: this build (report.json's provenance says the same) and
            // the SystemC it runs on.
            std::cout << "harris-vp " << config::project_version() << " (" << config::git_revision() << ")\n"
                      << "SystemC " << sc_core::sc_release() << ", TLM " << tlm::tlm_release() << "\n";
            std::exit(0);
        }
        po::notify(vm);
    } catch (const po::error& e) {
        usage_error(std::string(e.what()) + " (see --help)");
    }
    if (!list_params.empty()) {
        if (!positional.empty()) usage_error("unexpected argument '" + positional.front() + "' (see --help)");
        if (list_params == "json")
            std::cout << board_params().listing_json().dump(1) << "\n";
        else if (list_params == "text")
            std::cout << board_params().listing();
        else
            usage_error("--list-params=" + list_params + " is neither text nor json");
        std::exit(0);
    }
    if (!positional.empty())
        usage_error("unexpected argument '" + positional.front() +
                    "' (inputs are given as --left and --right; see --help)");
    o.frames = whole_number("frames", frames, 1, 100000);
    const auto params = read_params(vm, config_file, sets);
    o.threshold = int64_t(params->integer("fw.threshold"));
    o.clock_mhz = params->real("board.clock_mhz");
    o.arch = params->choice("accel.arch");
    o.ddr2 = params->choice("ddr2.grade");
    o.accurate = params->flag("accel.per_buffer_writes");
    o.params = params;
    if (const std::string e = board_problem(*params); !e.empty()) usage_error(e);
    if (const std::string e = stereo_problem(*params); !e.empty()) usage_error(e);
    o.save_frames = save_frames(save);
    if (o.log_level != "error" && o.log_level != "warning" && o.log_level != "info" && o.log_level != "debug")
        usage_error("--log-level " + o.log_level + " is not error, warning, info or debug");
    if (vm.count("timeline") && o.timeline.empty()) usage_error("--timeline needs a file name");
    if (o.timeline_rows && o.timeline.empty()) usage_error("--timeline-rows needs --timeline FILE.json");
    if (vm.count("record") && o.record.empty()) usage_error("--record needs a file name");
    if (vm.count("trace")) {
        if (o.trace.empty()) usage_error("--trace needs a file name");
        // SystemC's VCD writer appends .vcd to the name it is given: a name that ends
        // in .vcd is written exactly as given (main strips it before), any other is refused.
        const std::string ext = ".vcd";
        if (o.trace.size() <= ext.size() || o.trace.compare(o.trace.size() - ext.size(), ext.size(), ext) != 0)
            usage_error("--trace " + o.trace + ": the file name must end in .vcd");
    }
    return o;
}

}  // namespace hvp::app
