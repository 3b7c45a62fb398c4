// The stereo matcher model: its registers and refusals, its clocks on small frames
// against counts worked out by hand from the mechanisms stereo_matcher.cpp describes,
// and its matches against the core's match_frame, word for word in the result BR.
#include "stereo_matcher.h"
#include "block_ram.h"
#include "harris/stereo.h"
#include "hvp/hw/harris_accel_regs.h"
#include "hvp/hw/stereo_matcher_regs.h"
#include "reg_port.h"
#include "row_layout.h"
#include "sc_testing.h"
#include "test_memory.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <random>

using namespace sc_core;
using namespace hvp::stereo_regs;

namespace {

const sc_time clk(10, SC_NS);
constexpr uint32_t right_base = 1u << 20;

struct bench : sc_module {
    tlm_utils::simple_initiator_socket<bench> cpu{"cpu"};
    hvp::stereo_matcher matcher;
    test_memory memory;
    hvp::block_ram coord_left, coord_right;

    explicit bench(sc_module_name n, const hvp::stereo_timing& t = {})
        : sc_module(n),
          matcher("matcher", clk, t),
          memory("memory", 4 << 20, clk),
          coord_left("coord_left", 32, 32, 1024, clk),
          coord_right("coord_right", 32, 32, 1024, clk) {
        cpu.bind(matcher.socket);
        matcher.mem.bind(memory.socket);
        matcher.attach_coordinate_brs(coord_left, coord_right);
        memory.read_clocks_per_byte = 1;
    }
    void write(uint32_t reg, uint32_t v) { access(tlm::TLM_WRITE_COMMAND, reg, v); }
    uint32_t read(uint32_t reg) {
        uint32_t v = 0;
        access(tlm::TLM_READ_COMMAND, reg, v);
        return v;
    }
    void access(tlm::tlm_command cmd, uint32_t reg, uint32_t& v) {
        sc_time d = SC_ZERO_TIME;
        ASSERT_EQ(hvp::test::transport(cpu, cmd, reg, &v, 4, d), tlm::TLM_OK_RESPONSE)
            << "register 0x" << std::hex << reg;
        wait(d);
    }
    void load(const harris::image555& img, uint32_t base) {
        const auto l = hvp::layout::layout_for(uint32_t(img.width));
        for (std::size_t r = 0; r < img.height; ++r)
            hvp::layout::pack_raw(&img.pixels[r * img.width], img.width, &memory.bytes[base + r * 8192 + l.raw_offset]);
    }
    void corners(hvp::block_ram& br, const std::vector<harris::corner>& cs) {
        for (std::size_t i = 0; i < cs.size(); ++i) {
            const uint32_t e = hvp::accel_regs::coord_entry(uint32_t(cs[i].row), uint32_t(cs[i].col));
            br.write(i * 4, &e, 4);
        }
    }
    // Programs a frame and its corners; the algorithm's fields keep their reset values.
    void setup(uint32_t w, uint32_t h, uint32_t nl, uint32_t nr) {
        write(LEFT_BASE, 0);
        write(RIGHT_BASE, right_base);
        write(ROW_STRIDE, 8192);
        write(WIDTH, w);
        write(HEIGHT, h);
        write(LEFT_COUNT, nl);
        write(RIGHT_COUNT, nr);
    }
    // Starts a run and waits for its interrupt; returns the clocks it took.
    uint64_t run(uint32_t ctrl) {
        const sc_time t0 = sc_time_stamp();
        write(CTRL, ctrl | CTRL_START | CTRL_IRQ_EN);
        if (!matcher.irq.read()) wait(matcher.irq.posedge_event());
        const uint64_t clocks = uint64_t((sc_time_stamp() - t0) / clk + 0.5);
        write(STATUS, STATUS_DONE);
        return clocks;
    }
    std::vector<stereo::match> results() {
        std::vector<stereo::match> out;
        for (uint32_t i = 0; i < matcher.last_stats().matches_stored; ++i) {
            uint32_t e[result_words];
            matcher.result_br().read(i * result_entry_bytes, e, sizeof e);
            out.push_back({int32_t(hvp::accel_regs::coord_row(e[0])), int32_t(hvp::accel_regs::coord_col(e[0])),
                           int32_t(hvp::accel_regs::coord_row(e[1])), int32_t(hvp::accel_regs::coord_col(e[1])),
                           int32_t(result_disparity(e[2])), result_score(e[2])});
        }
        return out;
    }
};

// Random RGB555 texture; the right view is the left shifted `d` columns to the left.
std::pair<harris::image555, harris::image555> shifted_pair(std::size_t w, std::size_t h, int d) {
    std::mt19937 rng(7);
    harris::image555 l(w, h), r(w, h);
    for (auto& p : l.pixels) p = harris::pack_rgb555(rng() % 32, rng() % 32, rng() % 32);
    for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) r.at(y, x) = x + d < w ? l.at(y, x + d) : l.at(y, x);
    return {l, r};
}

