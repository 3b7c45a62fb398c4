// harris-vp's parameters end to end: --list-params, --set, --config and the shorthands
// change what they name and nothing else; every refusal is exit 2 and one line before
// anything runs; report.json records every parameter's value and origin, the build and
// the inputs' content hashes.
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using hvp::testing::scratch;
using hvp::testing::slurp;

hvp::testing::process_result vp(const std::string& args) {
    return hvp::testing::run_command("SC_COPYRIGHT_MESSAGE=DISABLE " + std::string(HARRIS_VP) + " " + args);
}

// Runs harris-vp with `args` into a fresh folder and returns its report.json.
json report(const std::string& name, const std::string& args) {
    const fs::path out = scratch(name);
    const auto r = vp("--quiet --out " + out.string() + " " + args);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    return json::parse(slurp(out / "report.json"));
}

// The report without what differs from run to run of the same configuration.
json figures(json j) {
    j.erase("wall_seconds");
    return j;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// FNV-1a 64 of the bytes, written out here as the reference for the report's hashes.
std::string fnv1a64(const std::string& bytes) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
    char s[17];
    std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
    return s;
}

TEST(params, list_params_names_every_parameter_the_report_records) {
    const auto r = vp("--list-params");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto listed = lines(r.out);
    ASSERT_GT(listed.size(), 1u);
    EXPECT_EQ(listed[0].rfind("name", 0), 0u);    // a header line
    std::map<std::string, std::string> defaults;  // name -> the listed default, as written
    std::set<std::string> names;
    for (size_t i = 1; i < listed.size(); ++i) {
        std::istringstream in(listed[i]);
        std::string name, type, def;
        in >> name >> type >> def;
        names.insert(name);
        defaults[name] = def;
    }
    const json j = report("default", "");
    std::set<std::string> recorded;
    for (const auto& [name, v] : j["config"].items()) {
        recorded.insert(name);
        EXPECT_EQ(v["origin"], "default") << name;
        // The listed default is the value a default run records.
        const json& value = v["value"];
        if (value.is_string())
            EXPECT_EQ(defaults[name], value.get<std::string>()) << name;
        else if (value.is_number())
            EXPECT_EQ(std::stod(defaults[name]), value.get<double>()) << name;
        else
            EXPECT_EQ(defaults[name], value.dump()) << name;
    }
    EXPECT_EQ(names, recorded);
    EXPECT_EQ(listed.size() - 1, names.size()) << "a name listed twice";
    for (const char* n :
         {"board.clock_mhz", "accel.arch", "accel.sogp.depth", "accel.data_buffer_bits", "ddr2.grade",
          "mig.clock_ratio", "sensor.xclk_hz", "sensor.right.phase_offset_ns", "fw.threshold", "fw.capture_timeout_us"})
        EXPECT_TRUE(names.count(n)) << n;
    EXPECT_EQ(j["config"]["board.clock_mhz"]["value"], 100.0);
    EXPECT_EQ(j["config"]["accel.arch"]["value"], "shared");
    EXPECT_EQ(j["config"]["ddr2.grade"]["value"], "DDR2-400");
    EXPECT_EQ(j["config"]["fw.threshold"]["value"], 1024);
}

