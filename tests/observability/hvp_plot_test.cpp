// tools/hvp-plot RUN.db -o DIR: from a recording, timeline.png and table2.png (PNG
// files of a sensible size), and one line with exit status 2 for what is not a recording.
// --list prints the bars of the timeline's top panel: what they show is checked against
// the recording itself.
#include "sqlite_query.h"
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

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

struct bar {
    std::string lane, name;
    int frame;
    double begin_ms, end_ms;
};

bool is_device_lane(const std::string& lane) {
    return lane == "CMOD capture" || lane == "CMOD copy" || lane == "display";
}

// hvp-plot --list's rows, after its header.
std::vector<bar> listed_bars(const fs::path& db, int frame) {
    const auto p = run_command(std::string(HVP_PLOT) + " " + db.string() + " --list --frame " + std::to_string(frame));
    EXPECT_EQ(p.status, 0) << p.err;
    std::istringstream in(p.out);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "lane\tname\tframe\tbegin_ms\tend_ms");
    std::vector<bar> bars;
    while (std::getline(in, line)) {
        std::istringstream f(line);
        bar b;
        std::string frame_text, begin, end;
        std::getline(f, b.lane, '\t');
        std::getline(f, b.name, '\t');
        std::getline(f, frame_text, '\t');
        std::getline(f, begin, '\t');
        std::getline(f, end, '\t');
        b.frame = std::stoi(frame_text);
        b.begin_ms = std::stod(begin);
        b.end_ms = std::stod(end);
        bars.push_back(b);
    }
    return bars;
}

