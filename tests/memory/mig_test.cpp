// The MIG in front of the DDR2, reached through the bus as the platform does: the fast
// path's timing against hand-worked command sequences at the default 100 MHz memory
// clock, temporal decoupling, queueing and refresh from absolute time, the FIFO user
// interface (order, no lost words, back-pressure, same timing as the fast path), data
// integrity against a reference memory, DMI, and bad accesses and commands.
//
// DDR2-400's nanoseconds at the default 10 ns clock (board facts, "at 100 MHz"): CL 3,
// tRCD 2, tRP 2, tRFC 11, tREFI 780; the MIG's tWTR = floor(10/10)+1 = 2.
#include "mig.h"
#include "bus.h"
#include "paced_transfer.h"
#include "sc_testing.h"
#include "tlm_bench.h"

#include <random>

using namespace sc_core;

namespace {

constexpr uint64_t CL = 3, WL = CL - 1, HALF = 2, tRCD = 2, tRP = 2, tRFC = 11;
constexpr uint64_t WR_TO_RD = 2 /* tWTR */ + (CL - 1) + HALF;  // 6
const sc_time clk(10, SC_NS);
constexpr uint64_t MB256 = uint64_t(256) << 20, ROW1 = 8192;

hvp::mig_config quick_config() {
    hvp::mig_config c;
    c.init_delay = SC_ZERO_TIME;
    return c;
}

struct board : sc_module {
    hvp::testing::initiator cpu{"cpu"}, dma{"dma"};
    hvp::bus bus{"bus"};
    hvp::ddr2 mem{"mem"};
    hvp::mig mig;
    board(sc_module_name n, hvp::mig_config cfg = quick_config(), uint64_t base = 0)
        : sc_module(n), mig("mig", mem, cfg) {
        cpu.out.bind(bus.in);
        dma.out.bind(bus.in);
        bus.map(mig.socket, base, MB256, "mig");
    }
    // Clocks from now until the transfer's last word, for a command arriving `at` clocks from now.
    uint64_t xfer(hvp::testing::initiator& who, tlm::tlm_command c, uint64_t addr, unsigned len, uint64_t at = 0) {
        std::vector<uint8_t> buf(len, 0x33);
        // From the time of the call: the MIG may hold a far-ahead call back (time order),
        // and the returned delay then counts from the later time.
        const sc_time called = sc_time_stamp();
        EXPECT_EQ(who.access(c, addr, buf.data(), len, clk * double(at)), tlm::TLM_OK_RESPONSE);
        return static_cast<uint64_t>((sc_time_stamp() + who.last_delay - called) / clk);
    }
    uint64_t rd(uint64_t addr, unsigned len, uint64_t at = 0) {
        return xfer(cpu, tlm::TLM_READ_COMMAND, addr, len, at);
    }
    uint64_t wr(uint64_t addr, unsigned len, uint64_t at = 0) {
        return xfer(cpu, tlm::TLM_WRITE_COMMAND, addr, len, at);
    }
    void wait_init() {
        if (!mig.phy_init_done.read()) wait(mig.phy_init_done.posedge_event());
    }
};

TEST(mig, default_clocks_give_128_bits_per_100_mhz_clock) {
    board b("b");
    EXPECT_EQ(b.mig.config().controller_clock, clk);
    EXPECT_EQ(b.mig.config().clock_ratio, 1u);
    EXPECT_EQ(b.mig.memory_clock(), clk);
    EXPECT_EQ(hvp::mig_config{}.init_delay, sc_time(200, SC_US));
    hvp::testing::run([&] {
        b.rd(0, 8192);  // one open row: 256 bursts back to back
        const uint64_t data_controller_clocks = b.mig.memory_stats().clocks.data / b.mig.config().clock_ratio;
        EXPECT_EQ(8192 / data_controller_clocks, 16u);  // 16 bytes = 128 bits a clock
    });
}

TEST(mig, clock_ratio_two_runs_ddr2_400_at_its_own_200_mhz) {
    hvp::mig_config cfg = quick_config();
    cfg.clock_ratio = 2;
    board b("b", cfg);
    EXPECT_EQ(b.mig.memory_clock(), sc_time(5, SC_NS));
    EXPECT_EQ(b.mig.engine().clocks().trcd, 3u);  // 15 ns at 5 ns
    hvp::testing::run([&] {
        EXPECT_EQ(b.rd(0, 32), (3 + 3 + 2) * 5 / 10);  // tRCD + CL + BL/2 = 8 memory clocks = 4 controller clocks
    });
}

TEST(mig, phy_init_done_rises_after_the_calibration_delay_and_commands_wait_for_it) {
    hvp::mig_config cfg = quick_config();
    cfg.init_delay = sc_time(1, SC_US);
    board b("b", cfg);
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] {
        EXPECT_FALSE(b.mig.phy_init_done.read());
        EXPECT_FALSE(b.mig.push_command(hvp::mig::cmd_read, 0));
        EXPECT_FALSE(b.mig.push_write_data(hvp::mig_word{}));  // nor kept for a later write
        EXPECT_EQ(b.mig.wdf_level(), 0u);
        EXPECT_EQ(b.rd(0, 32), 100 + tRCD + CL + HALF);  // waits the 100 clocks of calibration
        EXPECT_EQ(b.mig.stats().init_wait_clocks, 100u);
        wait(sc_time(1, SC_US));
        wait(SC_ZERO_TIME);
        EXPECT_TRUE(b.mig.phy_init_done.read());
    });
    EXPECT_EQ(hvp::testing::reports().size(), 2u);
    EXPECT_TRUE(hvp::testing::reported("before phy_init_done"));
    EXPECT_TRUE(hvp::testing::reported("write data: before phy_init_done"));
}

