// harris-vp --record FILE.db: the queries docs/observability.md documents give what
// report.json gives (the accelerator's rows add up to each phase's clocks, bucket by
// bucket; the bus's DDR2 bytes to the DDR2's bytes; the commands to its counts), the
// run's facts are there, recording changes no figure, and a file that cannot be
// written is refused before the run.
#include "sqlite_query.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <sstream>

namespace fs = std::filesystem;
using hvp::testing::recording_db;
using hvp::testing::run_command;
using hvp::testing::scratch;
using hvp::testing::slurp;
using nlohmann::json;

namespace {

json run_vp(const std::string& name, const std::string& args) {
    const fs::path out = scratch(name);
    fs::remove_all(out);
    const std::string cmd = std::string(HARRIS_VP) + " --quiet --save-frames none --out " + out.string() + " " + args;
    const auto r = run_command(cmd);
    EXPECT_EQ(r.status, 0) << cmd << "\n" << r.err;
    json report = json::parse(slurp(out / "report.json"));
    report.erase("wall_seconds");
    return report;
}

// Each frame's phases of one kind summed, as report.json's per_frame has them, against
// the same sums of the phases table and of the rows of those phases.
void expect_rows_add_up(const recording_db& db, const json& report) {
    size_t compared = 0;
    for (const auto& f : report.at("per_frame"))
        for (const auto& [kind, p] : f.at("phases").items()) {
            const std::string where =
                " WHERE p.frame = " + std::to_string(f.at("frame").get<int>()) + " AND p.phase = '" + kind + "'";
            const std::string rows = " FROM accel_rows r JOIN phases p ON r.phase_id = p.id" + where;
            const std::string phases = " FROM phases p" + where;
            const std::string at = "frame " + f.at("frame").dump() + " " + kind;
            EXPECT_EQ(db.integer("SELECT SUM(clocks)" + phases), p.at("cycles").get<int64_t>()) << at;
            // The rows tile each phase up to its final writes.
            EXPECT_EQ(db.integer("SELECT SUM(r.fill_wait + r.compute + r.drain + r.stall)" + rows) +
                          db.integer("SELECT SUM(final_writes)" + phases),
                      p.at("cycles").get<int64_t>())
                << at;
            EXPECT_EQ(db.integer("SELECT SUM(r.compute)" + rows), p.at("pixels").get<int64_t>()) << at;
            EXPECT_EQ(db.integer("SELECT SUM(r.drain)" + rows), p.at("pipeline_drain").get<int64_t>()) << at;
            EXPECT_EQ(db.integer("SELECT SUM(r.fill_wait)" + rows),
                      p.at("initial_fill").get<int64_t>() + p.at("br_fill_wait").get<int64_t>())
                << at;
            EXPECT_EQ(db.integer("SELECT SUM(r.stall)" + rows), p.at("ddr2_port_stall").get<int64_t>()) << at;
            ++compared;
        }
    EXPECT_GT(compared, 0u);
    // Rows are contiguous: each begins where the one before it in its phase ended.
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM accel_rows a JOIN accel_rows b ON a.phase_id = b.phase_id AND "
                         "b.rowid = a.rowid + 1 WHERE b.begin_ps != a.end_ps"),
              0);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM phases p WHERE begin_ps != "
                         "(SELECT MIN(begin_ps) FROM accel_rows r WHERE r.phase_id = p.id)"),
              0);
}

