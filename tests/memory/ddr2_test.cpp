// The DDR2 model on its own socket (DDR2-400 at its own 5 ns clock): the derived clock
// counts, and the duration of transfers against command sequences worked out by hand
// here from the datasheet's numbers (board facts: CL 3, tRCD 3, tRP 3, tRAS 8, tRC 11,
// tRRD 2, tRFC 21, tREFI 1560 at 5 ns; the MIG's rules convert tWTR 10 ns and tWR 15 ns
// as floor(t / tCK) + 1 = 3 and 4).
#include "ddr2.h"
#include "sc_testing.h"
#include "tlm_bench.h"

#include <random>

using namespace sc_core;

namespace {

// DDR2-400 at tCK = 5 ns, in clocks.
constexpr uint64_t CL = 3, WL = CL - 1, HALF = 2 /* BL4 / 2 */, tRCD = 3, tRP = 3, tRAS = 8, tRC = 11, tRFC = 21,
                   tREFI = 1560;
constexpr uint64_t WR_TO_RD = 3 /* tWTR */ + (CL - 1) + HALF;  // 7
constexpr uint64_t RD_TO_WR = HALF + 4;                        // 6
const sc_time tck(5, SC_NS);
constexpr uint64_t BANK1 = uint64_t(1) << 26, ROW1 = uint64_t(1) << 13;

struct bench : sc_module {
    hvp::testing::initiator cpu{"cpu"};
    hvp::ddr2 mem;
    bench(sc_module_name n, hvp::ddr2_config cfg = {}) : sc_module(n), mem("mem", cfg) { cpu.out.bind(mem.socket); }
    // Reads or writes `len` bytes whose command arrives `at` clocks from now; returns the
    // clock (from now) at which the last data beat is on the bus.
    uint64_t rd(uint64_t addr, unsigned len, uint64_t at = 0) { return xfer(tlm::TLM_READ_COMMAND, addr, len, at); }
    uint64_t wr(uint64_t addr, unsigned len, uint64_t at = 0) { return xfer(tlm::TLM_WRITE_COMMAND, addr, len, at); }
    uint64_t xfer(tlm::tlm_command c, uint64_t addr, unsigned len, uint64_t at) {
        std::vector<uint8_t> buf(len, 0x5a);
        EXPECT_EQ(cpu.access(c, addr, buf.data(), len, tck * double(at)), tlm::TLM_OK_RESPONSE);
        return static_cast<uint64_t>(cpu.last_delay / tck);
    }
};

TEST(ddr2_grades, clock_counts_follow_from_nanoseconds_and_tck) {
    const auto* g400 = hvp::find_ddr2_grade("DDR2-400");
    ASSERT_NE(g400, nullptr);
    EXPECT_STREQ(g400->name, "MT4HTF3264HY DDR2-400");
    auto c = hvp::ddr2_clocks::derive(*g400, 5000);
    // board facts, "derived clock counts at DDR2-400 (5 ns)"
    EXPECT_EQ(c.cl, 3u);
    EXPECT_EQ(c.trcd, 3u);
    EXPECT_EQ(c.trp, 3u);
    EXPECT_EQ(c.tras, 8u);
    EXPECT_EQ(c.trc, 11u);
    EXPECT_EQ(c.twr, 3u);
    EXPECT_EQ(c.twtr, 2u);
    EXPECT_EQ(c.trtp, 2u);
    EXPECT_EQ(c.trrd, 2u);
    EXPECT_EQ(c.tfaw, 10u);
    EXPECT_EQ(c.trfc, 21u);
    EXPECT_EQ(c.trefi, 1560u);
    EXPECT_EQ(c.rd_to_wr, 6u);
    EXPECT_EQ(c.wr_to_rd, 7u);   // floor(10/5)+1 + 2 + 2
    EXPECT_EQ(c.wr_to_pre, 8u);  // floor(15/5)+1 + 2 + 2
    // At 100 MHz (10 ns), board facts: tRCD 2, tRP 2, tRAS 4, tRC 6, tWR 2, tWTR 1, tRFC 11, tREFI 780;
    // CL stays 3 (15 ns is 2 clocks, below DDR2's minimum).
    c = hvp::ddr2_clocks::derive(*g400, 10000);
    EXPECT_EQ(c.cl, 3u);
    EXPECT_EQ(c.trcd, 2u);
    EXPECT_EQ(c.trp, 2u);
    EXPECT_EQ(c.tras, 4u);
    EXPECT_EQ(c.trc, 6u);
    EXPECT_EQ(c.twr, 2u);
    EXPECT_EQ(c.twtr, 1u);
    EXPECT_EQ(c.trfc, 11u);
    EXPECT_EQ(c.trefi, 780u);
    // DDR2-533 at 3.75 ns: CL 4, tRCD 15/3.75 = 4, tRC 55/3.75 = 14.7 -> 15, tWTR 7.5/3.75 = 2.
    c = hvp::ddr2_clocks::derive(*hvp::find_ddr2_grade("DDR2-533"), 3750);
    EXPECT_EQ(c.cl, 4u);
    EXPECT_EQ(c.trcd, 4u);
    EXPECT_EQ(c.trc, 15u);
    EXPECT_EQ(c.twtr, 2u);
    // DDR2-667 at 3 ns: CL 4, tRCD 4, tRC 18, tFAW 50/3 = 16.7 -> 17, tRFC 35, tREFI 2600.
    c = hvp::ddr2_clocks::derive(*hvp::find_ddr2_grade("MT4HTF3264HY DDR2-667"), 3000);
    EXPECT_EQ(c.cl, 4u);
    EXPECT_EQ(c.trcd, 4u);
    EXPECT_EQ(c.trc, 18u);
    EXPECT_EQ(c.tfaw, 17u);
    EXPECT_EQ(c.trfc, 35u);
    EXPECT_EQ(c.trefi, 2600u);
    // DDR2-800 at 2.5 ns: CL 5, tRCD 5, tRAS 16, tRC 22, tFAW 45/2.5 = 18, tRFC 42, tREFI 3120.
    c = hvp::ddr2_clocks::derive(*hvp::find_ddr2_grade("DDR2-800"), 2500, 8);
    EXPECT_EQ(c.cl, 5u);
    EXPECT_EQ(c.trcd, 5u);
    EXPECT_EQ(c.tras, 16u);
    EXPECT_EQ(c.trc, 22u);
    EXPECT_EQ(c.tfaw, 18u);
    EXPECT_EQ(c.trfc, 42u);
    EXPECT_EQ(c.trefi, 3120u);
    EXPECT_EQ(c.burst_clocks(), 4u);
    EXPECT_EQ(hvp::find_ddr2_grade("DDR2-1066"), nullptr);
    EXPECT_EQ(hvp::ddr2_grades().size(), 4u);
}

TEST(ddr2, address_split_is_column_9_0_row_22_10_bank_24_23_of_the_column_address) {
    using g = hvp::ddr2_geometry;
    const uint64_t col_addr = (uint64_t(2) << 23) | (uint64_t(0x1abc) << 10) | 0x155;
    const uint64_t byte = col_addr * 8 + 5;
    EXPECT_EQ(g::bank(byte), 2u);
    EXPECT_EQ(g::row(byte), 0x1abcu);
    EXPECT_EQ(g::column(byte), 0x155u);
    EXPECT_EQ(g::row(8191), 0u);  // a linear stream changes row every 8 KB
    EXPECT_EQ(g::row(8192), 1u);
    EXPECT_EQ(g::size_bytes, uint64_t(256) << 20);
}

TEST(ddr2, a_fresh_model_touches_no_memory_and_allocates_rows_lazily) {
    bench b("b");
    EXPECT_EQ(b.mem.store().allocated_bytes(), 0u);
    hvp::testing::run([&] {
        uint8_t v[4] = {};
        EXPECT_EQ(b.cpu.debug(tlm::TLM_READ_COMMAND, 200 << 20, v, 4), 4u);  // unwritten: zeros, no allocation
        EXPECT_EQ(b.mem.store().allocated_bytes(), 0u);
        b.wr(100 << 20, 1);
        EXPECT_EQ(b.mem.store().allocated_bytes(), 8192u);
        b.rd(150 << 20, 64);
        EXPECT_EQ(b.mem.store().allocated_bytes(), 8192u);
    });
}

TEST(ddr2, first_access_to_an_idle_bank_is_activate_then_cas) {
    bench b("b");
    hvp::testing::run([&] {
        EXPECT_EQ(b.rd(0, 32), tRCD + CL + HALF);  // ACT 0, READ 3, data 6..7
        EXPECT_EQ(b.mem.stats().row_empty, 1u);
        EXPECT_EQ(b.mem.stats().activates, 1u);
    });
}

TEST(ddr2, a_row_hit_costs_cas_latency_and_the_burst_and_bursts_follow_back_to_back) {
    bench b("b");
    hvp::testing::run([&] {
        const uint64_t first = b.rd(0, 32);
        EXPECT_EQ(b.rd(32, 32, first), first + CL + HALF);
        // Four bursts in one call from an open row: CAS every BL/2 clocks.
        const uint64_t at = 100;
        EXPECT_EQ(b.rd(64, 128, at), at + 3 * HALF + CL + HALF);
        EXPECT_EQ(b.mem.stats().row_hits, 5u);
        EXPECT_EQ(b.mem.stats().bursts, 6u);
    });
}

TEST(ddr2, a_row_miss_costs_precharge_activate_cas_and_waits_for_tras) {
    bench b("b");
    hvp::testing::run([&] {
        b.rd(0, 32);  // ACT at 0
        // Well after tRAS: PRE, ACT tRP later, READ tRCD later.
        EXPECT_EQ(b.rd(ROW1, 32, 20), 20 + tRP + tRCD + CL + HALF);
        EXPECT_EQ(b.mem.stats().row_misses, 1u);
        EXPECT_EQ(b.mem.stats().precharges, 1u);
    });
}

TEST(ddr2, a_row_miss_right_after_an_activate_waits_for_tras_and_trc) {
    bench b("b");
    hvp::testing::run([&] {
        b.rd(0, 32);  // ACT 0, READ 3, slot ends 5
        // PRE no earlier than tRAS after the ACT; ACT at tRAS + tRP = 11 = tRC; READ 14.
        EXPECT_EQ(b.rd(ROW1, 32, 5), tRAS + tRP + tRCD + CL + HALF);
        EXPECT_EQ(tRAS + tRP, tRC);
    });
}

TEST(ddr2, write_then_read_pays_the_write_to_read_turnaround) {
    bench b("b");
    hvp::testing::run([&] {
        EXPECT_EQ(b.wr(0, 32), tRCD + WL + HALF);  // ACT 0, WRITE 3, data done at 7
        // READ no earlier than WRITE + tWTR + (CL - 1) + BL/2 = 3 + 7 = 10.
        EXPECT_EQ(b.rd(32, 32, 7), tRCD + WR_TO_RD + CL + HALF);
        EXPECT_EQ(b.mem.stats().clocks.turnaround, tRCD + WR_TO_RD - 7);
    });
}

TEST(ddr2, read_then_write_pays_the_read_to_write_turnaround) {
    bench b("b");
    hvp::testing::run([&] {
        EXPECT_EQ(b.rd(0, 32), tRCD + CL + HALF);  // READ at 3, done 8
        // WRITE no earlier than READ + BL/2 + 4 = 9; data done WL + BL/2 later.
        EXPECT_EQ(b.wr(32, 32, 8), tRCD + RD_TO_WR + WL + HALF);
    });
}

TEST(ddr2, a_refresh_falling_due_mid_transfer_is_precharge_all_refresh_and_reactivate) {
    bench b("b");
    hvp::testing::run([&] {
        // Four bursts from A = 1552: ACT A, READs at A+3, A+5, A+7 = 1559 (slot ends 1561).
        // The refresh flag rises at tREFI = 1560 during the third burst: PRECHARGE ALL at
        // 1561 (tRAS and tRTP already met), AUTO REFRESH tRP + 1 later, banks usable tRFC
        // after that; the fourth burst re-activates: ACT, tRCD, READ, CL + BL/2.
        const uint64_t A = 1552;
        const uint64_t pre_all = A + tRCD + 3 * HALF;
        ASSERT_EQ(pre_all, 1561u);
        ASSERT_LT(pre_all - HALF, tREFI);
        const uint64_t expected = pre_all + tRP + 1 + tRFC + tRCD + CL + HALF;
        EXPECT_EQ(b.rd(0, 128, A), expected);
        EXPECT_EQ(b.mem.stats().refreshes, 1u);
        EXPECT_EQ(b.mem.stats().clocks.refresh, tRP + 1 + tRFC);
        EXPECT_EQ(b.mem.stats().activates, 2u);
    });
}

TEST(ddr2, a_refresh_in_an_idle_gap_costs_nothing_but_closes_the_rows) {
    bench b("b");
    hvp::testing::run([&] {
        b.rd(0, 32);
        EXPECT_EQ(b.rd(32, 32, 2000), 2000 + tRCD + CL + HALF);  // the row was closed at 1560
        EXPECT_EQ(b.mem.stats().refreshes, 1u);
        EXPECT_EQ(b.mem.stats().clocks.refresh, 0u);
        EXPECT_EQ(b.mem.stats().row_empty, 2u);
        // Long idle: refreshes keep counting, one per tREFI (at 1560 k for k = 1..64).
        b.rd(32, 32, 100000);
        EXPECT_EQ(b.mem.stats().refreshes, 100000 / tREFI);
    });
}

TEST(ddr2, a_long_sequential_stream_loses_only_row_changes_and_refreshes) {
    bench b("b");
    hvp::testing::run([&] {
        // 64 KB from 0 at clock 0: 2048 bursts in 8 rows of bank 0. Each of the 7 row
        // changes costs tRP + tRCD (the PRE issues at the end of the row's last burst), so
        // row r is activated at r * (256 * BL/2 + tRP + tRCD) = 518 r until a refresh.
        // Refresh falls due at 1560 and 3120, both mid-row, each costing tRP + 1 + tRFC and
        // the re-activation's tRCD. The first comes 6 clocks after row 3's ACT at 1554: the
        // burst in flight ends at 1561, but tRAS holds PRECHARGE ALL until 1554 + 8 = 1562,
        // one clock more. Then CL for the last burst.
        const uint64_t bursts = 65536 / 32;
        const uint64_t data = bursts * HALF;
        const uint64_t row_period = 256 * HALF + tRP + tRCD;
        ASSERT_EQ(3 * row_period, 1554u);
        const uint64_t tras_wait = (3 * row_period + tRAS) - (3 * row_period + tRCD + 2 * HALF);
        ASSERT_EQ(tras_wait, 1u);
        const uint64_t elapsed = tRCD + data + 7 * (tRP + tRCD) + 2 * (tRP + 1 + tRFC + tRCD) + tras_wait + CL;
        EXPECT_EQ(b.rd(0, 65536), elapsed);
        const auto& s = b.mem.stats();
        EXPECT_EQ(s.refreshes, 2u);
        EXPECT_EQ(s.row_misses, 7u);
        EXPECT_EQ(s.clocks.data, data);
        EXPECT_EQ(s.busy_clocks, elapsed);
        EXPECT_DOUBLE_EQ(s.efficiency(), double(data) / double(elapsed));
        EXPECT_GT(s.efficiency(), 0.97);  // 4096 / 4201
    });
}

TEST(ddr2, two_banks_interleaved_keep_both_rows_open_one_bank_ping_pong_pays_trc) {
    bench b("b"), c("c");
    hvp::testing::run([&] {
        // Eight 32-byte reads all arriving at 0, alternating bank 0 and bank 1.
        // #1 ACT0 0, READ 3; #2 ACT1 at the end of #1's slot (5, tRRD met), READ 8; then
        // row hits every BL/2: READs 10, 12, ..., 20. Last data at 20 + CL + BL/2.
        std::vector<uint64_t> done;
        for (int i = 0; i < 8; ++i) done.push_back(b.rd((i % 2 ? BANK1 : 0) + 32 * (i / 2), 32, 0));
        EXPECT_EQ(done.back(), 20 + CL + HALF);
        EXPECT_EQ(b.mem.stats().row_hits, 6u);
        EXPECT_EQ(b.mem.stats().row_empty, 2u);
        // The split adds up to the transfers' summed durations (all arrived at 0).
        uint64_t sum = 0;
        for (auto d : done) sum += d;
        EXPECT_EQ(b.mem.stats().clocks.total(), sum);
        EXPECT_EQ(b.mem.stats().clocks.data, 8 * HALF);
        EXPECT_EQ(b.mem.stats().clocks.row, 2 * tRCD);
        EXPECT_EQ(b.mem.stats().clocks.latency, 8 * CL);
        EXPECT_EQ(b.mem.stats().busy_clocks, 25u);

        // Same pattern on rows 0 and 1 of one bank: each access closes the other row, and
        // the ACT-to-ACT spacing tRC (= tRAS + tRP here) sets the pace: READs at 3 + 11 k.
        uint64_t last = 0;
        for (int i = 0; i < 8; ++i) last = c.rd((i % 2 ? ROW1 : 0) + 32 * (i / 2), 32, 0);
        EXPECT_EQ(last, tRCD + 7 * tRC + CL + HALF);
        EXPECT_EQ(c.mem.stats().row_misses, 7u);
    });
}

TEST(ddr2, burst_length_eight_moves_64_bytes_a_cas_in_four_clocks) {
    hvp::ddr2_config cfg;
    cfg.burst_length = 8;
    bench b("b", cfg);
    hvp::testing::run([&] {
        EXPECT_EQ(b.rd(0, 128), tRCD + 4 /* BL8 / 2 */ + CL + 4);  // two bursts, CAS 4 apart
        EXPECT_EQ(b.mem.stats().bursts, 2u);
    });
}

TEST(ddr2, with_one_open_row_allowed_the_least_recently_used_bank_is_closed) {
    hvp::ddr2_config cfg;
    cfg.policy.max_open_rows = 1;
    bench b("b", cfg);
    hvp::testing::run([&] {
        b.rd(0, 32);
        EXPECT_TRUE(b.mem.engine().row_open(0));
        b.rd(BANK1, 32, 20);
        EXPECT_FALSE(b.mem.engine().row_open(0));
        EXPECT_TRUE(b.mem.engine().row_open(1));
        EXPECT_EQ(b.mem.stats().precharges, 1u);
        // Back to bank 0: its row was closed, so this is an activate, not a hit.
        EXPECT_EQ(b.rd(32, 32, 40), 40 + tRCD + CL + HALF);
        EXPECT_EQ(b.mem.stats().row_hits, 0u);
    });
}

namespace {
// A transfer's result as one string, so that a mismatch shows every clock.
std::string clocks_of(const hvp::ddr2_engine::result& r) {
    return "first_cas " + std::to_string(r.first_cas) + " last_cas " + std::to_string(r.last_cas) + " done " +
           std::to_string(r.done) + " accepted " + std::to_string(r.accepted);
}
}  // namespace

TEST(ddr2_engine, row_runs_computed_in_one_step_match_burst_by_burst) {
    // A pacing array of zeros changes no timing but makes the engine walk every burst; the
    // same seeded traffic through both must give the same clocks, posted writes included
    // (a small write FIFO so that it fills), across row changes, turnarounds and refreshes.
    const auto clocks = hvp::ddr2_clocks::derive(hvp::default_ddr2_grade(), 10000);
    hvp::ddr2_engine fast(clocks), slow(clocks);
    fast.set_write_fifo(8);
    slow.set_write_fifo(8);
    slow.set_paced_runs(false);  // the zero pacing walks the general per-burst path
    std::mt19937 rng(7);
    const std::vector<uint64_t> zeros(1024, 0);
    hvp::ddr2_engine::pacing none, walk{zeros.data(), zeros.size(), 32};
    uint64_t t = 0;
    for (int i = 0; i < 3000; ++i) {
        const bool write = rng() % 2, posted = rng() % 4 != 0;
        const uint64_t len = 1 + rng() % 16384, addr = (rng() % 4) * BANK1 + rng() % (1 << 20);
        t += rng() % 3 == 0 ? rng() % 3000 : 0;
        const auto a = fast.transfer(write, addr, len, t, none, posted);
        const auto b = slow.transfer(write, addr, len, t, walk, posted);
        ASSERT_EQ(clocks_of(a), clocks_of(b)) << i;
        if (rng() % 2) t = write && posted ? a.accepted : a.done;
    }
    EXPECT_EQ(fast.stats().clocks.total(), slow.stats().clocks.total());
    EXPECT_EQ(fast.stats().row_hits, slow.stats().row_hits);
    EXPECT_EQ(fast.stats().refreshes, slow.stats().refreshes);
    EXPECT_GT(fast.stats().refreshes, 10u);
    EXPECT_GT(fast.stats().row_misses, 100u);
    EXPECT_GT(fast.stats().clocks.turnaround, 0u);
}

namespace {
// Every observable of an engine after a transfer: the statistics (all buckets), where the
// controller is free, the refresh counter and the open rows.
std::string engine_state(const hvp::ddr2_engine& e) {
    std::string s =
        e.stats().to_json() + " free " + std::to_string(e.free_at()) + " refresh " + std::to_string(e.next_refresh());
    for (unsigned bank = 0; bank < hvp::ddr2_geometry::banks; ++bank) {
        unsigned row = 0;
        s += e.row_open(bank, &row) ? " " + std::to_string(row) : " -";
    }
    return s;
}

// Random paced traffic through the tight loop for paced bursts and through the general
// per-burst path: ready spacings wider and tighter than the bus (the platform's 5.7 and 8
// clocks among them), unsorted ready times, rows crossed, refreshes met, reads and writes
// interleaved, posted and not, a write FIFO that back-pressures, unaligned addresses and
// granules other than the burst (which must fall back), offsets and floors (at_least).
void compare_paced_runs(unsigned seed, uint64_t tck_ps, unsigned fifo_words, unsigned transfers, unsigned bl = 4) {
    const auto clocks = hvp::ddr2_clocks::derive(hvp::default_ddr2_grade(), tck_ps, bl);
    const uint64_t bb = bl * 8;
    hvp::ddr2_engine fast(clocks), slow(clocks);
    fast.set_write_fifo(fifo_words);
    slow.set_write_fifo(fifo_words);
    slow.set_paced_runs(false);
    std::mt19937_64 rng(seed);
    std::vector<uint64_t> ready;
    uint64_t t = 0, next = 0;
    for (unsigned i = 0; i < transfers; ++i) {
        const bool write = rng() % 3 != 0, posted = rng() % 5 != 0;
        const bool aligned = rng() % 8 != 0;
        const uint64_t bursts = 1 + rng() % 300;
        uint64_t len = bursts * bb - (rng() % 4 == 0 ? rng() % bb : 0);
        uint64_t addr = (rng() % 4) * BANK1 + (rng() % 64) * ROW1 + (rng() % 128) * bb;
        if (rng() % 3 == 0) addr = (addr & ~(ROW1 - 1)) + ROW1 - bb * (1 + rng() % 64);  // near a row's end
        if (rng() % 4 == 0) addr = next;  // on from the last transfer, in its open row (a run from burst 0)
        if (!aligned) addr += 1 + rng() % (bb - 1);
        next = (addr + len + bb - 1) / bb * bb;
        const unsigned granule = unsigned(rng() % 6 == 0 ? (rng() % 2 ? bb / 2 : bb * 2) : bb);
        const uint64_t granules = (len + granule - 1) / granule;
        // Spacing in 1/8 clocks: 0 (all at once), under the bus's 2 clocks, the platform's
        // 5.7 (256 / 45) and 8, or random.
        static const uint64_t spacings[] = {0, 4, 8, 12, 16, 46, 64, 100, 240};
        const uint64_t eighths = rng() % 5 == 0 ? rng() % 200 : spacings[rng() % 9];
        // Ready times before the arrival too (data that was waiting): the UI's word rate then binds.
        const uint64_t start = rng() % 4 == 0 ? t - std::min<uint64_t>(t, rng() % 40) : t + rng() % 40;
        ready.resize(granules - (rng() % 8 == 0 ? std::min<uint64_t>(granules, rng() % 5) : 0));
        for (size_t k = 0; k < ready.size(); ++k) {
            ready[k] = start + (k + 1) * eighths / 8;
            if (rng() % 50 == 0) ready[k] = start + rng() % 400;  // out of order
        }
        hvp::ddr2_engine::pacing pace{ready.data(), ready.size(), granule};
        // The MIG's form: relative clocks plus an offset, and a floor (the command's arrival)
        // that may bind the first bursts or none.
        if (rng() % 3 == 0) {
            pace.offset = rng() % 64;
            pace.at_least = t + (rng() % 2 ? rng() % 16 : rng() % 2000);
        }
        const auto a = fast.transfer(write, addr, len, t, pace, posted);
        const auto b = slow.transfer(write, addr, len, t, pace, posted);
        ASSERT_EQ(clocks_of(a), clocks_of(b)) << i;
        ASSERT_EQ(engine_state(fast), engine_state(slow)) << i;
        // Next arrival: back to back, while the memory still works, or after an idle gap.
        switch (rng() % 4) {
        case 0: t = write && posted ? a.accepted : a.done; break;
        case 1: t = a.first_cas + rng() % 100; break;
        case 2: t = a.done + rng() % 3000; break;
        default: t = std::max(t, a.done - std::min<uint64_t>(a.done, rng() % 20)); break;
        }
    }
    EXPECT_GT(fast.stats().refreshes, 5u);
    EXPECT_GT(fast.stats().row_misses, 20u);
    EXPECT_GT(fast.stats().clocks.turnaround, 0u);
    EXPECT_GT(fast.stats().clocks.pacing, 0u);
    EXPECT_GT(fast.stats().clocks.refresh, 0u);
}
}  // namespace

TEST(ddr2_engine, paced_runs_match_the_per_burst_path_at_the_mig_clock) {
    compare_paced_runs(11, 10000, 64, 4000);  // the MIG's default FIFO
}

TEST(ddr2_engine, paced_runs_match_the_per_burst_path_with_a_small_fifo) {
    compare_paced_runs(12, 10000, 4, 4000);  // back-pressure: the FIFO binds
}

TEST(ddr2_engine, paced_runs_match_the_per_burst_path_at_5_ns) { compare_paced_runs(13, 5000, 16, 4000); }

TEST(ddr2_engine, paced_runs_match_the_per_burst_path_with_an_odd_fifo_and_bl8) {
    compare_paced_runs(14, 10000, 5, 3000);      // a burst's two words wrap around the ring
    compare_paced_runs(15, 10000, 64, 3000, 8);  // four words a burst: the generic loop
}

TEST(ddr2_engine, an_observer_sees_each_command_at_its_clock) {
    // DDR2-400 at 10 ns (the MIG's default clock): CL 3, tRCD 2, tRP 2, tRFC 11, tREFI 780.
    struct log : hvp::ddr2_observer {
        std::vector<std::string> seen;
        void activate(unsigned b, unsigned r, uint64_t t) override { add("ACT", b, r, t); }
        void precharge(unsigned b, unsigned r, uint64_t t) override { add("PRE", b, r, t); }
        void refresh(uint64_t t, uint64_t count, uint64_t interval) override { add("REF", t, count, interval); }
        void transfer(bool w, uint64_t a, uint64_t len, uint64_t arrival, const hvp::ddr2_engine::result& r) override {
            const uint64_t bursts = (a + len - 1) / 32 - a / 32 + 1;  // 32-byte bursts (BL4, 64 bits)
            seen.push_back(std::string(w ? "WR " : "RD ") + std::to_string(a) + "+" + std::to_string(len) + " @" +
                           std::to_string(arrival) + " " + std::to_string(bursts) + " bursts " +
                           std::to_string(r.first_cas) + ".." + std::to_string(r.last_cas) + " done " +
                           std::to_string(r.done));
        }
        void add(const char* what, uint64_t a, uint64_t b, uint64_t c) {
            seen.push_back(std::string(what) + " " + std::to_string(a) + " " + std::to_string(b) + " " +
                           std::to_string(c));
        }
    } obs;
    hvp::ddr2_engine e(hvp::ddr2_clocks::derive(hvp::default_ddr2_grade(), 10000));
    e.set_observer(&obs);
    e.transfer(false, 0, 64, 0);           // idle bank: ACT 0, READs 2 and 4, done 4 + 3 + 2
    e.transfer(false, ROW1, 32, 20);       // row miss: PRE 20, ACT 22, READ 24, done 29
    e.transfer(true, ROW1 + 32, 32, 800);  // the refresh due at 780 first: PRE ALL 780, REF 783, done 794
    e.transfer(false, 0, 32, 2400);        // refreshes at 1560 and 2340 (idle), then ACT 2400
    const std::vector<std::string> expect = {"ACT 0 0 0",
                                             "RD 0+64 @0 2 bursts 2..4 done 9",
                                             "PRE 0 0 20",
                                             "ACT 0 1 22",
                                             "RD 8192+32 @20 1 bursts 24..24 done 29",
                                             "REF 783 1 780",  // AUTO REFRESH at 783 (PRE ALL 780), one, tREFI apart
                                             "ACT 0 1 800",
                                             "WR 8224+32 @800 1 bursts 802..802 done 806",
                                             "REF 1563 1 780",  // the idle gap's two, one by one
                                             "REF 2343 1 780",
                                             "ACT 0 0 2400",
                                             "RD 0+32 @2400 1 bursts 2402..2402 done 2407"};
    EXPECT_EQ(obs.seen, expect);
    EXPECT_EQ(e.stats().refreshes, 3u);
}

TEST(ddr2, statistics_reset_and_print_as_json) {
    bench b("b");
    hvp::testing::run([&] {
        b.wr(0, 100);
        b.rd(0, 40);
        const auto& s = b.mem.stats();
        EXPECT_EQ(s.bytes_written, 100u);
        EXPECT_EQ(s.bytes_read, 40u);
        EXPECT_EQ(s.bursts, 4u + 2u);  // 100 bytes from 0 touch 4 bursts, 40 bytes 2
        const auto j = nlohmann::json::parse(s.to_json());
        EXPECT_EQ(j.at("bytes_written"), 100) << j;
        EXPECT_EQ(j.at("refresh_clocks"), 0) << j;
        EXPECT_TRUE(j.at("efficiency").is_number()) << j;
        b.mem.reset_stats();
        EXPECT_EQ(b.mem.stats().bursts, 0u);
        EXPECT_EQ(b.mem.stats().clocks.total(), 0u);
    });
}

TEST(ddr2, bad_accesses_get_address_and_burst_errors_with_a_warning) {
    bench b("b");
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] {
        std::vector<uint8_t> v(64);
        const uint64_t end = hvp::ddr2_geometry::size_bytes;
        EXPECT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, end, v.data(), 4), tlm::TLM_ADDRESS_ERROR_RESPONSE);
        EXPECT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, end - 32, v.data(), 64), tlm::TLM_ADDRESS_ERROR_RESPONSE);
        EXPECT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, 0, v.data(), 64, SC_ZERO_TIME, nullptr, 0, 8),
                  tlm::TLM_BURST_ERROR_RESPONSE);
        EXPECT_EQ(b.cpu.access(tlm::TLM_IGNORE_COMMAND, 0, v.data(), 4), tlm::TLM_COMMAND_ERROR_RESPONSE);
        EXPECT_EQ(b.cpu.last_delay, SC_ZERO_TIME);
        EXPECT_EQ(b.mem.stats().bursts, 0u);
        EXPECT_EQ(b.mem.store().allocated_bytes(), 0u);
    });
    EXPECT_EQ(hvp::testing::reports().size(), 4u);
    EXPECT_TRUE(hvp::testing::reported("hvp/ddr2"));
}

}  // namespace
