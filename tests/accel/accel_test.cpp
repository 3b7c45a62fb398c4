// The Harris accelerator: its registers and errors, the mechanisms of its timing on
// small frames against counts worked out by hand, and its results against the core.
#include "harris_accel.h"
#include "hvp/hw/harris_accel_regs.h"
#include "reg_port.h"
#include "row_layout.h"
#include "sc_testing.h"
#include "test_memory.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <random>

using namespace sc_core;
using namespace hvp::accel_regs;

namespace {

const sc_time clk(10, SC_NS);

struct bench : sc_module {
    tlm_utils::simple_initiator_socket<bench> cpu{"cpu"};
    hvp::harris_accel accel;
    test_memory memory;

    bench(sc_module_name n, hvp::accel_arch arch = hvp::accel_arch::shared)
        : sc_module(n), accel("accel", clk, arch), memory("memory", 4 << 20, clk) {
        cpu.bind(accel.socket);
        accel.mem.bind(memory.socket);
    }

    void write(uint32_t reg, uint32_t v) { access(tlm::TLM_WRITE_COMMAND, reg, v); }
    uint32_t read(uint32_t reg) {
        uint32_t v = 0;
        access(tlm::TLM_READ_COMMAND, reg, v);
        return v;
    }
    // The access takes the register latency the accelerator annotates.
    void access(tlm::tlm_command cmd, uint32_t reg, uint32_t& v) {
        sc_time d = SC_ZERO_TIME;
        ASSERT_EQ(hvp::test::transport(cpu, cmd, reg, &v, 4, d), tlm::TLM_OK_RESPONSE)
            << "register 0x" << std::hex << reg;
        wait(d);
    }