TEST(stereo_matcher, id_and_reset_values_are_the_cores_defaults) {
    bench b("b");
    hvp::testing::run([&] {
        EXPECT_EQ(b.read(ID), id_value);
        EXPECT_EQ(b.read(STATUS), 0u);
        EXPECT_EQ(b.read(CTRL), CTRL_SUBPIXEL);
        EXPECT_EQ(b.read(WINDOW), 5u);
        EXPECT_EQ(b.read(DISPARITY), disparity_field(0, 112));
        EXPECT_EQ(b.read(SEARCH), search_field(210, 1));
        EXPECT_EQ(b.read(RELAX_A), relax_a_field(1, 8, 6, 1));
        EXPECT_EQ(b.read(RELAX_B), relax_b_field(10, 15, 5, 48));
        EXPECT_EQ(b.read(ACCEPT_Q15), 22938u);
        EXPECT_EQ(b.read(RESULT_CAPACITY), 1024u);
        EXPECT_EQ(b.read(RESULT_LIMIT), 1024u);
    });
    const stereo::params p;
    EXPECT_EQ(p.window, 5);
    EXPECT_EQ(p.max_disparity, 112);
    EXPECT_EQ(p.uniqueness_q8, 210);
    EXPECT_EQ(p.accept_q15, 22938);
}

TEST(stereo_matcher, misprogramming_is_refused_with_an_error_code_and_a_warning) {
    bench b("b");
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] {
        auto refused = [&](uint32_t code) {
            b.write(CTRL, CTRL_START | CTRL_IRQ_EN);
            EXPECT_EQ(b.read(ERROR_CODE), code);
            EXPECT_TRUE(b.read(STATUS) & STATUS_ERROR);
            EXPECT_FALSE(b.read(STATUS) & STATUS_BUSY);
            wait(SC_ZERO_TIME);
            EXPECT_TRUE(b.matcher.irq.read());  // errors interrupt too
            b.write(STATUS, STATUS_ERROR);
        };
        b.setup(64, 16, 0, 0);
        b.write(WINDOW, 4);
        refused(ERR_BAD_PARAMS);  // an even window
        b.write(WINDOW, 5);
        b.write(DISPARITY, disparity_field(20, 10));
        refused(ERR_BAD_PARAMS);  // min above max
        b.write(DISPARITY, disparity_field(0, 15));
        b.write(WIDTH, 6);
        refused(ERR_BAD_SIZE);
        b.write(WIDTH, 64);
        b.write(RIGHT_BASE, 4096);
        refused(ERR_BAD_ADDRESS);
        b.write(RIGHT_BASE, right_base);
        b.write(LEFT_COUNT, 1025);
        refused(ERR_BAD_CORNERS);
        b.write(LEFT_COUNT, 0);
        b.write(RESULT_LIMIT, 1025);
        refused(ERR_BAD_PARAMS);
    });
    EXPECT_TRUE(hvp::testing::reported("bad matching parameter"));
    EXPECT_TRUE(hvp::testing::reported("bad corner list"));
}

TEST(stereo_matcher, corners_out_of_raster_order_are_refused_before_any_transfer) {
    bench b("b");
    hvp::testing::expect_reports expect;
    b.corners(b.coord_left, {{8, 40, 0}, {8, 30, 0}});
    hvp::testing::run([&] {
        b.setup(64, 16, 2, 0);
        b.write(CTRL, CTRL_START | CTRL_IRQ_EN);
        // Refused at the write, as every other bad setting: never busy, nothing started.
        EXPECT_EQ(b.read(ERROR_CODE), ERR_BAD_CORNERS);
        EXPECT_EQ(b.read(STATUS) & (STATUS_ERROR | STATUS_BUSY), STATUS_ERROR);
        wait(SC_ZERO_TIME);
        EXPECT_TRUE(b.matcher.irq.read());
    });
    EXPECT_EQ(b.memory.reads, 0u);
}

