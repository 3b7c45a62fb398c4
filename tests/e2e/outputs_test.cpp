// What harris-vp leaves in --out, and how a run ends: frame folders made when their
// frame is written, a rerun removing only the files the last run wrote (its
// manifest), --save-frames, PNGs that decode to exactly the displayed picture,
// report.json (per_frame, atomic), SIGINT/SIGTERM and a source failing mid-run
// keeping what was done, and the progress line only on a terminal.
#include "frame_outputs.h"
#include "imaging/memory_sources.h"
#include "output_folder.h"
#include "progress_line.h"
#include "test_files.h"

#include "imaging/rgb555.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using hvp::testing::scratch;
using hvp::testing::slurp;
using nlohmann::json;

namespace {

const std::string vp = std::string("SC_COPYRIGHT_MESSAGE=DISABLE ") + HARRIS_VP;

hvp::testing::process_result run_vp(const std::string& args) { return hvp::testing::run_command(vp + " " + args); }

json report_of(const fs::path& out) { return json::parse(slurp(out / "report.json")); }

// Every entry of the folder, as paths relative to it.
std::set<std::string> tree(const fs::path& dir) {
    std::set<std::string> s;
    for (const auto& e : fs::recursive_directory_iterator(dir)) s.insert(fs::relative(e.path(), dir).string());
    return s;
}

std::set<std::string> frame_files(unsigned frame, bool pictures) {
    const std::string d = hvp::app::frame_dir(frame);
    std::set<std::string> s = {d, d + "/corners_left.csv", d + "/corners_right.csv"};
    if (pictures) s.insert({d + "/left.png", d + "/right.png"});
    return s;
}

std::set<std::string> run_files(unsigned frames, const std::set<unsigned>& with_pictures) {
    std::set<std::string> s = {".harris-vp-outputs", "report.json"};
    for (unsigned f = 0; f < frames; ++f) {
        const auto ff = frame_files(f, with_pictures.count(f) != 0);
        s.insert(ff.begin(), ff.end());
    }
    return s;
}

std::vector<std::pair<int, int>> csv_corners(const fs::path& csv) {
    std::istringstream in(slurp(csv));
    std::string line;
    std::getline(in, line);
    std::vector<std::pair<int, int>> out;
    int r, c;
    char comma;
    while (in >> r >> comma >> c) out.emplace_back(r, c);
    return out;
}

bool cli_has(const std::string& option) { return run_vp("--help").out.find(option) != std::string::npos; }

// Starts a long run in the background, sends `sig` once frame 1's CSVs are written,
// and returns the run's exit status.
hvp::testing::process_result interrupt_run(const fs::path& out, const char* sig, const std::string& args = "") {
    const std::string o = out.string();
    const std::string script = vp + " --quiet --frames 5000 " + args + " --out " + o + " & pid=$!; " + "while [ ! -e " +
                               o + "/frame0001/corners_right.csv ] && kill -0 $pid 2>/dev/null; do sleep 0.01; done; " +
                               "kill -" + sig + " $pid; wait $pid";
    return hvp::testing::run_command("sh -c '" + script + "'");
}

void expect_clean_stop(const fs::path& out, const hvp::testing::process_result& r, int status) {
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find("interrupted after"), std::string::npos) << r.err;
    const json j = report_of(out);
    EXPECT_TRUE(j.at("interrupted").get<bool>());
    const unsigned done = j.at("frames_completed").get<unsigned>();
    EXPECT_GE(done, 2u);
    EXPECT_LT(done, 5000u);
    EXPECT_EQ(j.at("per_frame").size(), done);
    EXPECT_EQ(j.at("frames_requested").get<unsigned>(), 5000u);
    // Every finished frame complete, nothing of an unfinished one.
    EXPECT_EQ(tree(out), run_files(done, [&] {
                  std::set<unsigned> all;
                  for (unsigned f = 0; f < done; ++f) all.insert(f);
                  return all;
              }()));
    const cv::Mat last = cv::imread((out / hvp::app::frame_dir(done - 1) / "right.png").string());
    EXPECT_EQ(last.size(), cv::Size(640, 480));
}