    // Puts an RGB555 frame into memory in the accelerator's row layout.
    void load(const harris::image555& img, uint32_t base = 0) {
        const auto l = hvp::layout::layout_for(uint32_t(img.width));
        for (std::size_t r = 0; r < img.height; ++r)
            hvp::layout::pack_raw(&img.pixels[r * img.width], img.width, &memory.bytes[base + r * 8192 + l.raw_offset]);
    }
    void setup(uint32_t w, uint32_t h, uint32_t base = 0, uint32_t threshold = 1024) {
        write(IMAGE_BASE, base);
        write(ROW_STRIDE, 8192);
        write(WIDTH, w);
        write(HEIGHT, h);
        write(THRESHOLD, threshold);
    }
    // Starts a phase and waits for its end; returns the clocks it took.
    uint64_t run(phase p, unsigned image = 0) {
        const sc_time t0 = sc_time_stamp();
        write(CTRL, ctrl_start(p, image) | CTRL_IRQ_EN);
        if (!accel.irq.read()) wait(accel.irq.posedge_event());
        const uint64_t clocks = uint64_t((sc_time_stamp() - t0) / clk);
        write(STATUS, STATUS_DONE);
        return clocks;
    }
};

harris::image555 blocks(std::size_t w, std::size_t h, uint32_t seed) {
    std::mt19937 rng(seed);
    harris::image555 img(w, h);
    std::vector<harris::rgb555> colour(64);
    for (auto& c : colour) c = harris::pack_rgb555(rng() % 32, rng() % 32, rng() % 32);
    for (std::size_t r = 0; r < h; ++r)
        for (std::size_t c = 0; c < w; ++c) img.at(r, c) = colour[((r / 5) * 8 + c / 5) % 64];
    return img;
}

TEST(accel, id_and_reset_values) {
    bench b("b");
    hvp::testing::run([&] {
        EXPECT_EQ(b.read(ID), id_value);
        EXPECT_EQ(b.read(STATUS), 0u);
        EXPECT_EQ(b.read(WIDTH), 640u);
        EXPECT_EQ(b.read(HEIGHT), 480u);
        EXPECT_EQ(b.read(THRESHOLD), 1024u);
        EXPECT_EQ(b.read(ROW_STRIDE), 8192u);
    });
    EXPECT_EQ(b.accel.feeding_br_count(), 18u);  // the paper's 18 feeding BRs
}

// CONFIG tells a driver which phases the accelerator runs; it is read-only, like ID.
// (One board a process: each architecture is a test of its own.)
void expect_config(hvp::accel_arch arch, uint32_t value) {
    bench b("b", arch);
    hvp::testing::expect_reports expect;  // the refused write warns
    hvp::testing::run([&] {
        EXPECT_EQ(b.read(CONFIG), value);
        uint32_t v = ~value;
        sc_time d = SC_ZERO_TIME;
        EXPECT_EQ(hvp::test::transport(b.cpu, tlm::TLM_WRITE_COMMAND, CONFIG, &v, 4, d),
                  tlm::TLM_COMMAND_ERROR_RESPONSE);
        EXPECT_EQ(b.read(CONFIG), value);
    });
    EXPECT_TRUE(hvp::testing::reported("CONFIG"));
}

TEST(accel, config_of_the_shared_architecture_reads_0) { expect_config(hvp::accel_arch::shared, 0); }
TEST(accel, config_of_the_dedicated_architecture_reads_dedicated) {
    expect_config(hvp::accel_arch::dedicated, CONFIG_DEDICATED);
}

TEST(accel, misprogramming_is_refused_with_an_error_code_and_a_warning) {
    bench b("b");
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] {
        auto start_expect = [&](uint32_t ctrl, uint32_t code) {
            const bool was_busy = b.read(STATUS) & STATUS_BUSY;
            b.write(CTRL, ctrl | CTRL_IRQ_EN);
            EXPECT_EQ(b.read(ERROR_CODE), code);
            EXPECT_TRUE(b.read(STATUS) & STATUS_ERROR);
            EXPECT_EQ(bool(b.read(STATUS) & STATUS_BUSY), was_busy);  // a refused start changes nothing
            wait(SC_ZERO_TIME);
            EXPECT_TRUE(b.accel.irq.read());  // errors interrupt too
            b.write(STATUS, STATUS_ERROR);
            wait(SC_ZERO_TIME);
            EXPECT_FALSE(b.accel.irq.read());
        };
        b.setup(16, 9);
        start_expect(CTRL_START | (3u << CTRL_PHASE_SHIFT), ERR_BAD_PHASE);
        b.setup(6, 9);
        start_expect(ctrl_start(PHASE_SOGP, 0), ERR_BAD_SIZE);
        b.setup(800, 9);
        start_expect(ctrl_start(PHASE_SOGP, 0), ERR_BAD_SIZE);
        b.setup(16, 2000);
        start_expect(ctrl_start(PHASE_SOGP, 0), ERR_BAD_SIZE);
        b.setup(16, 9, 0x100);  // not on a DDR2 row
        start_expect(ctrl_start(PHASE_SOGP, 0), ERR_BAD_ADDRESS);
        b.setup(16, 480, 0x0FFF0000);  // runs off the end of the 256 MB
        start_expect(ctrl_start(PHASE_SOGP, 0), ERR_BAD_ADDRESS);
        b.setup(16, 9);
        b.write(CTRL, ctrl_start(PHASE_SOGP, 0));
        EXPECT_TRUE(b.read(STATUS) & STATUS_BUSY);
        start_expect(ctrl_start(PHASE_SOGP, 0), ERR_BUSY);
    });
    EXPECT_TRUE(hvp::testing::reported("bad image size"));
    EXPECT_TRUE(hvp::testing::reported("bad DDR2 address"));
    EXPECT_TRUE(hvp::testing::reported("started while busy"));
}

TEST(accel, a_memory_error_ends_the_phase_with_an_error) {
    bench b("b");
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] {
        b.setup(16, 600, 0);  // 600 rows of 8 KB: past the 4 MB test memory
        b.write(CTRL, ctrl_start(PHASE_SOGP, 0) | CTRL_IRQ_EN);
        if (!b.accel.irq.read()) wait(b.accel.irq.posedge_event());
        EXPECT_EQ(b.read(ERROR_CODE), ERR_MEMORY);
        EXPECT_EQ(b.read(STATUS) & (STATUS_ERROR | STATUS_DONE | STATUS_BUSY), STATUS_ERROR);
    });
    EXPECT_TRUE(hvp::testing::reported("DDR2 transfer error"));
}

// With a memory that costs nothing, a phase is its rows times (columns + depth):
// rows whose window fits, the pipeline draining after each (SOGP, NMS), or its rows
// back to back and one drain at the end (CM).
TEST(accel, timing_with_free_memory_is_rows_times_width_plus_depth) {
    bench b("b");
    hvp::testing::run([&] {
        b.load(blocks(16, 9, 1));
        b.setup(16, 9);
        EXPECT_EQ(b.run(PHASE_SOGP), 5u * (16 + 10));  // rows 2..6
        EXPECT_EQ(b.accel.last_stats().pixels, 5u * 16);
        EXPECT_EQ(b.accel.last_stats().drain, 5u * 10);
        // CM streams its rows back to back and drains once at the end (accel_timing.h).
        EXPECT_EQ(b.run(PHASE_CM), 5u * 16 + 11);
        EXPECT_EQ(b.run(PHASE_NMS), 3u * (16 + 6));  // rows 3..5
    });
}