// One left corner at (8, 40) of a 64x16 frame whose right view is shifted by 6, window 5,
// disparities 0..15. The memory takes a clock a byte: a raw row of 64 px is 120 bytes.
//  - rows 6..10 (the corner's row +- 2) of both images: 5 x (120 + 120) = 1200 clocks waited;
//  - 1 clock reads the corner from the coordinate BR;
//  - left-to-right scan: d = 0..15 (16 costs): 5 fill + 16 + 7 drain = 28;
//  - right-to-left scan from x = 34: e = 0..min(15, 63 - 2 - 34) (16 costs): 28 again.
// 1200 + 1 + 28 + 28 = 1257.
TEST(stereo_matcher, search_clocks_of_one_corner_worked_out_by_hand) {
    bench b("b");
    const auto [l, r] = shifted_pair(64, 16, 6);
    b.load(l, 0);
    b.load(r, right_base);
    const std::vector<harris::corner> left = {{8, 40, 0}};
    b.corners(b.coord_left, left);
    uint64_t clocks = 0;
    hvp::testing::run([&] {
        b.setup(64, 16, 1, 0);
        b.write(DISPARITY, disparity_field(0, 15));
        clocks = b.run(CTRL_SUBPIXEL);
        EXPECT_EQ(b.read(CYCLES_TOTAL), 1257u);
        EXPECT_EQ(b.read(CYCLES_BUSY), 32u);
        EXPECT_EQ(b.read(CYCLES_MEM), 1200u);
        EXPECT_EQ(b.read(MATCHES_FOUND), 1u);
        EXPECT_EQ(b.read(MATCHES_STORED), 1u);
    });
    EXPECT_EQ(clocks, 1257u);  // START to the interrupt
    const hvp::stereo_stats& st = b.matcher.last_stats();
    EXPECT_EQ(st.fill, 10u);
    EXPECT_EQ(st.drain, 14u);
    EXPECT_EQ(st.coord_reads, 1u);
    EXPECT_EQ(st.rows_read, 5u);
    EXPECT_EQ(st.transactions, 10u);
    EXPECT_EQ(st.bytes_read, 1200u);
    EXPECT_EQ(st.busy + st.fill + st.drain + st.coord_reads + st.scan + st.accept + st.mem_wait, st.cycles);
    stereo::params p;
    p.max_disparity = 15;
    const auto want = stereo::match_frame(l, r, left, {}, p);
    ASSERT_EQ(want.matches.size(), 1u);
    EXPECT_EQ(want.matches[0].disparity_q4 / 16, 6);
    EXPECT_EQ(b.results(), want.matches);
}

// Two corners on rows 3 and 12 of a 64x16 frame: rows 1..5 and 10..14 are read (not
// 6..9), and the second corner's rows are read while the first is computed only as
// the band allows: band = 2 x 2 + 2 = 6 rows, so row 10 may be read once row 4 is
// free, i.e. once the first corner (the last that could need row 4) is done.
//  - rows 1..5: 1200 clocks; corner 1 at (3, 20): 1 + scans of d = 0..15 and e =
//    0..15 (63 - 2 - x >= 15 for any x <= 46): 1 + 28 + 28 = 57, done at 1257;
//  - row 10 is issued at 1257: rows 10..14 take 1200, so corner 2 starts at 2457;
//    it waited 2457 - 1257 = 1200; corner 2 at (12, 40): 57 again: 2514.
TEST(stereo_matcher, rows_no_corner_needs_are_skipped_and_the_band_bounds_the_prefetch) {
    bench b("b");
    const auto [l, r] = shifted_pair(64, 16, 6);
    b.load(l, 0);
    b.load(r, right_base);
    const std::vector<harris::corner> left = {{3, 20, 0}, {12, 40, 0}};
    b.corners(b.coord_left, left);
    hvp::testing::run([&] {
        b.setup(64, 16, 2, 0);
        b.write(DISPARITY, disparity_field(0, 15));
        b.run(CTRL_SUBPIXEL);
    });
    const hvp::stereo_stats& st = b.matcher.last_stats();
    EXPECT_EQ(st.rows_read, 10u);
    EXPECT_EQ(st.mem_wait, 2400u);
    EXPECT_EQ(st.cycles, 2514u);
    stereo::params p;
    p.max_disparity = 15;
    EXPECT_EQ(b.results(), stereo::match_frame(l, r, left, {}, p).matches);
}

// Relaxation (the matcher's other fields at their reset values) on a 64x16 shifted pair with
// these corners and `sweeps` iterations; the pair is returned for the reference to check against.
std::pair<harris::image555, harris::image555> run_relaxation(bench& b, const std::vector<harris::corner>& left,
                                                             const std::vector<harris::corner>& right,
                                                             uint32_t sweeps) {
    auto pair = shifted_pair(64, 16, 6);
    b.load(pair.first, 0);
    b.load(pair.second, right_base);
    b.corners(b.coord_left, left);
    b.corners(b.coord_right, right);
    hvp::testing::run([&] {
        b.setup(64, 16, uint32_t(left.size()), uint32_t(right.size()));
        b.write(DISPARITY, disparity_field(0, 15));
        b.write(RELAX_B, relax_b_field(sweeps, 15, 5, 48));
        b.run(CTRL_RELAXATION);
    });
    return pair;
}