// The picture of a pipelined frame: its own steps on the firmware lane; on the device lanes
// exactly the recording's captures, copies and presents that overlap the frame, clipped to
// it (printed to the nanosecond); frame N + 1's capture and frame N - 1's presents under
// frame N's phases, frame N's copies after its coordinates.
TEST(hvp_plot, a_pipelined_frame_shows_the_devices_work_that_overlaps_it) {
    const fs::path db = scratch("lanes.db");
    const auto r =
        run_command(std::string(HARRIS_VP) + " --quiet --save-frames none --out " + scratch("lanes").string() +
                    " --frames 3 --set fw.pipeline=overlap --record " + db.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const hvp::testing::recording_db rec(db);
    const auto bars = listed_bars(db, 1);
    const int64_t t0 = rec.integer("SELECT begin_ps FROM steps WHERE name = 'frame 1'");
    const int64_t t1 = rec.integer("SELECT end_ps FROM steps WHERE name = 'frame 1'");
    const double frame_ms = double(t1 - t0) / 1e9;
    const auto ms = [&](const std::string& ps) { return double(std::stoll(ps) - t0) / 1e9; };

    std::vector<bar> steps, devices;
    for (const bar& b : bars) {
        if (b.lane == "step")
            steps.push_back(b);
        else if (is_device_lane(b.lane))
            devices.push_back(b);
    }
    const auto children = rec.rows(
        "SELECT s.name, s.begin_ps, s.end_ps FROM steps s JOIN steps f ON s.parent = f.id "
        "WHERE f.name = 'frame 1' ORDER BY s.begin_ps");
    ASSERT_EQ(steps.size(), children.size());
    ASSERT_FALSE(children.empty());
    for (std::size_t i = 0; i < steps.size(); ++i) {
        EXPECT_EQ(steps[i].name, children[i][0]);
        EXPECT_EQ(steps[i].frame, 1);
        EXPECT_NEAR(steps[i].begin_ms, ms(children[i][1]), 5e-7);
        EXPECT_NEAR(steps[i].end_ms, ms(children[i][2]), 5e-7);
    }

    const auto work =
        rec.rows("SELECT name, frame, begin_ps, end_ps FROM steps WHERE parent IS NULL AND end_ps > " +
                 std::to_string(t0) + " AND begin_ps < " + std::to_string(t1) +
                 " AND (name = 'capture' OR name LIKE 'blit %' OR name LIKE 'present %') ORDER BY begin_ps");
    ASSERT_EQ(devices.size(), work.size());
    for (const auto& w : work) {
        const std::string lane = w[0] == "capture"            ? "CMOD capture"
                                 : w[0].rfind("blit", 0) == 0 ? "CMOD copy"
                                                              : "display";
        const auto it = std::find_if(devices.begin(), devices.end(), [&](const bar& b) {
            return b.lane == lane && b.name == w[0] && b.frame == std::stoi(w[1]);
        });
        ASSERT_NE(it, devices.end()) << w[0] << " of frame " << w[1] << " on " << lane;
        EXPECT_NEAR(it->begin_ms, std::max(0.0, ms(w[2])), 5e-7) << w[0];
        EXPECT_NEAR(it->end_ms, std::min(frame_ms, ms(w[3])), 5e-7) << w[0];
    }
    const auto has = [&](const char* lane, const char* name, int frame) {
        return std::any_of(devices.begin(), devices.end(),
                           [&](const bar& b) { return b.lane == lane && b.name == name && b.frame == frame; });
    };
    EXPECT_TRUE(has("CMOD capture", "capture", 2));
    EXPECT_TRUE(has("CMOD copy", "blit left", 1));
    EXPECT_TRUE(has("CMOD copy", "blit right", 1));
    EXPECT_TRUE(has("display", "present left", 0));
    EXPECT_TRUE(has("display", "present right", 0));
    const auto first_phase =
        std::find_if(steps.begin(), steps.end(), [](const bar& b) { return b.name == "SOGP left"; });
    ASSERT_NE(first_phase, steps.end());
    for (const bar& b : devices) {
        if (b.name == "capture" && b.frame == 2) {
            EXPECT_LT(b.begin_ms, first_phase->end_ms) << "under the phases";
        }
        if (b.lane == "CMOD copy") {
            EXPECT_GE(b.begin_ms, steps.back().end_ms - 5e-7) << b.name << ": after the coordinates";
        }
    }
}

// A sequential frame's work is its own steps (its direct ones on the "step" lane): no device lane.
TEST(hvp_plot, a_sequential_frame_has_no_device_lane) {
    const fs::path db = scratch("sequential_lanes.db");
    const auto r = run_command(std::string(HARRIS_VP) + " --quiet --save-frames none --out " +
                               scratch("sequential_lanes").string() + " --frames 2 --record " + db.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto bars = listed_bars(db, 1);
    const hvp::testing::recording_db rec(db);
    EXPECT_EQ(std::count_if(bars.begin(), bars.end(), [](const bar& b) { return b.lane == "step"; }),
              rec.integer("SELECT COUNT(*) FROM steps s JOIN steps f ON s.parent = f.id "
                          "WHERE f.name = 'frame 1'"));
    for (const bar& b : bars) EXPECT_FALSE(is_device_lane(b.lane)) << b.lane << " " << b.name;
    EXPECT_TRUE(std::any_of(bars.begin(), bars.end(), [](const bar& b) { return b.name == "capture"; }));
    EXPECT_FALSE(std::any_of(bars.begin(), bars.end(), [](const bar& b) { return b.lane == "matcher"; }))
        << "no matcher lane without stereo.enable";
}

// The second panel: the frame's accelerator phases on a lane per image and the stereo matcher's
// run below them, each exactly as the recording has it (to the nanosecond), named by phase and by
// algorithm.
TEST(hvp_plot, a_frame_shows_its_phases_and_the_matchers_run) {
    const fs::path db = scratch("matcher_lanes.db");
    const auto r =
        run_command(std::string(HARRIS_VP) + " --quiet --save-frames none --out " + scratch("matcher_lanes").string() +
                    " --frames 2 --set stereo.enable=true --set stereo.algorithm=relaxation --record " + db.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const hvp::testing::recording_db rec(db);
    const int64_t t0 = rec.integer("SELECT begin_ps FROM steps WHERE name = 'frame 1'");
    const auto ms = [&](const std::string& ps) { return double(std::stoll(ps) - t0) / 1e9; };
    std::vector<bar> lower;
    for (const bar& b : listed_bars(db, 1))
        if (b.lane.rfind("phase ", 0) == 0 || b.lane == "matcher") lower.push_back(b);
    const auto want = rec.rows(
        "SELECT 'phase ' || image, phase, begin_ps, end_ps FROM phases WHERE frame = 1 "
        "UNION ALL SELECT 'matcher', algorithm, begin_ps, end_ps FROM stereo_runs WHERE frame = 1");
    ASSERT_EQ(lower.size(), want.size());
    ASSERT_EQ(want.size(), 7u) << "six phases and one matcher run";
    for (const auto& w : want) {
        const auto it =
            std::find_if(lower.begin(), lower.end(), [&](const bar& b) { return b.lane == w[0] && b.name == w[1]; });
        ASSERT_NE(it, lower.end()) << w[0] << " " << w[1];
        EXPECT_EQ(it->frame, 1);
        EXPECT_NEAR(it->begin_ms, ms(w[2]), 5e-7) << w[0] << " " << w[1];
        EXPECT_NEAR(it->end_ms, ms(w[3]), 5e-7) << w[0] << " " << w[1];
    }
    EXPECT_EQ(lower.back().lane, "matcher");
    EXPECT_EQ(lower.back().name, "relaxation");
}

// --table: table2.png's figures as text. Each phase's mean time and occupancy while active are
// report.json's (the same run, recorded), the paper's beside the shared board's phases, and
// none beside the dedicated board's single phase; occupancies far below the paper's (no spare
// feeding BRs) are printed as they are.
std::vector<std::vector<std::string>> table_rows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::istringstream l(line);
        for (std::string c; std::getline(l, c, '\t');) cells.push_back(c);
        rows.push_back(cells);
    }
    return rows;
}

std::string fixed(double v, int digits) {
    std::ostringstream o;
    o.setf(std::ios::fixed);
    o.precision(digits);
    o << v;
    return o.str();
}

TEST(hvp_plot, the_table_is_the_reports_phases_beside_the_papers) {
    const struct {
        const char* name;
        const char* args;
        std::vector<std::string> phases;
        std::vector<std::string> paper_ms;
    } cases[] = {
        {"table_shared", "--frames 2", {"sogp", "cm", "nms"}, {"6.24", "6.16", "6.17"}},
        {"table_dedicated", "--arch dedicated", {"all"}, {"-"}},
        {"table_no_spares",
         "--set accel.sogp.feeding_brs=5 --set accel.cm.feeding_brs=15 --set accel.nms.feeding_brs=14",
         {"sogp", "cm", "nms"},
         {"6.24", "6.16", "6.17"}},
    };
    for (const auto& c : cases) {
        const fs::path db = scratch(std::string(c.name) + ".db"), out = scratch(c.name);
        const auto r = run_command(std::string(HARRIS_VP) + " --quiet --save-frames none --out " + out.string() + " " +
                                   c.args + " --record " + db.string());
        ASSERT_EQ(r.status, 0) << r.err;
        const auto report = nlohmann::json::parse(slurp(out / "report.json"));
        const auto p = run_command(std::string(HVP_PLOT) + " " + db.string() + " --table");
        ASSERT_EQ(p.status, 0) << p.err;
        const auto rows = table_rows(p.out);
        ASSERT_EQ(rows.size(), c.phases.size() + 2) << p.out;
        EXPECT_EQ(rows[0],
                  (std::vector<std::string>{"phase", "ms", "occupancy_pct", "paper_ms", "paper_occupancy_pct"}));
        const hvp::testing::recording_db rec(db);
        double total = 0;  // the phases' own clocks, without the firmware's time between them
        for (std::size_t i = 0; i < c.phases.size(); ++i) {
            const auto& row = rows[i + 1];
            ASSERT_EQ(row.size(), 5u) << p.out;
            EXPECT_EQ(row[0], c.phases[i]) << c.name;
            if (c.phases[i] == "all") {  // report.json gives each module the one phase's clocks
                EXPECT_EQ(row[1], fixed(report["phases"]["sogp"]["ms"].get<double>(), 4)) << c.name;
                const double occupancy = 100.0 * double(rec.integer("SELECT SUM(pixels) FROM phases")) /
                                         double(rec.integer("SELECT SUM(clocks) FROM phases"));
                EXPECT_EQ(row[2], fixed(occupancy, 2)) << c.name;
            } else {
                const auto& phase = report["phases"][c.phases[i]];
                EXPECT_EQ(row[1], fixed(phase["ms"].get<double>(), 4)) << c.name;
                EXPECT_EQ(row[2], fixed(100 * phase["occupancy_active"].get<double>(), 2)) << c.name;
            }
            total += report["phases"][c.phases[i] == "all" ? "sogp" : c.phases[i]]["ms"].get<double>();
            EXPECT_EQ(row[3], c.paper_ms[i]) << c.name;
            EXPECT_EQ(row[4] == "-", c.paper_ms[i] == "-") << c.name;
        }
        EXPECT_EQ(rows.back(),
                  (std::vector<std::string>{"total", fixed(total, 4), "-", c.phases.size() == 3 ? "18.57" : "-", "-"}))
            << c.name;
        if (std::string(c.name) == "table_no_spares") {  // every row waits for its read
            for (std::size_t k = 1; k <= 3; ++k) EXPECT_LT(std::stod(rows[k][2]), 90.0) << p.out;
        }
    }
}

// A failed run's recording (the firmware stopped at its first phase) has frame 0's step but no
// finished phase: refused with one line before any picture or folder is made.
TEST(hvp_plot, a_recording_without_a_finished_phase_is_refused_before_anything_is_written) {
    const fs::path db = scratch("failed.db"), out = scratch("failed"), plots = scratch("failed_plots");
    const auto r = run_command(std::string(HARRIS_VP) + " --quiet --save-frames none --out " + out.string() +
                               " --set fw.phase_timeout_us=1 --record " + db.string());
    ASSERT_EQ(r.status, 1) << r.err;
    const auto p = run_command(std::string(HVP_PLOT) + " " + db.string() + " -o " + plots.string());
    EXPECT_EQ(p.status, 2);
    EXPECT_EQ(p.err, "hvp-plot: the recording has no finished phase\n");
    EXPECT_FALSE(fs::exists(plots));
}

// Options that do not go together, or that it does not know: one line and status 2, as a bad
// recording; the text piped into a reader that stops early ends the tool without a trace.
TEST(hvp_plot, wrong_options_are_one_line_and_a_closed_pipe_is_no_error) {
    const fs::path db = scratch("options.db");
    ASSERT_EQ(run_command(std::string(HARRIS_VP) + " --quiet --save-frames none --out " + scratch("options").string() +
                          " --record " + db.string())
                  .status,
              0);
    for (const char* args : {" --list --table", " --frames 2", " --frame two"}) {
        const auto p = run_command(std::string(HVP_PLOT) + " " + db.string() + args);
        EXPECT_EQ(p.status, 2) << args;
        EXPECT_EQ(std::count(p.err.begin(), p.err.end(), '\n'), 1) << args << ": " << p.err;
        EXPECT_EQ(p.err.rfind("hvp-plot: ", 0), 0u) << p.err;
    }
    const auto piped = run_command(std::string(HVP_PLOT) + " " + db.string() + " --list | head -c 0");
    EXPECT_EQ(piped.err, "");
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
