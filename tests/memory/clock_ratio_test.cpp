// The MIG's clock ratio and the DDR2 grade as on a board: the memory runs at the system
// clock times the ratio, the grade's nanoseconds become clocks of that memory clock, and
// what the user side (the 100 MHz system clock) sees is those clocks divided by the
// ratio, rounded up to its own clock edge. Each case's counts are worked by hand from the
// Micron MT47H32M16 datasheet (docs/memory.md's table): ceil(t / tCK), CL never below 3,
// tREFI = floor(7.8 us / tCK).
#include "bus.h"
#include "mig.h"
#include "sc_testing.h"
#include "tlm_bench.h"

#include <vector>

using namespace sc_core;

namespace {

const sc_time sys(10, SC_NS);  // the paper's 100 MHz system clock
constexpr uint64_t ROW1 = 8192;

struct ratio_case {
    const char* label;
    unsigned ratio;
    const char* grade;
    uint64_t tck_ps;
    unsigned cl, trcd, trp, tras, trfc, trefi;
};

// DDR2-400 at 100 MHz (the paper: 128 bits a system clock), DDR2-400 at its own 200 MHz
// (the ML501 reference build), DDR2-533 below its rate at 200 MHz (CL 4 x 3.75 ns = 15 ns
// is 3 clocks of 5 ns), DDR2-800 at its own 400 MHz.
const ratio_case cases[] = {
    {"paper_ddr2_400_at_100_mhz", 1, "DDR2-400", 10000, 3, 2, 2, 4, 11, 780},
    {"ml501_ddr2_400_at_200_mhz", 2, "DDR2-400", 5000, 3, 3, 3, 8, 21, 1560},
    {"ddr2_533_at_200_mhz", 2, "DDR2-533", 5000, 3, 3, 3, 8, 21, 1560},
    {"ddr2_800_at_400_mhz", 4, "DDR2-800", 2500, 5, 5, 5, 16, 42, 3120},
};

struct bench : sc_module {
    hvp::testing::initiator cpu{"cpu"};
    hvp::bus bus{"bus"};
    hvp::ddr2 mem;
    hvp::mig mig;
    bench(sc_module_name n, const ratio_case& c) : sc_module(n), mem("mem", memory(c)), mig("mig", mem, config(c)) {
        cpu.out.bind(bus.in);
        bus.map(mig.socket, 0, hvp::ddr2_geometry::size_bytes, "mig");
    }
    static hvp::ddr2_config memory(const ratio_case& c) {
        hvp::ddr2_config d;
        d.grade = hvp::find_ddr2_grade(c.grade);
        return d;
    }
    static hvp::mig_config config(const ratio_case& c) {
        hvp::mig_config m;
        m.init_delay = SC_ZERO_TIME;
        m.clock_ratio = c.ratio;
        return m;
    }
    // System clocks from the call until the transfer is done for the user.
    uint64_t access(tlm::tlm_command cmd, uint64_t addr, unsigned len, uint64_t at_sys) {
        std::vector<uint8_t> buf(len, 0x5a);
        const sc_time called = sc_time_stamp();
        EXPECT_EQ(cpu.access(cmd, addr, buf.data(), len, sys * double(at_sys)), tlm::TLM_OK_RESPONSE);
        const sc_time done = sc_time_stamp() + cpu.last_delay;
        EXPECT_EQ(done.value() % sys.value(), 0u) << "the user sees its own clock's edges";
        return static_cast<uint64_t>((done - called) / sys);
    }
};

uint64_t ceil_div(uint64_t a, uint64_t b) { return (a + b - 1) / b; }

class mig_clock_ratio : public ::testing::TestWithParam<ratio_case> {};

TEST_P(mig_clock_ratio, the_grade_becomes_clocks_of_the_memory_clock_the_ratio_sets) {
    const ratio_case& c = GetParam();
    bench b("b", c);
    EXPECT_EQ(b.mig.memory_clock(), sc_time(double(c.tck_ps), SC_PS));
    EXPECT_EQ(b.mig.memory_clock() * double(c.ratio), sys);
    const auto& k = b.mig.engine().clocks();
    EXPECT_EQ(k.cl, c.cl);
    EXPECT_EQ(k.trcd, c.trcd);
    EXPECT_EQ(k.trp, c.trp);
    EXPECT_EQ(k.tras, c.tras);
    EXPECT_EQ(k.trfc, c.trfc);
    EXPECT_EQ(k.trefi, c.trefi);
    // The refresh interval is the datasheet's 7.8 us whatever the clock: 780 system clocks.
    EXPECT_EQ(b.mig.memory().time_of(b.mig.engine().next_refresh()), sc_time(7.8, SC_US));
}

TEST_P(mig_clock_ratio, a_row_miss_costs_trp_trcd_cl_and_the_burst_over_the_ratio) {
    const ratio_case& c = GetParam();
    bench b("b", c);
    hvp::testing::run([&] {
        // Bank 0 idle: ACT, tRCD, READ, CL, BL/2 (2 memory clocks).
        EXPECT_EQ(b.access(tlm::TLM_READ_COMMAND, 0, 32, 0), ceil_div(c.trcd + c.cl + 2, c.ratio));
        // 100 system clocks later (tRAS long met), row 1 of the same bank: PRE, tRP, ACT, tRCD, READ.
        EXPECT_EQ(b.access(tlm::TLM_READ_COMMAND, ROW1, 32, 100) - 100, ceil_div(c.trp + c.trcd + c.cl + 2, c.ratio));
        EXPECT_EQ(b.mig.memory_stats().row_misses, 1u);
    });
}

TEST_P(mig_clock_ratio, a_burst_is_two_memory_clocks_so_the_user_side_moves_128_bits_times_the_ratio) {
    const ratio_case& c = GetParam();
    bench b("b", c);
    hvp::testing::run([&] {
        b.access(tlm::TLM_READ_COMMAND, 0, 32, 0);  // opens row 0
        const uint64_t data_before = b.mig.memory_stats().clocks.data;
        // The rest of the 8 KB row: 255 row hits back to back, CAS every BL/2 = 2 memory clocks.
        EXPECT_EQ(b.access(tlm::TLM_READ_COMMAND, 32, 8192 - 32, 100) - 100, ceil_div(255 * 2 + c.cl, c.ratio));
        EXPECT_EQ(b.mig.memory_stats().clocks.data - data_before, 255u * 2);
        // A posted 4 KB write, once the reads are done (and the refresh at 780 has closed
        // the row), is taken a 128-bit word a memory clock: 256 words in 256 / ratio system
        // clocks, 16 x ratio bytes a system clock.
        EXPECT_EQ(b.access(tlm::TLM_WRITE_COMMAND, 4096, 4096, 1000) - 1000, 256 / c.ratio);
    });
}

INSTANTIATE_TEST_SUITE_P(board, mig_clock_ratio, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<ratio_case>& i) { return std::string(i.param.label); });

TEST(mig_clock_ratio_limits, a_memory_clock_above_the_grade_is_reported) {
    // DDR2-400 at 4 x 100 MHz: its timings are not met at 400 MHz.
    hvp::testing::expect_reports expect;
    bench b("b", {"overclocked", 4, "DDR2-400", 2500, 0, 0, 0, 0, 0, 0});
    EXPECT_TRUE(hvp::testing::reported("memory clock 400 MHz is faster than DDR2-400 allows (200 MHz, tCK 5 ns)"));
}

}  // namespace
