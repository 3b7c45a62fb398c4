#include "board_params.h"

#include "ddr2_grades.h"
#include "hvp/fw/harris_job.h"
#include "hvp/hw/harris_accel_regs.h"
#include "hvp/hw/ov7720_regs.h"
#include "ml501_board.h"

#include "harris/stereo.h"

#include <algorithm>
#include <cstdio>

namespace hvp::app {
namespace {

using config::param_def;
using config::param_type;

param_def boolean(std::string name, bool def, std::string what, std::string source) {
    param_def d;
    d.name = std::move(name);
    d.type = param_type::boolean;
    d.default_value = def;
    d.description = std::move(what);
    d.source = std::move(source);
    return d;
}

param_def integer(std::string name, uint64_t def, std::string unit, uint64_t lo, uint64_t hi, std::string what,
                  std::string source) {
    param_def d = boolean(std::move(name), false, std::move(what), std::move(source));
    d.type = param_type::integer;
    d.default_value = def;
    d.unit = std::move(unit);
    d.lo = double(lo);
    d.hi = double(hi);
    return d;
}

// An integer whose values are lo, lo + step, ..., hi.
param_def stepped(param_def d, uint64_t step) {
    d.step = step;
    return d;
}

param_def real(std::string name, double def, std::string unit, double lo, double hi, std::string what,
               std::string source) {
    param_def d = integer(std::move(name), 0, std::move(unit), 0, 0, std::move(what), std::move(source));
    d.type = param_type::real;
    d.default_value = def;
    d.lo = lo;
    d.hi = hi;
    return d;
}

param_def choice(std::string name, std::string def, std::vector<std::string> choices, std::string what,
                 std::string source) {
    param_def d = boolean(std::move(name), false, std::move(what), std::move(source));
    d.type = param_type::choice;
    d.default_value = std::move(def);
    d.choices = std::move(choices);
    return d;
}

// The stereo matcher (issue 14): the algorithm's fields (stereo::params' defaults), the
// matcher's timing and result BR (stereo_timing.h), the rig for 3D (stereo::rig).
void add_stereo_params(config::registry& r) {
    const stereo::params p;
    const stereo::rig rig;
    const stereo_timing t;
    const std::string doc = "docs/stereo-matching.md";
    r.add(boolean("stereo.enable", false,
                  "run the stereo matcher after NMS: matches.csv, the matching phase in the report (off: Table II's "
                  "frame)",
                  doc));
    r.add(choice("stereo.algorithm", stereo::to_string(p.algo), {"search", "relaxation"},
                 "row search with uniqueness and left-right checks, or Barnard-Thompson relaxation", doc));
    r.add(choice("stereo.cost", stereo::to_string(p.cost), {"sad", "census"}, "window cost over the RGB555 channels",
                 doc));
    r.add(stepped(integer("stereo.window", uint64_t(p.window), "px", 3, 15, "side of the cost window (odd)", doc), 2));
    r.add(integer("stereo.min_disparity", uint64_t(p.min_disparity), "px", 0, 255, "smallest disparity", doc));
    r.add(integer("stereo.max_disparity", uint64_t(p.max_disparity), "px", 0, 255, "largest disparity", doc));
    r.add(integer("stereo.row_tolerance", uint64_t(p.row_tolerance), "rows", 0, 7,
                  "relaxation: right corners within +- this many rows (cameras rectified)", doc));
    r.add(integer("stereo.uniqueness_q8", uint64_t(p.uniqueness_q8), "1/256", 1, 256,
                  "search: best cost * 256 <= second best * this", doc));
    r.add(boolean("stereo.lr_check", p.lr_tolerance >= 0, "search: the left-right consistency check", doc));
    r.add(integer("stereo.lr_tolerance", uint64_t(std::max(p.lr_tolerance, 0)), "px", 0, 7,
                  "search: the left-right check's tolerance", doc));
    r.add(boolean("stereo.subpixel", p.subpixel, "search: 1/16 px from a parabola through three costs", doc));
    r.add(integer("stereo.candidates", uint64_t(p.max_candidates), "", 1, 32,
                  "relaxation: right corners kept per left corner", doc));
    r.add(integer("stereo.cost_shift", uint64_t(p.cost_shift), "", 0, 15, "relaxation: weight = recip[cost >> this]",
                  doc));
    r.add(integer("stereo.iterations", uint64_t(p.iterations), "", 0, 64, "relaxation: sweeps", doc));
    r.add(integer("stereo.radius", uint64_t(p.radius), "px", 1, 63, "relaxation: neighbourhood half side", doc));
    r.add(integer("stereo.support_tolerance", uint64_t(p.support_tolerance), "px", 0, 7,
                  "relaxation: a neighbour supports a disparity within this", doc));
    r.add(integer("stereo.a_q4", uint64_t(p.a_q4), "1/16", 0, 255, "relaxation: A of p <- p (A + B q)", doc));
    r.add(integer("stereo.b_q4", uint64_t(p.b_q4), "1/16", 0, 255, "relaxation: B of p <- p (A + B q)", doc));
    r.add(integer("stereo.accept_q15", uint64_t(p.accept_q15), "1/32768", 1, 32768,
                  "relaxation: a label is accepted at this probability", doc));
    r.add(integer("stereo.result_entries", t.result_entries, "matches", 1, 1024, "matches the result BR holds",
                  "assumption (the coordinate BRs' 1024)"));
    r.add(
        integer("stereo.cost_lanes", t.cost_lanes, "costs/clock", 1, 64, "window costs started a clock", "assumption"));
    r.add(integer("stereo.cost_depth", t.cost_depth, "clocks", 1, 64, "cost pipeline stages", "derived (" + doc + ")"));
    r.add(integer("stereo.support_lanes", t.support_lanes, "terms/clock", 1, 64,
                  "relaxation: support terms accumulated a clock", "assumption"));
    r.add(integer("stereo.update_depth", t.update_depth, "clocks", 1, 64, "relaxation: update pipeline stages",
                  "derived (" + doc + ")"));
    r.add(integer("stereo.focal_px", uint64_t(rig.focal_px), "px", 1, 100000,
                  "the rig's focal length at the frame's width", "assumption: 3.6 mm lens, 6 um pixels at VGA"));
    r.add(integer("stereo.baseline_mm", uint64_t(rig.baseline_mm), "mm", 1, 10000, "the rig's baseline",
                  "assumption about the robot"));
    r.add(integer("fw.stereo_timeout_us", 200000, "us", 1, 100000000,
                  "how long the firmware waits for the stereo matcher (a relaxation with many candidates, a "
                  "large radius and many iterations can take seconds)",
                  "assumption"));
}

const char* arch_name(accel_arch a) { return a == accel_arch::dedicated ? "dedicated" : "shared"; }

config::registry make() {
    const board_config b;
    const accel_timing& t = b.timing;
    const fw::job_config j;
    std::vector<std::string> grades;
    for (const auto& g : ddr2_grades()) grades.emplace_back(g.speed);
    const std::string iv = "paper, section IV";
    config::registry r;
    r.add(real("board.clock_mhz", b.clock_mhz, "MHz", 10, 500,
               "system clock: controller, accelerator, MIG user side (--clock-mhz)", "paper, section VI"));
    r.add(choice("accel.arch", arch_name(b.arch), {"shared", "dedicated"},
                 "shared: one set of feeding BRs, phases in turn; dedicated: BRs per module, all at once (--arch)",
                 iv));
    r.add(integer("accel.sogp.depth", t.sogp_depth, "clocks", 1, 64, "SOGP pipeline stages", "paper, section IV-A"));
    r.add(integer("accel.cm.depth", t.cm_depth, "clocks", 1, 64, "CM pipeline stages", "paper, section IV-B"));
    r.add(integer("accel.nms.depth", t.nms_depth, "clocks", 1, 64, "NMS pipeline stages", "derived (docs/timing.md)"));
    r.add(boolean("accel.sogp.drains_per_row", t.sogp_drains_per_row,
                  "the SOGP pipeline empties at the end of each row", "paper, Table II"));
    r.add(boolean("accel.cm.drains_per_row", t.cm_drains_per_row, "the CM pipeline empties at the end of each row",
                  "paper, Table II"));
    r.add(boolean("accel.nms.drains_per_row", t.nms_drains_per_row, "the NMS pipeline empties at the end of each row",
                  "paper, Table II"));
    r.add(stepped(integer("accel.data_buffer_bits", t.data_buffer_bits, "bits", burst_bits, 4096,
                          "output data buffer, written to DDR2 when full: whole 256-bit BL4 DDR2 bursts", iv),
                  burst_bits));
    r.add(boolean("accel.per_buffer_writes", t.per_buffer_writes,
                  "accurate mode: each data buffer is its own DDR2 transaction (--accurate)", "assumption"));
    r.add(choice("ddr2.grade", default_ddr2_grade().speed, grades, "the SODIMM's speed grade (--ddr2)",
                 "Micron datasheet; ML501 MIG reference build"));
    r.add(integer("mig.clock_ratio", b.mig_clock_ratio, "", 1, 4,
                  "memory clocks per system clock: DDR2 at system clock x ratio, 128 x ratio bits a system clock "
                  "(1: the paper; 2: ML501 reference build, DDR2-400 at 200 MHz; 4: DDR2-800 at 400 MHz)",
                  "paper, section VI (128 bits a clock); ML501 MIG reference build"));
    r.add(integer("mig.sync_quantum_clocks", b.mig_sync_quantum_clocks, "clocks", 0, 100000000,
                  "time order: an access this many system clocks or more ahead of its initiator's time waits until it "
                  "is this close, so that other initiators' earlier accesses are served first (0: call order)",
                  "model choice (docs/memory.md)"));
    const char* ug086 = "Xilinx MIG user guide (UG086); docs/memory.md";
    r.add(
        stepped(integer("mig.burst_length", b.mig_burst_length, "", 4, 8, "DDR2 burst length: BL4 or BL8", ug086), 4));
    r.add(boolean("mig.posted_writes", b.mig_posted_writes,
                  "a write returns once the write-data FIFO has its data (false: once it is on the memory bus)",
                  ug086));
    r.add(integer("mig.wdf_depth", b.mig_wdf_depth, "words", 2, 4096,
                  "write-data FIFO depth, 128-bit words (at least a burst: 2 at BL4, 4 at BL8)", ug086));
    r.add(integer("mig.cmd_latency_clocks", b.mig_cmd_latency, "memory clocks", 0, 1000,
                  "the MIG's pipeline from its user interface to the controller (the paper gives none)", ug086));
    r.add(integer("mig.read_latency_clocks", b.mig_read_latency, "memory clocks", 0, 1000,
                  "the MIG's pipeline from the memory bus to the read data's valid (the paper gives none)", ug086));
    r.add(boolean("ddr2.refresh", b.ddr2_refresh,
                  "the refresh counter runs (an AUTO REFRESH every tREFI); false: none, as a what-if",
                  "Micron MT47H32M16 datasheet (tREFI 7.8 us)"));
    r.add(integer("sensor.xclk_hz", b.sensor_xclk_hz, "Hz", 10000000, 48000000, "both OV7720s' XCLK",
                  "OV7720 datasheet (typical 24 MHz)"));
    r.add(integer("sensor.right.phase_offset_ns", uint64_t(b.right_sensor_offset.to_seconds() * 1e9 + 0.5), "ns", 0,
                  100000000,
                  "start of the right sensor's first frame after the left's (they run free; at most three frame "
                  "times, which the first capture waits within fw.capture_timeout_us)",
                  "assumption"));
    r.add(boolean("display.refresh_always", b.dvi_refresh_always,
                  "the DVI driver scans DDR2 every 60 Hz refresh, not only for a presented frame", "assumption"));
    r.add(boolean("board.fitted.left_sensor", b.fit_left_sensor, "the left OV7720 is on its header", "ML501 board"));
    r.add(boolean("board.fitted.right_sensor", b.fit_right_sensor, "the right OV7720 is on its header", "ML501 board"));
    r.add(boolean("board.fitted.dvi_encoder", b.fit_dvi_encoder, "the CH7301C DVI encoder is fitted", "ML501 board"));
    r.add(integer("fw.threshold", j.threshold, "", 0, 0xFFFFFFFFull, "CM threshold of a corner (--threshold)",
                  "docs/harris-fixed-point.md (assumption)"));
    r.add(boolean("fw.sccb_fast", j.sccb_fast != 0, "SCCB and I2C at 400 kHz instead of 100 kHz",
                  "docs/camera-display.md (the I2C master's CTRL.FAST)"));
    r.add(integer("fw.clkrc", j.clkrc, "", 0, 127,
                  "the sensors' CLKRC: PCLK = XCLK x 4 / (2 (CLKRC[5:0] + 1)), XCLK x 4 with bit 6",
                  "OV7720 datasheet"));
    r.add(integer("fw.phase_timeout_us", j.phase_timeout_us, "us", 1, 100000000,
                  "how long the firmware waits for an accelerator phase", "assumption"));
    r.add(integer(
        "fw.capture_timeout_us", j.capture_timeout_us, "us", 1, 100000000,
        "how long the firmware waits for a stereo capture: up to three sensor frame times (100 ms at the default "
        "CLKRC; raise it with a slower fw.clkrc or sensor.xclk_hz: 3.2 s at fw.clkrc=63)",
        "assumption"));
    r.add(integer("accel.coord_capacity", t.coord_capacity, "corners", 1, accel_regs::coord_entries,
                  "entries of each image's coordinate BR: the first corners found are kept, the rest dropped "
                  "(COORD_CAPACITY tells the firmware)",
                  "paper, section IV-C (1024)"));
    r.add(integer("accel.sogp.feeding_brs", t.sogp_feeding_brs, "BRs", 5, 48,
                  "SOGP's feeding BRs, 1 a row: the 5-row window and spare rows read ahead (5: none)", iv));
    r.add(stepped(integer("accel.cm.feeding_brs", t.cm_feeding_brs, "BRs", 15, 48,
                          "CM's feeding BRs, 3 a row: the 5-row window and spare rows (15: none)", iv),
                  3));
    r.add(stepped(integer("accel.nms.feeding_brs", t.nms_feeding_brs, "BRs", 14, 48,
                          "NMS's feeding BRs, 2 a row: the 7-row window and spare rows (14: none)", iv),
                  2));
    r.add(choice("sensor.resolution", j.qvga ? "qvga" : "vga", {"vga", "qvga"},
                 "the sensors' output, set by the firmware over SCCB: vga 640x480, qvga 320x240 (COM7[6], the array "
                 "2x2-averaged); the whole board runs at it",
                 "OV7720 datasheet (COM7); Linux ov772x (QVGA window and timing)"));
    r.add(integer("host.threads", b.host_threads, "threads", 1, 8,
                  "host threads for the accelerator's arithmetic, the simulation's own included (at most the cores "
                  "harris-vp may run on): a shared phase's rows are cut into bands computed at once; every result "
                  "is the same for any number",
                  "host (not a model parameter; docs/benchmarks.md)"));
    r.add(real("record.window_us", 10.0, "us", 0.1, 1000000,
               "window of --record's counters and --trace's DDR2 bandwidth (docs/observability.md)", "assumption"));
    add_stereo_params(r);
    // fw.pipeline (issue 13): the pipelined firmware.
    r.add(choice("fw.pipeline", j.overlap ? "overlap" : "sequential", {"sequential", "overlap"},
                 "sequential: capture, process and show one stereo frame at a time (Table II's reference); overlap: "
                 "capture frame n+1 while frame n is processed and frame n-1 shown (docs/platform.md)",
                 "assumption (issue 13)"));
    return r;
}

}  // namespace

namespace {

// "name=value (origin)": a value as a refusal of two parameters names it, with where it
// came from, since either may be a default or come from a file.
std::string given(const config::settings& s, const std::string& name) {
    return name + "=" + config::value_text(s.value(name)) + " (" + config::origin_name(s.origin_of(name)) + ")";
}

}  // namespace

std::string combination_problem(const config::settings& s) {
    const bool dedicated = s.choice("accel.arch") == "dedicated";
    const accel_timing defaults;
    // Whole rows of BRs (1, 3 and 2 a row) are the parameters' steps, refused by the registry.
    struct brs {
        const char* name;
        unsigned paper;
    } const sets[] = {{"accel.sogp.feeding_brs", defaults.sogp_feeding_brs},
                      {"accel.cm.feeding_brs", defaults.cm_feeding_brs},
                      {"accel.nms.feeding_brs", defaults.nms_feeding_brs}};
    for (const brs& b : sets) {
        const uint64_t n = s.integer(b.name);
        // The dedicated model passes rows module to module in lock step, one spare slot each.
        if (dedicated && n < b.paper)
            return given(s, b.name) + " leaves " + given(s, "accel.arch") + " no spare row (" +
                   std::to_string(b.paper) + " at least)";
    }
    return "";
}

const config::registry& board_params() {
    static const config::registry r = make();
    return r;
}

void apply(const config::settings& s, board_config& b, fw::job_config& j) {
    b.clock_mhz = s.real("board.clock_mhz");
    b.arch = s.choice("accel.arch") == "dedicated" ? accel_arch::dedicated : accel_arch::shared;
    b.timing.sogp_depth = unsigned(s.integer("accel.sogp.depth"));
    b.timing.cm_depth = unsigned(s.integer("accel.cm.depth"));
    b.timing.nms_depth = unsigned(s.integer("accel.nms.depth"));
    b.timing.sogp_drains_per_row = s.flag("accel.sogp.drains_per_row");
    b.timing.cm_drains_per_row = s.flag("accel.cm.drains_per_row");
    b.timing.nms_drains_per_row = s.flag("accel.nms.drains_per_row");
    b.timing.data_buffer_bits = unsigned(s.integer("accel.data_buffer_bits"));
    b.timing.per_buffer_writes = s.flag("accel.per_buffer_writes");
    b.timing.coord_capacity = unsigned(s.integer("accel.coord_capacity"));
    b.timing.sogp_feeding_brs = unsigned(s.integer("accel.sogp.feeding_brs"));
    b.timing.cm_feeding_brs = unsigned(s.integer("accel.cm.feeding_brs"));
    b.timing.nms_feeding_brs = unsigned(s.integer("accel.nms.feeding_brs"));
    b.memory_grade = find_ddr2_grade(s.choice("ddr2.grade"));
    b.mig_clock_ratio = unsigned(s.integer("mig.clock_ratio"));
    b.mig_sync_quantum_clocks = s.integer("mig.sync_quantum_clocks");
    b.mig_burst_length = unsigned(s.integer("mig.burst_length"));
    b.mig_posted_writes = s.flag("mig.posted_writes");
    b.mig_wdf_depth = unsigned(s.integer("mig.wdf_depth"));
    b.mig_cmd_latency = unsigned(s.integer("mig.cmd_latency_clocks"));
    b.mig_read_latency = unsigned(s.integer("mig.read_latency_clocks"));
    b.ddr2_refresh = s.flag("ddr2.refresh");
    b.sensor_xclk_hz = s.integer("sensor.xclk_hz");
    b.right_sensor_offset = sc_core::sc_time(double(s.integer("sensor.right.phase_offset_ns")), sc_core::SC_NS);
    b.dvi_refresh_always = s.flag("display.refresh_always");
    b.host_threads = unsigned(s.integer("host.threads"));
    b.fit_left_sensor = s.flag("board.fitted.left_sensor");
    b.fit_right_sensor = s.flag("board.fitted.right_sensor");
    b.fit_dvi_encoder = s.flag("board.fitted.dvi_encoder");
    j.dedicated = b.arch == accel_arch::dedicated;  // the firmware runs PHASE_ALL on that board
    j.threshold = uint32_t(s.integer("fw.threshold"));
    j.sccb_fast = s.flag("fw.sccb_fast") ? 1 : 0;
    j.clkrc = uint8_t(s.integer("fw.clkrc"));
    j.phase_timeout_us = s.integer("fw.phase_timeout_us");
    j.capture_timeout_us = s.integer("fw.capture_timeout_us");
    j.qvga = s.choice("sensor.resolution") == "qvga";
    j.width = j.qvga ? ov7720_regs::qvga.width : ov7720_regs::vga.width;
    j.height = j.qvga ? ov7720_regs::qvga.height : ov7720_regs::vga.height;
    j.overlap = s.choice("fw.pipeline") == "overlap";
    apply_stereo(s, b, j);
}

stereo::params stereo_params(const config::settings& s) {
    stereo::params p;
    p.algo = stereo::parse_algorithm(s.choice("stereo.algorithm"));
    p.cost = stereo::parse_cost(s.choice("stereo.cost"));
    p.window = int(s.integer("stereo.window"));
    p.min_disparity = int(s.integer("stereo.min_disparity"));
    p.max_disparity = int(s.integer("stereo.max_disparity"));
    p.row_tolerance = int(s.integer("stereo.row_tolerance"));
    p.uniqueness_q8 = int(s.integer("stereo.uniqueness_q8"));
    p.lr_tolerance = s.flag("stereo.lr_check") ? int(s.integer("stereo.lr_tolerance")) : -1;
    p.subpixel = s.flag("stereo.subpixel");
    p.max_candidates = int(s.integer("stereo.candidates"));
    p.cost_shift = int(s.integer("stereo.cost_shift"));
    p.iterations = int(s.integer("stereo.iterations"));
    p.radius = int(s.integer("stereo.radius"));
    p.support_tolerance = int(s.integer("stereo.support_tolerance"));
    p.a_q4 = int(s.integer("stereo.a_q4"));
    p.b_q4 = int(s.integer("stereo.b_q4"));
    p.accept_q15 = int(s.integer("stereo.accept_q15"));
    return p;
}

stereo::rig stereo_rig(const config::settings& s) {
    stereo::rig r;
    r.focal_px = int(s.integer("stereo.focal_px"));
    r.baseline_mm = int(s.integer("stereo.baseline_mm"));
    return r;
}

std::string board_problem(const config::settings& s) {
    // accel.data_buffer_bits (whole bursts) and mig.burst_length (4 or 8) are stepped
    // parameters: the registry refuses other values.
    const uint64_t bl = s.integer("mig.burst_length");
    if (const uint64_t words = s.integer("mig.wdf_depth"); words < bl / 2)
        return given(s, "mig.wdf_depth") + " holds less than one burst of " + given(s, "mig.burst_length") + ": " +
               std::to_string(bl / 2) + " words";
    return "";
}

std::string capture_timeout_warning(const config::settings& s) {
    // The sensor's PCLK as its model has it (ov7720_regs.h); the firmware leaves COM4's PLL at
    // its reset 4x (COM4_RESET, docs/camera-display.md).
    namespace ov = ov7720_regs;
    const double pclk_hz = double(s.integer("sensor.xclk_hz")) * ov::pll_factor(ov::COM4_RESET) /
                           ov::clkrc_divider(uint8_t(s.integer("fw.clkrc")));
    const ov::resolution& res = s.choice("sensor.resolution") == "qvga" ? ov::qvga : ov::vga;
    const double frame_ms = double(res.pclk_per_line) * res.lines_per_frame / pclk_hz * 1e3;
    const double timeout_ms = double(s.integer("fw.capture_timeout_us")) / 1e3;
    if (timeout_ms >= 3 * frame_ms) return "";
    char frame[32];
    std::snprintf(frame, sizeof frame, "%.1f", frame_ms);
    return given(s, "fw.capture_timeout_us") + " is less than three sensor frame times (3 x " + frame + " ms at " +
           given(s, "fw.clkrc") + " and " + given(s, "sensor.xclk_hz") + "): a stereo capture may time out";
}

std::string timeout_hint(const std::string& failure) {
    if (failure.find(": timed out after ") == std::string::npos) return "";
    // The firmware's step names (harris_job.cpp, pipelined_job.cpp, stereo_step.cpp).
    const std::pair<const char*, const char*> steps[] = {{"stereo matching", "fw.stereo_timeout_us"},
                                                         {"phase on the", "fw.phase_timeout_us"},
                                                         {"stereo capture", "fw.capture_timeout_us"}};
    for (const auto& [step, param] : steps)
        if (failure.find(step) != std::string::npos) return std::string(" (") + param + " sets the limit)";
    return "";
}

std::string stereo_problem(const config::settings& s) {
    // The one check between two parameters, in their names (the rest are each one's range).
    if (s.integer("stereo.min_disparity") > s.integer("stereo.max_disparity"))
        return given(s, "stereo.min_disparity") + " is above " + given(s, "stereo.max_disparity");
    try {
        stereo_params(s).validate();
        stereo_rig(s).validate();
    } catch (const std::invalid_argument& e) {
        return std::string("stereo.*: ") + e.what();
    }
    return "";
}

void apply_stereo(const config::settings& s, board_config& b, fw::job_config& j) {
    b.stereo.result_entries = unsigned(s.integer("stereo.result_entries"));
    b.stereo.cost_lanes = unsigned(s.integer("stereo.cost_lanes"));
    b.stereo.cost_depth = unsigned(s.integer("stereo.cost_depth"));
    b.stereo.support_lanes = unsigned(s.integer("stereo.support_lanes"));
    b.stereo.update_depth = unsigned(s.integer("stereo.update_depth"));
    const stereo::params p = stereo_params(s);
    fw::stereo_config& c = j.stereo;
    c.enabled = s.flag("stereo.enable");
    c.relaxation = p.algo == stereo::algorithm::relaxation;
    c.census = p.cost == stereo::cost_kind::census;
    c.subpixel = p.subpixel;
    c.window = uint32_t(p.window);
    c.min_disparity = uint32_t(p.min_disparity);
    c.max_disparity = uint32_t(p.max_disparity);
    c.uniqueness_q8 = uint32_t(p.uniqueness_q8);
    c.lr_tolerance = p.lr_tolerance;
    c.row_tolerance = uint32_t(p.row_tolerance);
    c.candidates = uint32_t(p.max_candidates);
    c.cost_shift = uint32_t(p.cost_shift);
    c.iterations = uint32_t(p.iterations);
    c.radius = uint32_t(p.radius);
    c.support_tolerance = uint32_t(p.support_tolerance);
    c.a_q4 = uint32_t(p.a_q4);
    c.b_q4 = uint32_t(p.b_q4);
    c.accept_q15 = uint32_t(p.accept_q15);
    c.result_limit = b.stereo.result_entries;
    c.timeout_us = s.integer("fw.stereo_timeout_us");
}

}  // namespace hvp::app
