#include "preflight.h"
#include "input_hashes.h"
#include "stop_signals.h"

#include "imaging/frame_sources.h"
#include "imaging/opencv_io.h"
#include "imaging/rgb555.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace hvp::app {
namespace {

// The folder's nearest ancestor that exists (the folder itself when it does).
fs::path nearest_existing(const fs::path& p) {
    fs::path a = fs::absolute(p).lexically_normal();
    std::error_code ec;
    while (!fs::exists(a, ec) && a.has_relative_path()) a = a.parent_path();
    return a;
}

// What may go wrong with --out, found without creating anything: the folder may
// not exist (then its nearest existing ancestor must be a folder we can write in),
// or be empty, or hold an earlier harris-vp run (its manifest); anything else is
// someone's data, written into only with --force.
void check_out(const options& o) {
    const fs::path out = o.out;
    const std::string name = "--out " + o.out;
    std::error_code ec;
    if (o.out.empty()) usage_error("--out needs a folder name");
    if (fs::exists(out, ec)) {
        if (!fs::is_directory(out, ec)) usage_error(name + ": exists and is not a folder");
        if (!imaging::can_create_in(out.string())) usage_error(name + ": folder cannot be written");
        const bool empty = fs::is_empty(out, ec);
        if (ec) usage_error(name + ": folder cannot be read (" + ec.message() + ")");
        if (!empty && !fs::exists(out / output_manifest, ec) && !o.force)
            usage_error(name + ": folder is not empty and is not a harris-vp output (it has no " +
                        std::string(output_manifest) + "); use --force to write into it");
        return;
    }
    const fs::path base = nearest_existing(out);
    if (!fs::is_directory(base, ec)) usage_error(name + ": " + base.string() + " is not a folder");
    if (!imaging::can_create_in(base.string()))
        usage_error(name + ": cannot be created (" + base.string() + " cannot be written)");
}

// The same file however it is spelt (relative, "..", a link to it); the path when it cannot be
// resolved.
fs::path resolved(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
    return ec ? fs::absolute(path).lexically_normal() : p;
}

// An output file the run writes (--trace, --timeline, --record), checked without
// creating it. The trace file is opened by SystemC when the simulation is built, and a
// failure there would be SystemC's error: all three are refused here instead. A file
// directly in an --out folder that does not exist yet is the folder's to check (check_out):
// the run makes the folder before it opens the file.
void check_writable(const options& o, const char* option, const std::string& path) {
    if (path.empty() || in_new_out_folder(o, path)) return;
    const std::string why = imaging::why_not_writable(path);
    if (!why.empty()) usage_error(std::string(option) + " " + path + ": " + why);
}

// `p` relative to the --out folder `out`; empty when it lies outside.
fs::path inside(const fs::path& out, const fs::path& p) {
    const fs::path rel = p.lexically_relative(out);
    return rel.empty() || *rel.begin() == ".." ? fs::path() : rel;
}

// The run's own files at the top of --out, and its per-frame folders (frameNNNN).
bool is_top_level_output(const std::string& name) {
    return name == "report.json" || name == "report.json.tmp" || name == output_manifest;
}
bool is_frame_folder(const std::string& name) {
    return name.size() > 5 && name.rfind("frame", 0) == 0 &&
           name.find_first_not_of("0123456789", 5) == std::string::npos;
}

// Is `rel` one of the files an earlier run's manifest in `out` lists (removed when the run starts)?
bool listed_in_manifest(const fs::path& out, const fs::path& rel) {
    std::ifstream manifest(out / output_manifest);
    for (std::string line; std::getline(manifest, line);)
        if (fs::path(line).lexically_normal() == rel) return true;
    return false;
}

// Is `p` the run's own output in the --out folder, or an earlier run's listed there? Those
// files are removed when the run starts and written by it: another output there would be
// lost, or destroy them.
bool is_run_output(const fs::path& out, const fs::path& p) {
    const fs::path rel = inside(out, p);
    if (rel.empty()) return false;
    const std::string first = rel.begin()->string();
    return is_top_level_output(first) || is_frame_folder(first) || listed_in_manifest(out, rel);
}

// The files --trace, --timeline and --record name: none is another's, nor one of the run's
// own outputs in --out; --record's is made anew (an existing file is removed first), so it
// must be a regular file if it exists: a device or a pipe would be replaced by a database.
void check_output_files(const options& o) {
    const std::pair<const char*, const std::string*> files[] = {
        {"--trace", &o.trace}, {"--timeline", &o.timeline}, {"--record", &o.record}};
    const fs::path out = resolved(o.out);
    for (std::size_t i = 0; i < std::size(files); ++i) {
        const auto& [option, path] = files[i];
        if (path->empty()) continue;
        const fs::path p = resolved(*path);
        // A file where the --out folder is to be (or a folder above it) would stop the folder
        // from being made, after the file had been written.
        if (p == out) usage_error(std::string(option) + " " + *path + ": is the --out folder");
        if (!inside(p, out).empty())
            usage_error(std::string(option) + " " + *path + ": the --out folder " + o.out + " lies inside it");
        for (std::size_t k = 0; k < i; ++k)
            if (!files[k].second->empty() && resolved(*files[k].second) == p)
                usage_error(std::string(files[k].first) + " and " + option + " name the same file, " + *path);
        if (is_run_output(out, p))
            usage_error(std::string(option) + " " + *path + ": is one of the run's own outputs in --out " + o.out);
    }
    std::error_code ec;
    const auto st = fs::status(o.record, ec);
    if (!o.record.empty() && fs::exists(st) && !fs::is_regular_file(st))
        usage_error("--record " + o.record + ": is not a regular file (the recording is a new database made there)");
    // An existing recording is removed first: that needs its folder, not only the file, writable
    // (the folder the name is in: a link is removed, not what it points to).
    if (!o.record.empty() && fs::exists(fs::symlink_status(o.record, ec)) &&
        !imaging::can_create_in(fs::absolute(o.record).parent_path().string()))
        usage_error("--record " + o.record + ": its folder cannot be written (the recording replaces the file)");
}

bool is_scene(const std::string& spec) { return spec == "scene" || spec.rfind("scene:", 0) == 0; }

// An input harris-vp reads more than once (checked, decoded, hashed) must be a file: a pipe
// would give each reader another part of the stream, a FIFO with no writer would hang. Each
// file the input uses (a folder's, a numbered sequence's) is looked at, before any is opened.
void check_regular_input(const std::string& opt, const std::string& spec, uint64_t frames) {
    if (is_scene(spec)) return;
    std::error_code ec;
    for (const std::string& file : files_of(spec, frames)) {
        const auto st = fs::status(file, ec);
        if (!ec && fs::exists(st) && !fs::is_directory(st) && !fs::is_regular_file(st))
            usage_error(opt + file +
                        ": is not a regular file (a pipe or a device; harris-vp reads its inputs more than once)");
    }
}

// Would the run remove or write `p`? The files an earlier run's manifest in --out lists are
// removed when the run starts, and these names are written by it (frameNNNN/...). Anything
// else in --out (a --force folder's own files) is left alone.
bool removed_or_written(const fs::path& out, const fs::path& p) {
    const fs::path rel = inside(out, p);
    if (rel.empty()) return false;
    if (listed_in_manifest(out, rel) || is_top_level_output(rel.begin()->string())) return true;
    if (!is_frame_folder(rel.begin()->string()) || std::distance(rel.begin(), rel.end()) != 2) return false;
    const std::string name = std::next(rel.begin())->string();
    for (const char* written : {"left.png", "right.png", "corners_left.csv", "corners_right.csv", "matches.csv"})
        if (name == written || name == std::string(written) + ".tmp") return true;
    return false;
}

// The same file: the same path once resolved, or (both existing) the same file by another
// name, a hard link.
bool same_file(const std::string& a, const fs::path& resolved_a, const std::string& b, const fs::path& resolved_b) {
    if (resolved_a == resolved_b) return true;
    std::error_code ec;
    return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

// Every file an input uses, against what the run removes or writes: an earlier run's outputs
// in --out are removed when the run starts, and --trace, --timeline and --record are written.
void check_inputs_against_outputs(const options& o, const nlohmann::ordered_json& provenance) {
    const fs::path out = resolved(o.out);
    const std::pair<const char*, const std::string*> outputs[] = {
        {"--trace", &o.trace}, {"--timeline", &o.timeline}, {"--record", &o.record}};
    for (const char* side : {"left", "right"}) {
        const auto& input = provenance.at("inputs").at(side);
        if (!input.contains("files")) continue;  // the built-in scene
        for (const auto& f : input.at("files")) {
            const std::string path = f.at("path").get<std::string>();
            const fs::path p = resolved(path);
            const std::string opt = std::string("--") + side + " " + path;
            if (removed_or_written(out, p))
                usage_error(opt + ": is one of the outputs in --out " + o.out +
                            ", which this run removes or writes (copy it elsewhere)");
            for (const auto& [option, file] : outputs)
                if (!file->empty() && same_file(*file, resolved(*file), path, p))
                    usage_error(std::string(option) + " " + *file + ": is the --" + side +
                                " input, which the run would overwrite");
        }
    }
}

// Qt, for --window: its own warnings ("This plugin does not support propagateSizeHints()") are
// outside harris-vp's form and its levels, so they are off unless the user set QT_LOGGING_RULES;
// and without XDG_RUNTIME_DIR it makes $TMPDIR/runtime-$USER and leaves it behind, so the run
// gives it a private one, removed however harris-vp ends (stop_signals.h).
std::string qt_runtime_dir;
void remove_qt_runtime_dir() {
    std::error_code ec;
    if (!qt_runtime_dir.empty()) fs::remove_all(qt_runtime_dir, ec);
}
void quiet_qt() {
    setenv("QT_LOGGING_RULES", "*.debug=false;*.info=false;*.warning=false", 0);
    if (const char* d = std::getenv("XDG_RUNTIME_DIR"); d && *d) return;
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/harris-vp-qt-XXXXXX";
    if (!mkdtemp(pattern.data())) return;  // Qt makes its own, as without harris-vp
    qt_runtime_dir = pattern;
    std::atexit(remove_qt_runtime_dir);
    std::at_quick_exit(remove_qt_runtime_dir);  // a fatal report's exit (logging.cpp)
    remove_when_killed(qt_runtime_dir);         // Qt leaves nothing in it: rmdir is enough
    setenv("XDG_RUNTIME_DIR", qt_runtime_dir.c_str(), 1);
}

// --window: OpenCV's highgui (loaded only for it, imaging/opencv_io.h) on Qt, which aborts
// the process when it cannot reach the display. So a child process shows a window first: if
// it dies, or has no answer within 10 s, the run is refused. Done first, while the process
// has no other thread (the picture readers start with the sources), so that the fork is safe.
void check_window() {
    auto set = [](const char* v) {
        const char* s = std::getenv(v);
        return s && *s;
    };
    if (!set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("QT_QPA_PLATFORM"))
        usage_error("--window: no display to show it on (DISPLAY, WAYLAND_DISPLAY and QT_QPA_PLATFORM are unset)");
    try {
        imaging::opencv();
    } catch (const std::exception& e) {
        usage_error(std::string("--window: ") + e.what());
    }
    quiet_qt();
    std::fflush(nullptr);
    // The parent times the child out itself (an alarm the child inherits may be ignored), and
    // reaps it even when SIGCHLD was set to be ignored (then waitpid could not see it).
    struct sigaction child_default {
    }, before{};
    child_default.sa_handler = SIG_DFL;
    sigaction(SIGCHLD, &child_default, &before);
    const pid_t child = fork();
    if (child == 0) {
        const int null = open("/dev/null", O_WRONLY);
        if (null >= 0) dup2(null, 2), dup2(null, 1);  // Qt's messages are the parent's to sum up
        imaging::opencv().show("harris-vp: checking the display", cv::Mat(8, 8, CV_8UC3, cv::Scalar(0, 0, 0)));
        _exit(0);
    }
    int status = 0;
    bool answered = child < 0;  // no child: nothing to wait for (the run will tell)
    for (int waited_ms = 0; !answered && waited_ms < 10000; waited_ms += 10) {
        const pid_t r = waitpid(child, &status, WNOHANG);
        if (r == child)
            answered = true;
        else if (r < 0 && errno != EINTR)
            break;
        else
            usleep(10000);
    }
    if (child > 0 && !answered) {
        kill(child, SIGKILL);
        while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
        }
    }
    sigaction(SIGCHLD, &before, nullptr);
    if (child < 0) return;
    const char* display = std::getenv("WAYLAND_DISPLAY") ? "WAYLAND_DISPLAY" : "DISPLAY";
    const std::string where = std::getenv(display) ? std::string(display) + "=" + std::getenv(display) : "the display";
    if (!answered) usage_error("--window: no answer from " + where + " within 10 s");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        usage_error("--window: cannot open a window on " + where + " (Qt cannot reach it)");
}

}  // namespace