TEST(mig, a_row_miss_adds_the_ui_latencies_to_precharge_activate_and_cas) {
    hvp::mig_config cfg = quick_config();
    cfg.cmd_latency = 1;
    cfg.read_latency = 2;
    board b("b", cfg);
    hvp::testing::run([&] {
        EXPECT_EQ(b.rd(0, 32), 1 + tRCD + CL + HALF + 2);
        // Arriving at 20: reaches the controller at 21, PRE, ACT, READ, data, read path.
        EXPECT_EQ(b.rd(ROW1, 32, 20), 20 + 1 + tRP + tRCD + CL + HALF + 2);
        EXPECT_EQ(b.mig.memory_stats().row_misses, 1u);
    });
}

TEST(mig, a_transfer_arriving_while_another_is_served_waits_and_pays_the_turnaround) {
    board b("b");
    hvp::testing::run([&] {
        // cpu writes 1 KB (32 bursts) at 0: ACT 0, WRITEs at 2, 4, ..., 64, slot free at 66.
        // The write is posted: it returns when its 64 words have crossed the UI, one a clock
        // (the memory drains them as fast, so the FIFO never fills).
        const uint64_t w = b.xfer(b.cpu, tlm::TLM_WRITE_COMMAND, 0, 1024);
        EXPECT_EQ(w, 1024u / 16u);
        const uint64_t write_span = tRCD + 31 * HALF + WL + HALF;  // until the last data is on the bus
        // dma reads 32 bytes of the same row, also at time 0: queued until 66, then the
        // write-to-read turnaround from the last WRITE at 64 holds the READ until 70.
        const uint64_t r = b.xfer(b.dma, tlm::TLM_READ_COMMAND, 4096, 32);
        const uint64_t last_write = tRCD + 31 * HALF;
        EXPECT_EQ(r, last_write + WR_TO_RD + CL + HALF);
        const auto& s = b.mig.memory_stats();
        EXPECT_EQ(s.clocks.queue, last_write + HALF);
        EXPECT_EQ(s.clocks.turnaround, WR_TO_RD - HALF);
        // Every clock of both transfers' time in the memory is accounted for once.
        EXPECT_EQ(s.clocks.total(), write_span + r);
        EXPECT_EQ(s.clocks.data, 33 * HALF);
        EXPECT_EQ(s.clocks.latency, WL + CL);
    });
}