// A harris::image555 of noise.
harris::image555 noise_frame(unsigned w, unsigned h, int seed) {
    harris::image555 f(w, h);
    cv::RNG rng(seed);
    for (auto& p : f.pixels) p = uint16_t(rng.uniform(0, 0x8000));
    return f;
}

}  // namespace

TEST(outputs, frame_folders_are_made_as_their_frames_are_written) {
    const fs::path out = scratch("lazy");
    const auto r = run_vp("--quiet --frames 2 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(tree(out), run_files(2, {0, 1}));
    // The manifest lists exactly what the run wrote (and the report's temporary).
    std::istringstream m(slurp(out / ".harris-vp-outputs"));
    std::set<std::string> listed;
    for (std::string line; std::getline(m, line);) listed.insert(line);
    EXPECT_EQ(listed, (std::set<std::string>{"frame0000/left.png", "frame0000/right.png", "frame0000/corners_left.csv",
                                             "frame0000/corners_right.csv", "frame0001/left.png", "frame0001/right.png",
                                             "frame0001/corners_left.csv", "frame0001/corners_right.csv",
                                             "report.json.tmp", "report.json"}));
}

TEST(outputs, a_rerun_removes_the_earlier_run_s_files_and_nothing_else) {
    const fs::path out = scratch("rerun");
    ASSERT_EQ(run_vp("--quiet --frames 3 --out " + out.string()).status, 0);
    // Files of the user's beside and inside harris-vp's folders, and a manifest
    // line pointing outside the folder: none of them is harris-vp's to remove.
    hvp::testing::write_file(out / "notes.txt", "mine");
    hvp::testing::write_file(out / "frame0002" / "mine.txt", "mine too");
    const fs::path outside = scratch("rerun_outside.txt");
    hvp::testing::write_file(outside, "not in --out");
    {
        std::ofstream m(out / ".harris-vp-outputs", std::ios::app);
        m << "../rerun_outside.txt\n" << outside.string() << "\n";
    }
    const auto r = run_vp("--quiet --frames 1 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    std::set<std::string> want = run_files(1, {0});
    want.insert({"notes.txt", "frame0002", "frame0002/mine.txt"});
    EXPECT_EQ(tree(out), want);  // frame0001 went with its files; frame0002 keeps the user's file
    EXPECT_EQ(slurp(outside), "not in --out");
    EXPECT_EQ(report_of(out).at("frames").get<int>(), 1);
}

// The policies through the sink, as harris-vp feeds it: frame f's left and right
// pictures (tags 2f, 2f + 1), then the frame's corners.
std::set<std::string> saved_with(hvp::app::save_policy policy, unsigned frames, unsigned completed) {
    const fs::path out = scratch("policy_" + std::to_string(int(policy.what)) + "_" + std::to_string(policy.every) +
                                 "_" + std::to_string(completed));
    hvp::app::output_folder folder(out);
    hvp::app::options o;
    o.frames = frames;
    o.save_frames = policy;
    hvp::app::frame_outputs sink(folder, o, "test");
    for (unsigned f = 0; f < completed; ++f) {
        for (unsigned side = 0; side < 2; ++side) {
            const harris::image555 p = noise_frame(8, 6, int(2 * f + side));
            sink.picture_shown(hvp::ch7301c::frame{2 * f + side, 2 * f + side, p});
        }
        hvp::fw::frame_result r;
        r.frame = f;
        sink.frame_done(r);
    }
    EXPECT_EQ(sink.finish(completed), "");
    std::set<std::string> pngs;
    for (const auto& e : fs::recursive_directory_iterator(out))
        if (e.path().extension() == ".png") pngs.insert(fs::relative(e.path(), out).string());
    return pngs;
}

TEST(outputs, save_frames_policies_choose_which_pictures_are_written) {
    using k = hvp::app::save_policy::kind;
    auto both = [](std::initializer_list<unsigned> frames) {
        std::set<std::string> s;
        for (unsigned f : frames)
            s.insert({hvp::app::frame_dir(f) + "/left.png", hvp::app::frame_dir(f) + "/right.png"});
        return s;
    };
    EXPECT_EQ(saved_with({k::all, 1}, 4, 4), both({0, 1, 2, 3}));
    EXPECT_EQ(saved_with({k::none, 1}, 4, 4), both({}));
    EXPECT_EQ(saved_with({k::every, 3}, 7, 7), both({0, 3, 6}));
    EXPECT_EQ(saved_with({k::last, 1}, 4, 4), both({3}));
    // An interrupted run's "last" is the last finished frame.
    EXPECT_EQ(saved_with({k::last, 1}, 10, 4), both({3}));
}

TEST(outputs, save_frames_on_the_command_line) {
    if (!cli_has("--save-frames")) GTEST_SKIP() << "--save-frames is not parsed by this build's options";
    const struct {
        const char* arg;
        std::set<unsigned> pictures;
    } cases[] = {{"all", {0, 1, 2, 3}}, {"none", {}}, {"last", {3}}, {"every=2", {0, 2}}};
    for (const auto& c : cases) {
        const fs::path out = scratch(std::string("save_") + c.arg);
        const auto r = run_vp(std::string("--quiet --frames 4 --save-frames ") + c.arg + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << c.arg << ": " << r.err;
        EXPECT_EQ(tree(out), run_files(4, c.pictures)) << c.arg;
    }
    // Interrupted, "last" is the last finished frame's.
    const fs::path out = scratch("save_last_interrupted");
    const auto r = interrupt_run(out, "INT", "--save-frames last");
    ASSERT_EQ(r.status, 130) << r.err;
    const unsigned done = report_of(out).at("frames_completed").get<unsigned>();
    ASSERT_GE(done, 2u);
    EXPECT_EQ(tree(out), run_files(done, {done - 1}));
}

// The pipelined firmware shows frame N while it processes N + 1: an interrupted run has
// finished frames the display has not shown yet. "last" keeps the latest finished frame whose
// two pictures were shown (it wrote none before), and nothing of a frame half shown.
TEST(outputs, save_frames_last_of_an_interrupted_pipelined_run_is_the_last_shown_frame) {
    const fs::path out = scratch("save_last_interrupted_overlap");
    const auto r = interrupt_run(out, "INT", "--save-frames last --set fw.pipeline=overlap");
    ASSERT_EQ(r.status, 130) << r.err;
    const unsigned done = report_of(out).at("frames_completed").get<unsigned>();
    ASSERT_GE(done, 2u);
    std::set<unsigned> shown;
    for (const auto& e : fs::recursive_directory_iterator(out))
        if (e.path().extension() == ".png") {
            const std::string dir = e.path().parent_path().filename().string();
            shown.insert(unsigned(std::stoul(dir.substr(5))));  // frameNNNN
        }
    ASSERT_EQ(shown.size(), 1u) << "one frame's pictures";
    const unsigned f = *shown.begin();
    EXPECT_LT(f, done);
    EXPECT_GE(f + 3, done) << "the display is at most two frames behind the corners";
    EXPECT_EQ(tree(out), run_files(done, {f}));
    for (const char* side : {"left.png", "right.png"})
        EXPECT_EQ(cv::imread((out / hvp::app::frame_dir(f) / side).string()).size(), cv::Size(640, 480)) << side;
}

TEST(outputs, sink_pngs_decode_to_exactly_the_emitted_picture) {
    const fs::path out = scratch("exact");
    hvp::app::output_folder folder(out);
    hvp::app::options o;
    hvp::app::frame_outputs sink(folder, o, "test");
    const harris::image555 p = noise_frame(640, 480, 9);
    sink.picture_shown(hvp::ch7301c::frame{0, 1, p});
    ASSERT_EQ(sink.finish(0), "");
    const cv::Mat back = cv::imread((out / "frame0000/right.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.type(), CV_8UC3);
    EXPECT_EQ(cv::norm(back, imaging::to_bgr(p), cv::NORM_INF), 0);
}

// The built-in scene as the board shows it: the sensor's RGB555, widened on the
// DVI link, with a 5x5 square outline of one colour around each corner of the CSV.
TEST(outputs, run_pngs_are_the_displayed_pictures) {
    const fs::path out = scratch("shown");
    ASSERT_EQ(run_vp("--quiet --out " + out.string()).status, 0);
    for (unsigned side = 0; side < 2; ++side) {
        const auto view = side ? hvp::stereo_view::right : hvp::stereo_view::left;
        const cv::Mat want = imaging::to_bgr(imaging::to_rgb555(hvp::make_scene_source(view)->frame(0)));
        const cv::Mat png = cv::imread((out / "frame0000" / (side ? "right.png" : "left.png")).string());
        ASSERT_EQ(png.size(), want.size());
        cv::Mat outline(png.size(), CV_8U, cv::Scalar(0));
        const auto corners = csv_corners(out / "frame0000" / (side ? "corners_right.csv" : "corners_left.csv"));
        ASSERT_FALSE(corners.empty());
        for (const auto& [r, c] : corners)
            cv::rectangle(outline, cv::Point(c - 2, r - 2), cv::Point(c + 2, r + 2), 255);
        std::set<std::array<int, 3>> mark;
        for (int y = 0; y < png.rows; ++y)
            for (int x = 0; x < png.cols; ++x) {
                const cv::Vec3b v = png.at<cv::Vec3b>(y, x);
                if (outline.at<uchar>(y, x))
                    mark.insert({v[0], v[1], v[2]});
                else
                    ASSERT_EQ(v, want.at<cv::Vec3b>(y, x)) << side << " " << y << "," << x;
            }
        EXPECT_EQ(mark.size(), 1u);
    }
}

TEST(outputs, report_json_gives_each_frame_and_means_that_are_their_mean) {
    const fs::path out = scratch("per_frame");
    const unsigned n = 4;  // the means of 4 frames' clocks are exact in binary and in 10 digits
    ASSERT_EQ(run_vp("--quiet --frames 4 --out " + out.string()).status, 0);
    const json j = report_of(out);
    EXPECT_FALSE(fs::exists(out / "report.json.tmp"));
    EXPECT_FALSE(j.at("interrupted").get<bool>());
    EXPECT_EQ(j.at("frames_completed"), n);
    EXPECT_EQ(j.at("mean_of_frames"), n);
    const json& pf = j.at("per_frame");
    ASSERT_EQ(pf.size(), n);
    double prev_presented = 0;
    for (unsigned f = 0; f < n; ++f) {
        const json& fr = pf[f];
        EXPECT_EQ(fr.at("frame"), f);
        const json& t = fr.at("simulated_ms");
        EXPECT_EQ(t.at("start").get<double>(), prev_presented);
        EXPECT_LT(t.at("start").get<double>(), t.at("processing_start").get<double>());
        EXPECT_LT(t.at("processing_start").get<double>(), t.at("processing_end").get<double>());
        EXPECT_LT(t.at("processing_end").get<double>(), t.at("presented").get<double>());
        prev_presented = t.at("presented").get<double>();
        for (const char* side : {"left", "right"}) {
            const json& im = fr.at("images").at(side);
            for (const char* k : {"corners_found", "corners_stored", "corners_dropped"})
                EXPECT_TRUE(im.at(k).is_number_integer()) << k;
            const auto csv = csv_corners(out / hvp::app::frame_dir(f) / (std::string("corners_") + side + ".csv"));
            EXPECT_EQ(im.at("corners_stored").get<std::size_t>(), csv.size()) << side;
        }
    }
    // The run's figures are the means of the frames'.
    for (const char* p : {"sogp", "cm", "nms"}) {
        double sum = 0, pixels = 0;
        for (const auto& fr : pf) {
            sum += fr.at("phases").at(p).at("cycles").get<double>();
            pixels += fr.at("phases").at(p).at("pixels").get<double>();
        }
        EXPECT_EQ(sum / n, j.at("phases").at(p).at("cycles").get<double>()) << p;
        EXPECT_EQ(pixels / n, j.at("breakdown").at(p).at("pixels").get<double>()) << p;
    }
    double total = 0;
    for (const auto& fr : pf) total += fr.at("total_cycles").get<double>();
    EXPECT_EQ(total / n, j.at("total_cycles").get<double>());
    for (const char* side : {"left", "right"}) {
        const json& c = j.at("images").at(side).at("corners_found");
        EXPECT_TRUE(c.at("min").is_number_integer() && c.at("max").is_number_integer() &&
                    c.at("total").is_number_integer());
        EXPECT_EQ(c.at("total").get<unsigned>(), n * 20);  // the built-in scene's 20 corners a side
    }
}

TEST(outputs, report_json_is_replaced_whole_or_not_at_all) {
    const fs::path out = scratch("atomic");
    hvp::app::output_folder folder(out);
    const std::string big(3 << 20, 'x');
    folder.write_atomically("report.json", big);
    EXPECT_EQ(slurp(out / "report.json"), big);
    EXPECT_FALSE(fs::exists(out / "report.json.tmp"));
    // The temporary cannot be written: the old report stays as it was.
    fs::create_directories(out / "report.json.tmp");
    EXPECT_THROW(folder.write_atomically("report.json", "{}"), std::runtime_error);
    EXPECT_EQ(slurp(out / "report.json"), big);
}

TEST(outputs, sigint_ends_the_run_after_a_frame_with_its_outputs_and_status_130) {
    const fs::path out = scratch("sigint");
    expect_clean_stop(out, interrupt_run(out, "INT"), 130);
}

TEST(outputs, sigterm_ends_the_run_after_a_frame_with_its_outputs_and_status_143) {
    const fs::path out = scratch("sigterm");
    expect_clean_stop(out, interrupt_run(out, "TERM"), 143);
}

// A sequence whose files go missing once the run is under way: the sensor fails
// mid-run (the checks before the run saw every file). The last ten of 60 go, so that the
// run cannot reach them before they are gone, however fast it runs its frames.
TEST(outputs, a_source_failing_mid_run_exits_1_and_keeps_the_frames_done) {
    const fs::path dir = scratch("vanishing");
    fs::create_directories(dir);
    const cv::Mat scene = hvp::make_scene_source(hvp::stereo_view::left)->frame(0);
    for (int i = 0; i < 60; ++i) cv::imwrite((dir / ("s_" + std::to_string(i) + ".png")).string(), scene);
    const fs::path out = scratch("vanishing_out");
    const std::string o = out.string(), seq = (dir / "s_%d.png").string();
    const std::string script = vp + " --quiet --frames 60 --left " + seq + " --right " + seq + " --out " + o +
                               " & pid=$!; while [ ! -e " + o +
                               "/frame0001/corners_right.csv ] && kill -0 $pid 2>/dev/null;" +
                               " do sleep 0.01; done; rm -f " + dir.string() + "/s_5?.png; wait $pid";
    const auto r = hvp::testing::run_command("sh -c '" + script + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("s_5"), std::string::npos) << r.err;
    const json j = report_of(out);
    const unsigned done = j.at("frames_completed").get<unsigned>();
    EXPECT_GE(done, 2u);
    EXPECT_LE(done, 50u);
    EXPECT_FALSE(j.at("interrupted").get<bool>());
    EXPECT_NE(j.at("error").get<std::string>().find("s_5"), std::string::npos);
    std::set<unsigned> all;
    for (unsigned f = 0; f < done; ++f) all.insert(f);
    EXPECT_EQ(tree(out), run_files(done, all));
}

// HVP_PROGRESS_AFTER_S=0 draws the line from the first frame, so that these do not
// depend on how fast the machine runs frames (a run of the default second would).
const std::string vp_line_at_once = "HVP_PROGRESS_AFTER_S=0 " + vp;

TEST(outputs, a_progress_delay_that_is_not_a_number_of_seconds_is_bad_input) {
    for (const char* bad : {"abc", "-1", "2s", " "}) {
        const fs::path out = scratch("bad_delay");
        const auto r = hvp::testing::run_command(std::string("HVP_PROGRESS_AFTER_S='") + bad + "' " + vp +
                                                 " --frames 2 --out " + out.string());
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_EQ(r.err,
                  std::string("harris-vp: HVP_PROGRESS_AFTER_S=") + bad + " is not a number of seconds (0 or more)\n");
        EXPECT_FALSE(fs::exists(out)) << "nothing is written";
    }
}

// The table cannot be written (standard output on a full disk): not a clean run.
TEST(outputs, a_table_that_cannot_be_written_is_a_failed_run) {
    const fs::path out = scratch("full_stdout");
    const auto r = hvp::testing::run_command("(" + vp + " --frames 1 --out " + out.string() + " > /dev/full)");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err,
              "harris-vp: standard output cannot be written: the table is lost (outputs and report.json are in " +
                  out.string() + "/)\n");
    EXPECT_TRUE(fs::exists(out / "report.json"));
}

// Empty is unset (VAR= in a script that clears it): the default delay, the run goes on.
TEST(outputs, an_empty_progress_delay_is_the_default) {
    const fs::path out = scratch("empty_delay");
    const auto r =
        hvp::testing::run_command("HVP_PROGRESS_AFTER_S= " + vp + " --quiet --frames 1 --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(fs::exists(out / "report.json"));
}

TEST(outputs, no_progress_line_when_standard_error_is_not_a_terminal) {
    const fs::path out = scratch("no_tty");
    const auto r = hvp::testing::run_command(vp_line_at_once + " --frames 20 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos);
    EXPECT_EQ(r.err.find("harris-vp: frame"), std::string::npos);
}

TEST(outputs, a_progress_line_on_a_terminal) {
    if (std::system("command -v script >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "needs script(1) from util-linux for a pty";
    const fs::path out = scratch("tty");
    const auto r = hvp::testing::run_command("script -qec \"" + vp_line_at_once + " --frames 20 --out " + out.string() +
                                             "\" /dev/null");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("\rharris-vp: frame "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" of 20, "), std::string::npos);
    EXPECT_NE(r.out.find(" frames/s, "), std::string::npos);
    // The last frame is always drawn, then the line is cleared before the table.
    EXPECT_NE(r.out.find("harris-vp: frame 20 of 20, "), std::string::npos) << r.out;
    // A run shorter than the delay: none.
    const auto s = hvp::testing::run_command("script -qec \"HVP_PROGRESS_AFTER_S=1000 " + vp + " --frames 20 --out " +
                                             out.string() + "\" /dev/null");
    ASSERT_EQ(s.status, 0) << s.out;
    EXPECT_EQ(s.out.find("harris-vp: frame"), std::string::npos) << s.out;
    // --quiet: none.
    const auto q = hvp::testing::run_command("script -qec \"" + vp_line_at_once + " --quiet --frames 20 --out " +
                                             out.string() + "\" /dev/null");
    ASSERT_EQ(q.status, 0) << q.out;
    EXPECT_EQ(q.out.find("harris-vp: frame"), std::string::npos) << q.out;
}

TEST(outputs, progress_line_reads_frames_time_rate_and_time_left) {
    EXPECT_EQ(hvp::app::progress_line::format(30, 300, 3141.6, 2.0),
              "harris-vp: frame 30 of 300, 3141.6 ms simulated, 15.0 frames/s, 18 s left");
}
