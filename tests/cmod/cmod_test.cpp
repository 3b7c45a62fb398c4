// The CMOD datapath driven as a firmware driver would drive it, with the two camera drivers
// fed rows directly: which sensor period a capture takes from each camera, CTRL.ABORT as a
// strobe, and the registers a capture and a copy take when CTRL starts them.
#include "camera_driver.h"
#include "cmod_datapath.h"
#include "hvp/hw/camera_driver_regs.h"
#include "hvp/hw/cmod_regs.h"
#include "reg_port.h"
#include "row_layout.h"
#include "sc_testing.h"

#include <tlm_utils/simple_target_socket.h>

#include <cstring>
#include <vector>

using namespace sc_core;
namespace cm = hvp::cmod_regs;
namespace cam = hvp::camera_regs;

namespace {

constexpr unsigned width = 640, rows = 4;
const sc_time row_time(100, SC_US), lag(50, SC_US);  // the right camera's rows come 50 us later

// A plain memory at 0 (no DMI: every row is copied through the payload).
struct test_memory : sc_module {
    tlm_utils::simple_target_socket<test_memory> socket{"socket"};
    std::vector<uint8_t> bytes = std::vector<uint8_t>(1 << 20);
    explicit test_memory(sc_module_name n) : sc_module(n) {
        socket.register_b_transport(this, &test_memory::b_transport);
    }
    void b_transport(tlm::tlm_generic_payload& tx, sc_time&) {
        const uint64_t a = tx.get_address(), len = tx.get_data_length();
        if (a + len > bytes.size()) return tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        if (tx.is_read())
            std::memcpy(tx.get_data_ptr(), &bytes[a], len);
        else
            std::memcpy(&bytes[a], tx.get_data_ptr(), len);
        tx.set_response_status(tlm::TLM_OK_RESPONSE);
    }
};

struct bench : sc_module {
    hvp::camera_driver left{"left"}, right{"right"};
    hvp::cmod_datapath cmod{"cmod", sc_time(10, SC_NS)};
    test_memory ddr{"ddr"};
    hvp::test::reg_port port{"port"}, lport{"lport"}, rport{"rport"};
    std::vector<uint8_t> row = std::vector<uint8_t>(2 * width);
    explicit bench(sc_module_name n) : sc_module(n) {
        cmod.attach_camera(0, left);
        cmod.attach_camera(1, right);
        cmod.mem.bind(ddr.socket);
        port.out.bind(cmod.socket);
        lport.out.bind(left.socket);
        rport.out.bind(right.socket);
    }
    void set_up(uint32_t left_base, uint32_t right_base) {
        port.write(cm::LEFT_BASE, left_base);
        port.write(cm::RIGHT_BASE, right_base);
        port.write(cm::ROW_STRIDE, 8192);
        port.write(cm::WIDTH, width);
        port.write(cm::HEIGHT, rows);
    }
    void drivers(bool on) {
        lport.write(cam::CTRL, on ? cam::CTRL_ENABLE : 0);
        rport.write(cam::CTRL, on ? cam::CTRL_ENABLE : 0);
    }
    // One sensor period on both cameras, the right one `lag` behind; every byte of a row is
    // the period's number, so an image shows which period it came from. `at(t)` is called
    // at each time step, before the rows due then.
    // The bytes of every row (default: each the period's number).
    std::function<void(std::vector<uint8_t>&, uint64_t)> fill;
    void period(uint64_t p, const std::function<void(sc_time)>& at = nullptr) {
        if (fill)
            fill(row, p);
        else
            std::fill(row.begin(), row.end(), uint8_t(p));
        const sc_time t0 = sc_time_stamp();
        auto step = [&](sc_time t) {
            if (t > sc_time_stamp()) wait(t - sc_time_stamp());
            if (at) at(t - t0);
        };
        for (unsigned r = 0; r < rows; ++r) {
            step(t0 + row_time * r);
            if (r == 0) left.dvp_frame_start(p, p);
            left.dvp_row_done(hvp::dvp_row{p, r, row.data(), row.size(), p});
            step(t0 + row_time * r + lag);
            if (r == 0) right.dvp_frame_start(p, p);
            right.dvp_row_done(hvp::dvp_row{p, r, row.data(), row.size(), p});
        }
        step(t0 + row_time * rows);
        left.dvp_frame_end(p);
        step(t0 + row_time * rows + lag);
        right.dvp_frame_end(p);
        step(t0 + row_time * (rows + 1));
    }
    // The byte value of the period the image at `base` came from (every pixel the same).
    int period_of(uint32_t base) const {
        const auto l = hvp::layout::layout_for(width);
        std::vector<uint16_t> px(width);
        hvp::layout::unpack_raw(&ddr.bytes[base + l.raw_offset], width, px.data());
        const uint16_t first = px[0];
        for (unsigned r = 0; r < rows; ++r) {
            hvp::layout::unpack_raw(&ddr.bytes[base + r * 8192 + l.raw_offset], width, px.data());
            for (uint16_t v : px)
                if (v != first) return -1;  // rows of different periods
        }
        return first & 0xFF;
    }
};

// Armed after the left camera's row 0 and before the right one's frame starts: the left frame
// of that period is missed, so both images come from the next period, never the right image of
// this one with the left of the next (33 ms apart on the board).
void expect_one_period(bool drivers_on_before) {
    bench b("b");
    hvp::testing::run([&] {
        b.set_up(0x00000, 0x40000);
        if (drivers_on_before) b.drivers(true);
        b.port.write(cm::CTRL, cm::CTRL_DISCARD_IDLE);
        b.period(1);
        b.period(2, [&](sc_time t) {
            if (t != lag) return;  // the left camera's row 0 is in, the right one's VSYNC is next
            if (!drivers_on_before) b.drivers(true);
            b.port.write(cm::CTRL, cm::CTRL_CAPTURE | cm::CTRL_IRQ_EN | cm::CTRL_DISCARD_IDLE);
        });
        b.period(3);
        b.period(4);
        EXPECT_TRUE(b.port.read(cm::STATUS) & cm::STATUS_DONE_CAPTURE);
        EXPECT_EQ(b.port.read(cm::FRAME_LEFT) - b.port.read(cm::FRAME_RIGHT), drivers_on_before ? 0u : -1u);
    });
    EXPECT_EQ(b.period_of(0x00000), 3);
    EXPECT_EQ(b.period_of(0x40000), 3);
}

// The pipelined firmware leaves the drivers on between captures.
TEST(cmod, a_capture_armed_between_the_two_frame_starts_takes_the_next_period_on_both) { expect_one_period(true); }

// The sequential firmware switches them on as it arms: the left driver missed that VSYNC.
TEST(cmod, the_same_with_the_drivers_switched_on_at_the_arming) { expect_one_period(false); }

// CTRL.ABORT is a strobe: it reads back 0, so a driver's read-modify-write of CTRL during a
// capture (here to set DISCARD_IDLE) does not abort it.
TEST(cmod, abort_reads_back_zero_and_a_read_modify_write_keeps_the_capture) {
    bench b("b");
    hvp::testing::run([&] {
        b.set_up(0x00000, 0x40000);
        b.drivers(true);
        b.port.write(cm::CTRL, cm::CTRL_ABORT);  // bring-up
        EXPECT_EQ(b.port.read(cm::CTRL) & cm::CTRL_ABORT, 0u);
        b.port.write(cm::CTRL, b.port.read(cm::CTRL) | cm::CTRL_CAPTURE | cm::CTRL_IRQ_EN);
        b.period(1, [&](sc_time t) {
            if (t == row_time * 2) b.port.write(cm::CTRL, b.port.read(cm::CTRL) | cm::CTRL_DISCARD_IDLE);
        });
        b.period(2);
        EXPECT_TRUE(b.port.read(cm::STATUS) & cm::STATUS_DONE_CAPTURE);
    });
    EXPECT_EQ(b.period_of(0x00000), 1);
    EXPECT_EQ(b.period_of(0x40000), 1);
}

// A capture uses the bases, stride, width and height CTRL found when it started: the firmware
// writing the next capture's (or a smaller HEIGHT) meanwhile changes nothing of this one, which
// ends after its rows with DONE.
TEST(cmod, a_capture_keeps_the_registers_it_started_with) {
    bench b("b");
    hvp::testing::run([&] {
        b.set_up(0x00000, 0x40000);
        b.drivers(true);
        b.port.write(cm::CTRL, cm::CTRL_CAPTURE | cm::CTRL_IRQ_EN | cm::CTRL_DISCARD_IDLE);
        b.period(1, [&](sc_time t) {
            if (t == row_time * 2) {  // two rows in: the next capture's set-up
                b.port.write(cm::LEFT_BASE, 0x80000);
                b.port.write(cm::RIGHT_BASE, 0xC0000);
                b.port.write(cm::HEIGHT, 1);
            }
        });
        b.period(2);
        EXPECT_EQ(b.port.read(cm::STATUS) & (cm::STATUS_DONE_CAPTURE | cm::STATUS_CAPTURING | cm::STATUS_ERROR),
                  cm::STATUS_DONE_CAPTURE);
        EXPECT_EQ(b.port.read(cm::ROWS_LEFT), rows);
    });
    EXPECT_EQ(b.period_of(0x00000), 1);
    EXPECT_EQ(b.period_of(0x40000), 1);
    const auto l = hvp::layout::layout_for(width);
    for (uint32_t base : {0x80000u, 0xC0000u})
        for (unsigned k = 0; k < l.raw_bytes; ++k)
            ASSERT_EQ(b.ddr.bytes[base + k], 0) << "nothing written at 0x" << std::hex << base;
}

// The byte order of the camera's 16-bit words: high byte first unless CTRL.LSB_FIRST (the
// sensor's COM3[3]); both sides must agree. The bytes 0x12, 0x34 are the pixel 0x1234 (bit 15
// cleared: 0x1234) high byte first, 0x3412 low byte first.
TEST(cmod, lsb_first_takes_the_camera_s_words_low_byte_first) {
    bench b("b");
    b.fill = [](std::vector<uint8_t>& row, uint64_t) {
        for (std::size_t i = 0; i < row.size(); i += 2) row[i] = 0x12, row[i + 1] = 0x34;
    };
    hvp::testing::run([&] {
        b.set_up(0x00000, 0x40000);
        b.drivers(true);
        b.port.write(cm::CTRL, cm::CTRL_CAPTURE | cm::CTRL_DISCARD_IDLE);
        b.period(1);
        b.period(2);
        b.set_up(0x80000, 0xC0000);
        b.port.write(cm::STATUS, cm::STATUS_DONE_CAPTURE);
        b.port.write(cm::CTRL, cm::CTRL_CAPTURE | cm::CTRL_DISCARD_IDLE | cm::CTRL_LSB_FIRST);
        b.period(3);
        b.period(4);
        EXPECT_TRUE(b.port.read(cm::STATUS) & cm::STATUS_DONE_CAPTURE);
    });
    const auto l = hvp::layout::layout_for(width);
    std::vector<uint16_t> px(width);
    for (const auto& [base, want] :
         {std::pair{0x00000u, 0x1234}, {0x40000u, 0x1234}, {0x80000u, 0x3412}, {0xC0000u, 0x3412}}) {
        hvp::layout::unpack_raw(&b.ddr.bytes[base + l.raw_offset], width, px.data());
        EXPECT_EQ(px[0], want) << std::hex << base;
        EXPECT_EQ(px[width - 1], want) << std::hex << base;
    }
}

// A blit reads only each row's raw field: a 1024-pixel image (the 1024x768 display mode) whose
// rows are 8 KB apart is copied, though its SOGP and CM fields would not fit 8 KB.
TEST(cmod, a_blit_needs_a_row_stride_for_the_raw_field_only) {
    bench b("b");
    constexpr unsigned wide = 1024;
    hvp::testing::run([&] {
        std::vector<uint16_t> px(wide);
        for (unsigned x = 0; x < wide; ++x) px[x] = uint16_t(x & 0x7FFF);
        const auto l = hvp::layout::layout_for(wide);
        for (unsigned r = 0; r < 2; ++r) hvp::layout::pack_raw(px.data(), wide, &b.ddr.bytes[r * 8192 + l.raw_offset]);
        b.port.write(cm::ROW_STRIDE, 8192);
        b.port.write(cm::WIDTH, wide);
        b.port.write(cm::HEIGHT, 2);
        b.port.write(cm::BLIT_SRC, 0);
        b.port.write(cm::BLIT_DST, 0x80000);
        b.port.write(cm::CTRL, cm::CTRL_BLIT);
        wait(1, SC_MS);
        EXPECT_EQ(b.port.read(cm::STATUS) & (cm::STATUS_DONE_BLIT | cm::STATUS_ERROR), cm::STATUS_DONE_BLIT);
    });
    for (unsigned r = 0; r < 2; ++r)
        for (unsigned x : {0u, 1u, 640u, wide - 1}) {
            uint16_t v;
            std::memcpy(&v, &b.ddr.bytes[0x80000 + (r * wide + x) * 2], 2);
            EXPECT_EQ(v, x) << r << " " << x;
        }
}

}  // namespace