// --list-params=json, for programs: the parameters of the text listing in its order, each with
// the default a default run records, a range that holds it (on its step), its choices, unit,
// description and source as the text has them. Another format is refused in one line.
TEST(params, list_params_json_is_the_listing_with_the_defaults_a_run_records) {
    const auto r = vp("--list-params=json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json list = json::parse(r.out);
    ASSERT_TRUE(list.is_array());
    const auto text = lines(vp("--list-params").out);
    ASSERT_EQ(list.size() + 1, text.size()) << "one entry a listed line";
    const json config = report("json_defaults", "--save-frames none")["config"];
    EXPECT_EQ(list.size(), config.size());
    for (size_t i = 0; i < list.size(); ++i) {
        const json& p = list[i];
        const std::string name = p.at("name");
        std::istringstream line(text[i + 1]);
        std::string listed_name, listed_type;
        line >> listed_name >> listed_type;
        EXPECT_EQ(name, listed_name) << "entry " << i;
        EXPECT_EQ(p.at("type"), listed_type) << name;
        EXPECT_NE(
            text[i + 1].find(p.at("description").get<std::string>() + " [" + p.at("source").get<std::string>() + "]"),
            std::string::npos)
            << name;
        ASSERT_TRUE(config.contains(name)) << name;
        EXPECT_EQ(p.at("default"), config[name]["value"]) << name;
        const std::string type = p.at("type");
        if (type == "int") {
            const uint64_t d = p["default"], lo = p.at("min"), hi = p.at("max"), step = p.at("step");
            EXPECT_TRUE(lo <= d && d <= hi && (d - lo) % step == 0) << name;
        } else if (type == "real") {
            const double d = p["default"], lo = p.at("min"), hi = p.at("max");
            EXPECT_TRUE(lo <= d && d <= hi) << name;
        } else if (type == "choice") {
            const auto& c = p.at("choices");
            EXPECT_NE(std::find(c.begin(), c.end(), p["default"]), c.end()) << name;
        } else {
            EXPECT_EQ(type, "bool") << name;
            EXPECT_TRUE(p["default"].is_boolean()) << name;
        }
        EXPECT_TRUE(p.at("unit").is_string()) << name;
    }
    const auto yaml = vp("--list-params=yaml");
    EXPECT_EQ(yaml.status, 2);
    EXPECT_EQ(yaml.err, "harris-vp: --list-params=yaml is neither text nor json\n");
    EXPECT_EQ(yaml.out, "");
}

// docs/parameters.md's table is the listing a user reads without running the program: every
// parameter --list-params names is a row of it with the same type and default, and no row names
// a parameter that is not (a knob added or renamed without its documentation fails here).
TEST(params, the_parameters_page_lists_every_parameter_with_its_type_and_default) {
    const auto r = vp("--list-params");
    ASSERT_EQ(r.status, 0) << r.err;
    std::map<std::string, std::pair<std::string, std::string>> listed, documented;
    const auto rows = lines(r.out);
    for (size_t i = 1; i < rows.size(); ++i) {
        std::istringstream in(rows[i]);
        std::string name, type, def;
        in >> name >> type >> def;
        listed[name] = {type, def};
    }
    std::istringstream page(slurp(fs::path(SOURCE_DIR) / "docs/parameters.md"));
    for (std::string line; std::getline(page, line);) {
        if (line.rfind("| `", 0) != 0) continue;
        std::vector<std::string> cells;
        for (size_t at = 1, bar; (bar = line.find('|', at)) != std::string::npos; at = bar + 1) {
            std::string c = line.substr(at, bar - at);
            c.erase(0, c.find_first_not_of(' '));
            c.erase(c.find_last_not_of(' ') + 1);
            cells.push_back(c);
        }
        ASSERT_GE(cells.size(), 3u) << line;
        documented[cells[0].substr(1, cells[0].size() - 2)] = {cells[1], cells[2]};
    }
    EXPECT_EQ(documented, listed);
}

TEST(params, set_gives_the_same_run_as_its_shorthand) {
    EXPECT_EQ(figures(report("clock_set", "--set board.clock_mhz=123")),
              figures(report("clock_short", "--clock-mhz 123")));
    const json dedicated = report("arch_set", "--set accel.arch=dedicated");
    EXPECT_EQ(figures(dedicated), figures(report("arch_short", "--arch dedicated")));
    EXPECT_EQ(dedicated["arch"], "dedicated");
    EXPECT_EQ(figures(report("ddr2_set", "--set ddr2.grade=ddr2-800")),
              figures(report("ddr2_short", "--ddr2 DDR2-800")));
    EXPECT_EQ(figures(report("thr_set", "--set fw.threshold=5000")), figures(report("thr_short", "--threshold 5000")));
    const json clocked = report("clock_set2", "--set board.clock_mhz=123");
    EXPECT_EQ(clocked["clock_mhz"], 123.0);
    EXPECT_EQ(clocked["config"]["board.clock_mhz"]["value"], 123.0);
    EXPECT_EQ(clocked["config"]["board.clock_mhz"]["origin"], "command line");
    // A later --set of the same name wins.
    EXPECT_EQ(report("twice", "--set fw.threshold=7 --set fw.threshold=9")["config"]["fw.threshold"]["value"], 9);
}

// docs/timing.md: SOGP drains its pipeline after each of the 476 rows whose 5-row window
// fits a 480-row image; a stereo frame is two images.
TEST(params, a_pipeline_depth_moves_the_clocks_by_its_drains) {
    const json deeper = report("sogp20", "--set accel.sogp.depth=20");
    const json base = report("sogp10", "");
    EXPECT_EQ(base["breakdown"]["sogp"]["pipeline_drain"], 2 * 476 * 10);
    EXPECT_EQ(deeper["breakdown"]["sogp"]["pipeline_drain"], 2 * 476 * 20);
    EXPECT_EQ(deeper["breakdown"]["sogp"]["pixels"], base["breakdown"]["sogp"]["pixels"]);
    // Another module's own clocks stay (its total may move a little: the DDR2's refreshes fall elsewhere).
    EXPECT_EQ(deeper["breakdown"]["cm"]["pipeline_drain"], base["breakdown"]["cm"]["pipeline_drain"]);
    EXPECT_EQ(deeper["breakdown"]["cm"]["pixels"], base["breakdown"]["cm"]["pixels"]);
    // Without a drain each row, the pipeline empties once a phase, at its end.
    const json once = report("sogp_once", "--set accel.sogp.drains_per_row=false --set accel.sogp.depth=20");
    EXPECT_EQ(once["breakdown"]["sogp"]["pipeline_drain"], 2 * 20);
}

// The sensors' pixel clock sets how long a capture takes: a slower XCLK makes the run
// longer, CLKRC 0 (PCLK = 2 x XCLK: 48 MHz) shorter; the accelerator's own clocks stay.
TEST(params, the_sensor_clock_moves_the_capture_not_the_accelerator) {
    const json base = report("xclk_base", "");
    const json slow = report("xclk_slow", "--set sensor.xclk_hz=12000000");
    const json fast = report("clkrc_fast", "--set fw.clkrc=0");
    EXPECT_GT(slow["simulated_clocks"].get<uint64_t>(), base["simulated_clocks"].get<uint64_t>());
    EXPECT_LT(fast["simulated_clocks"].get<uint64_t>(), base["simulated_clocks"].get<uint64_t>());
    for (const json* j : {&slow, &fast})
        for (const char* phase : {"sogp", "cm", "nms"}) {
            EXPECT_EQ((*j)["breakdown"][phase]["pixels"], base["breakdown"][phase]["pixels"]) << phase;
            EXPECT_EQ((*j)["breakdown"][phase]["pipeline_drain"], base["breakdown"][phase]["pipeline_drain"]) << phase;
        }
    EXPECT_EQ(slow["config"]["sensor.xclk_hz"], json({{"value", 12000000}, {"origin", "command line"}}));
}

// The MIG's and the DDR2's own knobs reach the models, each moving the figure its mechanism
// moves, and none changes a corner: no refresh runs with ddr2.refresh=false; BL8 moves a row in
// half the bursts (a partial burst at a field's end is a whole one); writes that wait for the
// memory bus, a longer MIG pipeline and a shallower write-data FIFO each slow the phases.
TEST(params, the_memory_parameters_reach_the_mig_and_the_ddr2) {
    const json base = report("mem_base", "");
    const auto whole = [](const json& j, const char* k) { return j["ddr2"]["whole_run"][k].get<uint64_t>(); };
    const auto clocks = [](const json& j) { return j["total_cycles"].get<double>(); };
    const json no_refresh = report("mem_no_refresh", "--set ddr2.refresh=false");
    EXPECT_GT(whole(base, "refreshes"), 0u);
    EXPECT_EQ(whole(no_refresh, "refreshes"), 0u);
    EXPECT_LT(clocks(no_refresh), clocks(base));
    const json bl8 = report("mem_bl8", "--set mig.burst_length=8");
    EXPECT_LT(whole(bl8, "bursts"), whole(base, "bursts") * 6 / 10);
    EXPECT_GT(whole(bl8, "bursts"), whole(base, "bursts") * 4 / 10);
    EXPECT_EQ(whole(bl8, "bytes_read"), whole(base, "bytes_read"));
    for (const char* args : {"--set mig.posted_writes=false", "--set mig.read_latency_clocks=5",
                             "--set mig.cmd_latency_clocks=5", "--set mig.wdf_depth=4"}) {
        const json j = report(std::string("mem_") + std::to_string(std::string(args).size()), args);
        EXPECT_GT(clocks(j), clocks(base)) << args;
        EXPECT_EQ(j["images"], base["images"]) << args;
    }
    for (const json* j : {&no_refresh, &bl8}) EXPECT_EQ((*j)["images"], base["images"]);
}

// The right sensor's largest offset still gives a run in both firmware modes: its first frame
// starts within the first capture's timeout. The first capture ends later by the offset.
TEST(params, the_largest_right_sensor_offset_runs_in_both_modes) {
    for (const char* mode : {"sequential", "overlap"}) {
        const json near = report(std::string("offset0_") + mode, std::string("--set fw.pipeline=") + mode);
        const json far = report(std::string("offset_max_") + mode,
                                std::string("--set sensor.right.phase_offset_ns=100000000 --set fw.pipeline=") + mode);
        EXPECT_EQ(far["frames_completed"], 1) << mode;
        EXPECT_GT(far["system"]["per_frame"][0]["captured_ms"].get<double>(),
                  near["system"]["per_frame"][0]["captured_ms"].get<double>() + 90.0)
            << mode;
    }
}

TEST(params, config_file_flat_and_nested_with_the_command_line_winning) {
    const fs::path f = scratch("run.json");
    hvp::testing::write_file(f, R"({"board": {"clock_mhz": 50, "fitted": {"dvi_encoder": true}},
                                     "fw.threshold": 2000, "accel.sogp.depth": 12})");
    const json j = report("from_file", "--config " + f.string() + " --set fw.threshold=3000");
    const json& c = j["config"];
    EXPECT_EQ(c["board.clock_mhz"], json({{"value", 50.0}, {"origin", "file"}}));
    EXPECT_EQ(c["board.fitted.dvi_encoder"], json({{"value", true}, {"origin", "file"}}));
    EXPECT_EQ(c["accel.sogp.depth"], json({{"value", 12}, {"origin", "file"}}));
    EXPECT_EQ(c["fw.threshold"], json({{"value", 3000}, {"origin", "command line"}}));
    EXPECT_EQ(c["accel.arch"]["origin"], "default");
    EXPECT_EQ(j["clock_mhz"], 50.0);
    EXPECT_EQ(j["breakdown"]["sogp"]["pipeline_drain"], 2 * 476 * 12);
    // A shorthand overrides the file too.
    EXPECT_EQ(report("file_short", "--config " + f.string() + " --clock-mhz 80")["clock_mhz"], 80.0);
    // The file's run is the run of the same values on the command line.
    EXPECT_EQ(figures(j).erase("config"), figures(report("same_by_set",
                                                         "--set board.clock_mhz=50 --set "
                                                         "fw.threshold=3000 --set accel.sogp.depth=12"))
                                              .erase("config"));
}

