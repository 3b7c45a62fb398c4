// harris-vp: the virtual ML501 end to end. The firmware probes and configures the
// sensors and the DVI encoder, captures stereo frames, runs SOGP, CM and NMS on
// both images, reads the corners and shows the marked images; the platform
// reports where every clock went.
//
//   harris-vp                          one stereo frame of the built-in scene
//   harris-vp --left a.png --right b.png --frames 3 --out run1
//
// A run that stops early (SIGINT, SIGTERM, a source that fails mid-run) keeps what
// was done: every finished frame's outputs and a report.json saying how it ended.
#include "board_params.h"
#include "ddr2_fanout.h"
#include "frame_outputs.h"
#include "input_hashes.h"
#include "logging.h"
#include "options.h"
#include "output_folder.h"
#include "preflight.h"
#include "progress_line.h"
#include "recording.h"
#include "run_report.h"
#include "stop_signals.h"
#include "system_report.h"
#include "timeline.h"
#include "vcd_signals.h"

#include "hvp/fw/harris_job.h"
#include "hvp/fw/pipelined_job.h"
#include "imaging/background_work.h"
#include "imaging/scene_pacing.h"
#include "ml501_board.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

using namespace sc_core;

namespace {

hvp::run_report::counters snapshot(const hvp::ddr2_stats& s) {
    hvp::run_report::counters c;
    s.for_each([&](const char* k, double v) { c[k] = v; });
    return c;
}

}  // namespace