bool in_new_out_folder(const options& o, const std::string& path) {
    std::error_code ec;
    if (path.empty() || o.out.empty() || fs::exists(o.out, ec)) return false;
    return resolved(path).parent_path() == resolved(o.out);
}

bool out_folder_needed_first(const options& o) {
    return in_new_out_folder(o, o.trace) || in_new_out_folder(o, o.timeline) || in_new_out_folder(o, o.record);
}

checked_inputs preflight(const options& o) {
    if (o.window) check_window();
    checked_inputs in;
    auto& sources = in.sources;
    const std::string* specs[2] = {&o.left, &o.right};
    for (int i = 0; i < 2; ++i) {
        const std::string opt = i ? "--right: " : "--left: ";
        check_regular_input(opt, *specs[i], o.frames);
        try {
            // Its first --frames frames: the pipelined firmware's sensors stream on after the
            // last capture, and must show the last picture then, not read one the run never uses.
            sources[i] = hvp::open_frame_source(*specs[i], o.frames);
        } catch (const std::exception& e) {
            usage_error(opt + e.what());
        }
        if (sources[i]->frame_count() < o.frames)
            usage_error(opt + sources[i]->describe() + " has " + std::to_string(sources[i]->frame_count()) +
                        " frames, --frames asks for " + std::to_string(o.frames));
        try {
            sources[i]->check_frames(o.frames);
        } catch (const std::exception& e) {
            usage_error(opt + e.what());
        }
    }
    check_out(o);
    check_writable(o, "--trace", o.trace);
    check_writable(o, "--timeline", o.timeline);
    check_writable(o, "--record", o.record);
    check_output_files(o);
    try {
        in.provenance = provenance(o);
    } catch (const std::exception& e) {
        usage_error(e.what());
    }
    check_inputs_against_outputs(o, in.provenance);
    return in;
}

}  // namespace hvp::app