TEST(params, every_refusal_is_exit_2_and_one_line_before_anything_runs) {
    const fs::path bad_json = scratch("bad.json"), wrong_type = scratch("wrong.json"),
                   unknown = scratch("unknown.json"), twice = scratch("twice.json"), array = scratch("array.json"),
                   same_key = scratch("same_key.json"), same_group = scratch("same_group.json"),
                   folder = scratch("config_folder");
    fs::create_directories(folder);
    // A JSON parser keeps the last of two equal keys: fw.pipeline=overlap would be lost.
    hvp::testing::write_file(same_key, R"({"fw": {"pipeline": "overlap", "pipeline": "sequential"}})");
    hvp::testing::write_file(same_group, R"({"fw": {"pipeline": "overlap"}, "fw": {"threshold": 5}})");
    hvp::testing::write_file(bad_json, "{\"board.clock_mhz\": ");
    hvp::testing::write_file(wrong_type, R"({"board.clock_mhz": "fast"})");
    const fs::path quoted_number = scratch("quoted.json");
    hvp::testing::write_file(quoted_number, R"({"mig": {"clock_ratio": "2"}})");
    hvp::testing::write_file(unknown, R"({"board": {"clock_hz": 5}})");
    hvp::testing::write_file(twice, R"({"board.clock_mhz": 50, "board": {"clock_mhz": 60}})");
    hvp::testing::write_file(array, "[1, 2]");
    const fs::path huge = scratch("huge.json");  // valid JSON, but no double holds it
    hvp::testing::write_file(huge, R"({"board.clock_mhz": 1e999})");
    const std::pair<std::string, std::string> cases[] = {
        {"--set board.clok_mhz=1", "--set board.clok_mhz is not a parameter (did you mean board.clock_mhz?)"},
        {"--set board.clock_mhz", "--set board.clock_mhz is not NAME=VALUE"},
        {"--set board.clock_mhz=abc", "--set board.clock_mhz=abc is not a decimal number in 10..500"},
        {"--set board.clock_mhz=1000", "--set board.clock_mhz=1000 is outside 10..500"},
        {"--set accel.sogp.depth=-1", "--set accel.sogp.depth=-1 is not a whole number in 1..64"},
        {"--set accel.sogp.depth=0", "--set accel.sogp.depth=0 is outside 1..64"},
        {"--set fw.sccb_fast=1", "--set fw.sccb_fast=1 is not true or false"},
        {"--set accel.arch=both", "--set accel.arch=both is not one of shared|dedicated"},
        {"--set sensor.xclk_hz=50000000", "--set sensor.xclk_hz=50000000 is outside 10000000..48000000"},
        {"--set sensor.right.phase_offset_ns=100000001",
         "--set sensor.right.phase_offset_ns=100000001 is outside 0..100000000"},
        {"--clock-mhz 50 --set board.clock_mhz=60", "--clock-mhz and --set board.clock_mhz both set board.clock_mhz"},
        {"--accurate --set accel.per_buffer_writes=false",
         "--accurate and --set accel.per_buffer_writes both set accel.per_buffer_writes"},
        {"--config " + scratch("missing.json").string(),
         "--config " + scratch("missing.json").string() + ": cannot be read"},
        {"--config " + wrong_type.string(),
         "--config " + wrong_type.string() + ": board.clock_mhz=\"fast\" is not a number in 10..500"},
        {"--config " + quoted_number.string(),
         "--config " + quoted_number.string() + ": mig.clock_ratio=\"2\" is not a whole number in 1..4"},
        // Stepped integers: every value that is not a step from the lowest, in range or not.
        {"--set accel.data_buffer_bits=300",
         "--set accel.data_buffer_bits=300 is not one of 256,512..4096 (a multiple of 256)"},
        {"--set accel.data_buffer_bits=128", "--set accel.data_buffer_bits=128 is not one of 256,512..4096"},
        {"--set accel.data_buffer_bits=4352", "--set accel.data_buffer_bits=4352 is not one of 256,512..4096"},
        {"--set mig.burst_length=6", "--set mig.burst_length=6 is not one of 4|8"},
        {"--set mig.burst_length=12", "--set mig.burst_length=12 is not one of 4|8"},
        {"--set stereo.window=4", "--set stereo.window=4 is not one of 3,5..15"},
        {"--set mig.burst_length=8 --set mig.wdf_depth=3",
         "mig.wdf_depth=3 (command line) holds less than one burst of mig.burst_length=8 (command line): 4 words"},
        {"--config " + unknown.string(),
         "--config " + unknown.string() + ": board.clock_hz is not a parameter (did you mean board.clock_mhz?)"},
        {"--config " + twice.string(), "--config " + twice.string() + ": board.clock_mhz is given twice"},
        {"--config " + array.string(), "--config " + array.string() + ": is not a JSON object of parameter names"},
        {"--config " + huge.string(),
         "--config " + huge.string() + ": is not valid JSON (number overflow parsing '1e999')"},
        {"--config " + same_key.string(), "--config " + same_key.string() + ": fw.pipeline is given twice"},
        {"--config " + same_group.string(), "--config " + same_group.string() + ": fw is given twice"},
        {"--config " + folder.string(), "--config " + folder.string() + ": is a folder, not a JSON file"},
    };
    for (const auto& [args, message] : cases) {
        const fs::path out = scratch("refused");
        const auto r = vp("--out " + out.string() + " " + args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(r.err, "harris-vp: " + message + "\n") << args;
        EXPECT_EQ(r.out, "") << args;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
    const auto r = vp("--out " + scratch("refused").string() + " --config " + bad_json.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("harris-vp: --config " + bad_json.string() + ": is not valid JSON (", 0), 0u) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
}

// --version names the build as report.json's provenance does, and the SystemC it runs on;
// it prints before anything runs and writes nothing.
TEST(params, version_names_the_build_the_report_names) {
    const fs::path out = scratch("version_out");
    const auto r = vp("--version --out " + out.string());
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_FALSE(fs::exists(out));
    const json p = report("version_scene", "")["provenance"];
    const std::string build =
        "harris-vp " + p["version"].get<std::string>() + " (" + p["git_revision"].get<std::string>() + ")\n";
    EXPECT_EQ(r.out.rfind(build + "SystemC 2.3.", 0), 0u) << r.out;
    EXPECT_NE(r.out.find(", TLM 2.0."), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2) << r.out;
}

TEST(params, report_names_the_build_and_hashes_the_inputs) {
    const json scene = report("scene", "");
    const json& p = scene["provenance"];
    EXPECT_FALSE(p["version"].get<std::string>().empty());
    EXPECT_FALSE(p["git_revision"].get<std::string>().empty());
    EXPECT_EQ(p["inputs"]["left"], json({{"spec", "scene:left"}, {"scene", "scene:left"}}));
    EXPECT_EQ(p["inputs"]["right"], json({{"spec", "scene:right"}, {"scene", "scene:right"}}));

    const fs::path pic = scratch("pic.png");
    cv::imwrite(pic.string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(10, 120, 200)));
    const std::string first_hash = fnv1a64(slurp(pic));
    const json a = report("pic_a", "--left " + pic.string());
    const json& left = a["provenance"]["inputs"]["left"];
    EXPECT_EQ(left["spec"], pic.string());
    EXPECT_EQ(left["fnv1a64"], first_hash);
    ASSERT_EQ(left["files"].size(), 1u);
    EXPECT_EQ(left["files"][0], json({{"path", pic.string()}, {"fnv1a64", first_hash}}));
    EXPECT_EQ(a["provenance"]["inputs"]["right"]["scene"], "scene:right");

    // The same name with other bytes: another hash.
    cv::imwrite(pic.string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(200, 120, 10)));
    const json b = report("pic_b", "--left " + pic.string());
    EXPECT_NE(b["provenance"]["inputs"]["left"]["fnv1a64"], first_hash);
    EXPECT_EQ(b["provenance"]["inputs"]["left"]["fnv1a64"], fnv1a64(slurp(pic)));
}

