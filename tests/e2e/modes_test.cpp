// Every mode of harris-vp end to end, as the default is: the shared and dedicated
// architectures, --accurate, another clock, another DDR2 grade and their mixes. Each
// runs on a real stereo pair whose two images have different corner counts, in both
// orders, and on a two-frame sequence whose frames differ, so that one image's or one
// frame's counts standing in for another's shows: each side's CSV must be harris-ref's
// for exactly that picture.
#include "test_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using hvp::testing::scratch;
using hvp::testing::slurp;

const fs::path data_dir = "/usr/share/doc/opencv-doc/examples/data";
const fs::path pictures[2] = {data_dir / "left01.jpg", data_dir / "right01.jpg"};  // 447 and 396 corners
const char* const side[2] = {"left", "right"};

struct mode {
    const char* name;
    const char* args;
};
void PrintTo(const mode& m, std::ostream* os) { *os << "harris-vp " << m.args; }  // test names stay readable

const mode modes[] = {
    {"shared", ""},
    {"dedicated", "--arch dedicated"},
    {"accurate", "--accurate"},
    {"clock_123_mhz", "--clock-mhz 123"},
    {"ddr2_800", "--ddr2 DDR2-800"},
    {"dedicated_accurate", "--arch dedicated --accurate"},
    {"dedicated_ddr2_800_123_mhz", "--arch dedicated --ddr2 DDR2-800 --clock-mhz 123"},
    {"accurate_ddr2_533", "--accurate --ddr2 DDR2-533"},
    {"overlap", "--set fw.pipeline=overlap"},
    {"overlap_dedicated_50_mhz", "--set fw.pipeline=overlap --arch dedicated --clock-mhz 50"},
    {"mig_ratio_2", "--set mig.clock_ratio=2"},
    {"ddr2_800_ratio_4_call_order", "--ddr2 DDR2-800 --set mig.clock_ratio=4 --set mig.sync_quantum_clocks=0"},
    {"one_host_thread", "--set host.threads=1"},
    {"four_host_threads_overlap", "--set host.threads=4 --set fw.pipeline=overlap"},
};

hvp::testing::process_result run(const std::string& exe, const std::string& args) {
    return hvp::testing::run_command("SC_COPYRIGHT_MESSAGE=DISABLE " + exe + " " + args);
}

// The (row, col) of every line after the header; harris-ref adds a cm column.
using corner_rows = std::vector<std::pair<int, int>>;
corner_rows read_corners(const fs::path& csv) {
    corner_rows rows;
    std::istringstream in(slurp(csv));
    std::string header, line;
    std::getline(in, header);
    while (std::getline(in, line)) {
        int r = -1, c = -1;
        char comma = 0;
        std::istringstream(line) >> r >> comma >> c;
        rows.emplace_back(r, c);
    }
    return rows;
}

struct reference {
    uint64_t found = 0;   // as harris-ref says on standard output
    corner_rows corners;  // the stored ones
};

// harris-ref on a picture, run once per picture and threshold in this test process.
const reference& harris_ref(const fs::path& picture, unsigned threshold = 1024) {
    static std::map<std::pair<std::string, unsigned>, reference> done;
    const auto key = std::make_pair(picture.string(), threshold);
    auto it = done.find(key);
    if (it != done.end()) return it->second;
    const fs::path csv = scratch("ref_" + std::to_string(done.size()) + ".csv");
    const auto r =
        run(HARRIS_REF, picture.string() + " --threshold " + std::to_string(threshold) + " --csv " + csv.string());
    EXPECT_EQ(r.status, 0) << r.err;
    reference ref;
    std::smatch m;
    if (std::regex_search(r.out, m, std::regex("found ([0-9]+) corners"))) ref.found = std::stoull(m[1]);
    ref.corners = read_corners(csv);
    return done.emplace(key, ref).first->second;
}

class modes_test : public ::testing::TestWithParam<mode> {
protected:
    void SetUp() override {
        for (const auto& p : pictures)
            if (!fs::exists(p)) GTEST_SKIP() << "needs Debian's opencv-doc for " << p << " (scripts/setup.sh)";
        // What makes a mix-up show: the two pictures' counts differ.
        ASSERT_NE(harris_ref(pictures[0]).corners.size(), harris_ref(pictures[1]).corners.size());
    }

    // A scratch name of this mode's own (the tests also run in one process).
    static std::string mine(const std::string& name) { return std::string(GetParam().name) + "_" + name; }

    // harris-vp in this mode; `extra` adds inputs and options.
    hvp::testing::process_result harris_vp(const fs::path& out, const std::string& extra) {
        return run(HARRIS_VP, std::string(GetParam().args) + " " + extra + " --out " + out.string());
    }

