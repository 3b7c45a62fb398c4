// Seeded random traffic from the controller's side of the bus over the whole memory
// map: mapped and unmapped addresses, misaligned and odd-length accesses, byte
// enables, ignore commands, writes to read-only registers, random values in every
// register (reserved bits and commands in the wrong state included). Every access must
// come back with the response docs/platform.md's memory map section documents, no
// model may crash or hang, and afterwards the firmware must still run a stereo frame
// with the same corners as the frame it ran on the clean board before the traffic.
#include "hvp/fw/harris_job.h"
#include "hvp/hw/camera_driver_regs.h"
#include "hvp/hw/cmod_regs.h"
#include "hvp/hw/display_regs.h"
#include "hvp/hw/harris_accel_regs.h"
#include "hvp/hw/i2c_master_regs.h"
#include "hvp/hw/memory_map.h"
#include "imaging/memory_sources.h"
#include "ml501_board.h"
#include "sc_testing.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <array>
#include <cstring>
#include <map>
#include <random>
#include <sstream>
#include <vector>

using namespace sc_core;
namespace b = hvp::board;

namespace {

constexpr unsigned accesses = 100000;
constexpr uint32_t seed = 20240917;

// A register-mapped region's registers: offset and whether the bus may write it
// (the RO / RW / W1C / WO notes of each *_regs.h).
struct reg_info {
    uint32_t offset;
    bool writable;
};
using reg_table = std::vector<reg_info>;

const reg_table accel_regs_table = [] {
    using namespace hvp::accel_regs;
    reg_table t = {{CTRL, true},       {STATUS, true}, {ERROR_CODE, false}, {IMAGE_BASE, true},
                   {ROW_STRIDE, true}, {WIDTH, true},  {HEIGHT, true},      {THRESHOLD, true}};
    for (uint32_t o = CYCLES_TOTAL; o <= CONFIG; o += 4) t.push_back({o, false});
    return t;
}();
const reg_table cmod_regs_table = [] {
    using namespace hvp::cmod_regs;
    reg_table t;
    for (uint32_t o = CTRL; o <= BLIT_DST; o += 4) t.push_back({o, true});
    for (uint32_t o = ROWS_LEFT; o <= FRAME_RIGHT; o += 4) t.push_back({o, false});
    t.push_back({BLIT_STRIDE, true});
    return t;
}();
const reg_table camera_regs_table = [] {
    using namespace hvp::camera_regs;
    return reg_table{{CTRL, true},       {STATUS, true},        {FRAME_COUNT, false},
                     {ROW_COUNT, false}, {OVERRUN_COUNT, true}, {BR0_INFO, false},
                     {BR1_INFO, false},  {RELEASE, true},       {ROW_BYTES, false}};
}();
const reg_table i2c_regs_table = [] {
    using namespace hvp::i2c_regs;
    return reg_table{{CTRL, true}, {ADDR, true}, {TXDATA, true}, {RXDATA, false}, {CMD, true}, {STATUS, true}};
}();
const reg_table display_regs_table = [] {
    using namespace hvp::display_regs;
    reg_table t;
    for (uint32_t o = CTRL; o <= PRESENT; o += 4) t.push_back({o, true});
    t.push_back({PRESENTED_COUNT, false});
    t.push_back({SCAN_COUNT, false});
    return t;
}();

// Every region of the memory map, with its registers (none for the memories).
struct target {
    b::region where;
    const reg_table* regs;  // nullptr: a memory (DDR2 through the MIG, a coordinate BR)
};
const std::array<target, 11> targets = {{{b::ddr2, nullptr},
                                         {b::accel, &accel_regs_table},
                                         {b::cmod, &cmod_regs_table},
                                         {b::camera_left, &camera_regs_table},
                                         {b::camera_right, &camera_regs_table},
                                         {b::sccb_left, &i2c_regs_table},
                                         {b::sccb_right, &i2c_regs_table},
                                         {b::i2c_dvi, &i2c_regs_table},
                                         {b::display, &display_regs_table},
                                         {b::coord_left, nullptr},
                                         {b::coord_right, nullptr}}};

struct access {
    tlm::tlm_command cmd;
    uint64_t addr;
    uint32_t len;
    bool byte_enables;
};

const target* target_of(uint64_t addr) {
    for (const auto& t : targets)
        if (addr >= t.where.base && addr - t.where.base < t.where.size) return &t;
    return nullptr;
}

// The documented response (docs/platform.md, "Memory map"): the bus first, then the
// memory's or the register file's own rules, in the order they are checked.
tlm::tlm_response_status expected(const access& a) {
    using namespace tlm;
    const target* t = target_of(a.addr);
    if (!t) return TLM_ADDRESS_ERROR_RESPONSE;
    const uint64_t offset = a.addr - t->where.base;
    if (a.len > 0 && a.len - 1 > t->where.size - 1 - offset) return TLM_ADDRESS_ERROR_RESPONSE;  // runs past its end
    if (a.cmd == TLM_IGNORE_COMMAND) return TLM_COMMAND_ERROR_RESPONSE;
    if (!t->regs) return a.len == 0 ? TLM_BURST_ERROR_RESPONSE : TLM_OK_RESPONSE;  // byte enables are honoured
    if (a.byte_enables) return TLM_BYTE_ENABLE_ERROR_RESPONSE;
    if (a.len != 4) return TLM_BURST_ERROR_RESPONSE;
    if (offset % 4 != 0) return TLM_ADDRESS_ERROR_RESPONSE;
    for (const reg_info& r : *t->regs)
        if (r.offset == offset)
            return a.cmd == TLM_WRITE_COMMAND && !r.writable ? TLM_COMMAND_ERROR_RESPONSE : TLM_OK_RESPONSE;
    return TLM_ADDRESS_ERROR_RESPONSE;
}

class traffic {
public:
    explicit traffic(uint32_t s) : rng_(s) {}