// Relaxation: one left corner at (8, 40), right corners at (7, 33), (8, 34) and (12, 30)
// (the last outside the row band of +- 1), 2 sweeps.
//  - rows 5..11 (the row +- 2 +- 1): 7 x 240 = 1680 clocks waited;
//  - 1 clock for the left corner; the right BR is read from its first entry to the last
//    of the band: 2 entries, 2 clocks; 2 candidates x 5 columns = 10 clocks, 7 drain,
//    2 divisions (their initial probabilities): 1 + 2 + 10 + 7 + 2 = 22;
//  - each sweep: no neighbours (0 support terms), 2 + 1 divisions, 19 drain: 22, twice;
//  - 1 clock picks the label. 1680 + 22 + 44 + 1 = 1747.
TEST(stereo_matcher, relaxation_clocks_worked_out_by_hand) {
    bench b("b");
    const std::vector<harris::corner> left = {{8, 40, 0}}, right = {{7, 33, 0}, {8, 34, 0}, {12, 30, 0}};
    const auto [l, r] = run_relaxation(b, left, right, 2);
    const hvp::stereo_stats& st = b.matcher.last_stats();
    EXPECT_EQ(st.mem_wait, 1680u);
    EXPECT_EQ(st.scan, 2u);
    EXPECT_EQ(st.work.candidates, 2u);
    EXPECT_EQ(st.accept, 1u);
    EXPECT_EQ(st.cycles, 1747u);
    EXPECT_EQ(st.busy + st.fill + st.drain + st.coord_reads + st.scan + st.accept + st.mem_wait, st.cycles);
    stereo::params p;
    p.algo = stereo::algorithm::relaxation;
    p.max_disparity = 15;
    p.iterations = 2;
    const auto want = stereo::match_frame(l, r, left, right, p);
    EXPECT_EQ(b.results(), want.matches);
    EXPECT_EQ(st.work.divisions, want.work.divisions);
}

// A left corner with no right corner in its row band has no labels: the sweeps have nothing to
// update, so they cost nothing, not update_depth each (the clocks are those of the rows, the
// coordinate read, the band's scan and the accept): rows 5..11 as in the test above, 1680; 1
// coordinate read; 1 right entry passed (row 2, above the band; row 14 below it ends the scan);
// 1 accept: 1683.
TEST(stereo_matcher, relaxation_sweeps_over_no_labels_cost_no_clocks) {
    bench b("b");
    run_relaxation(b, {{8, 40, 0}}, {{2, 33, 0}, {14, 34, 0}}, 4);
    const hvp::stereo_stats& st = b.matcher.last_stats();
    EXPECT_EQ(st.work.candidates, 0u);
    EXPECT_EQ(st.work.iterations, 4u);
    EXPECT_EQ(st.drain, 0u);
    EXPECT_EQ(st.busy, 0u);
    EXPECT_EQ(st.accept, 1u);
    EXPECT_EQ(st.mem_wait, 1680u);
    EXPECT_EQ(st.scan, 1u);
    EXPECT_EQ(st.cycles, 1683u);
    EXPECT_EQ(st.cycles, st.mem_wait + st.coord_reads + st.scan + st.accept);
    EXPECT_TRUE(b.results().empty());
}

// More matches than RESULT_LIMIT: the first ones are kept, the rest counted as dropped.
TEST(stereo_matcher, a_full_result_br_keeps_the_first_matches_and_counts_the_rest) {
    bench b("b");
    const auto [l, r] = shifted_pair(64, 16, 6);
    b.load(l, 0);
    b.load(r, right_base);
    const std::vector<harris::corner> left = {{8, 20, 0}, {8, 30, 0}, {8, 40, 0}};
    b.corners(b.coord_left, left);
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] {
        b.setup(64, 16, 3, 0);
        b.write(DISPARITY, disparity_field(0, 15));
        b.write(RESULT_LIMIT, 2);
        b.write(CTRL, CTRL_SUBPIXEL | CTRL_START | CTRL_IRQ_EN);
        wait(b.matcher.irq.posedge_event());
        EXPECT_TRUE(b.read(STATUS) & STATUS_DROPPED);
        EXPECT_EQ(b.read(MATCHES_FOUND), 3u);
        EXPECT_EQ(b.read(MATCHES_STORED), 2u);
        EXPECT_EQ(b.read(MATCHES_DROPPED), 1u);
    });
    stereo::params p;
    p.max_disparity = 15;
    auto want = stereo::match_frame(l, r, left, {}, p).matches;
    ASSERT_EQ(want.size(), 3u);
    want.pop_back();
    EXPECT_EQ(b.results(), want);
    EXPECT_TRUE(hvp::testing::reported("did not fit the result BR"));
}

}  // namespace