// Reads at one clock a byte: a raw row of 16 pixels (30 bytes) takes 30 clocks.
// The first five rows arrive at 30, 60, ..., 150; output row 2 starts then and
// asks for row 5 (done at 180) while it runs 16 + 10 = 26 clocks, to 176; so each
// later row waits 4 clocks for its BR: 150 + 5 * 26 + 4 * 4 = 296.
TEST(accel, timing_waits_for_feeding_brs_that_are_not_filled_yet) {
    bench b("b");
    b.memory.read_clocks_per_byte = 1;
    hvp::testing::run([&] {
        b.load(blocks(16, 9, 2));
        b.setup(16, 9);
        EXPECT_EQ(b.run(PHASE_SOGP), 296u);
        const auto& st = b.accel.last_stats();
        EXPECT_EQ(st.initial_fill, 150u);
        EXPECT_EQ(st.fill_wait, 16u);
        EXPECT_EQ(st.pixels, 80u);
        EXPECT_EQ(st.drain, 50u);
        EXPECT_EQ(st.mem_stall, 0u);
        EXPECT_EQ(st.final_writes, 0u);
        EXPECT_EQ(st.cycles, st.initial_fill + st.fill_wait + st.pixels + st.drain + st.mem_stall + st.final_writes);
        EXPECT_EQ(st.transactions, 9u + 9u);  // a read and a write per row
        EXPECT_EQ(st.bytes_read, 9u * 30);
        EXPECT_EQ(st.bytes_written, 9u * 90);
    });
}

// Writes at one clock a byte: an SOGP row is 90 bytes in three bursts (32, 32, 26),
// offered when the data buffer holds them, 10 + min(16, ceil(256 (k+1) / 45)) = 16,
// 22, 26 clocks into the row. Reads are free, so a row may start as soon as the
// previous row's last burst has left, less the 16 clocks (depth 10 + the 6 pixels of
// the next first buffer) the pipeline can run ahead with one data buffer.
//
// Port: the top border rows 0 and 1 (unpaced, 90 each) hold it 0..180.
//   row 2 starts 0:   bursts 180..212, 212..244, 244..270; next start 270 - 16 = 254
//   row 3 starts 254: ready 270, 276, 280: 270..302, 302..334, 334..360; next 344
//   row 4 starts 344: 360..392, 392..424, 424..450; next 434
//   row 5 starts 434: 450..482, 482..514, 514..540; next 524
//   row 6 starts 524: 540..572, 572..604, 604..630; pipeline free at 614
// Stalls: (254 - 26) + 4 x (90 - 26) = 484. Then the bottom border rows 7 and 8 go
// out from 630 for 180 clocks: the phase ends at 810, 196 clocks after 614.
TEST(accel, timing_stalls_when_the_port_cannot_take_the_data_buffer) {
    bench b("b");
    b.memory.write_clocks_per_byte = 1;
    hvp::testing::run([&] {
        b.load(blocks(16, 9, 3));
        b.setup(16, 9);
        const uint64_t clocks = b.run(PHASE_SOGP);
        const auto& st = b.accel.last_stats();
        EXPECT_EQ(st.mem_stall, 484u);
        EXPECT_EQ(clocks, 810u);
        EXPECT_EQ(st.final_writes, 196u);
        EXPECT_EQ(st.pixels, 5u * 16);
        EXPECT_EQ(st.drain, 5u * 10);
        EXPECT_EQ(st.cycles, st.initial_fill + st.fill_wait + st.pixels + st.drain + st.mem_stall + st.final_writes);
        EXPECT_EQ(b.memory.paced_writes, 5u);
    });
}

