// harris-vp as its users run it: the corners it reports are harris-ref's on the same
// RGB555 frames, a run is reproducible byte for byte, and bad input is refused.
#include "corner_lines.h"
#include "imaging/memory_sources.h"
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string data_dir = "/usr/share/doc/opencv-doc/examples/data/";

using hvp::testing::corner_lines;
using hvp::testing::scratch;
using hvp::testing::slurp;

hvp::testing::process_result run(const std::string& exe, const std::string& args) {
    return hvp::testing::run_command("SC_COPYRIGHT_MESSAGE=DISABLE " + exe + " " + args);
}

// harris-ref's corners for a picture file.
std::vector<std::string> reference_corners(const fs::path& picture) {
    const fs::path csv = scratch(picture.filename().string() + ".ref.csv");
    const auto r = run(HARRIS_REF, picture.string() + " --csv " + csv.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return corner_lines(slurp(csv));
}

void expect_same_corners_as_harris_ref(const fs::path& out_dir, const std::string& frame, const fs::path& left,
                                       const fs::path& right) {
    const auto vp_left = corner_lines(slurp(out_dir / frame / "corners_left.csv"));
    const auto vp_right = corner_lines(slurp(out_dir / frame / "corners_right.csv"));
    EXPECT_EQ(slurp(out_dir / frame / "corners_left.csv").rfind("row,col\n", 0), 0u);
    EXPECT_FALSE(vp_left.empty());
    EXPECT_EQ(vp_left, reference_corners(left));
    EXPECT_EQ(vp_right, reference_corners(right));
}

TEST(e2e, built_in_scene_corners_equal_harris_ref) {
    const fs::path out = scratch("scene");
    const auto r = run(HARRIS_VP, "--out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("total"), std::string::npos);
    // The same pictures the sensors saw, as files for harris-ref.
    const fs::path left = scratch("scene_left.png"), right = scratch("scene_right.png");
    cv::imwrite(left.string(), hvp::make_scene_source(hvp::stereo_view::left)->frame(0));
    cv::imwrite(right.string(), hvp::make_scene_source(hvp::stereo_view::right)->frame(0));
    expect_same_corners_as_harris_ref(out, "frame0000", left, right);
    for (const char* f : {"frame0000/left.png", "frame0000/right.png", "report.json"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    const cv::Mat shown = cv::imread((out / "frame0000/left.png").string());
    EXPECT_EQ(shown.cols, 640);
    EXPECT_EQ(shown.rows, 480);
}

TEST(e2e, real_stereo_pair_corners_equal_harris_ref) {
    const fs::path left = data_dir + "left01.jpg", right = data_dir + "right01.jpg";
    if (!fs::exists(left) || !fs::exists(right))
        GTEST_SKIP() << "needs Debian's opencv-doc for " << left
                     << " (apt-get install opencv-doc, or scripts/setup.sh)";
    const fs::path out = scratch("pair");
    const auto r =
        run(HARRIS_VP, "--quiet --left " + left.string() + " --right " + right.string() + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");  // --quiet
    expect_same_corners_as_harris_ref(out, "frame0000", left, right);
}

TEST(e2e, a_sequence_gives_one_picture_per_captured_frame) {
    const fs::path dir = scratch("seq");
    fs::create_directories(dir);
    // Two different pictures: the built-in scene and its mirror image.
    cv::Mat a = hvp::make_scene_source(hvp::stereo_view::left)->frame(0), b;
    cv::flip(a, b, 1);
    cv::imwrite((dir / "shot_0.png").string(), a);
    cv::imwrite((dir / "shot_1.png").string(), b);
    const fs::path out = scratch("seq_out");
    const std::string pattern = (dir / "shot_%d.png").string();
    const auto r =
        run(HARRIS_VP, "--quiet --frames 2 --left " + pattern + " --right " + pattern + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_corners_as_harris_ref(out, "frame0000", dir / "shot_0.png", dir / "shot_0.png");
    expect_same_corners_as_harris_ref(out, "frame0001", dir / "shot_1.png", dir / "shot_1.png");
    EXPECT_EQ(nlohmann::json::parse(slurp(out / "report.json")).at("frames"), 2);
}

// The text table's corner counts are report.json's, the mean to one decimal where it is not
// whole (three pictures with different counts: 401.7, not 401.6666667).
TEST(e2e, the_table_gives_the_corner_counts_mean_to_one_decimal) {
    const fs::path dir = scratch("three");
    fs::create_directories(dir);
    const char* pictures[3] = {"left01.jpg", "left02.jpg", "left04.jpg"};  // 447, 418 and 340 corners
    for (int i = 0; i < 3; ++i) fs::copy_file(data_dir + pictures[i], dir / ("shot_" + std::to_string(i) + ".jpg"));
    const fs::path out = scratch("three_out");
    const std::string pattern = (dir / "shot_%d.jpg").string();
    const auto r = run(HARRIS_VP, "--frames 3 --save-frames none --left " + pattern + " --right " + pattern +
                                      " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto found = nlohmann::json::parse(slurp(out / "report.json"))["images"]["left"]["corners_found"];
    const double mean = found["mean"].get<double>();
    ASSERT_NE(mean, std::floor(mean)) << "the three pictures should give a mean that is not whole";
    char expected[96];
    std::snprintf(expected, sizeof expected, "left  image corners (min/mean/max): %d/%.1f/%d found",
                  found["min"].get<int>(), mean, found["max"].get<int>());
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
}

TEST(e2e, the_same_run_twice_gives_byte_identical_outputs) {
    const fs::path a = scratch("twice_a"), b = scratch("twice_b");
    ASSERT_EQ(run(HARRIS_VP, "--quiet --frames 2 --out " + a.string()).status, 0);
    ASSERT_EQ(run(HARRIS_VP, "--quiet --frames 2 --out " + b.string()).status, 0);
    for (const char* f : {"frame0000/left.png", "frame0000/right.png", "frame0000/corners_left.csv",
                          "frame0000/corners_right.csv", "frame0001/left.png", "frame0001/corners_right.csv"}) {
        const std::string x = slurp(a / f), y = slurp(b / f);
        EXPECT_FALSE(x.empty()) << f;
        EXPECT_EQ(x, y) << f;
    }
    // report.json differs only in the wall time it measured.
    nlohmann::json ra = nlohmann::json::parse(slurp(a / "report.json")),
                   rb = nlohmann::json::parse(slurp(b / "report.json"));
    EXPECT_TRUE(ra.at("wall_seconds").is_number());
    ra.erase("wall_seconds");
    rb.erase("wall_seconds");
    EXPECT_EQ(ra, rb);
}

// host.threads changes how fast the accelerator's arithmetic is computed, never what the
// board does: one, two and three threads give the same pictures, CSVs and report (all but
// the wall time and the parameter itself), in both firmware modes, on two different pairs.
TEST(e2e, host_threads_change_no_output) {
    const fs::path in = scratch("threads_in");
    fs::create_directories(in);
    fs::copy_file(data_dir + "left01.jpg", in / "l_0.jpg");  // 447 corners
    fs::copy_file(data_dir + "right02.jpg", in / "l_1.jpg");
    fs::copy_file(data_dir + "right01.jpg", in / "r_0.jpg");  // 396
    fs::copy_file(data_dir + "left02.jpg", in / "r_1.jpg");
    const std::string pairs = "--left " + (in / "l_%d.jpg").string() + " --right " + (in / "r_%d.jpg").string();
    for (const std::string mode : {"sequential", "overlap"}) {
        SCOPED_TRACE(mode);
        nlohmann::json first;
        fs::path first_out;
        for (const char* threads : {"1", "2", "3"}) {
            const fs::path out = scratch(std::string("threads_") + mode + threads);
            const auto r = run(HARRIS_VP, "--quiet --frames 2 " + pairs + " --set fw.pipeline=" + mode +
                                              " --set host.threads=" + threads + " --out " + out.string());
            ASSERT_EQ(r.status, 0) << r.err;
            nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
            EXPECT_EQ(report.at("config").at("host.threads").at("value"), std::stoi(threads));
            report.erase("wall_seconds");
            report.at("config").erase("host.threads");
            if (first.is_null()) {
                first = report, first_out = out;
                continue;
            }
            EXPECT_EQ(report, first) << threads << " threads";
            for (const char* f : {"frame0000/left.png", "frame0000/right.png", "frame0000/corners_left.csv",
                                  "frame0000/corners_right.csv", "frame0001/left.png", "frame0001/right.png",
                                  "frame0001/corners_left.csv", "frame0001/corners_right.csv"}) {
                const std::string x = slurp(out / f);
                EXPECT_FALSE(x.empty()) << f;
                EXPECT_EQ(x, slurp(first_out / f)) << threads << " threads: " << f;
            }
        }
    }
}

TEST(e2e, report_json_has_the_figures_users_read) {
    const fs::path out = scratch("report");
    ASSERT_EQ(run(HARRIS_VP, "--quiet --out " + out.string()).status, 0);
    const nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
    for (const char* key : {"/clock_mhz", "/frames", "/wall_seconds", "/total_cycles", "/total_ms", "/pixels_per_clock",
                            "/ddr2/row_misses", "/ddr2/refreshes", "/ddr2/efficiency", "/breakdown/sogp/pixels",
                            "/images/left/corners_stored/mean", "/images/right/corners_dropped/max"})
        EXPECT_TRUE(j.contains(nlohmann::json::json_pointer(key))) << key;
    for (const char* p : {"sogp", "cm", "nms"})
        for (const char* k : {"cycles", "ms", "occupancy_active", "occupancy_total"})
            EXPECT_TRUE(j.at("phases").at(p).contains(k)) << p << " " << k;
}

// system.ddr2_use names every initiator's bytes, and they add up to what the DDR2 moved,
// whatever the display scans: a QVGA image shown in the DVI's 640x480 frame (the display
// reads 640 x 480 x 2 bytes a scan, not the image's), and scans that run on after the last
// frame (display.refresh_always: the last one is cut off by the run's end), in both modes.
TEST(e2e, ddr2_use_adds_up_to_the_ddr2_s_bytes_whatever_the_display_scans) {
    const std::pair<const char*, const char*> cases[] = {
        {"qvga", "--set sensor.resolution=qvga"},
        {"qvga_overlap", "--set sensor.resolution=qvga --set fw.pipeline=overlap --frames 2"},
        {"always", "--set display.refresh_always=true"},
        {"always_overlap", "--set display.refresh_always=true --set fw.pipeline=overlap --frames 2"},
    };
    for (const auto& [name, args] : cases) {
        const fs::path out = scratch(std::string("use_") + name);
        ASSERT_EQ(run(HARRIS_VP, "--quiet --save-frames none --out " + out.string() + " " + args).status, 0) << name;
        const nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
        const auto& u = j["system"]["ddr2_use"];
        uint64_t sum = 0;
        for (const char* k : {"cmod_capture", "cmod_blit", "accelerator", "display", "controller"})
            sum += u[k]["bytes"].get<uint64_t>();
        const auto& whole = j["ddr2"]["whole_run"];
        EXPECT_EQ(double(sum), whole["bytes_read"].get<double>() + whole["bytes_written"].get<double>()) << name;
        // At least one whole 640x480 scan of 16-bit pixels.
        EXPECT_GE(u["display"]["bytes"].get<uint64_t>(), 640u * 480 * 2) << name;
    }
    // A run the firmware stops with an error: its last phase or match was cut short, but the
    // DDR2 served what the accelerator and the matcher asked for until then, and so does ddr2_use.
    const std::pair<std::string, std::string> failing[] = {
        {"phase_timeout", "--set fw.phase_timeout_us=1"},
        {"phase_timeout_overlap", "--frames 2 --set fw.pipeline=overlap --set fw.phase_timeout_us=3000"},
        {"stereo_timeout", "--set stereo.enable=true --set fw.stereo_timeout_us=1 --left " + data_dir +
                               "aloeL.jpg --right " + data_dir + "aloeR.jpg"},
    };
    for (const auto& [name, args] : failing) {
        const fs::path out = scratch("use_" + name);
        ASSERT_EQ(run(HARRIS_VP, "--quiet --save-frames none --out " + out.string() + " " + args).status, 1) << name;
        const nlohmann::json j = nlohmann::json::parse(slurp(out / "report.json"));
        const auto& u = j["system"]["ddr2_use"];
        uint64_t sum = 0;
        for (const auto& [k, v] : u.items())
            if (v.is_object() && v.contains("bytes")) sum += v["bytes"].get<uint64_t>();
        const auto& whole = j["ddr2"]["whole_run"];
        EXPECT_EQ(double(sum), whole["bytes_read"].get<double>() + whole["bytes_written"].get<double>()) << name;
        EXPECT_GT(u["accelerator"]["bytes"].get<uint64_t>(), 0u) << name;
        // The message names the parameter that sets the limit that ran out.
        const std::string error = j["error"].get<std::string>();
        const std::string hint = name.rfind("phase", 0) == 0 ? "(fw.phase_timeout_us sets the limit)"
                                                             : "(fw.stereo_timeout_us sets the limit)";
        EXPECT_EQ(error.substr(error.size() - std::min(error.size(), hint.size())), hint) << name << ": " << error;
    }
}

// report.json names the run's warnings, which --quiet does not print: none in a default run,
// the DDR2's overclocking warning for DDR2-400 at 400 MHz (mig.clock_ratio=4).
TEST(e2e, report_json_names_the_warnings_quiet_did_not_print) {
    const fs::path clean = scratch("warn_none"), over = scratch("warn_over");
    ASSERT_EQ(run(HARRIS_VP, "--quiet --save-frames none --out " + clean.string()).status, 0);
    const auto r = run(HARRIS_VP, "--quiet --save-frames none --set mig.clock_ratio=4 --out " + over.string());
    ASSERT_EQ(r.status, 0);
    EXPECT_EQ(r.err, "");
    const auto none = nlohmann::json::parse(slurp(clean / "report.json"))["warnings"];
    EXPECT_EQ(none["count"], 0);
    EXPECT_TRUE(none["first"].empty());
    const auto w = nlohmann::json::parse(slurp(over / "report.json"))["warnings"];
    EXPECT_GE(w["count"].get<int>(), 1);
    EXPECT_EQ(w["first"].at(0), "ml501.ddr2: memory clock 400 MHz is faster than DDR2-400 allows (200 MHz, tCK 5 ns)");
}

TEST(e2e, bad_input_gives_one_line_and_status_2) {
    const fs::path empty_dir = scratch("empty_dir");
    fs::create_directories(empty_dir);
    const fs::path one = scratch("one_0.png");
    cv::imwrite(one.string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3)));
    const std::pair<std::string, std::string> cases[] = {
        {"--left /no/such.png", "/no/such.png"},
        {"--right " + empty_dir.string(), empty_dir.string()},
        {"--frames 0", "--frames"},
        {"--frames 2 --left " + scratch("one_%d.png").string(), "--frames"},
        {"--threshold -1", "--threshold"},
        {"--clock-mhz 0", "--clock-mhz"},
        {"--clock-mhz abc", "clock-mhz"},
        {"--arch triple", "--arch"},
        {"--log-level loud", "--log-level"},
        {"--ddr2 DDR9", "--ddr2"},
        {"--bogus", "bogus"},
        {"--out /proc/harris-vp-cannot", "/proc/harris-vp-cannot"},
    };
    for (const auto& [args, names] : cases) {
        const auto r = run(HARRIS_VP, args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.err;
        EXPECT_NE(r.err.find(names), std::string::npos) << args << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    }
}

TEST(e2e, window_shows_through_the_opencv_module_or_says_why_not) {
    // Qt's offscreen platform: a window with no display, through the dlopen()ed highgui.
    // Without XDG_RUNTIME_DIR, Qt makes $TMPDIR/runtime-$USER: harris-vp gives it one of its
    // own and removes it; and Qt's warnings stay out of a quiet run.
    const fs::path shown = scratch("window_offscreen"), tmp = scratch("window_tmp");
    fs::create_directories(tmp);
    const auto ok =
        run("env -u XDG_RUNTIME_DIR TMPDIR=" + tmp.string() + " QT_QPA_PLATFORM=offscreen " + std::string(HARRIS_VP),
            "--window --quiet --out " + shown.string());
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_EQ(ok.err, "");
    EXPECT_TRUE(fs::exists(shown / "frame0000/left.png"));
    EXPECT_TRUE(fs::is_empty(tmp)) << "left in TMPDIR: " << fs::directory_iterator(tmp)->path();
    // No display at all: one line, status 2, before the run (Qt would abort at the first frame).
    const auto none = run("env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + std::string(HARRIS_VP),
                          "--window --out " + scratch("window_none").string());
    EXPECT_EQ(none.status, 2) << none.err;
    EXPECT_EQ(
        none.err,
        "harris-vp: --window: no display to show it on (DISPLAY, WAYLAND_DISPLAY and QT_QPA_PLATFORM are unset)\n");
    // A display nobody answers on: Qt would abort the run at its first frame, after --out's
    // earlier outputs were removed; refused before, and they stay.
    const auto unreachable = run("env -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM DISPLAY=:97 " + std::string(HARRIS_VP),
                                 "--window --out " + shown.string());
    EXPECT_EQ(unreachable.status, 2) << unreachable.err;
    EXPECT_EQ(unreachable.err, "harris-vp: --window: cannot open a window on DISPLAY=:97 (Qt cannot reach it)\n");
    EXPECT_TRUE(fs::exists(shown / "frame0000/left.png"));
}

// An X display that takes the connection and never answers (a TCP port that listens and is
// never read: the kernel completes the handshake): the probe's child waits for the server's
// reply, and the run is refused after the probe's 10 s, before --out is made.
TEST(e2e, window_on_a_display_that_never_answers_is_refused_after_ten_seconds) {
    const int server = socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(server, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    int display = -1;
    for (int n = 40; n < 100 && display < 0; ++n) {  // X display n listens on TCP port 6000 + n
        a.sin_port = htons(uint16_t(6000 + n));
        if (bind(server, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0) display = n;
    }
    ASSERT_GE(display, 0) << "no free port for a display";
    ASSERT_EQ(listen(server, 4), 0);
    const std::string where = "DISPLAY=127.0.0.1:" + std::to_string(display);
    const fs::path out = scratch("window_silent");
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run("env -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + where + " " + std::string(HARRIS_VP),
                       "--window --out " + out.string());
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    close(server);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "harris-vp: --window: no answer from " + where + " within 10 s\n");
    EXPECT_GE(waited, 10.0) << "refused before the probe's time was up";
    EXPECT_FALSE(fs::exists(out));
}

// The second Ctrl-C kills a run at once (the first stops it at the frame's end): the Qt
// runtime folder harris-vp made goes with it. Frames of a long relaxation (about 0.3 s each
// here) leave the second signal, 10 ms after the first, inside the frame the first one ends.
TEST(e2e, window_runtime_folder_goes_when_a_second_signal_kills_the_run) {
    if (!fs::exists(data_dir + "aloeL.jpg")) GTEST_SKIP() << "needs Debian's opencv-doc";
    const fs::path out = scratch("window_killed"), tmp = scratch("window_killed_tmp");
    fs::create_directories(tmp);
    const std::string vp = "env -u XDG_RUNTIME_DIR TMPDIR=" + tmp.string() +
                           " QT_QPA_PLATFORM=offscreen SC_COPYRIGHT_MESSAGE=DISABLE " + std::string(HARRIS_VP) +
                           " --window --quiet --save-frames none --frames 100000 --set stereo.enable=true"
                           " --set stereo.algorithm=relaxation --set stereo.iterations=64 --set stereo.radius=63"
                           " --set stereo.candidates=32 --set fw.stereo_timeout_us=100000000 --left " +
                           data_dir + "aloeL.jpg --right " + data_dir + "aloeR.jpg --out " + out.string();
    // Signalled once its first frame is out (the run has begun), within a minute.
    const auto r = hvp::testing::run_command(vp + " & pid=$!; i=0; while [ ! -d " + out.string() +
                                             "/frame0000 ] && [ $i -lt 6000 ]; do sleep 0.01; i=$((i+1)); done;"
                                             " kill -INT $pid; sleep 0.01; kill -INT $pid; wait $pid; echo status=$?");
    EXPECT_EQ(r.out, "status=130\n") << r.err;
    EXPECT_TRUE(fs::is_empty(tmp)) << "left in TMPDIR: " << fs::directory_iterator(tmp)->path();
}

TEST(e2e, window_without_the_opencv_module_is_one_line_naming_it_and_status_2) {
    const auto r = run("QT_QPA_PLATFORM=offscreen HVP_OPENCV_IO=/no/libhvp_opencv_io.so " + std::string(HARRIS_VP),
                       "--window --out " + scratch("window").string());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("harris-vp: --window: OpenCV I/O module /no/libhvp_opencv_io.so cannot be loaded (", 0), 0u)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    // Without --window the module is not needed for the built-in scene, JPEG or PNG.
    const fs::path out = scratch("no_module");
    const fs::path png = scratch("no_module_left.png");
    cv::imwrite(png.string(), hvp::make_scene_source(hvp::stereo_view::left)->frame(0));
    EXPECT_EQ(run("HVP_OPENCV_IO=/no/libhvp_opencv_io.so " + std::string(HARRIS_VP),
                  "--quiet --left " + png.string() + " --out " + out.string())
                  .status,
              0);
}

TEST(e2e, harris_vp_does_not_link_opencv_codecs_video_or_gui) {
    // They are loaded on demand (imaging/opencv_io.h); linked, they cost ~140 ms of startup.
    const auto r = run("ldd", HARRIS_VP);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* lib : {"libopencv_imgcodecs", "libopencv_videoio", "libopencv_highgui", "libQt5", "libgdal"})
        EXPECT_EQ(r.out.find(lib), std::string::npos) << lib;
    EXPECT_NE(r.out.find("libopencv_core"), std::string::npos);
}

TEST(e2e, help_lists_every_option_with_its_default) {
    const auto r = run(HARRIS_VP, "--help");
    EXPECT_EQ(r.status, 0);
    for (const char* opt : {"--left", "--right", "--frames", "--out", "--threshold", "--clock-mhz", "--arch", "--trace",
                            "--log-level", "--quiet", "harris-vp-out", "scene:left"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(e2e, trace_writes_a_vcd_of_the_interrupt_lines) {
    const fs::path vcd = scratch("run.vcd");
    ASSERT_EQ(run(HARRIS_VP, "--quiet --out " + scratch("trace").string() + " --trace " + vcd.string()).status, 0);
    const std::string v = slurp(vcd);
    EXPECT_NE(v.find("$var"), std::string::npos);
    EXPECT_NE(v.find("irq_accel"), std::string::npos);
}

}  // namespace