// The DDR2 side against report.json's whole-run DDR2 counters.
void expect_ddr2_agrees(const recording_db& db, const json& report) {
    const json& d = report.at("ddr2").at("whole_run");
    const std::string ddr2 = " FROM transactions t JOIN regions g ON t.region = g.id WHERE g.name = 'ddr2'";
    EXPECT_EQ(db.integer("SELECT SUM(length)" + ddr2 + " AND command = 'read'"), d.at("bytes_read").get<int64_t>());
    EXPECT_EQ(db.integer("SELECT SUM(length)" + ddr2 + " AND command = 'write'"), d.at("bytes_written").get<int64_t>());
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM ddr2_transfers"),
              d.at("reads").get<int64_t>() + d.at("writes").get<int64_t>());
    EXPECT_EQ(db.integer("SELECT SUM(count) FROM ddr2_commands WHERE command = 'REF'"),
              d.at("refreshes").get<int64_t>());
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM ddr2_commands WHERE command = 'ACT'"), d.at("activates").get<int64_t>());
    // A refresh closes every bank with one PRECHARGE ALL.
    EXPECT_EQ(db.integer("SELECT SUM(count) FROM ddr2_commands WHERE command IN ('PRE', 'REF')"),
              d.at("precharges").get<int64_t>());
    for (const char* c : {"bursts", "row_hits", "row_misses", "row_empty", "activates"})
        EXPECT_EQ(db.integer(std::string("SELECT SUM(") + c + ") FROM ddr2_transfers"), d.at(c).get<int64_t>()) << c;
    // Refreshes fall due whether or not anyone transfers: those the transfers ran, and those of
    // the run's idle end after the last one (from its last data on), up to the run's end.
    EXPECT_EQ(db.integer("SELECT SUM(refreshes) FROM ddr2_transfers") +
                  db.integer("SELECT COALESCE(SUM(count), 0) FROM ddr2_commands WHERE command = 'REF' AND "
                             "time_ps >= (SELECT MAX(done_ps) FROM ddr2_transfers)"),
              d.at("refreshes").get<int64_t>());
    const int64_t end_ps = db.integer("SELECT value FROM run_info WHERE key = 'end_ps'");
    const int64_t last_ref_ps =
        db.integer("SELECT MAX(time_ps + (count - 1) * interval_ps) FROM ddr2_commands WHERE command = 'REF'");
    // (Issued tRP + 1 clocks after it fell due, so the last may be a few clocks past the end.)
    EXPECT_LT(last_ref_ps, end_ps + 1000000);
    EXPECT_GT(last_ref_ps, end_ps - 7800000 - 1000000) << "a refresh is due every 7.8 us (tREFI), to the end";
    for (const char* c : {"queue", "turnaround", "row", "refresh", "pacing", "data", "latency"})
        EXPECT_EQ(db.integer(std::string("SELECT SUM(") + c + "_clocks) FROM ddr2_transfers"),
                  d.at(std::string(c) + "_clocks").get<int64_t>())
            << c;
    // Every DDR2 transfer came through a bus transaction to the DDR2's region.
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM ddr2_transfers x JOIN transactions t ON x.transaction_id = t.id "
                         "JOIN regions g ON t.region = g.id WHERE g.name = 'ddr2' AND x.length = t.length"),
              db.integer("SELECT COUNT(*) FROM ddr2_transfers"));
    // The windows hold the bytes the DDR2 moved (spread over them, so summed as reals).
    EXPECT_NEAR(db.value("SELECT SUM(ddr2_read_bytes) FROM windows"), d.at("bytes_read").get<double>(), 1.0);
    EXPECT_NEAR(db.value("SELECT SUM(ddr2_write_bytes) FROM windows"), d.at("bytes_written").get<double>(), 1.0);
}

// A run with `args` recorded into `file` and one without: the same report, and the recording
// agrees with it (rows against phases, DDR2 side against the DDR2's counters). Returns the report.
json recorded_run(const std::string& name, const std::string& args, const fs::path& file) {
    const json recorded = run_vp(name + "_recorded", args + " --record " + file.string());
    EXPECT_EQ(recorded, run_vp(name + "_plain", args));
    recording_db db(file);
    expect_rows_add_up(db, recorded);
    expect_ddr2_agrees(db, recorded);
    return recorded;
}

