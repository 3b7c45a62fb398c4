// tools/hvp-plot RUN.db -o DIR: from a recording, timeline.png and table2.png (PNG
// files of a sensible size), and one line with exit status 2 for what is not a recording.
#include "test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using hvp::testing::run_command;
using hvp::testing::scratch;
using hvp::testing::slurp;

namespace {

bool is_png(const fs::path& p) { return fs::exists(p) && slurp(p).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

// Records a run of harris-vp with `args` as `name`.db and plots its frame 1 into `plots`.
hvp::testing::process_result record_and_plot(const std::string& name, const std::string& args, const fs::path& plots) {
    const fs::path db = scratch(name + ".db"), out = scratch(name);
    const auto r = run_command(std::string(HARRIS_VP) + " --quiet --save-frames none --out " + out.string() + " " +
                               args + " --record " + db.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return run_command(std::string(HVP_PLOT) + " " + db.string() + " -o " + plots.string() + " --frame 1");
}

TEST(hvp_plot, a_recording_becomes_a_timeline_and_the_table_ii_comparison) {
    const fs::path plots = scratch("plots");
    const auto p = record_and_plot("run", "--frames 2", plots);
    ASSERT_EQ(p.status, 0) << p.err;
    for (const char* name : {"timeline.png", "table2.png"}) {
        EXPECT_TRUE(is_png(plots / name)) << name;
        EXPECT_GT(fs::file_size(plots / name), 10000u) << name << ": a picture with something in it";
    }
    EXPECT_NE(p.out.find("timeline.png"), std::string::npos) << p.out;
}

// The pipelined firmware's recording: its captures, copies and presents are steps with no
// parent, and a frame's timeline shows those that overlap it.
TEST(hvp_plot, a_pipelined_recording_becomes_a_timeline) {
    const fs::path plots = scratch("overlap_plots");
    const auto p = record_and_plot("overlap", "--frames 3 --set fw.pipeline=overlap", plots);
    ASSERT_EQ(p.status, 0) << p.err;
    EXPECT_TRUE(is_png(plots / "timeline.png"));
    EXPECT_GT(fs::file_size(plots / "timeline.png"), 10000u);
}

TEST(hvp_plot, what_is_not_a_recording_is_refused_with_one_line) {
    const fs::path text = scratch("not.db"), plots = scratch("none");
    hvp::testing::write_file(text, "not a database\n");
    for (const std::string& args : {text.string(), (scratch("missing.db")).string()}) {
        const auto p = run_command(std::string(HVP_PLOT) + " " + args + " -o " + plots.string());
        EXPECT_EQ(p.status, 2) << args;
        EXPECT_EQ(std::count(p.err.begin(), p.err.end(), '\n'), 1) << p.err;
        EXPECT_FALSE(fs::exists(plots / "timeline.png"));
    }
}

}  // namespace