TEST(mig, refresh_falls_due_from_absolute_time) {
    // The offsets below count from the instant of each call, so the MIG must not hold a
    // far-ahead call back (time order has its own tests, time_order_test.cpp).
    hvp::mig_config cfg = quick_config();
    cfg.sync_quantum = SC_ZERO_TIME;
    board b("b", cfg);
    hvp::testing::run([&] {
        // 1 KB read arriving at 770: ACT 770, READs at 772..778; the tREFI counter (780)
        // fires as the fourth burst's slot ends at 780: PRECHARGE ALL, tRP + 1, REFRESH,
        // tRFC, then ACT and tRCD again for the remaining 28 bursts.
        const uint64_t without = tRCD + 31 * HALF + CL + HALF;
        EXPECT_EQ(b.rd(0, 1024, 770), 770 + without + tRP + 1 + tRFC + tRCD);
        EXPECT_EQ(b.mig.memory_stats().refreshes, 1u);
        // At 3000 the counter has also fired at 1560 and 2340; the row is closed.
        EXPECT_EQ(b.rd(0, 32, 3000), 3000 + tRCD + CL + HALF);
        EXPECT_EQ(b.mig.memory_stats().refreshes, 3u);
        // Simulated time passing counts the same as decoupled time: at 3100 the counter
        // has not fired again (next at 3120) and the controller is idle.
        wait(clk * 3100.0);
        EXPECT_EQ(b.rd(32, 32), CL + HALF);  // a row hit: the row opened at 3000 is still open
        EXPECT_EQ(b.mig.memory_stats().refreshes, 3u);
        // A command arriving while the controller is busy (decoupled work up to 3300 + 7)
        // waits for it: the wait is part of the returned delay.
        b.rd(ROW1 * 2, 32, 200);  // from now (3100): arrives at 3300, but refresh at 3120 ran first
        EXPECT_EQ(b.mig.memory_stats().refreshes, 4u);
        const uint64_t busy_until = 200 + tRCD + HALF;  // the last READ's slot ends there
        EXPECT_EQ(b.rd(ROW1 * 2 + 32, 32), busy_until + CL + HALF);
    });
}

TEST(mig, a_paced_write_issues_each_burst_no_earlier_than_its_data_is_offered) {
    board b("b");
    hvp::testing::run([&] {
        // Four bursts offered at 0, 10, 20, 30 clocks after arrival (a filling data buffer).
        // Each burst's two words cross the UI in the two clocks from its offer, so the
        // WRITEs issue at 2 (also tRCD after ACT 0), 12, 22 and 32; the posted write is done
        // for the initiator at 32, the last data is on the bus WL + BL/2 later.
        hvp::paced_transfer pace;
        for (int k = 0; k < 4; ++k) pace.ready.push_back(clk * (10.0 * k));
        std::vector<uint8_t> v(128, 1);
        tlm::tlm_generic_payload tx;
        sc_time d = SC_ZERO_TIME;
        tx.set_command(tlm::TLM_WRITE_COMMAND);
        tx.set_address(0);
        tx.set_data_ptr(v.data());
        tx.set_data_length(128);
        tx.set_streaming_width(128);
        tx.set_extension(&pace);
        b.cpu.out->b_transport(tx, d);
        tx.clear_extension(&pace);
        EXPECT_EQ(tx.get_response_status(), tlm::TLM_OK_RESPONSE);
        EXPECT_EQ(d, clk * 32.0);
        const auto& c = b.mig.memory_stats().clocks;
        EXPECT_EQ(c.pacing, (12 - (2 + HALF)) + (22 - (12 + HALF)) + (32 - (22 + HALF)));
        EXPECT_EQ(c.total(), 32 + WL + HALF);
    });
}

TEST(mig, a_posted_write_returns_when_the_fifo_has_its_data_and_waits_when_it_is_full) {
    hvp::mig_config small = quick_config(), large = quick_config(), unposted = quick_config();
    small.wdf_depth = 4;
    unposted.posted_writes = false;
    board s("s", small), l("l", large), u("u", unposted);
    hvp::testing::run([&] {
        // 192 bytes (12 words, 6 bursts) from 64 bytes below the end of row 0, at clock 0.
        // Row 0: ACT 0, WRITEs at 2 and 4 (words 0-3 entered at 0-3). Row 1: the PRECHARGE
        // waits for write-to-precharge (4 + 6 = 10), ACT 12, WRITEs at 14, 16, 18, 20.
        const uint64_t addr = ROW1 - 64, last_cas = 20;
        // With a 4-word FIFO, word 8 waits for word 4 to leave at 14: words 8-11 enter at
        // 14..17, so the write is taken at 18. With 64 words the UI pace sets it: 12.
        EXPECT_EQ(s.wr(addr, 192), 18u);
        EXPECT_EQ(l.wr(addr, 192), 12u);
        EXPECT_EQ(u.wr(addr, 192), last_cas + WL + HALF);  // not posted: the memory's completion
        // The memory is still busy when the posted write returns: a read issued then waits
        // for the last WRITE's slot (22) and the write-to-read turnaround (20 + 6).
        EXPECT_EQ(s.rd(addr + 128, 32, 18), last_cas + WR_TO_RD + CL + HALF);
        EXPECT_EQ(s.mig.memory_stats().clocks.queue, last_cas + HALF - 18);
    });
}

