// stereo-ref as its users run it: the CSV (against the core, and against the built-in
// scene's known disparities and depths), every mode and option, bad input.
#include "harris/stereo.h"
#include "harris/stereo_csv.h"
#include "imaging/png_writer.h"
#include "imaging/rgb555.h"
#include "imaging/scene.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using hvp::testing::run_command;
using hvp::testing::scratch;
using hvp::testing::slurp;

namespace {

hvp::testing::process_result run(const std::string& args) { return run_command(std::string(STEREO_REF) + " " + args); }

std::string expected_csv(const cv::Mat& l8, const cv::Mat& r8, const stereo::params& p, const stereo::rig& rig = {},
                         const harris::params& hp = {}) {
    const auto l = imaging::to_rgb555(l8), r = imaging::to_rgb555(r8);
    const auto res =
        stereo::match_frame(l, r, harris::detect_corners(l, hp).corners, harris::detect_corners(r, hp).corners, p);
    std::ostringstream s;
    stereo::write_matches_csv(s, res.matches, rig, int(l.width), int(l.height));
    return s.str();
}

std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(csv);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream l(line);
        while (std::getline(l, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        out.push_back(cells);
    }
    return out;
}

TEST(stereo_ref, built_in_scene_every_corner_at_its_objects_disparity_and_depth) {
    const auto r = run("");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto scene = imaging::make_textured_stereo_scene();
    EXPECT_EQ(r.out, expected_csv(scene.left.bgr, scene.right.bgr, {}));
    const auto rows = rows_of(r.out);
    ASSERT_EQ(rows.size(), 21u);
    EXPECT_EQ(r.out.rfind("left_row,left_col,right_row,right_col,disparity,score,x_mm,y_mm,z_mm\n", 0), 0u);
    // Every true corner of the scene is matched at its object's disparity, and its depth
    // is f b / d = 600 * 60 / d mm exactly (the disparities divide 36000).
    for (const auto& t : scene.left.corners) {
        const int d = scene.disparity[std::size_t(t.object)];
        const auto hit = std::find_if(rows.begin() + 1, rows.end(), [&](const auto& row) {
            return std::abs(std::stoi(row[0]) - t.row) <= 1 && std::abs(std::stoi(row[1]) - t.col) <= 1;
        });
        ASSERT_NE(hit, rows.end()) << t.row << "," << t.col;
        EXPECT_EQ((*hit)[4], std::to_string(d) + ".0000") << t.row << "," << t.col;
        EXPECT_EQ(std::stoi((*hit)[1]) - std::stoi((*hit)[3]), d);
        EXPECT_EQ((*hit)[8], std::to_string(36000 / d));
    }
    EXPECT_NE(
        r.err.find("built-in textured stereo scene: 640x480, search (sad): 20 left corners, 20 right, 20 matched"),
        std::string::npos)
        << r.err;
}

struct pair_files {
    fs::path left, right;
    cv::Mat l8, r8;
};

pair_files write_pair() {
    pair_files f;
    const auto scene = imaging::make_textured_stereo_scene(320, 240);
    f.l8 = scene.left.bgr;
    f.r8 = scene.right.bgr;
    f.left = scratch("l.png");
    f.right = scratch("r.png");
    imaging::write_png_fast(f.left.string(), f.l8);
    imaging::write_png_fast(f.right.string(), f.r8);
    return f;
}

TEST(stereo_ref, pictures_csv_file_and_every_mode_agree_with_the_core) {
    const pair_files f = write_pair();
    const fs::path csv = scratch("m.csv");
    const std::string pics = f.left.string() + " " + f.right.string();

    const auto s = run(pics + " --csv " + csv.string());
    ASSERT_EQ(s.status, 0) << s.err;
    const std::string search_csv = slurp(csv);
    EXPECT_EQ(search_csv, expected_csv(f.l8, f.r8, {}));
    EXPECT_NE(s.out.find("320x240, search (sad)"), std::string::npos) << s.out;

    stereo::params rp;
    rp.algo = stereo::algorithm::relaxation;
    const auto r = run(pics + " --algorithm relaxation");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, expected_csv(f.l8, f.r8, rp));
    EXPECT_NE(r.out, search_csv);  // relaxation scores are probabilities, search scores costs
    EXPECT_NE(r.err.find("relaxation (sad)"), std::string::npos);
    EXPECT_NE(r.err.find(" 10 iterations"), std::string::npos) << r.err;

    stereo::params cp;
    cp.cost = stereo::cost_kind::census;
    cp.window = 7;
    cp.max_disparity = 40;
    cp.uniqueness_q8 = 240;
    cp.lr_tolerance = -1;
    cp.subpixel = false;
    const auto c =
        run(pics + " --cost census --window 7 --max-disparity 40 --uniqueness 240 --lr-tolerance -1 --no-subpixel");
    ASSERT_EQ(c.status, 0) << c.err;
    EXPECT_EQ(c.out, expected_csv(f.l8, f.r8, cp));
    EXPECT_NE(c.out, search_csv);

    stereo::params xp;
    xp.algo = stereo::algorithm::relaxation;
    xp.row_tolerance = 0;
    xp.max_candidates = 3;
    xp.cost_shift = 3;
    xp.iterations = 2;
    xp.radius = 40;
    xp.support_tolerance = 2;
    xp.a_q4 = 2;
    xp.b_q4 = 60;
    xp.accept_q15 = 20000;
    xp.min_disparity = 2;
    stereo::rig rig;
    rig.focal_px = 300;
    rig.baseline_mm = 120;
    harris::params hp;
    hp.threshold = 5000;
    const auto x = run(pics +
                       " --algorithm relaxation --row-tolerance 0 --candidates 3 --cost-shift 3 --iterations 2"
                       " --radius 40 --support-tolerance 2 --a-q4 2 --b-q4 60 --accept-q15 20000"
                       " --min-disparity 2 --focal 300 --baseline 120 --threshold 5000");
    ASSERT_EQ(x.status, 0) << x.err;
    EXPECT_EQ(x.out, expected_csv(f.l8, f.r8, xp, rig, hp));
    EXPECT_NE(x.out, r.out);