TEST(params, a_sequence_is_hashed_file_by_file_and_as_one) {
    // Each file's own hash, and the spec's over all their bytes in order (both from one read of
    // each file), for a two-picture sequence whose pictures differ.
    const fs::path dir = scratch("seq_hash");
    fs::create_directories(dir);
    const fs::path first = dir / "shot_0.png", second = dir / "shot_1.png";
    cv::imwrite(first.string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(10, 120, 200)));
    cv::imwrite(second.string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 20, 60)));
    const std::string spec = (dir / "shot_%d.png").string();
    const json r = report("seq_hash_run", "--frames 2 --left " + spec);
    const json& left = r["provenance"]["inputs"]["left"];
    ASSERT_EQ(left["files"].size(), 2u);
    EXPECT_EQ(left["files"][0], json({{"path", first.string()}, {"fnv1a64", fnv1a64(slurp(first))}}));
    EXPECT_EQ(left["files"][1], json({{"path", second.string()}, {"fnv1a64", fnv1a64(slurp(second))}}));
    EXPECT_EQ(left["fnv1a64"], fnv1a64(slurp(first) + slurp(second)));
    EXPECT_NE(left["fnv1a64"], left["files"][0]["fnv1a64"]);
}

}  // namespace

// A slower sensor clock without a longer capture timeout is told before the run, as a warning
// (a short timeout is also how a firmware's timeout path is tried): at fw.clkrc=36 a frame is
// 1568 x 510 PCLK of 24 MHz x 4 / 74, 616.4 ms, and a capture can take three (1849.3 ms).
TEST(params, a_capture_timeout_under_three_sensor_frames_is_told_before_the_run) {
    const std::string warning =
        "fw.capture_timeout_us=1849000 (command line) is less than three sensor frame times (3 x 616.4 ms at "
        "fw.clkrc=36 (command line) and sensor.xclk_hz=24000000 (default)): a stereo capture may time out";
    const fs::path short_out = scratch("capture_timeout_short"), long_out = scratch("capture_timeout_long");
    const auto warned =
        vp("--save-frames none --frames 1 --set fw.clkrc=36 --set fw.capture_timeout_us=1849000 --out " +
           short_out.string());
    EXPECT_EQ(warned.status, 0) << warned.err;
    EXPECT_EQ(lines(warned.err), std::vector<std::string>{"harris-vp: warning: " + warning});
    const json w = json::parse(slurp(short_out / "report.json"))["warnings"];
    EXPECT_EQ(w["count"], 1);
    EXPECT_EQ(w["first"], json::array({warning}));
    // Three frame times or more: nothing to say.
    const auto quiet = vp("--save-frames none --frames 1 --set fw.clkrc=36 --set fw.capture_timeout_us=1850000 --out " +
                          long_out.string());
    EXPECT_EQ(quiet.status, 0) << quiet.err;
    EXPECT_EQ(quiet.err, "");
    EXPECT_EQ(json::parse(slurp(long_out / "report.json"))["warnings"]["count"], 0);
}