TEST(mig, random_traffic_matches_a_reference_memory_and_debug_reads_cost_nothing) {
    board b("b");
    hvp::testing::run([&] {
        std::mt19937 rng(20131212);
        const uint64_t window = 1 << 20;
        const uint64_t bases[2] = {0, MB256 - window};  // the bottom and the top of the module
        std::vector<uint8_t> ref[2] = {std::vector<uint8_t>(window, 0), std::vector<uint8_t>(window, 0)};
        sc_time local = SC_ZERO_TIME;  // the initiator's decoupled time
        for (int op = 0; op < 400; ++op) {
            const int w = rng() % 2;
            const unsigned len = 1 + rng() % 4096;
            const uint64_t off = rng() % (window - len + 1);
            std::vector<uint8_t> buf(len);
            if (rng() % 2) {
                for (auto& x : buf) x = static_cast<uint8_t>(rng());
                std::vector<uint8_t> be;
                if (rng() % 4 == 0) {
                    be.resize(1 + rng() % 8);
                    for (auto& e : be) e = rng() % 2 ? TLM_BYTE_ENABLED : TLM_BYTE_DISABLED;
                }
                ASSERT_EQ(b.cpu.access(tlm::TLM_WRITE_COMMAND, bases[w] + off, buf.data(), len, local,
                                       be.empty() ? nullptr : be.data(), static_cast<unsigned>(be.size())),
                          tlm::TLM_OK_RESPONSE);
                for (unsigned i = 0; i < len; ++i)
                    if (be.empty() || be[i % be.size()] == TLM_BYTE_ENABLED) ref[w][off + i] = buf[i];
            } else {
                ASSERT_EQ(b.cpu.access(tlm::TLM_READ_COMMAND, bases[w] + off, buf.data(), len, local),
                          tlm::TLM_OK_RESPONSE);
                ASSERT_TRUE(std::equal(buf.begin(), buf.end(), ref[w].begin() + off)) << "op " << op;
            }
            EXPECT_GT(b.cpu.last_delay, local);
            local = b.cpu.last_delay;
        }
        const sc_time before = sc_time_stamp();
        const auto bursts = b.mig.memory_stats().bursts;
        std::vector<uint8_t> all(window);
        for (int w = 0; w < 2; ++w) {
            EXPECT_EQ(b.cpu.debug(tlm::TLM_READ_COMMAND, bases[w], all.data(), window), window);
            EXPECT_EQ(all, ref[w]);
        }
        EXPECT_EQ(sc_time_stamp(), before);
        EXPECT_EQ(b.mig.memory_stats().bursts, bursts);  // debug reads touch no bank state
        EXPECT_GT(b.mig.memory_stats().refreshes, 0u);
    });
}

// Collects `n` read words from the UI as they become valid; records when the last came.
std::vector<hvp::mig_word> collect(hvp::mig& m, size_t n, sc_time* last = nullptr) {
    std::vector<hvp::mig_word> out;
    hvp::mig_word w;
    while (out.size() < n) {
        while (out.size() < n && m.pop_read_data(w)) out.push_back(w);
        if (out.size() < n) wait(m.read_data_event());
    }
    if (last) *last = sc_time_stamp();
    return out;
}

TEST(mig, ui_command_fifo_pushes_back_when_full_and_loses_nothing) {
    board b("b");
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] {
        b.wait_init();
        std::vector<uint8_t> pattern(16 * 32);
        for (size_t i = 0; i < pattern.size(); ++i) pattern[i] = static_cast<uint8_t>(i * 7 + 1);
        b.cpu.debug(tlm::TLM_WRITE_COMMAND, 0, pattern.data(), static_cast<unsigned>(pattern.size()));
        // Sixteen BL4 reads in zero time: almost full once 12 are in, full at 16.
        for (unsigned i = 0; i < 16; ++i) {
            EXPECT_EQ(b.mig.app_af_afull(), i >= 12) << i;
            EXPECT_TRUE(b.mig.push_command(hvp::mig::cmd_read, i * 4));
        }
        EXPECT_EQ(b.mig.cmd_fifo_level(), 16u);
        EXPECT_FALSE(b.mig.push_command(hvp::mig::cmd_read, 64));  // refused, not lost silently
        EXPECT_EQ(b.mig.stats().refused_pushes, 1u);
        const auto words = collect(b.mig, 32);
        for (size_t k = 0; k < 32; ++k)
            EXPECT_TRUE(std::equal(words[k].data.begin(), words[k].data.end(), pattern.begin() + 16 * k)) << k;
        EXPECT_EQ(b.mig.cmd_fifo_level(), 0u);
        EXPECT_EQ(b.mig.read_words_pending(), 0u);
        EXPECT_EQ(b.mig.stats().ui_read_words, 32u);
    });
    EXPECT_TRUE(hvp::testing::reported("command FIFO full"));
}