    access next() {
        access a{};
        const unsigned c = pick(100);
        a.cmd = c < 48 ? tlm::TLM_READ_COMMAND : c < 97 ? tlm::TLM_WRITE_COMMAND : tlm::TLM_IGNORE_COMMAND;
        a.byte_enables = pick(100) < 4;
        const unsigned kind = pick(100);
        if (kind < 50)
            register_access(a);
        else if (kind < 70)
            memory_access(a, targets[0].where);
        else if (kind < 78)
            memory_access(a, targets[9 + pick(2)].where);
        else if (kind < 88)
            at_an_edge(a);
        else
            anywhere(a);
        return a;
    }

    uint32_t value() {
        switch (pick(4)) {
        case 0: return uint32_t(rng_());
        case 1: return pick(16);                    // small: command codes, phases, flags
        case 2: return 1u << pick(32);              // one bit, reserved ones included
        default: return uint32_t(rng_()) & 0xFFFF;  // sizes, addresses
        }
    }

private:
    unsigned pick(unsigned n) { return unsigned(rng_() % n); }

    uint32_t odd_length() {
        static const uint32_t lengths[] = {0, 1, 2, 3, 5, 6, 7, 8, 12, 16, 31, 64};
        return lengths[pick(sizeof lengths / sizeof lengths[0])];
    }

    void register_access(access& a) {
        const target& t = targets[1 + pick(8)];
        const reg_table& regs = *t.regs;
        uint32_t offset;
        const unsigned how = pick(100);
        if (how < 75)
            offset = regs[pick(unsigned(regs.size()))].offset;  // a register
        else if (how < 90)
            offset = 4 * pick(0x48 / 4);  // registers and holes after them
        else
            offset = pick(t.where.size);  // anywhere, misaligned too
        if (pick(100) < 5) offset += 1 + pick(3);
        a.addr = t.where.base + offset;
        a.len = pick(100) < 88 ? 4 : odd_length();
    }

    void memory_access(access& a, const b::region& r) {
        a.len = pick(100) < 20 ? odd_length() : 1 + pick(300);
        // Writes stay in the firmware's first 16 MB of DDR2 mostly, so that the DDR2
        // model does not allocate pages all over its 256 MB.
        const uint64_t span =
            r.size > (16u << 20) && (a.cmd == tlm::TLM_WRITE_COMMAND ? pick(100) < 90 : pick(2)) ? 16u << 20 : r.size;
        a.addr = r.base + pick(uint32_t(span));
        if (pick(100) < 5) a.addr = uint64_t(r.base) + r.size - pick(a.len + 2);  // at or over the end
    }

    // Just before, at and after each region's first and last byte.
    void at_an_edge(access& a) {
        const b::region& r = targets[pick(unsigned(targets.size()))].where;
        const uint64_t edge = pick(2) ? uint64_t(r.base) : uint64_t(r.base) + r.size;
        a.addr = edge + pick(16) - 8;
        a.len = pick(2) ? 4 : odd_length();
        if (a.addr > 0xFFFFFFFFu) a.addr = 0xFFFFFFF0u;
    }

    void anywhere(access& a) {
        a.addr = uint32_t(rng_());
        a.len = pick(2) ? 4 : odd_length();
    }

