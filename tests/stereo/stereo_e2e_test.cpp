// harris-vp with the stereo matcher on (stereo.enable=true), end to end like the
// default run: the board's frameNNNN/matches.csv against stereo-ref's CSV on the same
// pictures (the built-in scene, Middlebury aloe scaled to 640x480 as the sensors scale
// it, left01/right01 in both orders), for both algorithms and both architectures;
// the scene's known disparities and depths; the DVI's colour marks; report.json's
// matching phase; and what the default run keeps (no matching, the same Harris figures).
#include "hvp/fw/stereo_step.h"
#include "imaging/scene.h"
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using hvp::testing::scratch;
using hvp::testing::slurp;

namespace {

const fs::path data_dir = "/usr/share/doc/opencv-doc/examples/data";
const char* const algorithms[2] = {"search", "relaxation"};

hvp::testing::process_result run(const std::string& exe, const std::string& args) {
    return hvp::testing::run_command("SC_COPYRIGHT_MESSAGE=DISABLE " + exe + " " + args);
}

// harris-vp into a scratch folder of this name; fails the test if it did not finish.
fs::path harris_vp(const std::string& name, const std::string& args) {
    const fs::path out = scratch(name);
    const auto r = run(HARRIS_VP, "--quiet " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return out;
}

std::string stereo_ref(const std::string& args) {
    static int n = 0;
    const fs::path csv = scratch("stereo_ref_" + std::to_string(n++) + ".csv");
    const auto r = run(STEREO_REF, args + " --csv " + csv.string());
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return slurp(csv);
}

nlohmann::json report(const fs::path& out) { return nlohmann::json::parse(slurp(out / "report.json")); }

std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream l(line);
        while (std::getline(l, cell, ',')) cells.push_back(cell);
        out.push_back(cells);
    }
    return out;
}

bool have(const char* file) { return fs::exists(data_dir / file); }

TEST(stereo_e2e, the_default_run_does_not_match_and_matching_leaves_the_harris_phases_alone) {
    const fs::path plain = harris_vp("plain", "");
    const fs::path matched = harris_vp("matched", "--set stereo.enable=true");
    EXPECT_FALSE(fs::exists(plain / "frame0000" / "matches.csv"));
    const auto a = report(plain), b = report(matched);
    EXPECT_FALSE(a.contains("stereo"));
    EXPECT_FALSE(a["per_frame"][0].contains("stereo"));
    ASSERT_TRUE(b.contains("stereo"));
    // The matcher runs after both NMS phases: every Harris figure is the default run's.
    for (const char* k : {"sogp", "cm", "nms"}) EXPECT_EQ(a["phases"][k], b["phases"][k]) << k;
    EXPECT_EQ(a["total_cycles"], b["total_cycles"]);
    EXPECT_EQ(a["breakdown"], b["breakdown"]);
    // The matching phase follows the last Harris phase and lengthens the processing by its clocks.
    const auto& f = b["per_frame"][0];
    const uint64_t nms_end = f["phases"]["nms"]["end_clock"], start = f["stereo"]["start_clock"],
                   end = f["stereo"]["end_clock"];
    EXPECT_GT(start, nms_end);
    EXPECT_EQ(end - start, f["stereo"]["cycles"].get<uint64_t>());
    EXPECT_EQ(b["stereo"]["processing_cycles_with_matching"].get<double>(),
              double(end - f["phases"]["sogp"]["start_clock"].get<uint64_t>()));
    // (report.json gives figures to 10 significant digits)
    const double with = 100e6 / b["stereo"]["processing_cycles_with_matching"].get<double>();
    const double without = 100e6 / b["total_cycles"].get<double>();
    EXPECT_NEAR(b["stereo"]["processing_fps_with_matching"].get<double>(), with, with * 1e-9);
    EXPECT_NEAR(b["stereo"]["processing_fps_without_matching"].get<double>(), without, without * 1e-9);
    EXPECT_LT(with, without);
}