TEST(recording, shared_run_agrees_with_the_report_and_changes_no_figure) {
    const fs::path file = scratch("shared.db");
    const json recorded = recorded_run("shared", "--frames 2", file);
    recording_db db(file);
    // The run's facts.
    EXPECT_EQ(db.integer("SELECT value FROM run_info WHERE key = 'clock_ps'"), 10000);
    EXPECT_EQ(db.integer("SELECT value FROM run_info WHERE key = 'frames_done'"), 2);
    EXPECT_EQ(db.rows("SELECT value FROM run_info WHERE key = 'version'").at(0).at(0),
              recorded.at("provenance").at("version").get<std::string>());
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM config"), int64_t(recorded.at("config").size()));
    EXPECT_EQ(db.rows("SELECT value FROM config WHERE name = 'accel.arch'").at(0).at(0), "\"shared\"");
    // Initiators and steps by name; six accelerator interrupts a frame.
    EXPECT_EQ(db.integer("SELECT COUNT(DISTINCT initiator) FROM transactions"), 4);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM transactions t JOIN initiators i ON t.initiator = i.id "
                         "WHERE i.name = 'harris_accel'"),
              db.integer("SELECT SUM(transactions) FROM phases"));
    for (const char* s : {"bring-up", "capture", "SOGP left", "NMS right", "coordinates left", "present right"})
        EXPECT_GT(db.integer(std::string("SELECT COUNT(*) FROM steps WHERE name = '") + s + "'"), 0) << s;
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM interrupts WHERE line = 'irq_accel' AND level = 1"), 12);
    // Steps nest inside their parents.
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM steps c JOIN steps p ON c.parent = p.id "
                         "WHERE c.begin_ps < p.begin_ps OR c.end_ps > p.end_ps"),
              0);
    // A module is busy at most the whole window, and SOGP's busy time over the windows is its pixels.
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM windows WHERE sogp_occupancy > 1.000001 OR ddr2_utilisation > 1.000001"),
              0);
    EXPECT_NEAR(db.value("SELECT SUM(sogp_occupancy * (end_ps - begin_ps)) FROM windows") / 10000.0,
                db.value("SELECT SUM(pixels) FROM phases WHERE phase = 'sogp'"), 1.0);
}

// The shortest windows allowed (0.1 us, shorter than a transfer): each window's DDR2 data time
// is at most the window (the data is counted where the bus carried it, not spread from the
// first command), and the windows' data time adds up to the DDR2's data clocks.
TEST(recording, the_shortest_windows_hold_no_more_ddr2_data_than_they_last) {
    const fs::path file = scratch("short_windows.db");
    const json recorded = recorded_run("short_windows", "--frames 1 --set record.window_us=0.1", file);
    recording_db db(file);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM windows WHERE ddr2_utilisation > 1.000001"), 0);
    EXPECT_GT(db.integer("SELECT COUNT(*) FROM windows WHERE ddr2_utilisation > 0.999999"), 0) << "a busy bus shows";
    const double tck = db.value("SELECT value FROM run_info WHERE key = 'memory_clock_ps'");
    EXPECT_NEAR(db.value("SELECT SUM(ddr2_utilisation * (end_ps - begin_ps)) FROM windows") / tck,
                recorded.at("ddr2").at("whole_run").at("data_clocks").get<double>(), 1.0);
}

TEST(recording, dedicated_run_at_another_clock_agrees_with_the_report) {
    const fs::path file = scratch("dedicated.db");
    const std::string args = "--frames 1 --arch dedicated --clock-mhz 125 --set record.window_us=50";
    recorded_run("dedicated", args, file);
    recording_db db(file);
    EXPECT_EQ(db.integer("SELECT value FROM run_info WHERE key = 'clock_ps'"), 8000);
    EXPECT_EQ(db.integer("SELECT value FROM run_info WHERE key = 'window_ps'"), 50000000);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM windows WHERE end_ps - begin_ps != 50000000"), 0);
    // All three modules at once: as busy as each other in every window.
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM windows WHERE sogp_occupancy != cm_occupancy OR "
                         "cm_occupancy != nms_occupancy"),
              0);
}

