// The structural parameters that used to be constants of the accelerator model, end to
// end: accel.coord_capacity (the coordinate BRs' entries) and accel.{sogp,cm,nms}.feeding_brs
// (the feeding BRs, whole rows of 1, 3 and 2 BRs: the window and spare rows). Each is
// shown to move what it should, by the amount worked out by hand, and nothing else.
#include "corner_lines.h"
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace fs = std::filesystem;

namespace {

using hvp::testing::corner_lines;
using hvp::testing::scratch;
using hvp::testing::slurp;

const fs::path& data_dir = hvp::testing::opencv_data;
const fs::path left01 = data_dir / "left01.jpg", right01 = data_dir / "right01.jpg";  // 447 and 396 corners

auto run(const std::string& exe, const std::string& args) { return hvp::testing::run_program(exe, args); }

nlohmann::json harris_vp(const fs::path& out, const std::string& args) {
    const auto r = run(HARRIS_VP, "--quiet --out " + out.string() + " " + args);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(slurp(out / "report.json"));
}

const nlohmann::json& part(const nlohmann::json& report, const std::string& prefix) {
    for (const auto& p : report["resources"]["breakdown"])
        if (p["part"].get<std::string>().rfind(prefix, 0) == 0) return p;
    static const nlohmann::json none;
    ADD_FAILURE() << "no resource line " << prefix;
    return none;
}

TEST(structure_params, coord_capacity_keeps_the_first_corners_and_counts_the_rest_dropped) {
    if (!fs::exists(left01) || !fs::exists(right01)) GTEST_SKIP() << "needs Debian's opencv-doc";
    const fs::path out = scratch("capacity_300");
    const auto report =
        harris_vp(out, "--set accel.coord_capacity=300 --left " + left01.string() + " --right " + right01.string());
    EXPECT_EQ(report["images"]["left"]["corners_stored"]["total"], 300);
    EXPECT_EQ(report["images"]["left"]["corners_dropped"]["total"], 447 - 300);
    EXPECT_EQ(report["images"]["right"]["corners_stored"]["total"], 300);
    EXPECT_EQ(report["images"]["right"]["corners_dropped"]["total"], 396 - 300);
    // The stored ones are the first 300 in raster order: harris-ref's first 300.
    const fs::path ref = scratch("capacity_ref.csv");
    ASSERT_EQ(run(HARRIS_REF, left01.string() + " --csv " + ref.string()).status, 0);
    auto expect = corner_lines(slurp(ref));
    ASSERT_EQ(expect.size(), 447u);
    expect.resize(300);
    EXPECT_EQ(corner_lines(slurp(out / "frame0000/corners_left.csv")), expect);
    // 300 x 32 bits still takes one RAMB36 (1Kx36) a BR: the device figure stays 27.
    EXPECT_EQ(part(report, "coordinate BRs")["depth"], 300);
    EXPECT_EQ(report["resources"]["block_rams"]["used"], 27);
}

TEST(structure_params, a_coordinate_br_of_512_entries_is_a_ramb18) {
    const auto paper = harris_vp(scratch("capacity_1024"), "");
    const auto half = harris_vp(scratch("capacity_512"), "--set accel.coord_capacity=512");
    EXPECT_EQ(half["images"], paper["images"]);  // the scene's 20 corners fit either
    // 512 x 32 bits: the RAMB18's 512x36 (a tie with a RAMB36, the half site wins).
    EXPECT_EQ(part(paper, "coordinate BRs")["ramb36"], 2);
    EXPECT_EQ(part(half, "coordinate BRs")["ramb36"], 0);
    EXPECT_EQ(part(half, "coordinate BRs")["ramb18"], 2);
    EXPECT_EQ(half["resources"]["ramb36"]["used"].get<int>(), paper["resources"]["ramb36"]["used"].get<int>() - 2);
    EXPECT_EQ(half["resources"]["ramb18"]["used"].get<int>(), paper["resources"]["ramb18"]["used"].get<int>() + 2);
}

TEST(structure_params, without_spare_feeding_brs_every_row_waits_for_its_read) {
    const auto paper = harris_vp(scratch("brs_paper"), "");
    const auto none = harris_vp(scratch("brs_none"),
                                "--set accel.sogp.feeding_brs=5 --set accel.cm.feeding_brs=15 "
                                "--set accel.nms.feeding_brs=14");
    for (const char* phase : {"sogp", "cm", "nms"}) {
        // The paper's spare BR hides every read behind the row before it...
        EXPECT_EQ(paper["breakdown"][phase]["br_fill_wait"], 0) << phase;
        // ...without it the read only starts when that row's columns are in.
        EXPECT_GT(none["breakdown"][phase]["br_fill_wait"].get<uint64_t>(), 476u * 50) << phase;
        EXPECT_EQ(none["breakdown"][phase]["pixels"], paper["breakdown"][phase]["pixels"]) << phase;
    }
    EXPECT_GT(none["total_cycles"].get<uint64_t>(), paper["total_cycles"].get<uint64_t>());
    EXPECT_EQ(none["images"], paper["images"]);  // the same corners
    // Shared: max(5, 15, 14) = 15 BRs instead of 18, one RAMB36 each: 27 - 3 = 24.
    EXPECT_EQ(part(none, "feeding BRs")["count"], 15);
    EXPECT_EQ(none["resources"]["block_rams"]["used"], 24);
}

TEST(structure_params, more_feeding_brs_cost_block_rams_in_either_architecture) {
    const auto shared = harris_vp(scratch("brs_cm24"), "--set accel.cm.feeding_brs=24");
    EXPECT_EQ(part(shared, "feeding BRs")["count"], 24);  // the largest set is the shared one
    EXPECT_EQ(shared["resources"]["block_rams"]["used"], 27 + 6);
    const auto paper = harris_vp(scratch("brs_dedicated"), "--arch dedicated");
    const auto more = harris_vp(scratch("brs_dedicated_nms18"), "--arch dedicated --set accel.nms.feeding_brs=18");
    // NMS's set holds 704 x 32-bit CMs, one RAMB36 a BR: 2 more.
    EXPECT_EQ(part(more, "feeding BRs of NMS")["count"], 18);
    EXPECT_EQ(more["resources"]["block_rams"]["used"].get<int>(),
              paper["resources"]["block_rams"]["used"].get<int>() + 2);
}

TEST(structure_params, feeding_br_counts_that_are_not_whole_rows_or_too_few_are_refused) {
    const struct {
        const char* args;
        const char* message;
    } cases[] = {
        {"--set accel.cm.feeding_brs=16",
         "harris-vp: --set accel.cm.feeding_brs=16 is not one of 15,18..48 (a multiple of 3)\n"},
        {"--set accel.nms.feeding_brs=15",
         "harris-vp: --set accel.nms.feeding_brs=15 is not one of 14,16..48 (a multiple of 2)\n"},
        {"--arch dedicated --set accel.sogp.feeding_brs=5",
         "harris-vp: accel.sogp.feeding_brs=5 (command line) leaves accel.arch=dedicated (command line) no spare row "
         "(6 at least)\n"},
        {"--set accel.cm.feeding_brs=12", "is not one of 15,18..48"},
        {"--set accel.coord_capacity=0", "outside 1..1024"},
        {"--set accel.coord_capacity=1025", "outside 1..1024"},
    };
    for (const auto& c : cases) {
        const fs::path out = scratch("refused");
        const auto r = run(HARRIS_VP, std::string(c.args) + " --out " + out.string());
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
}

}  // namespace
