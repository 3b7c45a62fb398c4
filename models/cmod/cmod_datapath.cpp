#include "cmod_datapath.h"
#include "hvp/hw/camera_driver_regs.h"
#include "hvp/hw/cmod_regs.h"
#include "hvp/hw/memory_map.h"
#include "payload.h"
#include "pixel_words.h"
#include "row_layout.h"

#include <algorithm>
#include <cstring>
#include <sstream>

using namespace sc_core;

namespace hvp {

cmod_datapath::cmod_datapath(sc_module_name name, sc_time clock_period)
    : register_device(name, clock_period), mem("mem") {
    using namespace cmod_regs;
    set_msg_type("cmod");
    irq_from(status_, STATUS_STICKY, ctrl_, CTRL_IRQ_EN);

    mem.register_invalidate_direct_mem_ptr(this, &cmod_datapath::invalidate_dmi);
    SC_HAS_PROCESS(cmod_datapath);
    SC_THREAD(capture_thread);
    SC_THREAD(blit_thread);
}

void cmod_datapath::attach_camera(unsigned index, camera_driver& driver) {
    cams_[index & 1] = &driver;
    driver.on_row_ready(
        [this, index](unsigned br, const camera_driver::row_info& info) { on_row(index & 1, br, info); });
}

void cmod_datapath::error(const std::string& why) {
    status_ |= cmod_regs::STATUS_ERROR;
    SC_REPORT_WARNING(msg_type(), (std::string(name()) + ": " + why).c_str());
}

// After the register stored the write (all but the strobes).
void cmod_datapath::write_ctrl(uint32_t v) {
    using namespace cmod_regs;
    const auto l = layout::layout_for(width_);
    // A capture's rows must leave room for the fields the accelerator adds (row_layout.h); a
    // blit reads only the raw field.
    const bool dims_ok = width_ >= 1 && width_ <= 2048 && height_ >= 1 && height_ <= board::max_image_rows;
    const bool size_ok = dims_ok && stride_ >= l.used_bytes;
    const bool blit_size_ok = dims_ok && stride_ >= l.raw_offset + l.raw_bytes;
    if ((v & CTRL_ABORT) && (status_ & STATUS_CAPTURING)) {
        armed_[0] = armed_[1] = false;
        started_[0] = started_[1] = false;
        done_pending_ = false;
        for (auto& r : rows_) r.held = true;  // released by the capture thread
        status_ &= ~STATUS_CAPTURING;
    }
    if (v & CTRL_CAPTURE) {
        if (status_ & STATUS_CAPTURING) return error("capture started while one runs");
        if (!cams_[0] || !cams_[1]) return error("capture needs both camera drivers attached");
        if (!size_ok) return error("capture: bad WIDTH, HEIGHT or ROW_STRIDE");
        if (width_ * 2 > camera_regs::row_br_bytes)
            return error("capture: WIDTH " + std::to_string(width_) + " is wider than a camera row BR (" +
                         std::to_string(camera_regs::row_br_bytes / 2) + " pixels)");
        status_ |= STATUS_CAPTURING;
        cap_ = capture_setup{{base_[0], base_[1]}, stride_, width_, height_, (v & CTRL_LSB_FIRST) != 0};
        for (int c = 0; c < 2; ++c) {
            armed_[c] = true;
            started_[c] = false;
            rows_done_[c] = 0;
        }
        capture_start_ = sc_time_stamp();
        // Rows from before the arming (drivers left enabled between captures, as the
        // pipelined firmware has them) belong to a frame whose start was missed: never
        // the new capture's. Those still queued are marked, those the drivers hold
        // are released.
        for (auto& r : rows_) r.held = true;
        for (unsigned c = 0; c < 2; ++c)
            for (unsigned k = 0; k < camera_regs::row_brs; ++k)
                if (cams_[c]->info(k).full && !holds(c, k)) cams_[c]->release(k);
    }
    if (v & CTRL_BLIT) {
        if (status_ & STATUS_BLITTING) return error("blit started while one runs");
        if (!blit_size_ok) return error("blit: bad WIDTH, HEIGHT or ROW_STRIDE");
        if (blit_dst_ % 16) return error("blit: BLIT_DST is not 16-byte aligned");
        if (blit_stride_ && (blit_stride_ % 16 || blit_stride_ < width_ * 2))
            return error("blit: BLIT_STRIDE " + std::to_string(blit_stride_) +
                         " is not a multiple of 16 of at least WIDTH x 2 bytes");
        status_ |= STATUS_BLITTING;
        blit_ = blit_setup{blit_src_, blit_dst_, stride_, blit_stride_ ? uint32_t(blit_stride_) : width_ * 2,
                           width_,    height_};
        blit_ev_.notify(SC_ZERO_TIME);
    }
}

bool cmod_datapath::holds(unsigned camera, unsigned br) const {
    for (const auto& r : rows_)
        if (r.camera == camera && r.br == br) return true;
    const sc_time now = sc_time_stamp();  // writes over but not yet retired hold nothing
    for (const auto& w : writes_)
        if (w.camera == camera && w.br == br && w.owns_br && w.done > now) return true;
    return false;
}

// The rows whose DDR2 writes are over give back their BRs; a capture whose last row
// is written is done.
void cmod_datapath::retire() {
    using namespace cmod_regs;
    const sc_time now = sc_time_stamp();
    // A write's BR went back to its driver when the write was issued, for the time the
    // write is over (camera_driver::release(k, at)): nothing to wake up for here.
    while (!writes_.empty() && writes_.front().done <= now) writes_.pop_front();
    if (done_pending_ && last_done_ <= now) {
        done_pending_ = false;
        status_ = (status_ & ~STATUS_CAPTURING) | STATUS_DONE_CAPTURE;
        capture_clocks_ = uint64_t((now - capture_start_) / clock_period());
        ++captures_;
        if (on_done_) on_done_(STATUS_DONE_CAPTURE);
    }
}

// In the sensor's process: queue the row; the capture thread moves it.
void cmod_datapath::on_row(unsigned camera, unsigned br, const camera_driver::row_info& info) {
    // Outside a capture the driver keeps its rows (the firmware may take them itself).
    // During one, every row is taken: those of the captured frame are copied, the rest
    // (a camera that has finished its image while the other has not) are released.
    if (!(status_ & cmod_regs::STATUS_CAPTURING)) {
        if (ctrl_ & cmod_regs::CTRL_DISCARD_IDLE) cams_[camera]->release(br);
        return;
    }
    // Asked as the row arrives: the other driver's state then is what tells.
    const bool other_may_pair = info.row != 0 || cams_[camera ^ 1]->may_send_row0_of(info.sensor_period);
    rows_.push_back({camera, br, info, false, other_may_pair});
    row_ev_.notify(SC_ZERO_TIME);
}

// May `camera` begin its image with this row 0? Both images of a stereo frame come from the
// same sensor period. The cameras run free, the right one's frames starting a phase offset
// after the left's: a capture armed between the two frame starts has missed the leading
// camera's frame, and must not take the lagging camera's frame of that period with the
// leading camera's next one (a pair 33 ms apart). So a camera begins only with a period the
// other has begun with too, or one whose row 0 the other can still send after the arming.
bool cmod_datapath::pairs_with(unsigned camera, const pending_row& row0) const {
    const unsigned other = camera ^ 1;
    const uint64_t p = row0.info.sensor_period;
    if (!started_[other]) return row0.other_may_pair;
    // The other camera began with an older period, whose row 0 this one never sent after the
    // arming (it was dropped): its unfinished image is given up (capture_thread).
    return period_[other] == p || (period_[other] < p && armed_[other]);
}

bool cmod_datapath::move(thread_payload& p, tlm::tlm_command cmd, uint64_t addr, uint8_t* data, uint32_t len,
                         sc_time& t, bool in_place) {
    tlm::tlm_generic_payload& tx = p.plain(cmd, addr, data, len, in_place);
    sc_time delay = t - sc_time_stamp();
    mem->b_transport(tx, delay);
    t = sc_time_stamp() + delay;
    if (tx.is_response_ok()) return true;
    std::ostringstream m;
    m << (cmd == tlm::TLM_READ_COMMAND ? "read" : "write") << " of " << len << " bytes at 0x" << std::hex << addr
      << " failed: " << tx.get_response_string();
    error(m.str());
    return false;
}

// Each row's DDR2 write is issued when the row is read out of its BR, without
// waiting for the previous one's to end (the MIG's write FIFO takes them in order);
// its BR is released when its write is over. When a camera's other BR still waits
// for its write, the older row is taken into the CMOD's queue (its BR released) so
// that the driver always has a BR for the next row: with the MIG serving a phase's
// booked transfers first (docs/platform.md, the pipelined firmware), a capture write
// can wait for a whole phase; row_queue_max() says how many rows waited at once.
// When each write ends before the next row arrives (the sequential firmware), every
// row keeps its BR until its write is over, as it always did.
void cmod_datapath::capture_thread() {
    using namespace cmod_regs;
    std::vector<uint16_t> px;
    std::vector<uint8_t> packed;
    for (;;) {
        retire();
        if (rows_.empty()) {
            const sc_time now = sc_time_stamp();
            if (done_pending_)
                wait(last_done_ - now, row_ev_);
            else
                wait(row_ev_);
            continue;
        }
        const pending_row pr = rows_.front();
        rows_.pop_front();
        camera_driver& cam = *cams_[pr.camera];
        const unsigned c = pr.camera;
        // A capture takes a whole frame: it begins at the first row 0 after arming whose
        // period the other camera can take too (pairs_with).
        if (!started_[c] && pr.info.row == 0 && armed_[c] && !pr.held && pairs_with(c, pr)) {
            const unsigned o = c ^ 1;
            if (started_[o] && period_[o] < pr.info.sensor_period) {  // starts again with this period
                started_[o] = false;
                rows_done_[o] = 0;
            }
            started_[c] = true;
            frame_[c] = pr.info.frame;
            period_[c] = pr.info.sensor_period;
        }
        if (pr.held || !started_[c] || !armed_[c] || pr.info.frame != frame_[c] || pr.info.row >= cap_.height) {
            cam.release(pr.br);
            continue;
        }
        if (pr.info.bytes != cap_.width * 2) {  // the sensor runs another resolution than WIDTH says
            cam.release(pr.br);
            armed_[0] = armed_[1] = false;
            status_ &= ~STATUS_CAPTURING;
            error(std::string("capture: the ") + (c ? "right" : "left") + " camera's rows are " +
                  std::to_string(pr.info.bytes / 2) + " pixels, WIDTH is " + std::to_string(cap_.width));
            continue;
        }
        // Read the BR over its 128-bit port (one clock of latency, a word a clock)
        // while the packed row streams into DDR2.
        const uint8_t* src = cam.row_data(pr.br);
        px.resize(cap_.width);
        rgb555_from_words(src, px.data(), cap_.width, !cap_.lsb_first);  // in the order the sensor sent them
        const auto l = layout::layout_for(cap_.width);
        const uint64_t addr = uint64_t(cap_.base[c]) + uint64_t(pr.info.row) * cap_.stride + l.raw_offset;
        // Packed straight into the DDR2 row when DMI allows, the write then timed only.
        uint8_t* out = dmi_.find(mem, tlm::TLM_WRITE_COMMAND, addr, l.raw_bytes);
        const bool in_place = out != nullptr;
        if (!in_place) {
            packed.assign(l.raw_bytes, 0);
            out = packed.data();
        }
        layout::pack_raw(px.data(), cap_.width, out);
        sc_time t =
            sc_time_stamp() + clock_cycles(cam.br(pr.br).port_clocks(block_ram::port_b_id, cap_.width * 2, true));
        const bool ok = move(capture_tx_, tlm::TLM_WRITE_COMMAND, addr, out, l.raw_bytes, t, in_place);
        if (!ok) {
            wait(t - sc_time_stamp());
            cam.release(pr.br);
            armed_[0] = armed_[1] = false;
            status_ &= ~STATUS_CAPTURING;
            done_pending_ = false;
            continue;
        }
        capture_bytes_ += l.raw_bytes;
        if (pr.info.row + 1 < cap_.height)  // the camera's next row, packed into its DDR2 row next
            if (const uint8_t* next = dmi_.find(mem, tlm::TLM_WRITE_COMMAND, addr + cap_.stride, l.raw_bytes))
                prefetch_bytes(next, l.raw_bytes, true);
        for (auto& w : writes_)
            if (w.camera == c && w.owns_br) {
                cam.release(w.br);
                w.owns_br = false;
            }
        writes_.push_back({c, pr.br, t, true});
        cam.release(pr.br, t);  // its BR is free when the write is over
        row_queue_max_ = std::max<uint64_t>(row_queue_max_, writes_.size());
        last_done_ = std::max(last_done_, t);
        if (++rows_done_[c] == cap_.height) {
            armed_[c] = false;
            ++images_taken_[c];
        }
        if (!armed_[0] && !armed_[1] && (status_ & STATUS_CAPTURING)) done_pending_ = true;
    }
}

void cmod_datapath::blit_thread() {
    using namespace cmod_regs;
    std::vector<uint8_t> raw;
    std::vector<uint16_t> px;
    for (;;) {
        wait(blit_ev_);
        const blit_setup job = blit_;
        const auto l = layout::layout_for(job.width);
        raw.resize(l.raw_bytes);
        px.resize(job.width);
        sc_time t = sc_time_stamp();
        bool ok = true;
        for (uint32_t r = 0; r < job.height && ok; ++r) {
            // Both rows in place when DMI allows (a frame-buffer row that straddles two
            // grants goes through the buffer).
            const uint64_t src = uint64_t(job.src) + uint64_t(r) * job.src_stride + l.raw_offset;
            const uint64_t dst = uint64_t(job.dst) + uint64_t(r) * job.dst_stride;
            uint8_t* in = dmi_.find(mem, tlm::TLM_READ_COMMAND, src, l.raw_bytes);
            uint8_t* out = dmi_.find(mem, tlm::TLM_WRITE_COMMAND, dst, job.width * 2);
            ok = move(blit_tx_, tlm::TLM_READ_COMMAND, src, in ? in : raw.data(), l.raw_bytes, t, in != nullptr);
            if (!ok) break;
            // The frame buffer holds 16-bit little-endian words: on this (little-endian)
            // host the unpacked pixels are those bytes already.
            uint8_t* fb = out ? out : reinterpret_cast<uint8_t*>(px.data());
            layout::unpack_raw(in ? in : raw.data(), job.width, reinterpret_cast<uint16_t*>(fb));
            ok = move(blit_tx_, tlm::TLM_WRITE_COMMAND, dst, fb, job.width * 2, t, out != nullptr);
            if (ok) blit_bytes_ += l.raw_bytes + job.width * 2;
        }
        wait(t - sc_time_stamp());
        status_ &= ~STATUS_BLITTING;
        if (ok) status_ |= STATUS_DONE_BLIT;
        if (ok && on_done_) on_done_(STATUS_DONE_BLIT);
    }
}

}  // namespace hvp