TEST(mig, ui_writes_with_masks_then_reads_keep_order_under_flow_control) {
    hvp::mig_config cfg = quick_config();
    cfg.wdf_depth = 8;  // almost full at 4 words: the writer has to wait
    board b("b", cfg);
    hvp::testing::run([&] {
        b.wait_init();
        std::vector<uint8_t> expected(16 * 32, 0xee);
        b.cpu.debug(tlm::TLM_WRITE_COMMAND, 0, expected.data(), static_cast<unsigned>(expected.size()));
        int waits = 0;
        for (unsigned k = 0; k < 16; ++k) {
            while (b.mig.app_af_afull() || b.mig.app_wdf_afull()) {
                ++waits;
                wait(b.mig.space_event());
            }
            ASSERT_TRUE(b.mig.push_command(hvp::mig::cmd_write, k * 4));
            for (unsigned i = 0; i < 2; ++i) {
                hvp::mig_word w;
                for (unsigned j = 0; j < 16; ++j) w.data[j] = static_cast<uint8_t>(k * 32 + i * 16 + j);
                w.mask = (k == 3 && i == 1) ? 0x00ff : 0;  // low 8 bytes of one word kept
                for (unsigned j = 0; j < 16; ++j)
                    if (!(w.mask >> j & 1)) expected[k * 32 + i * 16 + j] = w.data[j];
                ASSERT_TRUE(b.mig.push_write_data(w));
            }
        }
        EXPECT_GT(waits, 0);
        while (b.mig.cmd_fifo_level()) wait(b.mig.space_event());
        std::vector<uint8_t> got(expected.size());
        b.cpu.debug(tlm::TLM_READ_COMMAND, 0, got.data(), static_cast<unsigned>(got.size()));
        EXPECT_EQ(got, expected);
        EXPECT_EQ(got[3 * 32 + 16], 0xee);
        // Read back through the UI, pushing as space allows.
        for (unsigned k = 0; k < 16; ++k) {
            while (b.mig.app_af_afull()) wait(b.mig.space_event());
            ASSERT_TRUE(b.mig.push_command(hvp::mig::cmd_read, k * 4));
        }
        const auto words = collect(b.mig, 32);
        for (size_t k = 0; k < 32; ++k)
            EXPECT_TRUE(std::equal(words[k].data.begin(), words[k].data.end(), expected.begin() + 16 * k)) << k;
        EXPECT_EQ(b.mig.stats().ui_write_words, 32u);
        EXPECT_EQ(b.mig.stats().ui_commands, 32u);
    });
}

TEST(mig, ui_and_fast_path_give_the_same_timing_for_the_same_commands) {
    board ui("ui"), fast("fast");
    hvp::testing::run([&] {
        ui.wait_init();
        fast.wait_init();
        ASSERT_EQ(sc_time_stamp(), SC_ZERO_TIME);
        for (unsigned k = 0; k < 8; ++k) ASSERT_TRUE(ui.mig.push_command(hvp::mig::cmd_read, k * 4));
        const uint64_t f = fast.rd(0, 256);
        EXPECT_EQ(f, tRCD + 7 * HALF + CL + HALF);
        sc_time last;
        collect(ui.mig, 16, &last);
        EXPECT_EQ(last, clk * double(f));
        EXPECT_EQ(ui.mig.memory_stats().clocks.data, fast.mig.memory_stats().clocks.data);
        EXPECT_EQ(ui.mig.memory_stats().bursts, fast.mig.memory_stats().bursts);
    });
}

