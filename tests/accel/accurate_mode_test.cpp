// The fast path (one paced write a row) and the accurate mode (one write a data
// buffer, at the clock it fills) give the same clocks through the real MIG and
// DDR2, refreshes and row changes included: the fast path is no approximation.
// Likewise a phase whose rows lie in DMI grants (its arithmetic computed first, then
// its transfers timed) and one without DMI (row by row, each row copied), alone or
// with another initiator's traffic that the MIG serves in time order between them.
#include "bus.h"
#include "ddr2.h"
#include "harris_accel.h"
#include "host_workers.h"
#include "mig.h"
#include "reg_port.h"
#include "row_layout.h"
#include "sc_testing.h"
#include "tlm_bench.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <random>

using namespace sc_core;
using namespace hvp::accel_regs;

namespace {

const sc_time clk(10, SC_NS);

hvp::mig_config no_calibration() {
    hvp::mig_config c;
    c.init_delay = SC_ZERO_TIME;
    return c;
}

// The accelerator and a second initiator (`capture`, used by the last test) on a bus in
// front of the MIG, as on the board.
struct bench : sc_module {
    tlm_utils::simple_initiator_socket<bench> cpu{"cpu"};
    hvp::testing::initiator capture{"capture"};
    hvp::bus bus{"bus"};
    hvp::ddr2 memory{"ddr2"};
    hvp::mig mig{"mig", memory, no_calibration()};
    hvp::harris_accel accel;
    std::vector<uint64_t> capture_done;  // each of capture's writes' completion, in clocks