    std::mt19937 rng_;
};

// A second initiator on the bus beside the controller: the traffic goes out through
// it so that each access's response can be checked (the HAL turns an error into an
// exception). It is driven from the controller's thread, between two frames.
struct traffic_port : sc_module {
    tlm_utils::simple_initiator_socket<traffic_port> socket;
    explicit traffic_port(sc_module_name n) : sc_module(n), socket("socket") {}
};

std::string status_name(tlm::tlm_response_status s) {
    tlm::tlm_generic_payload tx;
    tx.set_response_status(s);
    return tx.get_response_string();
}

// Corners as firmware reads them, for comparing two frames.
std::vector<std::pair<uint32_t, uint32_t>> corners_of(const hvp::fw::image_result& r) {
    std::vector<std::pair<uint32_t, uint32_t>> v;
    for (const auto& c : r.corners) v.emplace_back(c.row, c.col);
    return v;
}

TEST(random_traffic, every_access_gets_its_documented_response_and_the_board_still_runs_a_frame) {
    hvp::testing::expect_reports expect;  // each refused access warns
    hvp::fw::frame_result clean, after;
    std::map<std::string, unsigned> wrong;  // "<expected> != <got> at <address>", first few
    unsigned wrong_count = 0, done = 0;
    std::map<tlm::tlm_response_status, unsigned> seen;
    std::string failure;
    bool finished = false;
    {
        hvp::ml501_board* board_ptr = nullptr;
        traffic_port* tp = nullptr;
        hvp::ml501_board board("ml501", {}, hvp::make_scene_source(hvp::stereo_view::left),
                               hvp::make_scene_source(hvp::stereo_view::right), [&](hvp::fw::hal& h) {
                                   {
                                       hvp::fw::harris_job job(h, {});
                                       job.bring_up();
                                       job.capture();
                                       job.detect(clean);
                                   }
                                   traffic gen(seed);
                                   std::vector<uint8_t> data(512), enables(512);
                                   for (; done < accesses; ++done) {
                                       const access a = gen.next();
                                       for (uint32_t i = 0; i < a.len; i += 4) {
                                           const uint32_t v = gen.value();
                                           std::memcpy(&data[i], &v, 4);
                                       }
                                       for (auto& e : enables) e = (gen.value() & 1) ? 0xFF : 0x00;
                                       tlm::tlm_generic_payload tx;
                                       tx.set_command(a.cmd);
                                       tx.set_address(a.addr);
                                       tx.set_data_ptr(data.data());
                                       tx.set_data_length(a.len);
                                       tx.set_streaming_width(a.len);
                                       if (a.byte_enables) {
                                           tx.set_byte_enable_ptr(enables.data());
                                           tx.set_byte_enable_length(4);
                                       }
                                       tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
                                       sc_time delay = board_ptr->clock_period();
                                       tp->socket->b_transport(tx, delay);
                                       wait(delay);
                                       const auto want = expected(a);
                                       ++seen[tx.get_response_status()];
                                       if (tx.get_response_status() != want && ++wrong_count <= 20) {
                                           std::ostringstream m;
                                           m << (a.cmd == tlm::TLM_READ_COMMAND    ? "read"
                                                 : a.cmd == tlm::TLM_WRITE_COMMAND ? "write"
                                                                                   : "ignore")
                                             << " of " << a.len << (a.byte_enables ? " (byte enables)" : "") << " at 0x"
                                             << std::hex << a.addr << ": want " << status_name(want) << ", got "
                                             << tx.get_response_string();
                                           wrong[m.str()]++;
                                       }
                                   }
                                   // Whatever the traffic started (a phase, a capture, a blit, I2C
                                   // commands) ends well within this.
                                   wait(sc_time(200, SC_MS));
                                   hvp::fw::harris_job job(h, {});
                                   job.bring_up();
                                   job.capture();
                                   job.detect(after);
                               });
        board_ptr = &board;
        traffic_port port_module("traffic");
        tp = &port_module;
        port_module.socket.bind(board.system_bus.in);
        sc_start(sc_time(60, SC_SEC));
        failure = board.cpu.failure();
        finished = board.cpu.finished();
    }
    EXPECT_TRUE(finished) << "the firmware did not finish; " << done << " accesses done";
    EXPECT_EQ(failure, "");
    EXPECT_EQ(done, accesses);
    EXPECT_EQ(wrong_count, 0u);
    for (const auto& [what, n] : wrong) ADD_FAILURE() << what;
    // The traffic reached every kind of answer.
    for (auto s : {tlm::TLM_OK_RESPONSE, tlm::TLM_ADDRESS_ERROR_RESPONSE, tlm::TLM_COMMAND_ERROR_RESPONSE,
                   tlm::TLM_BURST_ERROR_RESPONSE, tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE})
        EXPECT_GT(seen[s], 100u) << s;
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(clean.image[i].found, 20u) << i;  // the built-in scene's corners
        EXPECT_EQ(after.image[i].found, clean.image[i].found) << i;
        EXPECT_EQ(after.image[i].stored, clean.image[i].stored) << i;
        EXPECT_EQ(corners_of(after.image[i]), corners_of(clean.image[i])) << i;
    }
}

}  // namespace