    const auto z = run(pics + " --size 160x120");
    ASSERT_EQ(z.status, 0) << z.err;
    EXPECT_EQ(z.out, expected_csv(imaging::fit_to(f.l8, 160, 120), imaging::fit_to(f.r8, 160, 120), {}));
    EXPECT_NE(z.err.find("160x120"), std::string::npos);
}

TEST(stereo_ref, bad_input_gives_one_line_status_2_and_writes_nothing) {
    const pair_files f = write_pair();
    const fs::path junk = scratch("junk.png"), small = scratch("small.png"), csv = scratch("never.csv");
    hvp::testing::write_file(junk, "not a picture");
    imaging::write_png_fast(small.string(), imaging::fit_to(f.l8, 100, 80));
    const std::string pics = f.left.string() + " " + f.right.string() + " ";
    const std::pair<std::string, std::string> cases[] = {
        {"/no/such/l.png " + f.right.string(), "/no/such/l.png"},
        {f.left.string() + " " + junk.string(), "junk.png"},
        {f.left.string(), "LEFT and RIGHT"},
        {pics + f.left.string(), "LEFT and RIGHT"},
        {f.left.string() + " " + small.string(), "100x80"},
        {pics + "--algorithm sgm", "--algorithm"},
        {pics + "--cost ssd", "--cost"},
        {pics + "--window 4", "--window"},
        {pics + "--window 17", "--window"},
        {pics + "--max-disparity 300", "--max-disparity"},
        {pics + "--min-disparity 50 --max-disparity 40", "--min-disparity 50: "},
        {pics + "--max-disparity 40 --min-disparity 50", "--min-disparity 50: "},
        {pics + "--threshold 4294967296",
         "--threshold 4294967296 is out of range (Harris CM threshold, 0..4294967295, as harris-vp's --threshold)"},
        {pics + "--window 4294967299",
         "--window 4294967299 is out of range (cost window side, odd, 3..15)"},  // an int: 3
        {pics + "--radius 99999999999999999999",
         "--radius 99999999999999999999 is out of range (relaxation: neighbourhood half side in pixels, 1..63)"},
        {pics + "--radius 99999999999999999999x", "--radius '99999999999999999999x' is not an integer"},
        {pics + "--uniqueness 0", "--uniqueness"},
        {pics + "--uniqueness 1.5", "--uniqueness"},
        {pics + "--lr-tolerance -2", "--lr-tolerance"},
        {pics + "--iterations 65", "--iterations"},
        {pics + "--accept-q15 0", "--accept-q15"},
        {pics + "--threshold -1", "--threshold"},
        {pics + "--focal 0", "--focal"},
        {pics + "--baseline x", "--baseline"},
        {pics + "--size 0x10", "--size"},
        {pics + "--size big", "--size"},
        {pics + "--size 320x240 --qvga", "--size and --qvga both set the pictures' size: give one"},
        {pics + "--no-such-option", "no-such-option"},
        {pics + "--csv /no/such/dir/m.csv", "/no/such/dir/m.csv"},
    };
    for (const auto& [args, names] : cases) {
        const auto r = run(args + " --csv " + csv.string());
        const auto r2 = run(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(r2.status, 2) << args;
        EXPECT_NE(r2.err.find(names), std::string::npos) << args << ": " << r2.err;
        EXPECT_EQ(std::count(r2.err.begin(), r2.err.end(), '\n'), 1) << args << ": " << r2.err;
        EXPECT_EQ(r2.out, "") << args;
        EXPECT_FALSE(fs::exists(csv)) << args;
    }
}

// Values the board takes, which the reference took wrongly or refused: a minimum disparity above
// the default maximum (checked against the maximum given, in either order), thresholds up to
// 2^32 - 1, the algorithm and cost in any case.
TEST(stereo_ref, accepts_what_harris_vp_accepts) {
    const pair_files f = write_pair();
    const std::string pics = f.left.string() + " " + f.right.string();
    stereo::params p;
    p.min_disparity = 120;
    p.max_disparity = 200;
    for (const char* order : {" --min-disparity 120 --max-disparity 200", " --max-disparity 200 --min-disparity 120"}) {
        const auto r = run(pics + order);
        ASSERT_EQ(r.status, 0) << order << ": " << r.err;
        EXPECT_EQ(r.out, expected_csv(f.l8, f.r8, p)) << order;
    }
    harris::params hp;
    hp.threshold = 4294967295LL;
    const auto t = run(pics + " --threshold 4294967295");
    ASSERT_EQ(t.status, 0) << t.err;
    EXPECT_EQ(t.out, expected_csv(f.l8, f.r8, {}, {}, hp));
    stereo::params cp;
    cp.algo = stereo::algorithm::relaxation;
    cp.cost = stereo::cost_kind::census;
    const auto c = run(pics + " --algorithm Relaxation --cost CENSUS");
    ASSERT_EQ(c.status, 0) << c.err;
    EXPECT_EQ(c.out, expected_csv(f.l8, f.r8, cp));
}

TEST(stereo_ref, help_lists_the_options) {
    const auto r = run("--help");
    EXPECT_EQ(r.status, 0);
    for (const char* opt : {"--algorithm", "--cost", "--csv", "--size", "--window", "--max-disparity", "--uniqueness",
                            "--lr-tolerance", "--no-subpixel", "--iterations", "--accept-q15", "--focal", "--baseline"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

}  // namespace