// The pipelined firmware: frame n + 1's capture runs during frame n's phases, so the rows,
// the DDR2's transfers and the interrupts of frames interleave in the recording. Two
// pictures with different corners, so that a frame's phases put under another frame show.
TEST(recording, pipelined_run_agrees_with_the_report_and_changes_no_figure) {
    const fs::path file = scratch("overlap.db");
    const std::string data = "/usr/share/doc/opencv-doc/examples/data/";
    const std::string args =
        "--frames 3 --set fw.pipeline=overlap --left " + data + "left01.jpg --right " + data + "right02.jpg";
    recorded_run("overlap", args, file);
    recording_db db(file);
    EXPECT_EQ(db.integer("SELECT value FROM run_info WHERE key = 'frames_done'"), 3);
    EXPECT_EQ(db.rows("SELECT value FROM config WHERE name = 'fw.pipeline'").at(0).at(0), "\"overlap\"");
    // Six accelerator interrupts a frame, whatever runs beside them.
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM interrupts WHERE line = 'irq_accel' AND level = 1"), 18);
    // Captures overlap phases: some DDR2 write of the CMOD falls inside an accelerator phase.
    EXPECT_GT(db.integer("SELECT COUNT(*) FROM transactions t JOIN initiators i ON t.initiator = i.id "
                         "JOIN phases p ON t.begin_ps > p.begin_ps AND t.begin_ps < p.end_ps "
                         "WHERE i.name = 'cmod' AND t.command = 'write'"),
              0);
    EXPECT_EQ(db.integer("SELECT COUNT(*) FROM steps c JOIN steps p ON c.parent = p.id "
                         "WHERE c.begin_ps < p.begin_ps OR c.end_ps > p.end_ps"),
              0);
    // The work the firmware hands the CMOD and the display, steps of their own with their
    // frame: a capture, two copies and two presents a frame.
    for (int f = 0; f < 3; ++f) {
        const std::string of = " FROM steps WHERE parent IS NULL AND frame = " + std::to_string(f);
        EXPECT_EQ(db.integer("SELECT COUNT(*)" + of + " AND name = 'capture'"), 1) << f;
        EXPECT_EQ(db.integer("SELECT COUNT(*)" + of + " AND name IN ('blit left', 'blit right')"), 2) << f;
        EXPECT_EQ(db.integer("SELECT COUNT(*)" + of + " AND name IN ('present left', 'present right')"), 2) << f;
    }
    // Frame n + 1's capture runs during frame n's phases.
    EXPECT_GT(db.integer("SELECT COUNT(*) FROM steps c JOIN phases p ON p.frame = c.frame - 1 "
                         "WHERE c.name = 'capture' AND c.begin_ps < p.begin_ps AND c.end_ps > p.end_ps"),
              0);
}

// The stereo matcher is observable like the accelerator, in both firmware modes: a row of
// stereo_runs a frame, a slice a run on its own timeline track, a stereo_busy signal in the VCD,
// each agreeing with report.json's "stereo", and none of them changes a figure.
TEST(recording, the_stereo_matcher_s_runs_are_recorded_on_the_timeline_and_in_the_vcd) {
    const std::string data = "/usr/share/doc/opencv-doc/examples/data/";
    for (const char* mode : {"sequential", "overlap"}) {
        SCOPED_TRACE(mode);
        const std::string name = std::string("stereo_") + mode;
        const fs::path file = scratch(name + ".db"), timeline = scratch(name + ".json"), vcd = scratch(name + ".vcd");
        const std::string args = std::string("--frames 2 --set stereo.enable=true --set fw.pipeline=") + mode +
                                 " --left " + data + "aloeL.jpg --right " + data + "aloeR.jpg";
        const json report =
            recorded_run(name, args + " --timeline " + timeline.string() + " --trace " + vcd.string(), file);
        const json& stereo = report.at("stereo");
        recording_db db(file);
        EXPECT_EQ(db.integer("SELECT COUNT(*) FROM stereo_runs"), 2);
        EXPECT_EQ(db.integer("SELECT COUNT(DISTINCT frame) FROM stereo_runs"), 2);
        EXPECT_EQ(db.value("SELECT AVG(clocks) FROM stereo_runs"), stereo.at("cycles").get<double>());
        EXPECT_EQ(db.integer("SELECT SUM(matches_found) FROM stereo_runs"),
                  stereo.at("matches_found").at("total").get<int64_t>());
        EXPECT_EQ(db.integer("SELECT COUNT(*) FROM stereo_runs WHERE end_ps - begin_ps != clocks * 10000"), 0);
        EXPECT_EQ(db.integer("SELECT SUM(bytes_read) FROM stereo_runs"),
                  report.at("system").at("ddr2_use").at("stereo_matcher").at("bytes").get<int64_t>());
        // The timeline: its own track, a slice a run of the run's clocks (in us at 100 MHz).
        const json events = json::parse(slurp(timeline)).at("traceEvents");
        int64_t track = -1;
        for (const auto& e : events)
            if (e.value("ph", "") == "M" && e.at("args").value("name", "") == "stereo matcher: runs")
                track = e.at("tid").get<int64_t>();
        ASSERT_GE(track, 0);
        std::vector<double> slices;
        for (const auto& e : events)
            if (e.value("ph", "") == "X" && e.value("tid", int64_t(-1)) == track) {
                EXPECT_EQ(e.at("name"), "stereo matching");
                EXPECT_NEAR(e.at("dur").get<double>(), e.at("args").at("clocks").get<double>() / 100.0, 1e-6);
                slices.push_back(e.at("dur").get<double>());
            }
        EXPECT_EQ(slices.size(), 2u);
        // The VCD: stereo_busy rises once a frame ("$var wire 1 <id> stereo_busy $end", then "1<id>").
        std::istringstream lines(slurp(vcd));
        std::string line, id;
        std::size_t rises = 0;
        while (std::getline(lines, line)) {
            std::istringstream words(line);
            std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
            if (w.size() >= 5 && w[0] == "$var" && w[4] == "stereo_busy") id = w[3];
            if (!id.empty() && line == "1" + id) ++rises;
        }
        EXPECT_FALSE(id.empty());
        EXPECT_EQ(rises, 2u);
    }
}