TEST(stereo_e2e, built_in_scene_matches_are_stereo_refs_at_the_scenes_disparities_and_depths) {
    const fs::path out = harris_vp("scene_search", "--set stereo.enable=true");
    const std::string csv = slurp(out / "frame0000" / "matches.csv");
    EXPECT_EQ(csv, stereo_ref(""));
    EXPECT_EQ(csv.rfind("left_row,left_col,right_row,right_col,disparity,score,x_mm,y_mm,z_mm\n", 0), 0u);
    const auto rows = rows_of(csv);
    const auto scene = imaging::make_textured_stereo_scene();
    ASSERT_EQ(rows.size(), scene.left.corners.size());
    // Every true corner at its object's disparity, exactly, and Z = f b / d = 600 * 60 / d
    // mm to the millimetre (the scene's disparities divide 36000).
    for (const auto& t : scene.left.corners) {
        const int d = scene.disparity[std::size_t(t.object)];
        const auto hit = std::find_if(rows.begin(), rows.end(), [&](const auto& row) {
            return std::abs(std::stoi(row[0]) - t.row) <= 1 && std::abs(std::stoi(row[1]) - t.col) <= 1;
        });
        ASSERT_NE(hit, rows.end()) << t.row << "," << t.col;
        EXPECT_EQ((*hit)[4], std::to_string(d) + ".0000");
        EXPECT_EQ((*hit)[8], std::to_string(36000 / d));
    }
    const auto j = report(out);
    EXPECT_EQ(j["stereo"]["matches_found"]["total"].get<uint64_t>(), rows.size());
    EXPECT_EQ(j["stereo"]["algorithm"], "search");
}

TEST(stereo_e2e, another_rig_moves_the_depths_as_z_equals_f_b_over_d) {
    const fs::path out =
        harris_vp("scene_rig", "--set stereo.enable=true --set stereo.focal_px=500 --set stereo.baseline_mm=120");
    const std::string csv = slurp(out / "frame0000" / "matches.csv");
    EXPECT_EQ(csv, stereo_ref("--focal 500 --baseline 120"));
    for (const auto& row : rows_of(csv)) {
        const int d = std::stoi(row[4]);
        if (60000 % d == 0) {
            EXPECT_EQ(row[8], std::to_string(60000 / d)) << row[0] << "," << row[1];
        }
    }
}

TEST(stereo_e2e, relaxation_on_the_built_in_scene_is_stereo_refs) {
    const fs::path out = harris_vp("scene_relaxation", "--set stereo.enable=true --set stereo.algorithm=relaxation");
    const std::string csv = slurp(out / "frame0000" / "matches.csv");
    EXPECT_EQ(csv, stereo_ref("--algorithm relaxation"));
    EXPECT_GT(rows_of(csv).size(), 10u);
    EXPECT_EQ(report(out)["stereo"]["algorithm"], "relaxation");
}

class stereo_pairs : public ::testing::TestWithParam<const char*> {};

// Middlebury aloe (1282x1110): the sensors scale it to 640x480 with INTER_AREA, as
// stereo-ref --size 640x480 does; 727 left corners, 756 right.
TEST_P(stereo_pairs, aloe_matches_equal_stereo_refs) {
    if (!have("aloeL.jpg")) GTEST_SKIP() << "opencv-doc's aloe pair is not installed";
    const std::string l = (data_dir / "aloeL.jpg").string(), r = (data_dir / "aloeR.jpg").string();
    const fs::path out =
        harris_vp(std::string("aloe_") + GetParam(), "--save-frames none --left " + l + " --right " + r +
                                                         " --set stereo.enable=true --set "
                                                         "stereo.algorithm=" +
                                                         GetParam());
    const std::string csv = slurp(out / "frame0000" / "matches.csv");
    EXPECT_EQ(csv, stereo_ref(l + " " + r + " --size 640x480 --algorithm " + GetParam()));
    EXPECT_GT(rows_of(csv).size(), 300u);
}

