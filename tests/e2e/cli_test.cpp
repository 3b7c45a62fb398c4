// harris-vp's command line as users meet it: its messages (one line each, in its own
// form, filtered by --quiet and --log-level) and its refusals (bad input never starts
// a run: exit status 2, one line naming the problem, nothing written).
#include "imaging/memory_sources.h"
#include "sqlite_query.h"
#include "test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string data_dir = "/usr/share/doc/opencv-doc/examples/data/";

using hvp::testing::scratch;
using hvp::testing::slurp;

hvp::testing::process_result vp(const std::string& args) {
    return hvp::testing::run_command("SC_COPYRIGHT_MESSAGE=DISABLE " + std::string(HARRIS_VP) + " " + args);
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// A picture smaller than the sensor's array: the sensor fits it and warns, once.
fs::path small_picture() {
    const fs::path p = scratch("small.png");
    if (!fs::exists(p)) cv::imwrite(p.string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 120, 200)));
    return p;
}

// The first half of a real JPEG: its header is whole, its scan stops half way.
fs::path truncated_jpeg() {
    const fs::path p = scratch("truncated.jpg");
    const std::string whole = slurp(data_dir + "left01.jpg");
    hvp::testing::write_file(p, whole.substr(0, whole.size() / 2));
    return p;
}

// A PNG with bytes flipped in its IDAT chunk (its CRC no longer matches).
fs::path corrupt_png(const std::string& name) {
    const fs::path p = scratch(name);
    cv::imwrite(p.string(), hvp::make_scene_source(hvp::stereo_view::left)->frame(0));
    std::string bytes = slurp(p);
    const auto idat = bytes.find("IDAT");
    for (std::size_t i = idat + 100; i < idat + 110; ++i) bytes[i] = char(~bytes[i]);
    hvp::testing::write_file(p, bytes);
    return p;
}

fs::path good_png(const std::string& name) {
    const fs::path p = scratch(name);
    cv::imwrite(p.string(), hvp::make_scene_source(hvp::stereo_view::right)->frame(0));
    return p;
}

bool have_data() { return fs::exists(data_dir + "left01.jpg"); }

}  // namespace

// ---- Messages ---------------------------------------------------------------------

