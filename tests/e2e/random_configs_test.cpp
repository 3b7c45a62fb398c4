// Seeded random configurations of the board: a few of the parameters --list-params lists at
// a time, each at its lowest, its highest, its default or a value between (on its steps),
// both firmware modes, both architectures and the stereo matcher among them. A timing or
// structure parameter may move clocks, never what the accelerator computes, so every run
// of two frames must either finish with the corners the same inputs give at the defaults
// (and with report.json's DDR2 use by initiator adding up to the whole run's bytes), or be
// refused before it runs: exit 2 and one line naming a parameter. Each finished run's
// clocks and DDR2 counters must add up as report.json's breakdown and docs/memory.md say
// they do, and its system figures be in order. The seed is fixed, so a failure names a
// configuration that fails again.
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using hvp::testing::scratch;
using hvp::testing::slurp;
using nlohmann::json;

namespace {

const std::string data_dir = "/usr/share/doc/opencv-doc/examples/data/";

struct param {
    std::string name, type, fallback, range;
};

hvp::testing::process_result vp(const std::string& args) {
    return hvp::testing::run_command("SC_COPYRIGHT_MESSAGE=DISABLE " + std::string(HARRIS_VP) + " " + args);
}

std::vector<param> listed_params() {
    const auto r = vp("--list-params");
    EXPECT_EQ(r.status, 0);
    std::vector<param> ps;
    std::istringstream in(r.out);
    std::string line;
    std::getline(in, line);  // the heading
    while (std::getline(in, line)) {
        std::istringstream f(line);
        param p;
        if (f >> p.name >> p.type >> p.fallback >> p.range) ps.push_back(p);
    }
    return ps;
}

// What the corners depend on (the threshold, the image size, the coordinate BR's size),
// what a run cannot do without (the fitted devices), what ends a run on purpose (the
// firmware's timeouts, set long below) and what only --record reads are left at their
// defaults; so are the matcher's own knobs but for its switch, algorithm, cost and
// window, so that a relaxation of many candidates and sweeps does not take the suite's time.
bool varied(const std::string& name) {
    static const std::set<std::string> fixed = {"fw.threshold",
                                                "sensor.resolution",
                                                "accel.coord_capacity",
                                                "board.fitted.left_sensor",
                                                "board.fitted.right_sensor",
                                                "board.fitted.dvi_encoder",
                                                "fw.phase_timeout_us",
                                                "fw.capture_timeout_us",
                                                "fw.stereo_timeout_us",
                                                "record.window_us"};
    static const std::set<std::string> stereo = {"stereo.enable", "stereo.algorithm", "stereo.cost", "stereo.window"};
    if (fixed.count(name)) return false;
    return name.rfind("stereo.", 0) != 0 || stereo.count(name);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string part; std::getline(in, part, sep);) out.push_back(part);
    return out;
}

// One value of the parameter's range: its ends, its default, or one between on its steps.
std::string pick(const param& p, std::mt19937& rng) {
    auto one_of = [&](const std::vector<std::string>& vs) {
        return vs[std::uniform_int_distribution<size_t>(0, vs.size() - 1)(rng)];
    };
    if (p.type == "bool") return one_of({"true", "false"});
    if (p.type == "choice" || p.range.find('|') != std::string::npos) return one_of(split(p.range, '|'));
    const auto dots = p.range.find("..");
    const std::string low = p.range.substr(0, dots), high = p.range.substr(dots + 2);
    if (p.type == "real") {
        const double lo = std::stod(low), hi = std::stod(high);
        const double v = std::uniform_real_distribution<double>(lo, hi)(rng);
        return one_of({low, high, p.fallback, std::to_string(int64_t(v)) + "." + std::to_string(int64_t(v * 10) % 10)});
    }
    // "lo..hi" or stepped "first,second..hi" (the steps start at `second`).
    const auto comma = low.find(',');
    const uint64_t first = std::stoull(low.substr(0, comma)), hi = std::stoull(high);
    const uint64_t from = comma == std::string::npos ? first : std::stoull(low.substr(comma + 1));
    const uint64_t step = comma == std::string::npos ? 1 : from - first;
    const uint64_t between = from + step * std::uniform_int_distribution<uint64_t>(0, (hi - from) / step)(rng);
    return one_of({std::to_string(first), high, p.fallback, std::to_string(between)});
}

std::string corners_of(const fs::path& out, unsigned frames) {
    std::string all;
    for (unsigned f = 0; f < frames; ++f)
        for (const char* side : {"corners_left.csv", "corners_right.csv"})
            all += slurp(out / ("frame000" + std::to_string(f)) / side);
    return all;
}