int sc_main(int argc, char** argv) {
    const auto wall_start = std::chrono::steady_clock::now();
    const hvp::app::options o = hvp::app::parse_options(argc, argv);
    double progress_after_s = 1.0;
    if (std::string problem; !hvp::app::progress_line::after_seconds_from_environment(progress_after_s, problem)) {
        std::cerr << "harris-vp: " << problem << "\n";
        return hvp::app::exit_usage;
    }

    // FFmpeg (OpenCV's video reader) prints its decoders' complaints itself ("[mpeg4 @ 0x...]
    // ac-tex damaged"), past --quiet and out of harris-vp's form; they are shown only from
    // --log-level info on (OpenCV reads OPENCV_FFMPEG_LOGLEVEL when its reader starts; -8 is
    // AV_LOG_QUIET). A value the user set is left alone.
    if (o.quiet || (o.log_level != "info" && o.log_level != "debug")) setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);

    // Everything that can be wrong with the input is found before the simulation starts.
    hvp::app::checked_inputs in = hvp::app::preflight(o);
    auto& sources = in.sources;
    hvp::app::install_report_handler(o);

    hvp::fw::job_config job;
    job.frames = uint32_t(o.frames);
    hvp::board_config cfg;
    hvp::app::apply(*o.params, cfg, job);         // every parameter (board_params.h)
    cfg.host_busy = &imaging::background_work();  // the picture reader's and PNG writer's cores go first
    // Said before the run, not after a timeout (board_params.h).
    if (const std::string w = hvp::app::capture_timeout_warning(*o.params); !w.empty())
        SC_REPORT_WARNING("hvp/config", w.c_str());

    hvp::run_report report(o.clock_mhz, cfg.arch, job.width, job.height);
    report.set_resources(hvp::estimate_resources(cfg.arch, cfg.timing));
    if (job.stereo.enabled) {  // the matcher's block RAMs and DSP48E beside the accelerator's
        hvp::resource_estimate with_matcher = hvp::estimate_resources(cfg.arch, cfg.timing);
        hvp::add_stereo_resources(with_matcher, cfg.stereo, hvp::app::stereo_params(*o.params));
        report.set_resources(with_matcher);
    }
    report.set_provenance(o.params->to_json(), in.provenance);
    hvp::app::progress_line progress(!o.quiet, o.frames, progress_after_s);
    uint64_t captured = 0;
    std::unique_ptr<hvp::app::frame_outputs> outputs;
    std::function<uint64_t()> clock_now;
    std::unique_ptr<hvp::app::run_recording> recording;  // --record's
    // The pipelined firmware captures the next frame before this one is shown: each
    // side's pictures follow the images the CMOD took from its camera, so that the
    // sensor frame after an image shows the next picture (set once the board exists).
    std::function<uint64_t(unsigned)> images_taken;
    std::unique_ptr<hvp::system_report> system;  // report.json's `system` (made with the board)
    auto paced = [&](std::unique_ptr<hvp::frame_source> s, unsigned side) {
        return std::make_unique<hvp::per_capture_source>(
            std::move(s), [&captured, &images_taken, side] { return images_taken ? images_taken(side) : captured; });
    };
    auto firmware = [&](hvp::fw::hal& hal) {
        auto on_frame = [&](const hvp::fw::frame_result& r) {
            report.frame_done(r, clock_now());
            system->frame_done(r);
            outputs->frame_done(r);
            if (recording) recording->frame_done(r.frame);
            captured = r.frame + 1;
            progress.frame_done(captured, sc_time_stamp().to_seconds() * 1e3);
            // A stop signal ends the run here, after the frame's outputs.
            if (hvp::app::stop_signal()) sc_stop();
        };
        if (job.overlap)
            hvp::fw::pipelined_job(hal, job).run(on_frame);
        else
            hvp::fw::harris_job(hal, job).run(on_frame);
    };
    hvp::ml501_board board("ml501", cfg, paced(std::move(sources[0]), 0), paced(std::move(sources[1]), 1), firmware);
    // Times from the clock's period as simulated (whole picoseconds), as the recording and the
    // timeline have them: at 75 MHz that is 13,333 ps, 75.0019 MHz.
    const double clock_ps = board.clock_period().to_seconds() * 1e12;
    report.set_clock_period_ps(clock_ps);
    system = std::make_unique<hvp::system_report>(job.overlap ? "overlap" : "sequential", 1e6 / clock_ps);
    board.dvi_encoder.on_frame([&](const hvp::ch7301c::frame& f) {
        outputs->picture_shown(f);
        system->picture_shown(f.tag, uint64_t(sc_time_stamp().to_seconds() * 1e9 + 0.5));
    });
    if (job.overlap) images_taken = [&board](unsigned side) { return board.cmod.images_taken(side); };
    const sc_time clk = board.clock_period();
    clock_now = [&] { return uint64_t(sc_time_stamp() / clk + 0.5); };
    // An output file directly in an --out folder that does not exist yet needs the folder first
    // (preflight.h); a refusal below removes it again, with what the run had begun in it.
    std::error_code made_ec;
    const bool out_made_early =
        hvp::app::out_folder_needed_first(o) && std::filesystem::create_directories(o.out, made_ec);
    auto refuse = [&](const char* option, const std::exception& e) {
        std::cerr << "harris-vp: " << option << " " << e.what() << "\n";
        if (out_made_early) std::filesystem::remove_all(o.out, made_ec);
        return hvp::app::exit_usage;
    };
    std::unique_ptr<hvp::app::board_timeline> timeline;
    try {
        if (!o.timeline.empty())
            timeline = std::make_unique<hvp::app::board_timeline>(o.timeline, board, o.timeline_rows);
    } catch (const std::exception& e) {
        return refuse("--timeline", e);
    }
    // The window of --record's counters and of --trace's DDR2 bandwidth.
    const uint64_t window_ps = uint64_t(std::llround(o.params->real("record.window_us") * 1e6));
    try {
        if (!o.record.empty())
            recording = std::make_unique<hvp::app::run_recording>(
                o.record, board, window_ps,
                hvp::app::run_recording::run_facts{o.params->to_json(), in.provenance, o.frames});
    } catch (const std::exception& e) {
        return refuse("--record", e);
    }
    // The --out folder last of the files a refusal can still stop: making it removes the
    // earlier run's outputs, which a run refused here must leave as they were.
    std::unique_ptr<hvp::app::output_folder> out;
    try {
        out = std::make_unique<hvp::app::output_folder>(o.out);
    } catch (const std::exception& e) {
        return refuse("--out", e);
    }
    outputs = std::make_unique<hvp::app::frame_outputs>(*out, o, board.dvi_encoder.name());
    outputs->set_rig(hvp::app::stereo_rig(*o.params), int(job.width), int(job.height));
    hvp::app::ddr2_fanout ddr2_watchers;
    if (recording) ddr2_watchers.add(recording.get());
    sc_trace_file* tf = nullptr;
    std::unique_ptr<hvp::app::vcd_signals> signals;  // --trace's, beside the interrupt lines
    if (!o.trace.empty()) {
        std::string base = o.trace;
        if (base.size() > 4 && base.substr(base.size() - 4) == ".vcd") base.resize(base.size() - 4);
        tf = sc_create_vcd_trace_file(base.c_str());
        for (unsigned i = 0; i < hvp::board::IRQ_COUNT; ++i)
            sc_trace(tf, *board.irq_lines[i], hvp::app::irq_line_names[i]);
        signals = std::make_unique<hvp::app::vcd_signals>(tf, board, window_ps);
        ddr2_watchers.add(&signals->ddr2_feed());
    }
    // The run's watchers, each told every event of the hooks below (run_observer.h).
    std::vector<hvp::app::run_observer*> watchers;
    for (hvp::app::run_observer* w :
         {static_cast<hvp::app::run_observer*>(timeline.get()), static_cast<hvp::app::run_observer*>(recording.get()),
          static_cast<hvp::app::run_observer*>(signals.get())})
        if (w) watchers.push_back(w);
    board.accel.on_phase_start([&](uint32_t phase, uint32_t image) {
        report.phase_started(clock_now(), snapshot(board.memory.stats()));
        system->phase_started(clock_now());
        for (auto* w : watchers) w->phase_started(phase, image);
    });
    board.accel.on_phase_done([&](const hvp::phase_stats& st) {
        report.phase_done(st, clock_now(), snapshot(board.memory.stats()));
        system->phase_done(clock_now(), st.pixels);
        for (auto* w : watchers) w->phase_done(st);
    });
    board.stereo.on_run_start([&] {
        report.stereo_started(clock_now());
        for (auto* w : watchers) w->stereo_started();
    });
    board.stereo.on_run_done([&](const hvp::stereo_stats& st) {
        report.stereo_done(st, clock_now());
        for (auto* w : watchers) w->stereo_done(st);
    });
    // The accelerator's rows, the firmware's steps and the devices' work reach their hooks
    // only when someone watches them: without, a run costs a null check each.
    std::vector<hvp::app::run_observer*> row_watchers;
    for (auto* w : watchers)
        if (w->wants_rows()) row_watchers.push_back(w);
    if (!row_watchers.empty())
        board.accel.on_row([&](const hvp::row_span& r) {
            for (auto* w : row_watchers) w->row_done(r);
        });
    if (!watchers.empty()) {
        board.cpu.on_step([&](const std::string& name, bool begin) {
            for (auto* w : watchers) w->step(name, begin);
        });
        // The CMOD's and the display's work, from the firmware's command to the device's end.
        board.cpu.on_work([&](const std::string& name, uint32_t frame) {
            for (auto* w : watchers) w->work_begins(name, frame);
        });
        board.cmod.on_done([&](uint32_t done_bit) {
            for (auto* w : watchers) w->cmod_done(done_bit);
        });
        board.display.on_present_done([&](uint32_t tag, bool) {
            for (auto* w : watchers) w->present_done(tag);
        });
    }
    if (!ddr2_watchers.empty()) board.memory.engine().set_observer(&ddr2_watchers);

    // How the run ends: it finished, a signal stopped it, or something failed on the way.
    std::string failure;
    bool failure_printed = false;
    hvp::app::catch_stop_signals();
    try {
        sc_start();
    } catch (const sc_report& e) {
        failure = e.get_msg();
    } catch (const std::exception& e) {
        failure = e.what();
    }
    // A model's error is the first cause, whatever followed it (a throw, a stop signal, an
    // output that did not finish): its line is printed below, once (the handler kept it).
    if (!hvp::app::simulation_error().empty()) {
        failure = hvp::app::simulation_error();
        failure_printed = true;
    }
    // The recording's database could not be written (a full disk): that stopped the run, and
    // the line names the file, not the exception SystemC saw.
    if (recording && !recording->failure().empty()) {
        failure = "--record " + o.record + ": " + recording->failure();
        failure_printed = false;
    }
    // The refreshes of the run's idle end, after the last transfer, into the totals and the
    // recording: those due by the last memory clock at or before the run's end.
    {
        const uint64_t after = board.memory.clock_at_or_after(sc_time_stamp());
        const bool on_edge = board.memory.time_of(after) == sc_time_stamp();
        board.memory.engine().settle(on_edge || after == 0 ? after : after - 1);
    }
    if (tf) {
        sc_close_vcd_trace_file(tf);
        const std::string why = hvp::app::vcd_write_failure(o.trace);
        if (!why.empty() && failure.empty()) failure = "--trace " + o.trace + ": " + why;
    }
    if (timeline) try {
            timeline->finish();
        } catch (const std::exception& e) {
            if (failure.empty()) failure = "--timeline " + o.timeline + ": " + e.what();
        }
    board.memory.engine().set_observer(nullptr);
    if (recording) try {
            recording->finish(report.frames());
        } catch (const std::exception& e) {
            if (failure.empty()) failure = "--record " + o.record + ": " + e.what();
        }
    progress.finish();
    const uint64_t done = report.frames();
    // A signal after the last frame's outputs stopped nothing.
    const int signal = done < o.frames ? hvp::app::stop_signal() : 0;
    if (failure.empty() && !signal) {
        // An error report that stopped the simulation without throwing (as the
        // report handler's actions may have it) is the reason, if there was one.
        const sc_report* cached = sc_report_handler::get_cached_report();
        if (cached && cached->get_severity() >= SC_ERROR)
            failure = cached->get_msg();
        else if (!board.cpu.finished())
            failure = "the simulation ended before the firmware finished";
        else if (!board.cpu.failure().empty())
            failure = "firmware: " + board.cpu.failure() + hvp::app::timeout_hint(board.cpu.failure());
    }
    const std::string output_error = outputs->finish(done);
    if (failure.empty() && !output_error.empty()) failure = output_error;

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    report.set_totals(snapshot(board.memory.stats()), wall, clock_now());
    {
        hvp::system_report::ddr2_use u;
        u.capture_bytes = board.cmod.capture_bytes();
        u.blit_bytes = board.cmod.blit_bytes();
        u.accel_bytes = board.accel.bytes_moved();
        u.display_bytes = board.display.bytes_read();
        u.controller_bytes = board.cpu.ddr2_bytes();
        u.stereo = job.stereo.enabled;
        u.stereo_bytes = board.stereo.bytes_read();
        u.busy_clocks = double(board.memory.stats().busy_clocks);
        u.memory_clock_mhz = 1e-6 / board.memory_controller.memory_clock().to_seconds();
        u.run_ns = uint64_t(sc_time_stamp().to_seconds() * 1e9 + 0.5);
        u.cmod_row_queue_max = board.cmod.row_queue_max();
        system->set_ddr2_use(u);
        system->set_sensor_frame_ms(board.sensor_left.frame_time().to_seconds() * 1e3);
        report.set_system(system->json(), system->table());
    }
    report.set_ending(o.frames, signal != 0, failure);
    report.set_warnings(hvp::app::warnings_raised().count, hvp::app::warnings_raised().first);
    try {
        out->write_atomically("report.json", [&](std::ostream& f) {
            report.write_json(f);
            f << "\n";
        });
    } catch (const std::exception& e) {
        if (failure.empty()) failure = e.what();
    }
    if (!failure.empty()) {
        // One line: what stopped the run (a model's error as the report handler formats it),
        // then how many frames it kept.
        const std::string& kept = hvp::app::simulation_error_line();
        const std::string what = failure_printed && !kept.empty() ? kept : "harris-vp: " + failure;
        std::cerr << what << " (stopped after " << done << " of " << o.frames
                  << " frame(s); their outputs and report.json are in " << o.out << "/)\n";
        return hvp::app::exit_failed;
    }
    if (!o.quiet) {
        std::cout << report.table() << "outputs in " << o.out << "/\n" << std::flush;
        if (!std::cout) {  // > /dev/full, a closed pipe: a script would take the run for a clean one
            std::cerr << "harris-vp: standard output cannot be written: the table is lost (outputs and report.json are "
                         "in "
                      << o.out << "/)\n";
            return hvp::app::exit_failed;
        }
    }
    if (signal) {
        std::cerr << "harris-vp: interrupted after " << done << " of " << o.frames << " frame(s)\n";
        return 128 + signal;
    }
    return 0;
}

// Our own entry point, so that the SystemC banner stays out of harris-vp's output
// (SystemC prints it while it starts, before sc_main, unless told not to). The heap is set
// up even earlier, before the libraries load (host_memory.h).
int main(int argc, char** argv) {
    ::setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 0);
    return sc_core::sc_elab_and_sim(argc, argv);
}