// A real pair whose images differ in corner counts (447, 396), in both orders: one
// side's corners standing in for the other's would show.
TEST_P(stereo_pairs, left01_right01_in_both_orders_equal_stereo_refs) {
    if (!have("left01.jpg")) GTEST_SKIP() << "opencv-doc's left01/right01 are not installed";
    const std::string pics[2] = {(data_dir / "left01.jpg").string(), (data_dir / "right01.jpg").string()};
    std::string csvs[2];
    for (unsigned first = 0; first < 2; ++first) {
        const std::string& l = pics[first];
        const std::string& r = pics[1 - first];
        const fs::path out = harris_vp(std::string("chess_") + GetParam() + std::to_string(first),
                                       "--save-frames none --left " + l + " --right " + r +
                                           " --set stereo.enable=true --set stereo.algorithm=" + GetParam());
        csvs[first] = slurp(out / "frame0000" / "matches.csv");
        EXPECT_EQ(csvs[first], stereo_ref(l + " " + r + " --algorithm " + GetParam())) << "left " << l;
    }
    EXPECT_NE(csvs[0], csvs[1]);
}

// The dedicated architecture detects the same corners: the same matches.
TEST_P(stereo_pairs, the_dedicated_architecture_matches_the_same) {
    const fs::path out =
        harris_vp(std::string("dedicated_") + GetParam(),
                  std::string("--arch dedicated --set stereo.enable=true --set stereo.algorithm=") + GetParam());
    EXPECT_EQ(slurp(out / "frame0000" / "matches.csv"), stereo_ref(std::string("--algorithm ") + GetParam()));
}

// Sensors in QVGA (each 2x2 block of the fitted 640x480 picture averaged): stereo-ref --qvga
// sees the pictures as they do, where --size 320x240 scales them another way. Both orders of
// a pair whose sides differ in corners.
TEST_P(stereo_pairs, qvga_matches_equal_stereo_refs_qvga_in_both_orders) {
    if (!have("aloeL.jpg")) GTEST_SKIP() << "opencv-doc's aloe pair is not installed";
    const std::string pics[2] = {(data_dir / "aloeL.jpg").string(), (data_dir / "aloeR.jpg").string()};
    std::string csvs[2];
    for (unsigned first = 0; first < 2; ++first) {
        const std::string &l = pics[first], &r = pics[1 - first];
        const fs::path out = harris_vp(std::string("qvga_") + GetParam() + std::to_string(first),
                                       "--save-frames none --set sensor.resolution=qvga --left " + l + " --right " + r +
                                           " --set stereo.enable=true --set stereo.algorithm=" + GetParam());
        csvs[first] = slurp(out / "frame0000" / "matches.csv");
        EXPECT_EQ(csvs[first], stereo_ref(l + " " + r + " --qvga --algorithm " + GetParam())) << "left " << l;
        if (first == 0) {
            EXPECT_GT(rows_of(csvs[first]).size(), 50u);  // swapped, few disparities are positive
        }
    }
    EXPECT_NE(csvs[0], csvs[1]);
}

INSTANTIATE_TEST_SUITE_P(algorithms, stereo_pairs, ::testing::ValuesIn(algorithms));

// Both frames of a two-frame run are matched (the scene is shown at every frame).
TEST(stereo_e2e, every_frame_of_a_run_is_matched) {
    const fs::path out = harris_vp("two_frames", "--frames 2 --save-frames none --set stereo.enable=true");
    EXPECT_EQ(slurp(out / "frame0000" / "matches.csv"), slurp(out / "frame0001" / "matches.csv"));
    const auto j = report(out);
    EXPECT_EQ(j["stereo"]["frames"], 2);
    EXPECT_EQ(j["per_frame"][1]["stereo"]["matches_found"], j["per_frame"][0]["stereo"]["matches_found"]);
}

