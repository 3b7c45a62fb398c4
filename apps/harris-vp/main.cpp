// harris-vp: the virtual ML501 end to end. The firmware probes and configures the
// sensors and the DVI encoder, captures stereo frames, runs SOGP, CM and NMS on
// both images, reads the corners and shows the marked images; the platform
// reports where every clock went.
//
//   harris-vp                          one stereo frame of the built-in scene
//   harris-vp --left a.png --right b.png --frames 3 --out run1
#include "hvp/fw/harris_job.h"
#include "imaging/corners_io.h"
#include "imaging/opencv_io.h"
#include "ml501_board.h"
#include "run_report.h"
#include "scene_pacing.h"

#include <boost/program_options.hpp>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace sc_core;

namespace {

constexpr int exit_usage = 2, exit_failed = 1;

[[noreturn]] void usage_error(const std::string& msg) {
    std::cerr << "harris-vp: " << msg << "\n";
    std::exit(exit_usage);
}

struct options {
    std::string left = "scene:left", right = "scene:right", out = "harris-vp-out", trace, log_level = "warning",
                arch = "shared", ddr2 = "DDR2-400";
    uint64_t frames = 1;
    int64_t threshold = 1024;
    double clock_mhz = 100.0;
    bool quiet = false, window = false, accurate = false;
};

options parse(int argc, char** argv) {
    options o;
    po::options_description d(
        "Usage: harris-vp [options]\n\n"
        "Runs the virtual ML501 board: two OV7720 sensors, DDR2 behind the MIG, the Harris\n"
        "corner accelerator and the CH7301C DVI output, driven by the controller firmware.\n"
        "With no options: one stereo frame of the built-in synthetic scene.\n\nOptions");
    d.add_options()("help,h", "show this help and exit")
        ("left", po::value(&o.left)->default_value(o.left), "left sensor's input: picture, pattern (img_%03d.png), folder, video, or scene:left")
        ("right", po::value(&o.right)->default_value(o.right), "right sensor's input (as --left; scene:right by default)")
        ("frames", po::value(&o.frames)->default_value(o.frames), "stereo frames to capture and process (1..100000)")
        ("out", po::value(&o.out)->default_value(o.out), "output folder (created if missing)")
        ("threshold", po::value(&o.threshold)->default_value(o.threshold), "CM threshold (0..4294967295)")
        ("clock-mhz", po::value(&o.clock_mhz)->default_value(o.clock_mhz), "system clock in MHz (10..500)")
        ("arch", po::value(&o.arch)->default_value(o.arch), "shared (the paper's second option) or dedicated (separate BRs, modules at once)")
        ("ddr2", po::value(&o.ddr2)->default_value(o.ddr2), "DDR2 speed grade: DDR2-400, DDR2-533, DDR2-667, DDR2-800")
        ("trace", po::value(&o.trace), "write a VCD trace of the interrupt lines to FILE.vcd")
        ("log-level", po::value(&o.log_level)->default_value(o.log_level), "error, warning, info or debug")
        ("accurate", po::bool_switch(&o.accurate), "accurate mode: every 256-bit data buffer is its own DDR2 transaction (same clocks, slower)")
        ("window", po::bool_switch(&o.window), "also show each DVI frame in a window")
        ("quiet", po::bool_switch(&o.quiet), "print nothing but errors");
    po::variables_map vm;
    try {
        po::store(po::parse_command_line(argc, argv, d), vm);
        if (vm.count("help")) {
            std::cout << d << "\nOutputs in the --out folder: frameNNNN/left.png and right.png (as the DVI showed\n"
                              "them), frameNNNN/corners_left.csv and corners_right.csv (row,col), report.json.\n"
                              "Exit status: 0 done, 1 the firmware stopped with an error, 2 bad input.\n";
            std::exit(0);
        }
        po::notify(vm);
    } catch (const po::error& e) {
        usage_error(std::string(e.what()) + " (see --help)");
    }
    if (o.frames < 1 || o.frames > 100000) usage_error("--frames " + std::to_string(o.frames) + " is outside 1..100000");
    if (o.threshold < 0 || o.threshold > 0xFFFFFFFFll)
        usage_error("--threshold " + std::to_string(o.threshold) + " is outside 0..4294967295");
    if (!(o.clock_mhz >= 10 && o.clock_mhz <= 500)) usage_error("--clock-mhz " + std::to_string(o.clock_mhz) + " is outside 10..500");
    if (o.arch != "shared" && o.arch != "dedicated") usage_error("--arch '" + o.arch + "' is neither shared nor dedicated");
    if (o.log_level != "error" && o.log_level != "warning" && o.log_level != "info" && o.log_level != "debug")
        usage_error("--log-level '" + o.log_level + "' is not error, warning, info or debug");
    if (!hvp::find_ddr2_grade(o.ddr2)) usage_error("--ddr2 '" + o.ddr2 + "' is not a known speed grade");
    if (vm.count("trace") && o.trace.empty()) usage_error("--trace needs a file name");
    return o;
}

void set_log_level(const std::string& level) {
    using sc_core::sc_report_handler;
    sc_report_handler::set_verbosity_level(level == "debug" ? SC_DEBUG : SC_MEDIUM);
    if (level == "error" || level == "warning") sc_report_handler::set_actions(SC_INFO, SC_DO_NOTHING);
    if (level == "error") sc_report_handler::set_actions(SC_WARNING, SC_DO_NOTHING);
}

hvp::run_report::counters snapshot(const hvp::ddr2_stats& s) {
    hvp::run_report::counters c;
    s.for_each([&](const char* k, double v) { c[k] = v; });
    return c;
}

std::string frame_dir(uint64_t frame) {
    char b[32];
    std::snprintf(b, sizeof b, "frame%04llu", static_cast<unsigned long long>(frame));
    return b;
}

}  // namespace

