// harris-vp --timeline: the Chrome trace-event JSON that Perfetto opens. The file
// must load, every event must carry what the format asks of its kind, the slices of a
// track must nest, each frame's flow must run from its capture to its present, the
// accelerator's slices must last exactly the clocks report.json gives, and writing
// the timeline must not change report.json.
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using hvp::testing::run_command;
using hvp::testing::scratch;
using hvp::testing::slurp;
using nlohmann::json;

namespace {

struct run {
    json report, timeline;
    uint64_t timeline_bytes = 0;
};

run run_vp(const std::string& name, const std::string& args, bool with_timeline) {
    const fs::path out = scratch(name), file = scratch(name + ".json");
    fs::remove_all(out);
    fs::remove(file);
    const std::string cmd = std::string(HARRIS_VP) + " --quiet --save-frames none --out " + out.string() + " " + args +
                            (with_timeline ? " --timeline " + file.string() : "");
    const auto r = run_command(cmd);
    EXPECT_EQ(r.status, 0) << cmd << "\n" << r.err;
    run v;
    v.report = json::parse(slurp(out / "report.json"));
    if (with_timeline) {
        v.timeline_bytes = fs::file_size(file);
        v.timeline = json::parse(slurp(file));
    }
    return v;
}

// Simulated time in picoseconds: the file gives microseconds with six decimals.
uint64_t ps(const json& us) { return uint64_t(std::llround(us.get<double>() * 1e6)); }

const json& events(const run& v) { return v.timeline.at("traceEvents"); }

std::vector<json> of_kind(const run& v, const std::string& ph) {
    std::vector<json> r;
    for (const auto& e : events(v))
        if (e.at("ph") == ph) r.push_back(e);
    return r;
}

void expect_well_formed(const run& v) {
    ASSERT_TRUE(v.timeline.is_object());
    EXPECT_EQ(v.timeline.at("displayTimeUnit"), "ns");
    for (const auto& e : events(v)) {
        ASSERT_TRUE(e.contains("ph") && e.contains("pid") && e.contains("name")) << e.dump();
        const std::string ph = e.at("ph");
        ASSERT_TRUE(std::string("XCisftM").find(ph) != std::string::npos) << e.dump();
        if (ph != "M") {
            EXPECT_TRUE(e.contains("ts") && e.at("ts").is_number()) << e.dump();
        }
        if (ph == "X") {
            EXPECT_TRUE(e.contains("dur") && e.at("dur").get<double>() >= 0) << e.dump();
        }
        if (ph == "X" || ph == "i" || ph == "M") {
            EXPECT_TRUE(ph == "M" || e.contains("tid")) << e.dump();
        }
        if (ph == "C") {
            EXPECT_TRUE(e.contains("args") && e.at("args").is_object() && !e.at("args").empty());
        }
        if (ph == "s" || ph == "t" || ph == "f") {
            EXPECT_TRUE(e.contains("id") && e.contains("tid")) << e.dump();
        }
        if (ph == "M") {
            EXPECT_TRUE(e.contains("args")) << e.dump();
        }
    }
}

// Slices of one track, sorted by start (the longer first at a tie), each inside the
// innermost slice still open when it starts.
void expect_nested(const run& v) {
    std::map<int, std::vector<std::pair<uint64_t, uint64_t>>> by_track;
    for (const auto& e : of_kind(v, "X")) by_track[e.at("tid")].push_back({ps(e.at("ts")), ps(e.at("dur"))});
    EXPECT_GE(by_track.size(), 4u) << "firmware, accelerator, CMOD and display tracks";
    for (auto& [tid, slices] : by_track) {
        std::sort(slices.begin(), slices.end(), [](const auto& a, const auto& b) {
            return a.first != b.first ? a.first < b.first : a.second > b.second;
        });
        std::vector<uint64_t> ends;  // of the open slices, innermost last
        for (const auto& [start, dur] : slices) {
            while (!ends.empty() && ends.back() <= start) ends.pop_back();
            if (!ends.empty()) {
                EXPECT_LE(start + dur, ends.back())
                    << "track " << tid << ": slice at " << start << " ps overlaps its parent";
            }
            ends.push_back(start + dur);
        }
    }
}

// Every flow starts once, ends once, and has a step on each of the frame's phases.
void expect_flows(const run& v, size_t frames, size_t phases_per_frame) {
    std::map<uint64_t, std::string> kinds;
    std::map<uint64_t, std::vector<std::pair<uint64_t, char>>> points;  // by flow: time, kind
    for (const auto& e : events(v)) {
        const std::string ph = e.at("ph");
        if (ph == "s" || ph == "t" || ph == "f") {
            kinds[e.at("id")] += ph;
            points[e.at("id")].push_back({ps(e.at("ts")), ph[0]});
        }
    }
    // In time, a flow runs from its capture through its phases to its present.
    for (auto& [id, p] : points) {
        std::sort(p.begin(), p.end());
        EXPECT_EQ(p.front().second, 's') << "flow " << id;
        EXPECT_EQ(p.back().second, 'f') << "flow " << id;
    }
    EXPECT_EQ(kinds.size(), frames);
    for (const auto& [id, k] : kinds) {
        EXPECT_EQ(std::count(k.begin(), k.end(), 's'), 1) << "flow " << id;
        EXPECT_EQ(std::count(k.begin(), k.end(), 'f'), 1) << "flow " << id;
        EXPECT_EQ(std::count(k.begin(), k.end(), 't'), long(phases_per_frame)) << "flow " << id;
    }
}

// The accelerator's slices, in clocks, summed per frame and phase as report.json's
// per_frame phases are.
void expect_phase_clocks(const run& v) {
    const uint64_t period_ps = uint64_t(std::llround(1e6 / v.report.at("clock_mhz").get<double>()));
    std::map<std::pair<uint64_t, std::string>, uint64_t> clocks;
    size_t slices = 0;
    for (const auto& e : of_kind(v, "X")) {
        if (e.at("tid") != 2) continue;
        ++slices;
        const std::string name = e.at("name");
        const std::string phase = name.substr(0, name.find(' '));
        const std::string key = phase == "SOGP" ? "sogp" : phase == "CM" ? "cm" : phase == "NMS" ? "nms" : "all";
        const uint64_t d = ps(e.at("dur"));
        EXPECT_EQ(d % period_ps, 0u) << name << ": not a whole number of clocks";
        EXPECT_EQ(d / period_ps, e.at("args").at("clocks").get<uint64_t>()) << name;
        clocks[{e.at("args").at("frame").get<uint64_t>(), key}] += d / period_ps;
    }
    size_t compared = 0;
    for (const auto& f : v.report.at("per_frame"))
        for (const auto& [key, p] : f.at("phases").items()) {
            EXPECT_EQ(clocks[std::make_pair(f.at("frame").get<uint64_t>(), key)], p.at("cycles").get<uint64_t>())
                << "frame " << f.at("frame") << " " << key;
            ++compared;
        }
    EXPECT_GT(compared, 0u);
    EXPECT_GT(slices, 0u);
}

// The CMOD's captures and copies and the display's presents on their tracks: one capture,
// two copies and two presents a frame, named by frame and image.
void expect_device_work(const run& v, unsigned frames) {
    std::multiset<std::string> captures, copies, presents;
    for (const auto& e : of_kind(v, "X")) {
        const std::string name = e.at("name");
        if (e.at("tid") == 3) captures.insert(name);
        if (e.at("tid") == 7) copies.insert(name);
        if (e.at("tid") == 4) presents.insert(name);
    }
    std::multiset<std::string> want_captures, want_copies, want_presents;
    for (unsigned f = 0; f < frames; ++f) {
        const std::string n = " frame " + std::to_string(f);
        want_captures.insert("capture" + n);
        for (const char* side : {"left", "right"}) {
            want_copies.insert(std::string("blit ") + side + n);
            want_presents.insert(std::string("present ") + side + n);
        }
    }
    EXPECT_EQ(captures, want_captures);
    EXPECT_EQ(copies, want_copies);
    EXPECT_EQ(presents, want_presents);
}

json without_wall_time(json r) {
    r.erase("wall_seconds");
    return r;
}

TEST(timeline, shared_run_loads_nests_flows_and_keeps_the_report) {
    const run plain = run_vp("plain", "--frames 2", false), traced = run_vp("traced", "--frames 2", true);
    expect_well_formed(traced);
    expect_nested(traced);
    expect_flows(traced, 2, 6);  // SOGP, CM and NMS on both images
    expect_phase_clocks(traced);
    EXPECT_EQ(without_wall_time(traced.report), without_wall_time(plain.report));

    // The firmware's steps, the tracks' names and the interrupts the run waits on.
    std::set<std::string> steps, tracks, irqs;
    for (const auto& e : of_kind(traced, "X"))
        if (e.at("tid") == 1) steps.insert(e.at("name"));
    for (const auto& e : of_kind(traced, "M"))
        if (e.at("name") == "thread_name") tracks.insert(e.at("args").at("name"));
    for (const auto& e : of_kind(traced, "i")) irqs.insert(e.at("name"));
    for (const char* s : {"bring-up", "frame 0", "frame 1", "capture", "SOGP left", "CM right", "NMS left",
                          "coordinates right", "blit left", "marks right", "present right"})
        EXPECT_TRUE(steps.count(s)) << s;
    EXPECT_EQ(tracks,
              (std::set<std::string>{"controller: firmware steps", "Harris accelerator: phases", "CMOD: captures",
                                     "CMOD: frame-buffer copies", "display: presents", "interrupt lines"}));
    expect_device_work(traced, 2);
    for (const char* i : {"irq_accel", "irq_cmod", "irq_display", "irq_sccb_left", "irq_i2c_dvi"})
        EXPECT_TRUE(irqs.count(i)) << i;
    // Six accelerator interrupts a frame: one per phase.
    EXPECT_EQ(std::count_if(events(traced).begin(), events(traced).end(),
                            [](const json& e) { return e.at("ph") == "i" && e.at("name") == "irq_accel"; }),
              12);
    std::set<std::string> counters;
    for (const auto& e : of_kind(traced, "C")) counters.insert(e.at("name"));
    EXPECT_EQ(counters, (std::set<std::string>{"DDR2 MB/s", "accelerator occupancy"}));
    // Well under the 50 MB a frame that keeps a timeline openable.
    EXPECT_LT(traced.timeline_bytes / 2, 1u << 20) << traced.timeline_bytes << " bytes for 2 frames";
}

TEST(timeline, dedicated_run_at_another_clock_has_exact_phase_clocks) {
    const std::string args = "--frames 1 --arch dedicated --clock-mhz 125";
    const run plain = run_vp("dplain", args, false), traced = run_vp("dtraced", args, true);
    expect_well_formed(traced);
    expect_nested(traced);
    expect_flows(traced, 1, 2);  // the one combined phase on each image
    expect_phase_clocks(traced);
    EXPECT_EQ(without_wall_time(traced.report), without_wall_time(plain.report));
}

// The pipelined firmware: frame n + 1's capture runs on the CMOD's track during frame n's
// phases and the display shows frame n - 1 meanwhile, so tracks are busy at once and flows
// cross. Two pictures with different corners, so that a phase under the wrong frame shows.
TEST(timeline, pipelined_run_nests_flows_and_keeps_the_report) {
    const std::string data = "/usr/share/doc/opencv-doc/examples/data/";
    const std::string args =
        "--frames 3 --set fw.pipeline=overlap --left " + data + "left01.jpg --right " + data + "right02.jpg";
    const run plain = run_vp("oplain", args, false), traced = run_vp("otraced", args, true);
    expect_well_formed(traced);
    expect_nested(traced);
    expect_flows(traced, 3, 6);
    expect_phase_clocks(traced);
    expect_device_work(traced, 3);
    EXPECT_EQ(without_wall_time(traced.report), without_wall_time(plain.report));
    EXPECT_EQ(std::count_if(events(traced).begin(), events(traced).end(),
                            [](const json& e) { return e.at("ph") == "i" && e.at("name") == "irq_accel"; }),
              18);
    // Some capture slice of the CMOD's track runs while an accelerator phase does.
    std::vector<std::pair<uint64_t, uint64_t>> phases, captures;
    for (const auto& e : of_kind(traced, "X")) {
        const std::pair<uint64_t, uint64_t> span{ps(e.at("ts")), ps(e.at("ts")) + ps(e.at("dur"))};
        if (e.at("tid") == 2) phases.push_back(span);
        if (e.at("tid") == 3 && e.at("name").get<std::string>().rfind("capture", 0) == 0) captures.push_back(span);
    }
    ASSERT_FALSE(captures.empty());
    EXPECT_TRUE(std::any_of(captures.begin(), captures.end(), [&](const auto& c) {
        return std::any_of(phases.begin(), phases.end(),
                           [&](const auto& p) { return c.first < p.second && p.first < c.second; });
    }));
}

// --timeline-rows: a slice per accelerator row on a track of its own, inside its phase,
// the rows of a phase adding up to its clocks but for its final writes.
TEST(timeline, rows_nest_in_their_phases_and_add_up_to_their_clocks) {
    const run traced = run_vp("rows", "--frames 1 --timeline-rows", true);
    expect_well_formed(traced);
    expect_nested(traced);
    expect_phase_clocks(traced);
    const uint64_t period_ps = 10000;
    std::map<std::string, uint64_t> row_clocks;  // by phase ("SOGP left")
    std::map<std::string, std::pair<uint64_t, uint64_t>> phase_span;
    size_t rows = 0;
    for (const auto& e : of_kind(traced, "X")) {
        const std::string name = e.at("name");
        if (e.at("tid") == 6) {
            ++rows;
            row_clocks[name.substr(0, name.find(" row "))] += ps(e.at("dur")) / period_ps;
            EXPECT_EQ(e.at("args").at("fill_wait").get<uint64_t>() + e.at("args").at("compute").get<uint64_t>() +
                          e.at("args").at("drain").get<uint64_t>() + e.at("args").at("stall").get<uint64_t>(),
                      ps(e.at("dur")) / period_ps)
                << name;
        }
    }
    size_t phases = 0;
    for (const auto& e : of_kind(traced, "X")) {
        if (e.at("tid") != 2) continue;
        ++phases;
        const json& a = e.at("args");
        EXPECT_EQ(row_clocks[e.at("name")] + a.at("final_writes").get<uint64_t>(), a.at("clocks").get<uint64_t>())
            << e.at("name");
        const uint64_t start = ps(e.at("ts")), end = start + ps(e.at("dur"));
        for (const auto& r : of_kind(traced, "X"))
            if (r.at("tid") == 6 &&
                r.at("name").get<std::string>().rfind(e.at("name").get<std::string>() + " row ", 0) == 0) {
                EXPECT_GE(ps(r.at("ts")), start);
                EXPECT_LE(ps(r.at("ts")) + ps(r.at("dur")), end);
            }
    }
    EXPECT_EQ(phases, 6u);
    EXPECT_EQ(rows, 2u * (476 + 476 + 474)) << "SOGP and CM output 476 rows an image, NMS 474";
    EXPECT_LT(traced.timeline_bytes, 2u << 20) << "a frame with rows stays far below 50 MB";
}

TEST(timeline, a_file_that_cannot_be_written_is_refused_before_the_run) {
    const fs::path out = scratch("refused");
    fs::remove_all(out);
    const auto r = run_command(std::string(HARRIS_VP) + " --quiet --out " + out.string() + " --timeline " +
                               (scratch("no-such-folder") / "t.json").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--timeline"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written before the run";
}

// --trace's signals beside the interrupt lines: the VCD declares them, and they change
// as the run goes (the accelerator busy once per phase, the CMOD capturing and blitting).
// "$var wire 1 aaaai accel_busy $end": each name's identifier code.
std::map<std::string, std::string> vcd_codes(const std::string& text) {
    std::map<std::string, std::string> code;
    for (size_t at = text.find("$var"); at != std::string::npos; at = text.find("$var", at + 1)) {
        std::istringstream line(text.substr(at, text.find("$end", at) - at));
        std::string var, kind, width, id, name;
        line >> var >> kind >> width >> id >> name;
        code[name] = id;
    }
    return code;
}

// Value changes of `name` to `value`: "1<id>" for a bit, "b10 <id>" for a vector.
size_t vcd_changes_to(const std::string& text, std::map<std::string, std::string>& code, const std::string& value,
                      const std::string& name) {
    const std::string scalar = "\n" + value + code[name] + "\n", vector = "\nb" + value + " " + code[name] + "\n";
    size_t n = 0;
    for (const std::string& pat : {scalar, vector})
        for (size_t at = text.find(pat); at != std::string::npos; at = text.find(pat, at + 1)) ++n;
    return n;
}

TEST(vcd, trace_has_the_accelerator_and_cmod_signals_and_keeps_the_report) {
    const fs::path vcd = scratch("signals.vcd");
    const run plain = run_vp("vplain", "--frames 2", false);
    const run traced = run_vp("vtraced", "--frames 2 --trace " + vcd.string(), false);
    EXPECT_EQ(without_wall_time(traced.report), without_wall_time(plain.report));
    const std::string text = slurp(vcd);
    std::map<std::string, std::string> code = vcd_codes(text);
    for (const char* n : {"irq_accel", "accel_busy", "accel_phase", "accel_image", "sogp_busy", "cm_busy", "nms_busy",
                          "cmod_state", "cmod_capturing", "cmod_blitting", "vsync_left", "vsync_right", "rows_left",
                          "rows_right", "ddr2_read_mb_s", "ddr2_write_mb_s", "ddr2_utilisation"})
        ASSERT_TRUE(code.count(n)) << n << " is not in the VCD";
    auto changes_to = [&](const std::string& value, const std::string& name) {
        return vcd_changes_to(text, code, value, name);
    };
    EXPECT_EQ(changes_to("1", "accel_busy"), 12u) << "six phases a frame";
    EXPECT_EQ(changes_to("1", "sogp_busy"), 4u) << "SOGP on both images of both frames";
    EXPECT_EQ(changes_to("1", "cmod_state"), 2u) << "a capture a frame";
    EXPECT_EQ(changes_to("10", "cmod_state"), 4u) << "two blits a frame";
    EXPECT_EQ(changes_to("1", "cmod_capturing"), 2u);
    EXPECT_EQ(changes_to("1", "cmod_blitting"), 4u);
    EXPECT_EQ(changes_to("10", "accel_phase"), 2u) << "NMS once a frame after CM";
    // Each camera: row by row from 1 to 480 in every frame it sends rows for (the two
    // captured at least), and VSYNC rises at every frame it sends and falls 4 lines later
    // (the dump's initial value is one 0 more; a run may end in a VSYNC).
    for (const std::string side : {"left", "right"}) {
        const size_t full = changes_to("111100000", "rows_" + side);
        EXPECT_GE(full, 2u) << side;
        EXPECT_EQ(changes_to("1", "rows_" + side), full) << side;
        const size_t rises = changes_to("1", "vsync_" + side), falls = changes_to("0", "vsync_" + side);
        EXPECT_GE(rises, full) << side;
        EXPECT_GE(falls, rises) << side;
        EXPECT_LE(falls, rises + 1) << side;
    }
    // The DDR2's bandwidth is a real that the processing drives above zero.
    size_t reals = 0;
    for (const char* n : {"ddr2_read_mb_s", "ddr2_write_mb_s"}) {
        const std::string tail = " " + code[n] + "\n";
        for (size_t at = text.find(tail); at != std::string::npos; at = text.find(tail, at + 1)) {
            const size_t line = text.rfind('\n', at) + 1;
            if (text[line] == 'r' && std::stod(text.substr(line + 1, at - line - 1)) > 100.0) ++reals;
        }
    }
    EXPECT_GT(reals, 100u) << "windows of 10 us over two frames' processing";
}

// The pipelined firmware copies frame n's images while frame n + 1 is captured: each has a
// signal of its own, and both show every capture and every copy.
TEST(vcd, pipelined_trace_shows_captures_and_copies_at_once) {
    const fs::path vcd = scratch("pipelined.vcd");
    const std::string data = "/usr/share/doc/opencv-doc/examples/data/";
    const std::string args =
        "--frames 3 --set fw.pipeline=overlap --left " + data + "left01.jpg --right " + data + "right02.jpg";
    const run plain = run_vp("pvplain", args, false);
    const run traced = run_vp("pvtraced", args + " --trace " + vcd.string(), false);
    EXPECT_EQ(without_wall_time(traced.report), without_wall_time(plain.report));
    const std::string text = slurp(vcd);
    auto code = vcd_codes(text);
    EXPECT_EQ(vcd_changes_to(text, code, "1", "cmod_capturing"), 3u) << "a capture a frame";
    EXPECT_EQ(vcd_changes_to(text, code, "1", "cmod_blitting"), 6u) << "two copies a frame";
    EXPECT_EQ(vcd_changes_to(text, code, "10", "cmod_state"), 6u) << "a copy shows before a capture";
    // Some time step where a copy begins while a capture runs: cmod_blitting rises with
    // cmod_capturing high.
    const std::string cap = code["cmod_capturing"], blit = code["cmod_blitting"];
    bool capturing = false, both = false;
    std::istringstream lines(text.substr(text.find("$enddefinitions")));
    for (std::string l; std::getline(lines, l);) {
        if (l == "1" + cap) capturing = true;
        if (l == "0" + cap) capturing = false;
        if (l == "1" + blit && capturing) both = true;
    }
    EXPECT_TRUE(both);
}

}  // namespace