// The pipelined firmware matches frame n on frame n's image set while frame n + 1 is
// captured into the other: on a sequence of two pairs with different corners, each
// frame's matches are stereo-ref's on its own pair.
TEST(stereo_e2e, the_pipelined_firmware_matches_each_frame_on_its_own_pair) {
    if (!have("left02.jpg")) GTEST_SKIP() << "opencv-doc's left01..right02 are not installed";
    const fs::path seq = scratch("pipelined_pairs");
    fs::create_directories(seq);
    for (const char* side : {"left", "right"})
        for (int n = 0; n < 2; ++n)
            fs::copy_file(data_dir / (std::string(side) + "0" + std::to_string(n + 1) + ".jpg"),
                          seq / (std::string(side) + "_00" + std::to_string(n) + ".jpg"),
                          fs::copy_options::overwrite_existing);
    const fs::path out =
        harris_vp("pipelined_stereo",
                  "--frames 2 --save-frames none --set fw.pipeline=overlap "
                  "--set stereo.enable=true --left " +
                      (seq / "left_%03d.jpg").string() + " --right " + (seq / "right_%03d.jpg").string());
    std::string csvs[2];
    for (int n = 0; n < 2; ++n) {
        const std::string pair = (data_dir / ("left0" + std::to_string(n + 1) + ".jpg")).string() + " " +
                                 (data_dir / ("right0" + std::to_string(n + 1) + ".jpg")).string();
        csvs[n] = slurp(out / ("frame000" + std::to_string(n)) / "matches.csv");
        EXPECT_EQ(csvs[n], stereo_ref(pair)) << "frame " << n;
    }
    EXPECT_NE(csvs[0], csvs[1]);
    EXPECT_EQ(report(out)["stereo"]["frames"], 2);
}

// system.ddr2_use names every initiator of the DDR2: with the matcher on, in both firmware
// modes, its entries add up to the bytes the DDR2 moved over the run, the matcher's being its
// row reads (2 frames x its bytes a frame).
TEST(stereo_e2e, ddr2_use_counts_the_matcher_and_adds_up_to_the_ddr2_s_bytes) {
    for (const char* mode : {"sequential", "overlap"}) {
        const auto j =
            report(harris_vp(std::string("use_") + mode, std::string("--frames 2 --save-frames none --set "
                                                                     "stereo.enable=true --set fw.pipeline=") +
                                                             mode));
        const auto& u = j["system"]["ddr2_use"];
        uint64_t sum = 0;
        for (const char* k : {"cmod_capture", "cmod_blit", "accelerator", "display", "controller", "stereo_matcher"})
            sum += u[k]["bytes"].get<uint64_t>();
        const auto& whole = j["ddr2"]["whole_run"];
        EXPECT_EQ(double(sum), whole["bytes_read"].get<double>() + whole["bytes_written"].get<double>()) << mode;
        EXPECT_EQ(u["stereo_matcher"]["bytes"].get<double>(), 2 * j["stereo"]["ddr2"]["bytes_read"].get<double>())
            << mode;
        EXPECT_GT(u["stereo_matcher"]["bytes"].get<uint64_t>(), 0u) << mode;
    }
    // Without the matcher, no entry for it (and the default report as it was).
    EXPECT_FALSE(report(harris_vp("use_plain", "--save-frames none"))["system"]["ddr2_use"].contains("stereo_matcher"));
}

// What the DVI showed: at each match a 3x3 square in its disparity's colour, on the
// left picture at the left corner and on the right picture at the right one.
TEST(stereo_e2e, the_dvi_marks_matched_corners_in_the_colour_of_their_disparity) {
    const fs::path out = harris_vp("colours", "--set stereo.enable=true");
    const auto rows = rows_of(slurp(out / "frame0000" / "matches.csv"));
    ASSERT_FALSE(rows.empty());
    const cv::Mat shown[2] = {cv::imread((out / "frame0000" / "left.png").string()),
                              cv::imread((out / "frame0000" / "right.png").string())};
    auto expand = [](unsigned c5) { return int((c5 << 3) | (c5 >> 2)); };
    std::map<uint16_t, int> colours;
    for (const auto& row : rows) {
        const uint32_t d_q4 = uint32_t(std::lround(std::stod(row[4]) * 16));
        const uint16_t c = hvp::fw::disparity_colour(d_q4, 112);
        ++colours[c];
        for (unsigned side = 0; side < 2; ++side) {
            const int r = std::stoi(row[side * 2]), x = std::stoi(row[side * 2 + 1]);
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const cv::Vec3b p = shown[side].at<cv::Vec3b>(r + dy, x + dx);
                    EXPECT_EQ(p[2], expand((c >> 10) & 31)) << side << " " << r << "," << x;
                    EXPECT_EQ(p[1], expand((c >> 5) & 31));
                    EXPECT_EQ(p[0], expand(c & 31));
                }
        }
    }
    EXPECT_GE(colours.size(), 3u);  // the scene's depths show as different colours
}