    // Both CSVs of one frame against harris-ref on the pictures that frame showed.
    static void expect_frame_equals_harris_ref(const fs::path& frame_dir, const fs::path& left, const fs::path& right,
                                               unsigned threshold = 1024) {
        const fs::path shown[2] = {left, right};
        for (unsigned i = 0; i < 2; ++i) {
            const fs::path csv = frame_dir / ("corners_" + std::string(side[i]) + ".csv");
            EXPECT_EQ(slurp(csv).rfind("row,col\n", 0), 0u) << csv;
            EXPECT_EQ(read_corners(csv), harris_ref(shown[i], threshold).corners)
                << csv << " against harris-ref on " << shown[i];
        }
    }

    // Two stereo frames: left01 then right01 on the left sensor, the other way round
    // on the right one (copies in a scratch folder, read as a numbered sequence).
    hvp::testing::process_result swapping_sequence(const fs::path& out, const std::string& extra) {
        std::string input[2];
        for (unsigned i = 0; i < 2; ++i) {
            const fs::path dir = scratch(mine(std::string(side[i]) + "_sequence"));
            fs::create_directories(dir);
            for (unsigned frame = 0; frame < 2; ++frame)
                fs::copy_file(pictures[(frame + i) % 2], dir / ("shot_" + std::to_string(frame) + ".jpg"),
                              fs::copy_options::overwrite_existing);
            input[i] = (dir / "shot_%d.jpg").string();
        }
        return harris_vp(out, extra + " --frames 2 --left " + input[0] + " --right " + input[1]);
    }
};

TEST_P(modes_test, each_side_of_a_pair_equals_harris_ref_in_both_orders) {
    for (unsigned first = 0; first < 2; ++first) {
        const fs::path& l = pictures[first];
        const fs::path& r = pictures[1 - first];
        const fs::path out = scratch(mine(std::string("pair_") + side[first] + "_first"));
        const auto res = harris_vp(out, "--quiet --left " + l.string() + " --right " + r.string());
        ASSERT_EQ(res.status, 0) << res.err;
        EXPECT_EQ(res.err, "");
        expect_frame_equals_harris_ref(out / "frame0000", l, r);
    }
}

// Each side goes from more corners to fewer (left) and from fewer to more (right):
// rows left over from frame 0, or frame 1 cut to frame 0's count, would show.
TEST_P(modes_test, frames_of_a_sequence_keep_nothing_of_each_other) {
    const fs::path out = scratch(mine("seq_out"));
    const auto res = swapping_sequence(out, "--quiet");
    ASSERT_EQ(res.status, 0) << res.err;
    expect_frame_equals_harris_ref(out / "frame0000", pictures[0], pictures[1]);
    expect_frame_equals_harris_ref(out / "frame0001", pictures[1], pictures[0]);
}

// Threshold 0: thousands of corners, more than the 1024 a coordinate BR holds. Each
// image of each frame says so once, naming itself, and its CSV has the stored ones.
TEST_P(modes_test, a_full_coordinate_br_is_a_warning_naming_frame_and_image) {
    const fs::path out = scratch(mine("busy_out"));
    const auto res = swapping_sequence(out, "--threshold 0");
    ASSERT_EQ(res.status, 0) << res.err;
    // SystemC's own handler prints reports on standard output, harris-vp's on standard
    // error: where the line goes is the logging's business, its words are tested here.
    const std::string said = res.err + res.out;
    for (unsigned frame = 0; frame < 2; ++frame)
        for (unsigned i = 0; i < 2; ++i) {
            const reference& ref = harris_ref(pictures[(frame + i) % 2], 0);
            ASSERT_GT(ref.found, 1024u);
            std::ostringstream msg;
            msg << "frame " << frame << ", " << side[i] << " image: " << ref.found
                << " corners found, 1024 stored in the coordinate BR, " << ref.found - 1024 << " dropped";
            const std::regex once("warning[^\n]*" + msg.str() + "\n", std::regex::icase);
            EXPECT_EQ(std::distance(std::sregex_iterator(said.begin(), said.end(), once), std::sregex_iterator()), 1)
                << msg.str() << " in:\n"
                << said;
            const fs::path csv =
                out / ("frame000" + std::to_string(frame)) / ("corners_" + std::string(side[i]) + ".csv");
            EXPECT_EQ(read_corners(csv).size(), 1024u) << csv;
        }
    expect_frame_equals_harris_ref(out / "frame0000", pictures[0], pictures[1], 0);
    expect_frame_equals_harris_ref(out / "frame0001", pictures[1], pictures[0], 0);
}

INSTANTIATE_TEST_SUITE_P(harris_vp, modes_test, ::testing::ValuesIn(modes),
                         [](const ::testing::TestParamInfo<mode>& info) { return std::string(info.param.name); });

}  // namespace