int sc_main(int argc, char** argv) {
    const auto wall_start = std::chrono::steady_clock::now();
    const options o = parse(argc, argv);

    // Everything that can be wrong with the input is found before the simulation starts.
    try {
        fs::create_directories(o.out);
        for (uint64_t f = 0; f < o.frames; ++f) fs::create_directories(fs::path(o.out) / frame_dir(f));
        const fs::path probe = fs::path(o.out) / ".harris-vp-write-test";
        std::ofstream(probe) << "x";
        if (!fs::exists(probe)) throw std::runtime_error("not writable");
        fs::remove(probe);
    } catch (const std::exception& e) {
        usage_error("--out " + o.out + ": cannot be written (" + e.what() + ")");
    }
    std::unique_ptr<hvp::frame_source> sources[2];
    const std::string* specs[2] = {&o.left, &o.right};
    for (int i = 0; i < 2; ++i) {
        try {
            sources[i] = hvp::open_frame_source(*specs[i]);
        } catch (const std::exception& e) {
            usage_error(std::string(i ? "--right: " : "--left: ") + e.what());
        }
        if (sources[i]->frame_count() < o.frames)
            usage_error(std::string(i ? "--right: " : "--left: ") + sources[i]->describe() + " has " +
                        std::to_string(sources[i]->frame_count()) + " frames, --frames asks for " + std::to_string(o.frames));
    }
    // The window is OpenCV's highgui, which is loaded only for it (imaging/opencv_io.h).
    if (o.window) {
        // Without one, Qt aborts the process at the first frame.
        auto set = [](const char* v) { const char* s = std::getenv(v); return s && *s; };
        if (!set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("QT_QPA_PLATFORM"))
            usage_error("--window: no display to show it on (DISPLAY, WAYLAND_DISPLAY and QT_QPA_PLATFORM are unset)");
        try {
            imaging::opencv();
        } catch (const std::exception& e) {
            usage_error(std::string("--window: ") + e.what());
        }
    }
    set_log_level(o.log_level);

    hvp::fw::job_config job;
    job.frames = uint32_t(o.frames);
    job.threshold = uint32_t(o.threshold);
    job.dedicated = o.arch == "dedicated";

    hvp::board_config cfg;
    cfg.clock_mhz = o.clock_mhz;
    cfg.arch = job.dedicated ? hvp::accel_arch::dedicated : hvp::accel_arch::shared;
    cfg.memory_grade = hvp::find_ddr2_grade(o.ddr2);
    cfg.timing.per_buffer_writes = o.accurate;
    cfg.dvi.dir = o.out;
    cfg.dvi.window = o.window;

    hvp::run_report report(o.clock_mhz, cfg.arch, job.width, job.height);
    uint64_t captured = 0;
    std::string csv_error;
    auto paced = [&](std::unique_ptr<hvp::frame_source> s) {
        return std::make_unique<hvp::per_capture_source>(std::move(s), [&captured] { return captured; });
    };
    auto firmware = [&](hvp::fw::hal& hal) {
        hvp::fw::harris_job j(hal, job);
        j.run([&](const hvp::fw::frame_result& r) {
            report.frame_done(r);
            for (unsigned i = 0; i < 2; ++i) {
                std::vector<harris::corner> cs;
                for (const auto& c : r.image[i].corners) cs.push_back({int32_t(c.row), int32_t(c.col), 0});
                try {
                    imaging::write_corners_csv((fs::path(o.out) / frame_dir(r.frame) / (i ? "corners_right.csv" : "corners_left.csv")).string(), cs, false);
                } catch (const std::exception& e) {
                    csv_error = e.what();
                }
            }
            captured = r.frame + 1;
        });
    };
    hvp::ml501_board board("ml501", cfg, paced(std::move(sources[0])), paced(std::move(sources[1])), firmware);
    board.dvi_encoder.set_namer([](uint64_t, uint32_t tag) { return frame_dir(tag / 2) + (tag % 2 ? "/right.png" : "/left.png"); });
    const sc_time clk = board.clock_period();
    auto clock_now = [&] { return uint64_t(sc_time_stamp() / clk + 0.5); };
    board.accel.on_phase_start([&](uint32_t, uint32_t) { report.phase_started(clock_now(), snapshot(board.memory.stats())); });
    board.accel.on_phase_done([&](const hvp::phase_stats& st) { report.phase_done(st, clock_now(), snapshot(board.memory.stats())); });
    board.cpu.on_log([&](hvp::fw::hal::level l, const std::string& m) {
        if (l == hvp::fw::hal::level::warning) SC_REPORT_WARNING("hvp/firmware", m.c_str());
        else if (o.log_level == "info" || o.log_level == "debug") std::cerr << "firmware: " << m << "\n";
    });

    sc_trace_file* tf = nullptr;
    if (!o.trace.empty()) {
        std::string base = o.trace;
        if (base.size() > 4 && base.substr(base.size() - 4) == ".vcd") base.resize(base.size() - 4);
        tf = sc_create_vcd_trace_file(base.c_str());
        static const char* const names[hvp::board::IRQ_COUNT] = {"irq_accel", "irq_cmod", "irq_camera_left", "irq_camera_right",
                                                                 "irq_sccb_left", "irq_sccb_right", "irq_i2c_dvi", "irq_display"};
        for (unsigned i = 0; i < hvp::board::IRQ_COUNT; ++i) sc_trace(tf, *board.irq_lines[i], names[i]);
    }

    sc_start();
    if (tf) sc_close_vcd_trace_file(tf);

    if (!board.cpu.finished()) {
        std::cerr << "harris-vp: the simulation ended before the firmware finished\n";
        return exit_failed;
    }
    if (!board.cpu.failure().empty()) {
        std::cerr << "harris-vp: firmware: " << board.cpu.failure() << "\n";
        return exit_failed;
    }
    if (!csv_error.empty()) {
        std::cerr << "harris-vp: " << csv_error << "\n";
        return exit_usage;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    report.set_totals(snapshot(board.memory.stats()), wall, clock_now());
    std::ofstream(fs::path(o.out) / "report.json") << report.json();
    if (!o.quiet) std::cout << report.table() << "outputs in " << o.out << "/\n";
    return 0;
}

// Our own entry point, so that the SystemC banner stays out of harris-vp's output
// (SystemC prints it while it starts, before sc_main, unless told not to).
int main(int argc, char** argv) {
    ::setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 0);
    return sc_core::sc_elab_and_sim(argc, argv);
}