TEST(random_configs, timing_and_structure_never_change_the_corners_and_refusals_are_one_line) {
    const std::vector<param> params = listed_params();
    std::vector<param> pool;
    for (const auto& p : params)
        if (varied(p.name)) pool.push_back(p);
    ASSERT_GT(pool.size(), 30u) << "--list-params lists fewer parameters than the board has";

    const bool pictures = fs::exists(data_dir + "left01.jpg") && fs::exists(data_dir + "right02.jpg");
    std::vector<std::string> inputs = {""};  // the built-in scene
    if (pictures) {
        inputs.push_back("--left " + data_dir + "left01.jpg --right " + data_dir + "right01.jpg");
        inputs.push_back("--left " + data_dir + "right02.jpg --right " + data_dir + "left05.jpg");  // swapped sides
    }
    // Long enough for the slowest sensor clock (3 frames of 2.6 s at XCLK 10 MHz and CLKRC 63)
    // and the slowest memory settings: a timeout is a firmware's choice, not the board's.
    const std::string common =
        " --quiet --save-frames none --frames 2 --set fw.capture_timeout_us=10000000"
        " --set fw.phase_timeout_us=10000000 --set fw.stereo_timeout_us=10000000 ";
    std::map<std::string, std::string> at_defaults;
    for (const auto& in : inputs) {
        const fs::path out = scratch("defaults");
        fs::remove_all(out);
        const auto r = vp(in + common + "--out " + out.string());
        ASSERT_EQ(r.status, 0) << in << "\n" << r.err;
        at_defaults[in] = corners_of(out, 2);
        ASSERT_GT(std::count(at_defaults[in].begin(), at_defaults[in].end(), '\n'), 40) << in;  // corners to compare
    }

    std::mt19937 rng(2026);
    unsigned finished = 0, refused = 0;
    for (int run = 0; run < 60; ++run) {
        std::vector<param> chosen = pool;
        std::shuffle(chosen.begin(), chosen.end(), rng);
        chosen.resize(std::uniform_int_distribution<size_t>(2, 7)(rng));
        // The four modes in turn (firmware, architecture), the matcher on wherever one of its
        // knobs was drawn; the drawn values come after, so a drawn mode or switch wins.
        std::string sets = std::string("--set fw.pipeline=") + (run % 2 ? "overlap" : "sequential") +
                           " --set accel.arch=" + (run / 2 % 2 ? "dedicated" : "shared") + " ";
        for (const auto& p : chosen)
            if (p.name.rfind("stereo.", 0) == 0) sets += "--set stereo.enable=true ";
        for (const auto& p : chosen) sets += "--set " + p.name + "=" + pick(p, rng) + " ";
        const std::string& in = inputs[std::uniform_int_distribution<size_t>(0, inputs.size() - 1)(rng)];
        const fs::path out = scratch("run");
        fs::remove_all(out);
        const std::string args = in + common + sets + "--out " + out.string();
        const auto r = vp(args);
        if (r.status == 2) {
            ++refused;
            EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
            EXPECT_NE(r.err.find('='), std::string::npos) << "names no parameter: " << r.err;
            EXPECT_FALSE(fs::exists(out / "report.json")) << args;
            continue;
        }
        ASSERT_EQ(r.status, 0) << args << "\n" << r.err;
        ++finished;
        EXPECT_EQ(corners_of(out, 2), at_defaults[in]) << args;
        const json j = json::parse(slurp(out / "report.json"));
        uint64_t used = 0;
        for (const auto& [who, u] : j["system"]["ddr2_use"].items())
            if (u.is_object() && u.contains("bytes")) used += u["bytes"].get<uint64_t>();
        const auto& whole = j["ddr2"]["whole_run"];
        EXPECT_EQ(double(used), whole["bytes_read"].get<double>() + whole["bytes_written"].get<double>()) << args;
        // The DDR2's counters as docs/memory.md defines them: each burst a row hit, miss or
        // empty bank; an activate for each miss and empty bank; BL/2 data clocks a burst.
        const uint64_t bursts = whole["bursts"], hits = whole["row_hits"], misses = whole["row_misses"],
                       empty = whole["row_empty"];
        EXPECT_EQ(bursts, hits + misses + empty) << args;
        EXPECT_EQ(whole["activates"].get<uint64_t>(), misses + empty) << args;
        EXPECT_EQ(whole["data_clocks"].get<uint64_t>(),
                  bursts * j["config"]["mig.burst_length"]["value"].get<uint64_t>() / 2)
            << args;
        EXPECT_EQ(j["frames_completed"], 2) << args;
        // Every phase's clocks split by mechanism add up to them, and the frame is its
        // phases (one after another, or all at once in the dedicated architecture) and the
        // controller's clocks between them.
        const auto& phases = j["phases"];
        double phase_sum = 0;
        for (const auto& [name, b] : j["breakdown"].items()) {
            if (!b.is_object()) continue;
            double parts = 0;
            for (const auto& [part, clocks] : b.items())
                if (clocks.is_number()) parts += clocks.get<double>();
            const double cycles = phases.at(name)["cycles"].get<double>();
            EXPECT_DOUBLE_EQ(parts, cycles) << name << ": " << args;
            const double occupancy = phases.at(name)["occupancy_active"].get<double>();
            EXPECT_TRUE(occupancy > 0 && occupancy <= 1) << name << " " << occupancy << ": " << args;
            phase_sum = j["arch"] == "dedicated" ? cycles : phase_sum + cycles;
        }
        // The board as a system: frames captured one after the other, each one's corners
        // before its display, and each latency's min, mean and max in order.
        const auto& sys = j["system"];
        EXPECT_GT(sys["fps"].get<double>(), 0) << args;
        double captured = -1;
        for (const auto& f : sys["per_frame"]) {
            EXPECT_GT(f["captured_ms"].get<double>(), captured) << args;
            captured = f["captured_ms"].get<double>();
            if (f["capture_to_display_ms"].is_number()) {
                EXPECT_LT(f["capture_to_corners_ms"].get<double>(), f["capture_to_display_ms"].get<double>())
                    << "frame " << f["frame"] << ": " << args;
            }
        }
        for (const auto& [what, l] : sys["latency_ms"].items()) {
            EXPECT_LE(l["min"].get<double>(), l["mean"].get<double>()) << what << ": " << args;
            EXPECT_LE(l["mean"].get<double>(), l["max"].get<double>()) << what << ": " << args;
        }
        EXPECT_DOUBLE_EQ(j["total_cycles"].get<double>(),
                         phase_sum + j["breakdown"]["controller_between_phases"].get<double>())
            << args;
    }
    // Most draws are boards that run; a handful are combinations refused.
    EXPECT_GE(finished, 45u);
    RecordProperty("finished", int(finished));
    RecordProperty("refused", int(refused));
}

}  // namespace