// When a burst of a row's output can go to DDR2: when the data buffer holding it is full.
// A 640-pixel SOGP row (45 bits a pixel, 28,800 bits, 113 bursts, the last one half full):
//   256-bit buffers: burst k when pixel ceil(256 (k + 1) / 45) is out: 6, 12, ...;
//   512-bit buffers: bursts 0 and 1 together at ceil(512 / 45) = 12, 2 and 3 at
//     ceil(1024 / 45) = 23; the last buffer (bursts 112 and the missing 113) at the row's end;
//   1024-bit buffers: bursts 0..3 at 23, 4..7 at ceil(2048 / 45) = 46.
// CM (32 bits a pixel) in 1024-bit buffers: 32 pixels a buffer, bursts 0..3 at 32.
TEST(accel, a_burst_goes_to_ddr2_when_its_data_buffer_is_full) {
    using hvp::burst_ready_pixels;
    EXPECT_EQ(burst_ready_pixels(0, 256, 45, 640), 6u);
    EXPECT_EQ(burst_ready_pixels(1, 256, 45, 640), 12u);
    EXPECT_EQ(burst_ready_pixels(111, 256, 45, 640), 638u);  // 28,672 bits
    EXPECT_EQ(burst_ready_pixels(112, 256, 45, 640), 640u);
    EXPECT_EQ(burst_ready_pixels(0, 512, 45, 640), 12u);
    EXPECT_EQ(burst_ready_pixels(1, 512, 45, 640), 12u);
    EXPECT_EQ(burst_ready_pixels(2, 512, 45, 640), 23u);
    EXPECT_EQ(burst_ready_pixels(3, 512, 45, 640), 23u);
    EXPECT_EQ(burst_ready_pixels(112, 512, 45, 640), 640u);
    for (uint64_t k = 0; k < 4; ++k) EXPECT_EQ(burst_ready_pixels(k, 1024, 45, 640), 23u) << k;
    EXPECT_EQ(burst_ready_pixels(4, 1024, 45, 640), 46u);
    for (uint64_t k = 0; k < 4; ++k) EXPECT_EQ(burst_ready_pixels(k, 1024, 32, 640), 32u) << k;
    EXPECT_FALSE(hvp::valid_data_buffer_bits(64));
    EXPECT_FALSE(hvp::valid_data_buffer_bits(300));
    EXPECT_TRUE(hvp::valid_data_buffer_bits(768));
}

// A data buffer that is not whole bursts is an error naming it, and the paper's 256 bits are taken.
TEST(accel, a_data_buffer_of_part_of_a_burst_is_an_error) {
    hvp::testing::expect_reports expect;
    hvp::accel_timing t;
    t.data_buffer_bits = 64;
    hvp::harris_accel a("a", sc_time(10, SC_NS), hvp::accel_arch::shared, t);
    EXPECT_TRUE(hvp::testing::reported("data_buffer_bits 64 is not a multiple of the 256-bit DDR2 burst"));
}

// The results: SOGP and CM rows in memory, and corners in the coordinate BR, are
// exactly the core library's.
TEST(accel, three_phases_compute_exactly_what_the_core_computes) {
    bench b("b");
    const auto img = blocks(40, 30, 4);
    hvp::testing::run([&] {
        b.load(img);
        b.setup(40, 30, 0, 500);
        b.run(PHASE_SOGP);
        b.run(PHASE_CM);
        b.run(PHASE_NMS, 1);
    });
    harris::params p;
    p.threshold = 500;
    const auto want = harris::detect_corners(img, p, true);
    const auto l = hvp::layout::layout_for(40);
    std::vector<int32_t> xx(40), yy(40), xy(40);
    std::vector<uint32_t> cm(40);
    for (int r = 0; r < 30; ++r) {
        hvp::layout::unpack_sogp(&b.memory.bytes[r * 8192 + l.sogp_offset], 40, xx.data(), yy.data(), xy.data());
        hvp::layout::unpack_cm(&b.memory.bytes[r * 8192 + l.cm_offset], 40, cm.data());
        for (int x = 0; x < 40; ++x) {
            ASSERT_EQ(xx[x], want.sogp_plane[r * 40 + x].xx) << r << "," << x;
            ASSERT_EQ(xy[x], want.sogp_plane[r * 40 + x].xy) << r << "," << x;
            ASSERT_EQ(cm[x], want.cm_plane[r * 40 + x]) << r << "," << x;
        }
    }
    ASSERT_GT(want.corners.size(), 3u);
    EXPECT_EQ(b.accel.last_stats().corners_stored, want.corners.size());
    for (std::size_t i = 0; i < want.corners.size(); ++i) {
        uint32_t e = 0;
        b.accel.coord_br(1).read(i * 4, &e, 4);
        EXPECT_EQ(coord_row(e), uint32_t(want.corners[i].row));
        EXPECT_EQ(coord_col(e), uint32_t(want.corners[i].col));
    }
}

