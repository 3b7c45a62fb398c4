#include "display_controller.h"
#include "hvp/hw/display_regs.h"
#include "pixel_words.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace hvp {

using namespace display_regs;

display_controller::display_controller(sc_core::sc_module_name name, ch7301c& encoder, sc_core::sc_time clock_period,
                                       bool refresh_always)
    : register_device(name, clock_period), bus("bus"), encoder_(encoder), refresh_always_(refresh_always) {
    set_msg_type("display_controller");
    irq_from(status_, STATUS_STICKY, ctrl_, CTRL_IRQ_EN);
    bus.register_invalidate_direct_mem_ptr(this, &display_controller::invalidate_dmi);
    SC_HAS_PROCESS(display_controller);
    SC_THREAD(run);
}

void display_controller::write_present() {
    if (pending_) {
        SC_REPORT_WARNING(msg_type(), (std::string(this->name()) + ": PRESENT written before the previous one "
                                                                   "reached a refresh; the newer tag replaces it")
                                          .c_str());
    }
    pending_ = true;
    wake_ev_.notify(sc_core::SC_ZERO_TIME);
}

uint32_t display_controller::status() const {
    return status_.get() | (scanning_ ? STATUS_SCANNING : 0) | (pending_ || presenting_ ? STATUS_PENDING : 0);
}

sc_core::sc_time display_controller::pixel_time(uint64_t n, uint32_t pixclk_khz) {
    // ps = n x 1e12 / (kHz x 1000): 40000 ps a pixel at 25 MHz, exact.
    return sc_core::sc_time(double(n * 1000000000ull / pixclk_khz), sc_core::SC_PS);
}

const mode* display_controller::check_config() {
    std::ostringstream m;
    m << name() << ": ";
    const mode* found = nullptr;
    for (const auto& md : modes)
        if (md.width == width_ && md.height == height_) found = &md;
    if (!found)
        m << "WIDTH x HEIGHT = " << width_ << "x" << height_
          << " is not a mode the controller has (640x480, 800x600, 1024x768)";
    else if (pixclk_khz_ == 0 || pixclk_khz_ > 165000)
        m << "PIXCLK_KHZ = " << pixclk_khz_ << " is outside 1..165000";
    else if (fb_ % 16 != 0)
        m << "FB_ADDR = 0x" << std::hex << fb_ << " is not 16-byte aligned";
    else
        return found;
    SC_REPORT_WARNING(msg_type(), (m.str() + "; scanning stopped (CTRL.ENABLE cleared)").c_str());
    status_ |= STATUS_CONFIG_ERR;
    ctrl_ &= ~CTRL_ENABLE;
    if (pending_) status_ |= STATUS_REFUSED;  // the PRESENT is dropped, not kept for later
    pending_ = false;
    return nullptr;
}

bool display_controller::read_row(uint32_t fb, uint32_t y, uint32_t width, harris::image555& img, bool keep) {
    // The frame buffer's 16-bit little-endian words land straight in the frame's row
    // (the host is little-endian too); bit 15 is then cleared.
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "frame-buffer words are read in place");
    harris::rgb555* dst = &img.pixels[std::size_t(y) * width];
    const unsigned bytes = width * 2;
    const uint64_t addr = uint64_t(fb) + uint64_t(y) * width * 2;
    // Through DMI when the row lies in one grant: the read is timed (tagged direct_data) and
    // the row taken from the DDR2 page after it, at the same simulated time, and only when
    // this refresh is presented (nothing else looks at the frame). Else copied by the read.
    const uint8_t* in = dmi_.find(bus, tlm::TLM_READ_COMMAND, addr, bytes);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    tlm::tlm_generic_payload& tx =
        payload_.plain(tlm::TLM_READ_COMMAND, addr, in ? const_cast<uint8_t*>(in) : reinterpret_cast<uint8_t*>(dst),
                       bytes, in != nullptr);
    bus->b_transport(tx, delay);
    if (tx.get_response_status() != tlm::TLM_OK_RESPONSE) {
        std::ostringstream m;
        m << name() << ": frame-buffer read of row " << y << " at 0x" << std::hex << tx.get_address()
          << " failed: " << tx.get_response_string();
        SC_REPORT_WARNING(msg_type(), m.str().c_str());
        status_ |= STATUS_BUS_ERR;
        return false;
    }
    bytes_read_ += bytes;
    if (in && keep) {
        rgb555_from_words(in, dst, width, false);
        if (y + 1 < img.height)  // the next row, read at the next line
            if (const uint8_t* next = dmi_.find(bus, tlm::TLM_READ_COMMAND, addr + bytes, bytes))
                prefetch_bytes(next, bytes, false);
    } else if (!in)
        for (uint32_t x = 0; x < width; ++x) dst[x] &= 0x7FFF;  // bit 15 is not a colour bit
    read_done_ = sc_core::sc_time_stamp() + delay;
    return true;
}

void display_controller::run() {
    for (;;) {
        while (!(ctrl_ & CTRL_ENABLE) || (!refresh_always_ && !pending_)) wait(wake_ev_);
        const mode* md = check_config();
        if (!md) continue;
        // A pending PRESENT is taken by this refresh; one written during it waits for the next.
        const bool present = pending_;
        presenting_ = present;
        pending_ = false;
        // FB_ADDR too is taken at the refresh's start, as the tag: a driver may queue its next
        // buffer during this refresh (FB_ADDR, then PRESENT) without tearing this one.
        const uint32_t tag = tag_, fb = fb_, w = md->width, h = md->height;
        const uint64_t h_total = md->h_total, v_total = md->v_total;
        const uint32_t khz = pixclk_khz_, pixel_hz = khz * 1000;
        const sc_core::sc_time t0 = sc_core::sc_time_stamp();
        const sc_core::sc_time t_end = t0 + pixel_time(h_total * v_total, khz);
        // A member, not a local: this thread never returns, and its locals would never be freed.
        if (img_.width != w || img_.height != h) img_ = harris::image555(w, h);
        harris::image555& img = img_;
        bool ok = true;
        scanning_ = true;
        read_done_ = sc_core::SC_ZERO_TIME;
        for (uint32_t y = 0; y < h && ok; ++y) {
            const sc_core::sc_time t = std::max(t0 + pixel_time(y * h_total, khz), read_done_);
            if (t > sc_core::sc_time_stamp()) wait(t - sc_core::sc_time_stamp());
            ok = read_row(fb, y, w, img, present);
        }
        if (read_done_ > sc_core::sc_time_stamp()) wait(read_done_ - sc_core::sc_time_stamp());
        if (t_end > sc_core::sc_time_stamp()) wait(t_end - sc_core::sc_time_stamp());
        scanning_ = false;
        ++scans_;
        if (present) {
            presenting_ = false;
            const bool shown = ok && encoder_.present_swap(img, pixel_hz, tag);
            if (shown) {
                ++presented_;
                status_ |= STATUS_PRESENTED;
            } else {
                status_ |= STATUS_REFUSED;
            }
            if (on_present_done_) on_present_done_(tag, shown);
        }
    }
}

}  // namespace hvp