TEST(cli_messages, reports_are_one_harris_vp_line_each_on_standard_error) {
    const fs::path out = scratch("msg");
    const auto r = vp("--left " + small_picture().string() + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto ls = lines(r.err);
    ASSERT_FALSE(ls.empty());
    for (const auto& l : ls) EXPECT_EQ(l.rfind("harris-vp: ", 0), 0u) << l;
    // The sensor's warning, named by its instance, without file or process (not debug).
    const auto w = std::find_if(ls.begin(), ls.end(), [](const std::string& l) {
        return l.rfind("harris-vp: warning: ml501.sensor_left: ", 0) == 0;
    });
    ASSERT_NE(w, ls.end()) << r.err;
    EXPECT_EQ(w->find(".cpp:"), std::string::npos) << *w;
    EXPECT_EQ(w->find("process"), std::string::npos) << *w;
    EXPECT_EQ(r.err.find("Simulation stopped by user"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("harris-vp: info:"), std::string::npos) << r.err;  // warning is the default level
}

TEST(cli_messages, quiet_prints_nothing_but_errors) {
    const auto r = vp("--quiet --left " + small_picture().string() + " --out " + scratch("quiet").string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");  // the sensor's warning is not shown
    EXPECT_EQ(r.out, "");  // nor the table
    // A damaged video: FFmpeg's decoders print their complaints themselves, past --quiet.
    const fs::path video = scratch("truncated.avi");
    hvp::testing::write_file(video, slurp(data_dir + "Megamind.avi").substr(0, 300000));
    const auto v = vp("--quiet --frames 3 --left " + video.string() + " --out " + scratch("quiet_video").string());
    EXPECT_EQ(v.status, 0) << v.err;
    EXPECT_EQ(v.err, "");
    // --quiet wins over --log-level.
    const auto d = vp("--quiet --log-level debug --out " + scratch("quiet_debug").string());
    EXPECT_EQ(d.status, 0) << d.err;
    EXPECT_EQ(d.err, "");
}

TEST(cli_messages, info_shows_the_firmware_and_no_debug) {
    const auto r = vp("--log-level info --out " + scratch("info").string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("harris-vp: info: ml501.controller: firmware: left sensor: OV7720 (PID 0x77, VER 0x20)\n"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("debug:"), std::string::npos);
    EXPECT_EQ(r.err.find("Simulation stopped by user"), std::string::npos);
}

TEST(cli_messages, debug_shows_every_register_access_and_i2c_transfer_with_simulated_time) {
    const auto r = vp("--log-level debug --left " + small_picture().string() + " --out " + scratch("debug").string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto ls = lines(r.err);
    // The firmware's accesses through its HAL, each with the time, the value and the register.
    const std::regex reg(
        R"(^harris-vp: debug: [0-9]+\.[0-9]{6} ms: ml501\.controller: (read|write) 0x[0-9a-f]{8} (to|from) 0x[0-9a-f]{8} \(([a-z_]+) ([A-Z_0-9]+)\) \[platform/controller\.cpp:[0-9]+, process ml501\.controller\.thread\]$)");
    unsigned accesses = 0, accel_starts = 0;
    for (const auto& l : ls) {
        std::smatch m;
        if (!std::regex_match(l, m, reg)) continue;
        ++accesses;
        if (m[1] == "write" && m[3] == "harris_accel" && m[4] == "CTRL") ++accel_starts;
    }
    EXPECT_GT(accesses, 100u);
    EXPECT_GE(accel_starts, 6u);  // SOGP, CM and NMS on both images
    // The ID the firmware reads first, with its value.
    EXPECT_NE(r.err.find(": ml501.controller: read 0x48520001 from 0x4000003c (harris_accel ID)"), std::string::npos);
    // I2C: the sensor's SCCB probe and the DVI encoder's bring-up, START to STOP.
    for (const char* want : {"ml501.sccb_left_master: START 0x21 write: ACK", "ml501.sccb_left_master: STOP",
                             "ml501.dvi_i2c_master: START 0x76 write: ACK",
                             "ml501.dvi_i2c_master: START 0x76 read: ACK", ", NACK sent (last byte)"})
        EXPECT_NE(r.err.find(want), std::string::npos) << want;
    const std::regex i2c(
        R"(^harris-vp: debug: [0-9]+\.[0-9]{6} ms: ml501\.sccb_right_master: wrote 0x[0-9a-f]{2}: ACK \[models/i2c/i2c_master\.cpp:[0-9]+, process .+\]$)");
    EXPECT_TRUE(std::any_of(ls.begin(), ls.end(), [&](const std::string& l) { return std::regex_match(l, i2c); }));
    // Warnings too carry the time, file and process at debug.
    const std::regex warn(
        R"(^harris-vp: warning: [0-9]+\.[0-9]{6} ms: ml501\.sensor_left: .* \[models/camera/ov7720\.cpp:[0-9]+, process ml501\.sensor_left\..+\]$)");
    EXPECT_TRUE(std::any_of(ls.begin(), ls.end(), [&](const std::string& l) { return std::regex_match(l, warn); }))
        << r.err;
    for (const auto& l : ls) EXPECT_EQ(l.rfind("harris-vp: ", 0), 0u) << l;
    EXPECT_EQ(r.err.find("Simulation stopped by user"), std::string::npos);
}

// ---- Bad input never starts a run -------------------------------------------------

struct refusal {
    std::string args, message;  // the whole line harris-vp prints, without "harris-vp: "
};

void expect_refused(const refusal& c, const fs::path& out) {
    const auto r = vp(c.args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_EQ(r.err, "harris-vp: " + c.message + "\n") << c.args;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_FALSE(fs::exists(out)) << c.args << ": " << out << " was created";
}

// What an --out folder holds, with its CSVs' contents: a refusal must leave it as it was.
std::string out_listing(const std::string& out) {
    return hvp::testing::run_command("cd " + out + " && find . -type f | sort && cat */*.csv").out;
}

// A refusal into an --out that holds an earlier run: the line, status 2, that run's files kept.
void expect_refused_keeping(const refusal& c, const std::string& out, const std::string& before) {
    const auto r = vp(c.args + " --out " + out);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_EQ(r.err, "harris-vp: " + c.message + "\n") << c.args;
    EXPECT_EQ(out_listing(out), before) << c.args << ": the earlier run's outputs changed";
}

TEST(cli_refuses, options_that_are_wrong_echoing_them_as_written) {
    const fs::path out = scratch("refused_options");
    const refusal cases[] = {
        {"left.png", "unexpected argument 'left.png' (inputs are given as --left and --right; see --help)"},
        {"--frames -1", "--frames -1 is not a whole number in 1..100000"},
        {"--frames 1e3", "--frames 1e3 is not a whole number in 1..100000"},
        {"--frames 100001", "--frames 100001 is outside 1..100000"},
        {"--frames 99999999999999999999999", "--frames 99999999999999999999999 is outside 1..100000"},
        {"--threshold -1", "--threshold -1 is not a whole number in 0..4294967295"},
        {"--threshold 4294967296", "--threshold 4294967296 is outside 0..4294967295"},
        {"--clock-mhz 0.5", "--clock-mhz 0.5 is outside 10..500"},
        {"--clock-mhz 1e2", "--clock-mhz 1e2 is not a decimal number in 10..500"},
        {"--clock-mhz nan", "--clock-mhz nan is not a decimal number in 10..500"},
        {"--ddr2 DDR2-1066", "--ddr2 DDR2-1066 is not a speed grade: DDR2-400, DDR2-533, DDR2-667, DDR2-800"},
        {"--arch Shared", "--arch Shared is neither shared nor dedicated"},
        {"--save-frames some", "--save-frames some is not all, last, none or every=N (N a whole number >= 1)"},
        {"--save-frames every=", "--save-frames every= is not all, last, none or every=N (N a whole number >= 1)"},
        {"--save-frames every=-2", "--save-frames every=-2 is not all, last, none or every=N (N a whole number >= 1)"},
        {"--save-frames every=0", "--save-frames every=0: N must be a whole number from 1 up"},
        {"--trace foo", "--trace foo: the file name must end in .vcd"},
        {"--trace " + scratch("no_such_dir").string() + "/t.vcd",
         "--trace " + scratch("no_such_dir").string() + "/t.vcd: no folder " + scratch("no_such_dir").string() +
             " to write it in"},
        {"--trace /proc/harris-vp.vcd", "--trace /proc/harris-vp.vcd: cannot be created (/proc cannot be written)"},
        {"--trace " + scratch("a_folder.vcd").string(),
         "--trace " + scratch("a_folder.vcd").string() + ": is a folder"},
    };
    fs::create_directories(scratch("a_folder.vcd"));
    for (const auto& c : cases) expect_refused(c, out);
    EXPECT_FALSE(fs::exists(scratch("no_such_dir")));
}

// harris-vp as a user whom file permissions bind. The suite usually runs as root, which
// passes every permission check (CAP_DAC_OVERRIDE); so root runs it with those capabilities
// dropped from its bounding set (util-linux's setpriv), which the exec then takes away.
// Empty when that cannot be done (root without CAP_SETPCAP).
std::string as_bound_by_permissions() {
    if (::geteuid() != 0) return " ";
    const std::string drop = "setpriv --bounding-set -dac_override,-dac_read_search ";
    return hvp::testing::run_command(drop + "true").status == 0 ? drop : "";
}

TEST(cli_refuses, outputs_where_permissions_forbid_writing) {
    const std::string prefix = as_bound_by_permissions();
    if (prefix.empty()) GTEST_SKIP() << "root without CAP_SETPCAP: permissions cannot be made to apply";
    // A folder nobody may write, holding a recording of an earlier run, and a read-only file.
    const fs::path ro = scratch("perm_ro"), rw = scratch("perm_rw"), out = scratch("perm_out");
    fs::create_directories(ro);
    fs::create_directories(rw);
    { std::ofstream(ro / "run.db") << "an earlier recording"; }
    { std::ofstream(rw / "old.vcd") << "an earlier trace"; }
    fs::permissions(rw / "old.vcd", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
    const std::string r = ro.string();
    const refusal cases[] = {
        {"--record " + r + "/run.db",
         "--record " + r + "/run.db: its folder cannot be written (the recording replaces the file)"},
        {"--record " + r + "/new.db", "--record " + r + "/new.db: cannot be created (" + r + " cannot be written)"},
        {"--trace " + r + "/t.vcd", "--trace " + r + "/t.vcd: cannot be created (" + r + " cannot be written)"},
        {"--timeline " + r + "/t.json", "--timeline " + r + "/t.json: cannot be created (" + r + " cannot be written)"},
        {"--trace " + (rw / "old.vcd").string(), "--trace " + (rw / "old.vcd").string() + ": file cannot be written"},
    };
    for (const auto& c : cases) {
        const auto res = hvp::testing::run_command(prefix + "env SC_COPYRIGHT_MESSAGE=DISABLE " + HARRIS_VP + " " +
                                                   c.args + " --out " + out.string());
        EXPECT_EQ(res.status, 2) << c.args << ": " << res.err;
        EXPECT_EQ(res.err, "harris-vp: " + c.message + "\n") << c.args;
        EXPECT_FALSE(fs::exists(out)) << c.args << ": " << out << " was created";
    }
    for (const auto& [args, message] :
         {std::pair{"--out " + r + "/out", "--out " + r + "/out: cannot be created (" + r + " cannot be written)"},
          std::pair{"--out " + r, "--out " + r + ": folder cannot be written"}}) {
        const auto res =
            hvp::testing::run_command(prefix + "env SC_COPYRIGHT_MESSAGE=DISABLE " + HARRIS_VP + " " + args);
        EXPECT_EQ(res.status, 2) << args << ": " << res.err;
        EXPECT_EQ(res.err, "harris-vp: " + message + "\n") << args;
    }
    EXPECT_EQ(slurp(ro / "run.db"), "an earlier recording");  // nothing replaced or added
    EXPECT_EQ(slurp(rw / "old.vcd"), "an earlier trace");
    EXPECT_EQ(std::distance(fs::directory_iterator(ro), fs::directory_iterator()), 1);
    fs::permissions(ro, fs::perms::owner_write, std::filesystem::perm_options::add);  // for the scratch clean-up
}

TEST(cli_refuses, a_truncated_or_corrupt_picture) {
    if (!have_data()) GTEST_SKIP() << "needs Debian's opencv-doc (scripts/setup.sh)";
    const fs::path out = scratch("refused_pictures");
    const std::string jpg = truncated_jpeg().string(), png = corrupt_png("corrupt.png").string();
    expect_refused(
        {"--left " + jpg, "--left: " + jpg + ": corrupt or truncated JPEG (libjpeg: Premature end of JPEG file)"}, out);
    expect_refused(
        {"--right " + png, "--right: " + png + ": corrupt or truncated PNG (libpng: bad adaptive filter value)"}, out);
}

TEST(cli_refuses, any_unreadable_frame_of_a_folder_or_sequence_the_run_would_use) {
    if (!have_data()) GTEST_SKIP() << "needs Debian's opencv-doc (scripts/setup.sh)";
    const fs::path out = scratch("refused_frames");
    // A folder of three pictures whose last is cut short: --frames 2 is fine, 3 is not.
    const fs::path dir = scratch("frames_dir");
    fs::create_directories(dir);
    fs::copy_file(good_png("a.png"), dir / "a.png");
    fs::copy_file(good_png("b.png"), dir / "b.png");
    fs::copy_file(truncated_jpeg(), dir / "c.jpg");
    const auto ok = vp("--quiet --frames 2 --left " + dir.string() + " --out " + scratch("frames_ok").string());
    EXPECT_EQ(ok.status, 0) << ok.err;
    expect_refused({"--frames 3 --left " + dir.string(),
                    "--left: folder " + dir.string() + ": frame 2: " + (dir / "c.jpg").string() +
                        ": corrupt or truncated JPEG (libjpeg: Premature end of JPEG file)"},
                   out);
    // A numbered sequence whose second picture is a corrupt PNG.
    const fs::path seq = scratch("seq");
    fs::create_directories(seq);
    fs::copy_file(good_png("s0.png"), seq / "shot_0.png");
    fs::copy_file(corrupt_png("s1.png"), seq / "shot_1.png");
    fs::copy_file(good_png("s2.png"), seq / "shot_2.png");
    const std::string pattern = (seq / "shot_%d.png").string();
    expect_refused({"--frames 3 --right " + pattern,
                    "--right: sequence " + pattern + ": frame 1: " + (seq / "shot_1.png").string() +
                        ": corrupt or truncated PNG (libpng: bad adaptive filter value)"},
                   out);
}

// A folder with more pictures than the run uses: the pictures after the last it uses are never
// read, in either firmware mode, on either side. The pipelined firmware's sensors stream on
// after the last capture; they went on to the next picture, and a damaged one there stopped the
// run at its frame 1.
TEST(cli_accepts, a_folder_s_pictures_past_the_run_s_frames_are_not_read_in_either_mode) {
    if (!have_data()) GTEST_SKIP() << "needs Debian's opencv-doc (scripts/setup.sh)";
    const fs::path dir = scratch("longer_folder");
    fs::create_directories(dir);
    fs::copy_file(good_png("a.png"), dir / "a.png");
    fs::copy_file(good_png("b.png"), dir / "b.png");
    fs::copy_file(truncated_jpeg(), dir / "c.jpg");  // the third: unused at --frames 2
    for (const char* mode : {"sequential", "overlap"})
        for (const char* side : {"--left ", "--right "}) {
            const fs::path out = scratch(std::string("longer_") + mode + "_" + (side[2] == 'l' ? "left" : "right"));
            const auto r = vp(std::string("--quiet --save-frames none --frames 2 --set fw.pipeline=") + mode + " " +
                              side + dir.string() + " --out " + out.string());
            EXPECT_EQ(r.status, 0) << mode << " " << side << ": " << r.err;
            EXPECT_EQ(r.err, "") << mode << " " << side;
            EXPECT_EQ(nlohmann::json::parse(slurp(out / "report.json"))["frames_completed"], 2) << mode << " " << side;
        }
}

TEST(cli_refuses, an_out_folder_that_cannot_be_used_and_creates_nothing) {
    const fs::path base = scratch("out_cases");
    fs::create_directories(base);
    hvp::testing::write_file(base / "a_file", "x");
    const refusal cases[] = {
        {"--out /proc/harris-vp-out", "--out /proc/harris-vp-out: cannot be created (/proc cannot be written)"},
        {"--out " + (base / "a_file/sub").string(),
         "--out " + (base / "a_file/sub").string() + ": " + (base / "a_file").string() + " is not a folder"},
        {"--out " + (base / "a_file").string(), "--out " + (base / "a_file").string() + ": exists and is not a folder"},
        {"--out /",
         "--out /: folder is not empty and is not a harris-vp output (it has no .harris-vp-outputs); use --force to "
         "write into it"},
    };
    for (const auto& c : cases) {
        const auto r = vp(c.args);
        EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
        EXPECT_EQ(r.err, "harris-vp: " + c.message + "\n") << c.args;
    }
    // A missing --out is not made for a refused run, nor its missing parents.
    const fs::path deep = base / "x/y/z";
    expect_refused({"--frames 0", "--frames 0 is outside 1..100000"}, deep);
    expect_refused({"--left /no/such.png", "--left: /no/such.png: no such file or not readable"}, deep);
    EXPECT_FALSE(fs::exists(base / "x"));
    EXPECT_EQ(std::distance(fs::directory_iterator(base), fs::directory_iterator()), 1);  // a_file only: no probe left
}

TEST(cli_refuses, a_non_empty_folder_that_is_not_a_harris_vp_output_unless_forced) {
    const fs::path mine = scratch("someones_data");
    fs::create_directories(mine);
    hvp::testing::write_file(mine / "thesis.tex", "precious");
    const auto r = vp("--quiet --out " + mine.string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "harris-vp: --out " + mine.string() +
                         ": folder is not empty and is not a harris-vp output (it has no .harris-vp-outputs); use "
                         "--force to write into it\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(mine), fs::directory_iterator()), 1);
    const auto forced = vp("--quiet --force --out " + mine.string());
    EXPECT_EQ(forced.status, 0) << forced.err;
    EXPECT_TRUE(fs::exists(mine / "frame0000/corners_left.csv"));
    EXPECT_EQ(slurp(mine / "thesis.tex"), "precious");
    // A folder holding harris-vp's manifest is an earlier run's: written into without --force.
    const fs::path earlier = scratch("earlier_run");
    fs::create_directories(earlier / "frame0000");
    hvp::testing::write_file(earlier / ".harris-vp-outputs", "frame0000/corners_left.csv\n");
    EXPECT_EQ(vp("--quiet --out " + earlier.string()).status, 0);
    // An empty one too.
    const fs::path empty = scratch("empty_out");
    fs::create_directories(empty);
    EXPECT_EQ(vp("--quiet --out " + empty.string()).status, 0);
}

// --trace, --timeline and --record: two naming one file would leave only the last written; one
// of the run's own files in --out (or an earlier run's, listed in its manifest) would be removed
// when the run starts or overwritten by it; --record replaces what is there by a database, so a
// device or a pipe is refused. Nothing is written or removed: the earlier run stays whole.
TEST(cli_refuses, output_files_that_collide_with_each_other_or_with_the_run_s_outputs) {
    const fs::path out = scratch("collide_out"), dir = scratch("collide_files");
    fs::create_directories(dir);
    ASSERT_EQ(vp("--quiet --frames 1 --out " + out.string()).status, 0);
    const std::string before = out_listing(out.string());
    const std::string same = (dir / "same.vcd").string(), o = out.string();
    const std::string fifo = (dir / "a_pipe").string();
    ASSERT_EQ(hvp::testing::run_command("mkfifo " + fifo).status, 0);
    const refusal cases[] = {
        {"--trace " + same + " --timeline " + same, "--trace and --timeline name the same file, " + same},
        {"--timeline " + (dir / "t.json").string() + " --record " + (dir / "." / "t.json").string(),
         "--timeline and --record name the same file, " + (dir / "." / "t.json").string()},
        {"--timeline " + o + "/report.json",
         "--timeline " + o + "/report.json: is one of the run's own outputs in --out " + o},
        {"--timeline " + o + "/.harris-vp-outputs",
         "--timeline " + o + "/.harris-vp-outputs: is one of the run's own outputs in --out " + o},
        {"--record " + o + "/frame0000/corners_left.csv",
         "--record " + o + "/frame0000/corners_left.csv: is one of the run's own outputs in --out " + o},
        {"--record " + fifo,
         "--record " + fifo + ": is not a regular file (the recording is a new database made there)"},
    };
    for (const auto& c : cases) expect_refused_keeping(c, o, before);
    EXPECT_FALSE(fs::exists(dir / "same.vcd"));
    EXPECT_FALSE(fs::exists(dir / "t.json"));
    // A file where a new --out folder is to be made, or above it: the folder could not be made
    // once the file was written, so neither is.
    const fs::path fresh = scratch("collide_new_out"), above = scratch("collide_above");
    expect_refused({"--record " + fresh.string(), "--record " + fresh.string() + ": is the --out folder"}, fresh);
    expect_refused({"--timeline " + above.string(), "--timeline " + above.string() + ": the --out folder " +
                                                        (above / "run").string() + " lies inside it"},
                   above / "run");
    EXPECT_FALSE(fs::exists(above));
    // A file of its own in --out is fine, and stays through a rerun.
    const std::string mine = o + "/timeline.json";
    const auto r = vp("--quiet --frames 1 --timeline " + mine + " --out " + o);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(mine));
    EXPECT_EQ(vp("--quiet --frames 1 --out " + o).status, 0);
    EXPECT_TRUE(fs::exists(mine)) << "not the run's: a rerun leaves it";
}

// Inputs against what the run removes and writes: an earlier run's picture in --out (the run
// removes those first), an output file that is the input, a pipe or a FIFO (read more than
// once, or never answered). Each is refused in one line, and the earlier run's outputs and
// the input are left as they were.
TEST(cli_refuses, inputs_the_run_would_remove_or_overwrite_or_cannot_read_twice) {
    const fs::path out = scratch("inputs_out"), dir = scratch("inputs_files");
    fs::create_directories(dir);
    ASSERT_EQ(vp("--quiet --frames 1 --out " + out.string()).status, 0);
    const std::string o = out.string(), before = out_listing(o);
    const std::string shown = o + "/frame0000/left.png";
    const std::string picture = (dir / "in.jpg").string();
    fs::copy_file(data_dir + "left01.jpg", picture);
    const std::string fifo = (dir / "a_pipe").string();
    ASSERT_EQ(hvp::testing::run_command("mkfifo " + fifo).status, 0);
    const std::string sequence_fifo = (dir / "seq001.png").string();  // the first file of seq%03d.png
    ASSERT_EQ(hvp::testing::run_command("mkfifo " + sequence_fifo).status, 0);
    const std::string hard_link = (dir / "hard.json").string();  // the input by another name
    fs::create_hard_link(picture, hard_link);
    const refusal cases[] = {
        {"--left " + (dir / "seq%03d.png").string() + " --frames 1",
         "--left: " + sequence_fifo +
             ": is not a regular file (a pipe or a device; harris-vp reads its inputs more than once)"},
        {"--left " + picture + " --timeline " + hard_link,
         "--timeline " + hard_link + ": is the --left input, which the run would overwrite"},
        {"--left " + shown, "--left " + shown + ": is one of the outputs in --out " + o +
                                ", which this run removes or writes (copy it "
                                "elsewhere)"},
        {"--right " + o + "/frame0000 --frames 1",  // a folder of the earlier run's pictures
         "--right " + o + "/frame0000/left.png: is one of the outputs in --out " + o +
             ", which this run removes or writes (copy it elsewhere)"},
        {"--left " + picture + " --record " + picture,
         "--record " + picture + ": is the --left input, which the run would overwrite"},
        {"--right " + picture + " --timeline " + (dir / "." / "in.jpg").string(),
         "--timeline " + (dir / "." / "in.jpg").string() + ": is the --right input, which the run would overwrite"},
        {"--left " + fifo,
         "--left: " + fifo + ": is not a regular file (a pipe or a device; harris-vp reads its inputs more than once)"},
    };
    for (const auto& c : cases) expect_refused_keeping(c, o, before);
    EXPECT_EQ(slurp(picture), slurp(data_dir + "left01.jpg")) << "the input was overwritten";
    // A folder of someone's own data, written into with --force: its files are neither removed
    // (no manifest lists them) nor written (no name the run writes), so one is an input.
    const fs::path data = scratch("inputs_own_data");
    fs::create_directories(data / "frame0001");
    fs::copy_file(picture, data / "frame0001" / "cam0.jpg");
    hvp::testing::write_file(data / "notes.txt", "mine\n");
    const auto own = vp("--quiet --frames 1 --force --left " + (data / "frame0001" / "cam0.jpg").string() + " --out " +
                        data.string());
    EXPECT_EQ(own.status, 0) << own.err;
    EXPECT_EQ(slurp(data / "frame0001" / "cam0.jpg"), slurp(data_dir + "left01.jpg"));
    EXPECT_TRUE(fs::exists(data / "notes.txt"));
}

// A file name that is not UTF-8 (Latin-1 "cafe" with an acute e, legal on Linux): the run
// goes through, report.json and the recording are JSON with U+FFFD for the byte, and the
// input's hash is its bytes'.
TEST(cli_accepts, an_input_whose_name_is_not_utf8) {
    const fs::path dir = scratch("latin1"), out = scratch("latin1_out"), db = scratch("latin1.db");
    fs::create_directories(dir);
    const std::string name = (dir / "caf\xe9.jpg").string();
    fs::copy_file(data_dir + "left01.jpg", name);
    const auto r = vp("--quiet --left '" + name + "' --out " + out.string() + " --record " + db.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto report = nlohmann::json::parse(slurp(out / "report.json"));
    const auto& left = report["provenance"]["inputs"]["left"];
    EXPECT_EQ(left["spec"], (dir / "caf\xEF\xBF\xBD.jpg").string());
    const auto plain = vp("--quiet --left " + data_dir + "left01.jpg --out " + scratch("latin1_plain").string());
    ASSERT_EQ(plain.status, 0) << plain.err;
    const auto same = nlohmann::json::parse(slurp(scratch("latin1_plain") / "report.json"));
    EXPECT_EQ(left["fnv1a64"], same["provenance"]["inputs"]["left"]["fnv1a64"]);
    const auto inputs = hvp::testing::recording_db(db).rows("SELECT value FROM run_info WHERE key = 'inputs'");
    ASSERT_EQ(inputs.size(), 1u);
    EXPECT_EQ(nlohmann::json::parse(inputs[0][0])["left"]["spec"], left["spec"]);
}

TEST(cli_accepts, ddr2_grades_in_any_case_save_frames_and_a_trace_named_as_given) {
    const fs::path out = scratch("accepted");
    const fs::path trace = scratch("irq.vcd");
    const auto r =
        vp("--quiet --ddr2 ddr2-533 --save-frames every=2 --trace " + trace.string() + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(trace));  // exactly the name given, not irq.vcd.vcd
    EXPECT_FALSE(fs::exists(trace.string() + ".vcd"));
    EXPECT_NE(slurp(trace).find("irq_accel"), std::string::npos);
}

// The trace, the timeline and the recording may go into the --out folder when it does not exist
// yet: the run makes it first. A rerun into it replaces them.
TEST(cli_accepts, output_files_in_an_out_folder_the_run_makes) {
    const fs::path out = scratch("files_in_new_out");
    const std::string files = " --trace " + (out / "irq.vcd").string() + " --timeline " +
                              (out / "timeline.json").string() + " --record " + (out / "run.db").string();
    for (int run = 0; run < 2; ++run) {
        const auto r = vp("--quiet --frames 1" + files + " --out " + out.string());
        ASSERT_EQ(r.status, 0) << "run " << run << ": " << r.err;
        EXPECT_TRUE(fs::exists(out / "report.json"));
        EXPECT_NE(slurp(out / "irq.vcd").find("irq_accel"), std::string::npos);
        EXPECT_TRUE(nlohmann::json::parse(slurp(out / "timeline.json")).contains("traceEvents"));
        EXPECT_EQ(hvp::testing::recording_db(out / "run.db")
                      .integer("SELECT value FROM run_info WHERE key = "
                               "'frames_done'"),
                  1);
    }
}

TEST(cli_messages, help_lists_the_new_options) {
    const auto r = vp("--help");
    EXPECT_EQ(r.status, 0);
    for (const char* opt : {"--force", "--save-frames", "every=N", "--trace", ".vcd", "--log-level", "--quiet"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}