TEST(accel, more_corners_than_the_coordinate_br_holds_are_counted) {
    bench b("b");
    harris::image555 img(400, 300);  // noise: corners everywhere
    std::mt19937 rng(9);
    for (auto& px : img.pixels) px = harris::pack_rgb555(rng() % 32, rng() % 32, rng() % 32);
    const auto want = harris::detect_corners(img, {});
    ASSERT_GT(want.found, 1024u);
    hvp::testing::run([&] {
        b.load(img);
        b.setup(400, 300);
        b.run(PHASE_SOGP);
        b.run(PHASE_CM);
        b.run(PHASE_NMS);
        EXPECT_EQ(b.read(CORNERS_FOUND), want.found);
        EXPECT_EQ(b.read(CORNERS_STORED), 1024u);
        EXPECT_EQ(b.read(CORNERS_DROPPED), want.found - 1024);
    });
}

// Two small frames with different corner counts, at two bases in memory.
struct two_images {
    harris::image555 img[2] = {blocks(40, 30, 4), blocks(40, 30, 11)};
    uint32_t base[2] = {0, 1u << 20};
    harris::frame_result want[2];
    two_images() {
        harris::params p;
        p.threshold = 500;
        for (int i = 0; i < 2; ++i) want[i] = harris::detect_corners(img[i], p);
    }
};

void expect_counters(bench& b, const harris::frame_result& want) {
    EXPECT_EQ(b.read(CORNERS_FOUND), want.found);
    EXPECT_EQ(b.read(CORNERS_STORED), want.corners.size());
    EXPECT_EQ(b.read(CORNERS_DROPPED), 0u);
}

void expect_br_holds(bench& b, unsigned image, const harris::frame_result& want) {
    for (std::size_t i = 0; i < want.corners.size(); ++i) {
        uint32_t e = 0;
        b.accel.coord_br(image).read(i * 4, &e, 4);
        EXPECT_EQ(e, coord_entry(uint32_t(want.corners[i].row), uint32_t(want.corners[i].col))) << image << ": " << i;
    }
}

// One set of counters serves both coordinate BRs: it is the last NMS phase's, and a
// SOGP or CM phase on the other image (as the paper's order runs them) keeps it.
TEST(accel, corner_counters_are_the_last_nms_phases_whatever_ran_after_it) {
    bench b("b");
    two_images t;
    ASSERT_NE(t.want[0].found, t.want[1].found);
    hvp::testing::run([&] {
        for (unsigned i = 0; i < 2; ++i) b.load(t.img[i], t.base[i]);
        b.setup(40, 30, t.base[0], 500);
        for (phase p : {PHASE_SOGP, PHASE_CM, PHASE_NMS}) b.run(p, 0);
        expect_counters(b, t.want[0]);
        b.setup(40, 30, t.base[1], 500);
        b.run(PHASE_SOGP, 1);
        expect_counters(b, t.want[0]);
        b.run(PHASE_CM, 1);
        expect_counters(b, t.want[0]);
        b.run(PHASE_NMS, 1);
        expect_counters(b, t.want[1]);
    });
    expect_br_holds(b, 0, t.want[0]);
    expect_br_holds(b, 1, t.want[1]);
}

// Dedicated: each image's pass replaces the counters; its BR is its own.
TEST(accel, dedicated_passes_give_each_image_its_counters_and_br) {
    bench b("b", hvp::accel_arch::dedicated);
    two_images t;
    hvp::testing::run([&] {
        for (unsigned i = 0; i < 2; ++i) b.load(t.img[i], t.base[i]);
        for (unsigned i = 0; i < 2; ++i) {
            b.setup(40, 30, t.base[i], 500);
            b.run(phase(hvp::accel_regs::PHASE_ALL), i);
            expect_counters(b, t.want[i]);
        }
    });
    expect_br_holds(b, 0, t.want[0]);
    expect_br_holds(b, 1, t.want[1]);
}

// The first option: one pass over the raw rows; rows 4 .. H-1 each take a slot of
// width + the deepest pipeline that drains each row (SOGP's 10), then 5 slots while
// CM and NMS catch up, then CM's one drain (11).
TEST(accel, dedicated_architecture_runs_the_modules_at_once) {
    bench b("b", hvp::accel_arch::dedicated);
    const auto img = blocks(40, 30, 5);
    uint64_t clocks = 0;
    hvp::testing::run([&] {
        b.load(img);
        b.setup(40, 30, 0, 500);
        clocks = b.run(phase(hvp::accel_regs::PHASE_ALL), 0);
    });
    EXPECT_EQ(clocks, (26u + 5u) * (40 + 10) + 11);
    EXPECT_EQ(b.accel.feeding_br_count(), 40u);
    harris::params p;
    p.threshold = 500;
    const auto want = harris::detect_corners(img, p);
    EXPECT_EQ(b.accel.last_stats().corners_found, want.found);
}

}  // namespace