TEST(recording, a_file_that_cannot_be_written_is_refused_before_the_run) {
    for (const fs::path& bad : {scratch("no-such-folder") / "r.db", scratch("a-folder")}) {
        fs::create_directories(scratch("a-folder"));
        const fs::path out = scratch("refused");
        fs::remove_all(out);
        const auto r =
            run_command(std::string(HARRIS_VP) + " --quiet --out " + out.string() + " --record " + bad.string());
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_NE(r.err.find("--record " + bad.string() + ": "), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(out)) << "nothing is written before the run";
    }
}

// harris-vp with `args` under a file-size limit of `blocks` (the shell's ulimit: 512-byte blocks
// in POSIX sh, Debian's dash), the signal the limit sends ignored, so that a write past it fails
// with EFBIG as a write to a full disk fails.
hvp::testing::process_result run_with_file_limit(unsigned blocks, const std::string& args) {
    return run_command("trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; " + std::string(HARRIS_VP) + " " +
                       args);
}

TEST(recording, a_disk_that_fills_during_the_run_stops_it_with_one_line_keeping_the_frames_done) {
    // The recording grows some 3.7 MB a stereo frame: a 4 MB file-size limit stops the database
    // in the first frames. The run then ends with one line naming the file and why, status 1,
    // and the frames finished before it kept, with report.json saying how many.
    const fs::path out = scratch("full_disk"), db = scratch("full_disk.db");
    fs::remove_all(out);
    fs::remove(db);
    const auto r = run_with_file_limit(8192, "--quiet --frames 8 --out " + out.string() + " --record " + db.string());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("harris-vp: --record " + db.string() + ": SQLite: ", 0), 0u) << r.err;
    const json report = json::parse(slurp(out / "report.json"));
    const uint64_t done = report.at("frames_completed").get<uint64_t>();
    EXPECT_GE(done, 1u);
    EXPECT_LT(done, 8u);
    EXPECT_NE(r.err.find("(stopped after " + std::to_string(done) + " of 8 frame(s)"), std::string::npos) << r.err;
    for (uint64_t f = 0; f < done; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "frame%04llu", static_cast<unsigned long long>(f));
        EXPECT_TRUE(fs::exists(out / name / "left.png")) << name;
    }
    fs::remove(db);
}

TEST(trace, a_trace_cut_short_by_a_full_disk_is_reported_not_kept_silently) {
    // SystemC writes the VCD and reports no failed write: with a 1 MB file-size limit the trace
    // stops in the second frame, and the run says so (status 1) instead of ending as a clean one.
    const fs::path out = scratch("full_trace"), vcd = scratch("full_trace.vcd");
    fs::remove_all(out);
    fs::remove(vcd);
    const auto r = run_with_file_limit(2048, "--quiet --frames 4 --out " + out.string() + " --trace " + vcd.string());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(
        r.err.rfind("harris-vp: --trace " + vcd.string() +
                        ": writing failed (File too large): the trace is incomplete (stopped after 4 of 4 frame(s)",
                    0),
        0u)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    // The same run with room for the trace is clean.
    fs::remove_all(out);
    const auto ok =
        run_command(std::string(HARRIS_VP) + " --quiet --frames 4 --out " + out.string() + " --trace " + vcd.string());
    EXPECT_EQ(ok.status, 0) << ok.err;
    EXPECT_GT(fs::file_size(vcd), uint64_t(1) << 20);
    fs::remove(vcd);
}

}  // namespace
