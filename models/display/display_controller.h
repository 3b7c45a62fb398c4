// The FPGA's DVI driver: scans a frame buffer in DDR2 out to the CH7301C.
// Register map in display_regs.h.
//
// Timing: with CTRL.ENABLE a refresh starts every h_total x v_total pixel clocks
// (800 x 525 at 25 MHz for 640x480: 16.8 ms); row y is fetched with ONE bus read
// (width x 2 bytes) at the start of its line, t0 + y x h_total pixel clocks, and the
// refresh ends v_total lines after t0. A refresh that began with a PRESENT pending
// is handed to the encoder when it ends. With `refresh_always` false the controller
// only scans for a PRESENT (same timing, less simulation when nobody watches).
#pragma once

#include "ch7301c.h"
#include "hvp/hw/display_regs.h"
#include "payload.h"
#include "register_device.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <functional>

namespace hvp {

class display_controller : public register_device {
public:
    tlm_utils::simple_initiator_socket<display_controller> bus;
    // irq (register_device's): CTRL.IRQ_EN and a sticky STATUS bit

    display_controller(sc_core::sc_module_name name, ch7301c& encoder,
                       sc_core::sc_time clock_period = sc_core::sc_time(10, sc_core::SC_NS),
                       bool refresh_always = true);

    // The time of n pixel clocks at `pixclk_khz` (whole picoseconds, rounded down).
    static sc_core::sc_time pixel_time(uint64_t n, uint32_t pixclk_khz);
    uint32_t status() const;
    uint64_t scans() const { return scans_; }
    // Frame-buffer bytes read so far, every row the bus answered (those of a scan still
    // running too): what the display took from the memory.
    uint64_t bytes_read() const { return bytes_read_; }
    // Called as a present's scan ends, with the PRESENT tag the firmware gave it and whether
    // the encoder showed it (STATUS_PRESENTED) or refused it: for timelines, which show a
    // present from the firmware's command to here.
    void on_present_done(std::function<void(uint32_t tag, bool shown)> fn) { on_present_done_ = std::move(fn); }

private:
    void run();  // SC_THREAD: one refresh per iteration
    // The mode for the registers, or null after a warning saying which is wrong.
    const display_regs::mode* check_config();
    // Row y of the frame buffer into `img` (`keep` false: timed only, when the frame is not
    // presented and DMI lets the copy be skipped); sets read_done_ (the read's data is in
    // then) instead of waiting.
    bool read_row(uint32_t fb, uint32_t y, uint32_t width, harris::image555& img, bool keep);
    void invalidate_dmi(sc_dt::uint64 start, sc_dt::uint64 end) { dmi_.invalidate(start, end); }
    void write_present();

    ch7301c& encoder_;
    bool refresh_always_;
    bool pending_ = false, presenting_ = false, scanning_ = false;
    uint64_t scans_ = 0, presented_ = 0, bytes_read_ = 0;
    std::function<void(uint32_t, bool)> on_present_done_;
    harris::image555 img_;
    // When the last row read's data is all in (read_row does not wait for it): the scan
    // waits once a row, for that and the next row's time together, so that the display
    // adds no timed wake-up of its own between rows (each one would make the MIG hold a
    // far-ahead initiator back for nothing: docs/memory.md).
    sc_core::sc_time read_done_;
    dmi_cache dmi_;           // the frame buffer's DDR2 rows
    thread_payload payload_;  // every row read of the thread's
    sc_core::sc_event wake_ev_;

    // Registers (display_regs.h). STATUS stores its sticky bits; a read adds the live
    // ones. The mode registers are taken at the start of each refresh.
    reg32 ctrl_{*this,
                "CTRL",
                display_regs::CTRL,
                0,
                reg_rules::rw().only(display_regs::CTRL_ENABLE | display_regs::CTRL_IRQ_EN),
                nullptr,
                [this](uint32_t) { wake_ev_.notify(sc_core::SC_ZERO_TIME); }};
    reg32 status_{*this,
                  "STATUS",
                  display_regs::STATUS,
                  0,
                  reg_rules::rw().w1c(display_regs::STATUS_STICKY).hw(~display_regs::STATUS_STICKY),
                  [this] { return status(); }};
    reg32 fb_{*this, "FB_ADDR", display_regs::FB_ADDR};
    reg32 width_{*this, "WIDTH", display_regs::WIDTH, display_regs::default_width};
    reg32 height_{*this, "HEIGHT", display_regs::HEIGHT, display_regs::default_height};
    reg32 pixclk_khz_{*this, "PIXCLK_KHZ", display_regs::PIXCLK_KHZ, display_regs::default_pixclk_khz};
    reg32 tag_{
        *this, "PRESENT", display_regs::PRESENT, 0, reg_rules::rw(), nullptr, [this](uint32_t) { write_present(); }};
    reg32 presented_count_{*this, "PRESENTED_COUNT", display_regs::PRESENTED_COUNT,
                           0,     reg_rules::ro(),   [this] { return uint32_t(presented_); }};
    reg32 scan_count_{*this, "SCAN_COUNT",    display_regs::SCAN_COUNT,
                      0,     reg_rules::ro(), [this] { return uint32_t(scans_); }};
};

}  // namespace hvp