TEST(stereo_e2e, the_resource_estimate_adds_the_matcher_search_fits_relaxation_does_not) {
    const auto search = report(harris_vp("res_search", "--save-frames none --set stereo.enable=true"))["resources"];
    const auto relax = report(harris_vp("res_relax",
                                        "--save-frames none --set stereo.enable=true --set "
                                        "stereo.algorithm=relaxation"))["resources"];
    EXPECT_EQ(search["block_rams"]["used"], 42);
    EXPECT_EQ(search["dsp48e"]["used"], 13);
    EXPECT_TRUE(search["fits"]);
    EXPECT_EQ(relax["block_rams"]["used"], 60);
    EXPECT_EQ(relax["dsp48e"]["used"], 16);
    EXPECT_FALSE(relax["fits"]);
}

TEST(stereo_e2e, bad_stereo_parameters_are_one_line_and_exit_2_before_anything_is_written) {
    for (const char* bad : {"stereo.window=4", "stereo.min_disparity=20 --set stereo.max_disparity=10",
                            "stereo.algorithm=block", "stereo.window=17"}) {
        const fs::path out = scratch(std::string("bad_") + std::to_string(std::hash<std::string>()(bad)));
        const auto r = run(HARRIS_VP, std::string("--set ") + bad + " --out " + out.string());
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find("stereo."), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out)) << bad;
    }
    // Two parameters that disagree: both named, and how.
    const auto r = run(HARRIS_VP, "--set stereo.min_disparity=200 --out " + scratch("bad_min_max").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err,
              "harris-vp: stereo.min_disparity=200 (command line) is above stereo.max_disparity=112 (default)\n");
}

}  // namespace

namespace {

// A result BR smaller than the frame's matches: the first ones are kept, the firmware warns.
TEST(stereo_e2e, a_small_result_br_keeps_the_first_matches_and_the_firmware_warns) {
    const fs::path out = scratch("small_br");
    const auto r = run(
        HARRIS_VP, "--save-frames none --set stereo.enable=true --set stereo.result_entries=5 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("20 matches found, 15 did not fit the result BR"), std::string::npos) << r.err;
    const auto all = rows_of(stereo_ref(""));
    const auto kept = rows_of(slurp(out / "frame0000" / "matches.csv"));
    ASSERT_EQ(kept.size(), 5u);
    EXPECT_TRUE(std::equal(kept.begin(), kept.end(), all.begin()));
    const auto f = report(out)["per_frame"][0]["stereo"];
    EXPECT_EQ(f["matches_found"], 20);
    EXPECT_EQ(f["matches_stored"], 5);
    EXPECT_EQ(f["matches_dropped"], 15);
}

// The firmware's error path: a matcher that does not answer in time stops the run with
// one line naming the frame and the step, exit status 1, and the report says so.
TEST(stereo_e2e, a_matcher_timeout_is_a_firmware_error_naming_the_step) {
    const fs::path out = scratch("timeout");
    const auto r = run(
        HARRIS_VP, "--save-frames none --set stereo.enable=true --set fw.stereo_timeout_us=1 --out " + out.string());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("frame 0, stereo matching: timed out after 1 us waiting for its interrupt "
                         "(fw.stereo_timeout_us sets the limit)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(report(out)["error"].get<std::string>().find("stereo matching"), std::string::npos);
}

}  // namespace