TEST(mig, dmi_is_forwarded_through_the_bus_translated_and_revoked) {
    const uint64_t base = 0x40000000;
    board b("b", quick_config(), base);
    hvp::testing::run([&] {
        tlm::tlm_dmi d;
        ASSERT_TRUE(b.cpu.dmi(base + 0x2010, d));
        EXPECT_EQ(d.get_start_address(), base + 0x2000);  // one 8 KB row
        EXPECT_EQ(d.get_end_address(), base + 0x3fff);
        EXPECT_EQ(d.get_read_latency(), clk * double(CL + HALF));
        EXPECT_EQ(d.get_write_latency(), clk * double(WL + HALF));
        d.get_dmi_ptr()[0x10] = 0x77;
        uint8_t v = 0;
        b.cpu.debug(tlm::TLM_READ_COMMAND, base + 0x2010, &v, 1);
        EXPECT_EQ(v, 0x77);
        b.mig.set_dmi_enabled(false);
        EXPECT_EQ(b.cpu.invalidations, 1);
        EXPECT_EQ(b.cpu.invalidated_start, base);
        EXPECT_EQ(b.cpu.invalidated_end, base + MB256 - 1);
        EXPECT_EQ(b.dma.invalidations, 1);
        EXPECT_FALSE(b.cpu.dmi(base + 0x2010, d));
    });
}

TEST(mig, statistics_print_as_json_with_both_clocks) {
    board b("b");
    hvp::testing::run([&] {
        b.rd(0, 64);
        const auto j = nlohmann::json::parse(b.mig.stats_json());
        EXPECT_EQ(j.at("memory_clock_ps"), 10000) << j;
        EXPECT_EQ(j.at("mig").at("transfers"), 1) << j;
        EXPECT_EQ(j.at("ddr2").at("reads"), 1) << j;
        b.mig.reset_stats();
        EXPECT_EQ(b.mig.stats().transfers, 0u);
        EXPECT_EQ(b.mig.memory_stats().reads, 0u);
    });
}

struct direct : sc_module {
    hvp::testing::initiator cpu{"cpu"};
    hvp::ddr2 mem{"mem"};
    hvp::mig mig;
    direct(sc_module_name n) : sc_module(n), mig("mig", mem, quick_config()) { cpu.out.bind(mig.socket); }
};

TEST(mig, bad_accesses_and_bad_ui_commands_are_refused_with_a_warning) {
    direct d("d");
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] {
        if (!d.mig.phy_init_done.read()) wait(d.mig.phy_init_done.posedge_event());
        std::vector<uint8_t> v(64);
        EXPECT_EQ(d.cpu.access(tlm::TLM_READ_COMMAND, MB256, v.data(), 4), tlm::TLM_ADDRESS_ERROR_RESPONSE);
        EXPECT_EQ(d.cpu.access(tlm::TLM_WRITE_COMMAND, MB256 - 8, v.data(), 16), tlm::TLM_ADDRESS_ERROR_RESPONSE);
        EXPECT_EQ(d.cpu.access(tlm::TLM_READ_COMMAND, 0, v.data(), 64, SC_ZERO_TIME, nullptr, 0, 16),
                  tlm::TLM_BURST_ERROR_RESPONSE);
        const uint8_t be = TLM_BYTE_ENABLED;
        EXPECT_EQ(d.cpu.access(tlm::TLM_WRITE_COMMAND, 0, v.data(), 8, SC_ZERO_TIME, &be, 0),
                  tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        EXPECT_EQ(d.cpu.last_delay, SC_ZERO_TIME);
        EXPECT_FALSE(d.mig.push_command(0b010, 0));               // not a command
        EXPECT_FALSE(d.mig.push_command(hvp::mig::cmd_read, 2));  // not burst aligned
        EXPECT_FALSE(d.mig.push_command(hvp::mig::cmd_write, MB256 / 8));
        EXPECT_EQ(d.mig.cmd_fifo_level(), 0u);
        EXPECT_EQ(d.mig.memory_stats().bursts, 0u);
    });
    EXPECT_EQ(hvp::testing::reports().size(), 7u);
    EXPECT_TRUE(hvp::testing::reported("hvp/mig"));
    EXPECT_TRUE(hvp::testing::reported("not a read (001) or write (000)"));
    EXPECT_TRUE(hvp::testing::reported("not aligned to the burst"));
}

// A burst length DDR2 has not (BL4 and BL8 only) is an error naming it, and BL4 is
// taken: a length of 0 divided by zero, 6 was accepted.
TEST(mig, a_burst_length_other_than_4_or_8_is_an_error_and_bl4_is_taken) {
    hvp::testing::expect_reports expect;
    hvp::ddr2 memory("ddr2");
    hvp::mig_config cfg = quick_config();
    cfg.burst_length = 6;
    hvp::mig m("m", memory, cfg);
    EXPECT_EQ(m.config().burst_length, 4u);
    EXPECT_TRUE(hvp::testing::reported("burst length 6 is not 4 or 8"));
}

}  // namespace
