// The MIG serves its initiators in simulated-time order, whichever order their calls
// come in: one initiator books an access far ahead of its own time (temporal decoupling,
// as the accelerator books a phase), another then issues one that arrives earlier. The
// schedules below are worked by hand from DDR2-400's counts at the default 10 ns memory
// clock (board facts, "at 100 MHz"): CL 3, tRCD 2, tRP 2, tRAS 4, tRC 6, BL/2 2, tREFI 780;
// read CAS to precharge BL/2 + max(tRTP, 2) - 2 = 2.
#include "bus.h"
#include "mig.h"
#include "payload.h"
#include "sc_testing.h"
#include "tlm_bench.h"

#include <vector>

using namespace sc_core;

namespace {

const sc_time clk(10, SC_NS);
constexpr uint64_t ROW1 = 8192;  // bank 0, row 1

struct two_initiators : sc_module {
    hvp::testing::initiator far{"far"}, near{"near"};
    hvp::bus bus{"bus"};
    hvp::ddr2 mem{"mem"};
    hvp::mig mig;
    // What each access saw, in the order the MIG served them: who, and the clock at which
    // its last data word was delivered (absolute, from time 0).
    std::vector<std::pair<char, uint64_t>> served;

    explicit two_initiators(sc_module_name n, sc_time quantum) : sc_module(n), mig("mig", mem, config(quantum)) {
        far.out.bind(bus.in);
        near.out.bind(bus.in);
        bus.map(mig.socket, 0, hvp::ddr2_geometry::size_bytes, "mig");
    }
    static hvp::mig_config config(sc_time quantum) {
        hvp::mig_config c;
        c.init_delay = SC_ZERO_TIME;
        c.sync_quantum = quantum;
        return c;
    }
    // A 32-byte read at `addr` arriving `ahead` clocks after the caller's current time.
    uint64_t read(hvp::testing::initiator& who, char tag, uint64_t addr, uint64_t ahead) {
        std::vector<uint8_t> buf(32);
        EXPECT_EQ(who.access(tlm::TLM_READ_COMMAND, addr, buf.data(), 32, clk * double(ahead)), tlm::TLM_OK_RESPONSE);
        const uint64_t done = static_cast<uint64_t>((sc_time_stamp() + who.last_delay) / clk);
        served.emplace_back(tag, done);
        return done;
    }
    // The same read through a thread_payload claiming that nothing else is due at or before
    // `until` clocks (time_order_horizon.h).
    uint64_t read_claiming(hvp::testing::initiator& who, char tag, uint64_t addr, uint64_t ahead, uint64_t until) {
        std::vector<uint8_t> buf(32);
        hvp::thread_payload p;
        tlm::tlm_generic_payload& tx = p.plain(tlm::TLM_READ_COMMAND, addr, buf.data(), 32);
        p.no_activity_until(clk * double(until));
        sc_time delay = clk * double(ahead);
        who.out->b_transport(tx, delay);
        EXPECT_TRUE(tx.is_response_ok());
        const uint64_t done = static_cast<uint64_t>((sc_time_stamp() + delay) / clk);
        served.emplace_back(tag, done);
        return done;
    }
    // At time 0 `far` books a read of row 0 arriving at 600 (claiming, with `claim`, that
    // nothing is due up to that clock); `near`, at time 200 (by the kernel's clock, so its
    // call comes after far's), reads row 1 of the same bank at once.
    void run_both(int64_t claim = -1) {
        hvp::testing::run([&] {
            sc_spawn([&] {
                wait(clk * 200.0);
                read(near, 'n', ROW1, 0);
            });
            if (claim < 0)
                read(far, 'f', 0, 600);
            else
                read_claiming(far, 'f', 0, 600, uint64_t(claim));
            wait(clk * 1000.0);  // both done
        });
    }
};

TEST(mig_time_order, an_earlier_access_called_later_is_served_first) {
    two_initiators b("b", clk * 100.0);  // the default quantum: 100 clocks
    b.run_both();
    // far's call is held until 500 (600 - 100), so near's read is served at its own time:
    //   near: bank 0 idle: ACT 200, READ 202 (tRCD), data done 202 + CL 3 + BL/2 2 = 207.
    //   far:  arrives 600, row 1 open: PRE 600 (tRAS from 200 and READ + 2 long passed),
    //         ACT 602 (tRP), READ 604, done 609.
    ASSERT_EQ(b.served.size(), 2u);
    EXPECT_EQ(b.served[0], std::make_pair('n', uint64_t(207)));
    EXPECT_EQ(b.served[1], std::make_pair('f', uint64_t(609)));
    EXPECT_EQ(b.mig.stats().syncs, 1u);
    const auto& s = b.mig.memory_stats();
    EXPECT_EQ(s.row_empty, 1u);
    EXPECT_EQ(s.row_misses, 1u);
    EXPECT_EQ(s.clocks.queue, 0u);  // neither waited for the other
}

TEST(mig_time_order, with_no_quantum_calls_are_served_in_call_order) {
    two_initiators b("b", SC_ZERO_TIME);  // call order: what the MIG did before time order
    b.run_both();
    // far first: ACT 600, READ 602, done 607; the controller is busy until 604.
    // near arrives at 200 but queues behind it: PRE 604 (tRAS from 600, READ 602 + 2),
    // ACT 606 (tRP; tRC from 600), READ 608, done 613: 406 clocks late.
    ASSERT_EQ(b.served.size(), 2u);
    EXPECT_EQ(b.served[0], std::make_pair('f', uint64_t(607)));
    EXPECT_EQ(b.served[1], std::make_pair('n', uint64_t(613)));
    EXPECT_EQ(b.mig.stats().syncs, 0u);
    EXPECT_EQ(b.mig.memory_stats().clocks.queue, 604u - 200u);
}

// With far's read claiming that nothing is due up to `claim`: the order and clocks served, and
// the holds.
std::vector<std::pair<char, uint64_t>> served_with_claim(uint64_t claim, uint64_t& holds) {
    two_initiators b("b", clk * 100.0);
    b.run_both(int64_t(claim));
    holds = b.mig.stats().syncs;
    return b.served;
}

TEST(mig_time_order, an_initiators_claim_that_nothing_is_due_stands_for_the_mig_asking) {
    // The controller asks SystemC after each DDR2 access whether anything else is due, and says
    // what it found on its next one (time_order_horizon.h), so that the MIG need not ask again.
    // The MIG takes the claim as it is: here it is false (near's read is due at 200), and far's
    // read is served at once, as in call order (the case above: far 607, near 613).
    uint64_t holds = 0;
    const auto served = served_with_claim(500, holds);  // covers the access: 500 + the quantum 100 >= 600
    const std::vector<std::pair<char, uint64_t>> call_order{{'f', 607}, {'n', 613}};
    EXPECT_EQ(served, call_order);
    EXPECT_EQ(holds, 0u);
}

TEST(mig_time_order, a_claim_short_of_the_access_leaves_the_mig_to_ask) {
    // 499 + 100 < 600: the claim does not reach the clock far's read would be let go at, so the
    // MIG asks itself, finds near due, and holds far back (the first case: near 207, far 609).
    uint64_t holds = 0;
    const auto served = served_with_claim(499, holds);
    const std::vector<std::pair<char, uint64_t>> time_order{{'n', 207}, {'f', 609}};
    EXPECT_EQ(served, time_order);
    EXPECT_EQ(holds, 1u);
}

TEST(mig_time_order, a_lone_initiator_held_back_sees_the_clocks_of_call_order) {
    // One initiator books reads ahead of its time while another process has timed activity
    // pending (so the MIG does hold it back); its absolute completion clocks are those of
    // serving the calls at once, worked by hand below. This is why the default sequential
    // run keeps its figures.
    two_initiators b("b", clk * 100.0);
    hvp::testing::run([&] {
        sc_spawn([&] {
            for (int i = 0; i < 50; ++i) wait(clk * 37.0);  // activity, no memory access
        });
        std::vector<uint64_t> got;
        for (uint64_t k = 0; k < 12; ++k) {  // rows 0, 1, 0, ... of bank 0, at 0, 150, 300, ...
            const uint64_t now = static_cast<uint64_t>(sc_time_stamp() / clk);
            got.push_back(b.read(b.far, 'f', (k % 2) * ROW1 + 32 * k, 150 * k - now));
        }
        EXPECT_GT(b.mig.stats().syncs, 0u);
        // Each read is a row miss (PRE, tRP, ACT, tRCD, READ, CL, BL/2) but the first and
        // those after a refresh, which find every bank closed: the refreshes at 780 and 1560
        // (done 780 + tRP 2 + 1 + tRFC 11 = 794, and 1574) fall in idle gaps, so the reads
        // at 900 and 1650 cost only ACT, tRCD, READ, CL, BL/2.
        for (uint64_t k = 0; k < 12; ++k) {
            const bool empty = k == 0 || k == 6 || k == 11;
            EXPECT_EQ(got[k], 150 * k + (empty ? 0 : 2) + 2 + 3 + 2) << "read " << k;
        }
        EXPECT_EQ(b.mig.memory_stats().refreshes, 2u);
        wait(clk * 3000.0);
    });
}

}  // namespace