    bench(sc_module_name n, const hvp::accel_timing& t)
        : sc_module(n), accel("accel", clk, hvp::accel_arch::shared, t) {
        cpu.bind(accel.socket);
        accel.mem.bind(bus.in);
        capture.out.bind(bus.in);
        bus.map(mig.socket, 0, hvp::ddr2_geometry::size_bytes, "mig");
    }
    void write(uint32_t reg, uint32_t v) {
        sc_time d = SC_ZERO_TIME;
        EXPECT_EQ(hvp::test::transport(cpu, tlm::TLM_WRITE_COMMAND, reg, &v, 4, d), tlm::TLM_OK_RESPONSE)
            << "register 0x" << std::hex << reg;
        wait(d);
    }
    uint64_t run(phase p) {
        write(CTRL, ctrl_start(p, 0) | CTRL_IRQ_EN);
        if (!accel.irq.read()) wait(accel.irq.posedge_event());
        write(STATUS, STATUS_DONE);
        return accel.last_stats().cycles;
    }
    // Like the CMOD's capture: a 256-byte write every 130 clocks, at this process's own
    // simulated time, into rows from 16 MB on (the phases use the first rows).
    void traffic(unsigned writes) {
        std::vector<uint8_t> row(256);
        for (unsigned k = 0; k < writes; ++k) {
            wait(clk * 130.0);
            for (std::size_t b = 0; b < row.size(); ++b) row[b] = uint8_t(k + b);
            EXPECT_EQ(capture.write(uint64_t(1) << 24 | uint64_t(k) * 8192, row), tlm::TLM_OK_RESPONSE);
            capture_done.push_back(static_cast<uint64_t>((sc_time_stamp() + capture.last_delay) / clk));
        }
    }
};

struct outcome {
    uint64_t cycles[3] = {};
    uint64_t transactions[3] = {};
    uint64_t corners = 0;
};

void load_frame(bench& b, uint32_t w, uint32_t h, unsigned seed = 7, unsigned stripe = 4) {
    std::mt19937 rng(seed);
    std::vector<uint16_t> px(w);
    const auto l = hvp::layout::layout_for(w);
    std::vector<uint8_t> packed(l.raw_bytes);
    for (uint32_t r = 0; r < h; ++r) {
        for (auto& p : px) p = uint16_t(((r / stripe + rng() % 2) % 2) ? 0x7FFF : 0x0421 * (rng() % 8));
        hvp::layout::pack_raw(px.data(), w, packed.data());
        b.memory.store().write(uint64_t(r) * 8192 + l.raw_offset, packed.data(), packed.size());
    }
}

// Every pixel its own colour: corners all over the frame.
void load_noise(bench& b, uint32_t w, uint32_t h, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<uint16_t> px(w);
    const auto l = hvp::layout::layout_for(w);
    std::vector<uint8_t> packed(l.raw_bytes);
    for (uint32_t r = 0; r < h; ++r) {
        for (auto& p : px) p = uint16_t(rng() & 0x7FFF);
        hvp::layout::pack_raw(px.data(), w, packed.data());
        b.memory.store().write(uint64_t(r) * 8192 + l.raw_offset, packed.data(), packed.size());
    }
}

void run_phases(bench& b, uint32_t w, uint32_t h, outcome& o) {
    b.write(IMAGE_BASE, 0);
    b.write(ROW_STRIDE, 8192);
    b.write(WIDTH, w);
    b.write(HEIGHT, h);
    b.write(THRESHOLD, 100);
    for (uint32_t p = 0; p < 3; ++p) {
        o.cycles[p] = b.run(phase(p));
        o.transactions[p] = b.accel.last_stats().transactions;
    }
    o.corners = b.accel.last_stats().corners_found;
}

// Both boards run the three phases at once, each in its own process.
void run_side_by_side(bench& x, bench& y, uint32_t w, uint32_t h, outcome& ox, outcome& oy) {
    hvp::testing::run([&] {
        sc_event done_x, done_y;
        sc_spawn([&] {
            run_phases(x, w, h, ox);
            done_x.notify();
        });
        sc_spawn([&] {
            run_phases(y, w, h, oy);
            done_y.notify();
        });
        wait(done_x & done_y);
    });
}

// Moved in place (d, DMI) or copied (c): the same clocks, transactions, corners, bursts and
// DDR2 fields (each row's raw, SOGP and CM).
void expect_same_phases(bench& in_place, const outcome& d, bench& copied, const outcome& c, uint32_t w, uint32_t h) {
    for (int p = 0; p < 3; ++p) {
        EXPECT_EQ(d.cycles[p], c.cycles[p]) << "phase " << p;
        EXPECT_EQ(d.transactions[p], c.transactions[p]) << "phase " << p;
    }
    EXPECT_GT(d.corners, 0u);
    EXPECT_EQ(d.corners, c.corners);
    EXPECT_EQ(in_place.memory.stats().bursts, copied.memory.stats().bursts);
    EXPECT_EQ(in_place.mig.stats().transfers, copied.mig.stats().transfers);
    const auto l = hvp::layout::layout_for(w);
    std::vector<uint8_t> a(l.used_bytes), b(l.used_bytes);
    for (uint32_t r = 0; r < h; ++r) {
        in_place.memory.store().read(uint64_t(r) * 8192, a.data(), a.size());
        copied.memory.store().read(uint64_t(r) * 8192, b.data(), b.size());
        EXPECT_EQ(a, b) << "row " << r;
    }
}

// Both boards live in one simulation (a SystemC kernel is elaborated once a process)
// and run side by side from time 0, so their refresh counters agree.
TEST(accurate_mode, one_write_a_data_buffer_gives_the_same_clocks_as_one_paced_write_a_row) {
    hvp::accel_timing fast_t, accurate_t;
    accurate_t.per_buffer_writes = true;
    bench fast("fast", fast_t), accurate("accurate", accurate_t);
    const uint32_t w = 64, h = 24;
    load_frame(fast, w, h);
    load_frame(accurate, w, h);
    outcome f, a;
    run_side_by_side(fast, accurate, w, h, f, a);
    EXPECT_GT(fast.memory.stats().refreshes, 0u);  // long enough to meet refreshes
    for (int p = 0; p < 3; ++p) EXPECT_EQ(a.cycles[p], f.cycles[p]) << "phase " << p;
    EXPECT_GT(a.transactions[0], 2 * f.transactions[0]);  // it really wrote buffer by buffer
    EXPECT_EQ(a.corners, f.corners);
    EXPECT_EQ(accurate.memory.stats().bursts, fast.memory.stats().bursts);
}

// Wider data buffers (several bursts each, ready together when the buffer fills): the
// paced row write and one write a buffer still give the same clocks, and the accurate
// mode writes one transaction a buffer: a SOGP row of 64 pixels (360 bytes, 12 bursts)
// takes 6 writes of 512 bits or 3 of 1024.
TEST(accurate_mode, wider_data_buffers_give_the_same_clocks_written_whole_or_a_buffer_at_a_time) {
    // One simulation a process: the four boards are built first and run side by side.
    const unsigned sizes[2] = {512, 1024};
    hvp::accel_timing t[2][2];  // [size][fast, accurate]
    for (int i = 0; i < 2; ++i)
        for (int m = 0; m < 2; ++m) {
            t[i][m].data_buffer_bits = sizes[i];
            t[i][m].per_buffer_writes = m == 1;
        }
    bench fast512("fast512", t[0][0]), accurate512("accurate512", t[0][1]), fast1024("fast1024", t[1][0]),
        accurate1024("accurate1024", t[1][1]);
    bench* boards[2][2] = {{&fast512, &accurate512}, {&fast1024, &accurate1024}};
    const uint32_t w = 64, h = 24;
    outcome o[2][2];
    for (auto& size : boards)
        for (bench* b : size) load_frame(*b, w, h);
    hvp::testing::run([&] {
        sc_event done[2][2];
        for (int i = 0; i < 2; ++i)
            for (int m = 0; m < 2; ++m)
                sc_spawn([&, i, m] {
                    run_phases(*boards[i][m], w, h, o[i][m]);
                    done[i][m].notify();
                });
        wait(done[0][0] & done[0][1] & done[1][0] & done[1][1]);
    });
    for (int i = 0; i < 2; ++i) {
        SCOPED_TRACE(sizes[i]);
        const outcome &f = o[i][0], &a = o[i][1];
        for (int p = 0; p < 3; ++p) EXPECT_EQ(a.cycles[p], f.cycles[p]) << "phase " << p;
        // SOGP writes its 20 rows whose 5-row window fits: one write a row against one a buffer.
        const uint64_t writes_a_row = (hvp::layout::layout_for(w).sogp_bytes * 8 + sizes[i] - 1) / sizes[i];
        EXPECT_EQ(a.transactions[0] - f.transactions[0], (writes_a_row - 1) * (h - 4));
        EXPECT_EQ(boards[i][1]->memory.stats().bursts, boards[i][0]->memory.stats().bursts);
        EXPECT_EQ(a.corners, f.corners);
    }
    // A wider buffer leaves later: the phases take at least as long as with the smaller one.
    for (int p = 0; p < 2; ++p) EXPECT_LE(o[0][0].cycles[p], o[1][0].cycles[p]) << "phase " << p;
}

// The rows' bytes moved in place through DMI (the default) or copied through each
// payload (DMI refused): the same clocks, transactions, bursts, corners, and the same
// SOGP and CM fields in DDR2.
TEST(accurate_mode, rows_moved_in_place_through_dmi_give_what_copied_rows_give) {
    hvp::accel_timing t;
    bench in_place("in_place", t), copied("copied", t);
    copied.mig.set_dmi_enabled(false);
    const uint32_t w = 64, h = 24;
    load_frame(in_place, w, h);
    load_frame(copied, w, h);
    outcome d, c;
    run_side_by_side(in_place, copied, w, h, d, c);
    expect_same_phases(in_place, d, copied, c, w, h);
}

// A second initiator on the same MIG, like the CMOD's capture (bench::traffic), from the
// first phase's start. The accelerator books each phase ahead, so the MIG holds its calls
// (mig.h, time order) and serves the writes between them: the computed-first phase must
// see that traffic exactly as the row-by-row one does.
TEST(accurate_mode, a_phase_computed_first_sees_another_initiators_traffic_as_one_computed_row_by_row) {
    const hvp::accel_timing t;
    bench in_place("in_place", t), copied("copied", t), quiet("quiet", t);
    copied.mig.set_dmi_enabled(false);
    const uint32_t w = 96, h = 32;
    load_frame(in_place, w, h, 11, 3);
    load_frame(copied, w, h, 11, 3);
    load_frame(quiet, w, h, 11, 3);
    outcome d, c, alone;
    const unsigned writes = 60;
    hvp::testing::run([&] {
        sc_event done[5];
        sc_spawn([&] { run_phases(in_place, w, h, d), done[0].notify(); });
        sc_spawn([&] { run_phases(copied, w, h, c), done[1].notify(); });
        sc_spawn([&] { run_phases(quiet, w, h, alone), done[2].notify(); });
        sc_spawn([&] { in_place.traffic(writes), done[3].notify(); });
        sc_spawn([&] { copied.traffic(writes), done[4].notify(); });
        wait(done[0] & done[1] & done[2] & done[3] & done[4]);
    });
    // The traffic met the phases: calls were held, and they took longer than without it.
    EXPECT_GT(in_place.mig.stats().syncs, 0u);
    EXPECT_GT(d.cycles[0] + d.cycles[1] + d.cycles[2], alone.cycles[0] + alone.cycles[1] + alone.cycles[2]);
    expect_same_phases(in_place, d, copied, c, w, h);
    EXPECT_EQ(in_place.capture_done, copied.capture_done);
    EXPECT_EQ(in_place.mig.stats().syncs, copied.mig.stats().syncs);
}

// A shared phase's arithmetic cut into bands of rows on several host threads
// (harris_accel::set_host_threads): the same clocks, transactions, bursts, DDR2 fields,
// corner counts and coordinate BR, band by band in the order one thread gives, on a
// frame of more corners than the BR holds (which ones are kept shows the order) and
// bands of unequal height (203 rows: 4 bands with 2 threads, 6 with 3).
TEST(accurate_mode, a_phase_computed_in_bands_on_host_threads_gives_what_one_thread_gives) {
    const hvp::accel_timing t;
    bench one("one", t), two("two", t), three("three", t);
    two.accel.set_host_threads(2);
    three.accel.set_host_threads(3);
    const uint32_t w = 512, h = 203;
    bench* boards[3] = {&one, &two, &three};
    outcome o[3];
    for (bench* b : boards) load_noise(*b, w, h, 5);
    hvp::testing::run([&] {
        sc_event done[3];
        for (int i = 0; i < 3; ++i) sc_spawn([&, i] { run_phases(*boards[i], w, h, o[i]), done[i].notify(); });
        wait(done[0] & done[1] & done[2]);
    });
    EXPECT_EQ(one.accel.banded_phases(), 0u);
    // SOGP, CM and NMS each in bands (on one core there is one thread, and no bands).
    const uint64_t banded = hvp::host_workers::usable_cores() > 1 ? 3 : 0;
    EXPECT_EQ(two.accel.banded_phases(), banded);
    EXPECT_EQ(three.accel.banded_phases(), banded);
    const auto& kept = one.accel.last_stats();
    ASSERT_GT(kept.corners_found, t.coord_capacity);  // some dropped: the BR holds the first ones
    for (bench* b : {&two, &three}) {
        SCOPED_TRACE(b->name());
        expect_same_phases(*b, o[b == &two ? 1 : 2], one, o[0], w, h);
        EXPECT_EQ(b->accel.last_stats().corners_stored, kept.corners_stored);
        EXPECT_EQ(b->accel.last_stats().corners_dropped, kept.corners_dropped);
        for (uint32_t i = 0; i < kept.corners_stored; ++i) {
            uint32_t want = 0, got = 0;
            one.accel.coord_br(0).read(i * 4, &want, 4);
            b->accel.coord_br(0).read(i * 4, &got, 4);
            ASSERT_EQ(got, want) << "coordinate " << i;
        }
    }
}

}  // namespace
