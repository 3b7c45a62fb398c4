#include "hvp/fw/pipelined_job.h"

#include "hvp/hw/camera_driver_regs.h"
#include "hvp/hw/cmod_regs.h"
#include "hvp/hw/display_regs.h"
#include "hvp/hw/memory_map.h"

#include <algorithm>
#include <string>

namespace hvp::fw {
namespace {

using namespace hvp::board;

const char* const side_name[2] = {"left", "right"};
constexpr uint32_t camera_base[2] = {camera_left.base, camera_right.base};
// Buffer set k (frames k, k + 2, ...): images and frame buffers, left and right.
constexpr uint32_t image_set[2][2] = {{image_left, image_right}, {image_left_b, image_right_b}};
// Frame-buffer sets, left and right.
constexpr uint32_t fb_sets[3][2] = {{framebuffer_left, framebuffer_right},
                                    {framebuffer_left_b, framebuffer_right_b},
                                    {framebuffer_left_c, framebuffer_right_c}};
constexpr uint32_t background = 1u << IRQ_CMOD | 1u << IRQ_DISPLAY;  // served while anything waits
constexpr uint64_t blit_timeout_us = 100000;
constexpr uint64_t show_timeout_us = 200000;  // a frame's two refreshes are 33.6 ms

std::string frame_name(uint32_t frame) { return "frame " + std::to_string(frame); }

}  // namespace

void pipelined_job::expect_irq(unsigned line, uint64_t timeout_us, const std::string& what) {
    if (!serving_ || (background >> line & 1)) return harris_job::expect_irq(line, timeout_us, what);
    const uint64_t deadline = hal_.now_ns() + timeout_us * 1000;
    for (;;) {
        const uint64_t now = hal_.now_ns();
        const uint32_t high =
            hal_.wait_irqs(1u << line | background, now < deadline ? (deadline - now + 999) / 1000 : 0);
        serve(high & background);
        if (high >> line & 1) return;
        if (!high && hal_.now_ns() >= deadline)
            throw fw_error(what + ": timed out after " + std::to_string(timeout_us) + " us waiting for its interrupt");
    }
}

void pipelined_job::wait_until(const std::function<bool()>& done, uint64_t timeout_us, const std::string& what) {
    const uint64_t deadline = hal_.now_ns() + timeout_us * 1000;
    while (!done()) {
        const uint64_t now = hal_.now_ns();
        if (now >= deadline) throw fw_error(what + ": timed out after " + std::to_string(timeout_us) + " us");
        serve(hal_.wait_irqs(background, (deadline - now + 999) / 1000));
    }
}

void pipelined_job::serve(uint32_t high) {
    if (high >> IRQ_CMOD & 1) serve_cmod();
    if (high >> IRQ_DISPLAY & 1) serve_display();
}

// The CMOD's line is high for a finished capture, a finished blit or an error; each
// sticky bit is cleared alone, so that the other's event is not lost.
void pipelined_job::serve_cmod() {
    using namespace cmod_regs;
    const uint32_t st = hal_.read32(cmod.base + STATUS);
    if (st & STATUS_ERROR)
        throw fw_error((armed_ != none ? frame_name(armed_) + ": " : std::string()) +
                       "the CMOD reported an error (capture or frame buffer copy)");
    if (!(st & (STATUS_DONE_CAPTURE | STATUS_DONE_BLIT)))
        throw fw_error("the CMOD's interrupt is high with nothing done (status " + std::to_string(st) + ")");
    if (st & STATUS_DONE_BLIT) {
        hal_.write32(cmod.base + STATUS, STATUS_DONE_BLIT);
        blit_done_ = true;
    }
    if (st & STATUS_DONE_CAPTURE) {
        hal_.write32(cmod.base + STATUS, STATUS_DONE_CAPTURE);
        if (armed_ == none) throw fw_error("the CMOD finished a capture that was not armed");
        const uint32_t frame = armed_;
        frame_result& r = frames_[frame];
        r.frame = frame;
        r.captured_ns = hal_.now_ns();
        // The drivers number the frames they saw begin since they were enabled: the
        // gap between two captures' numbers, less one, is the frames not taken.
        const uint32_t sensor[2] = {hal_.read32(cmod.base + FRAME_LEFT), hal_.read32(cmod.base + FRAME_RIGHT)};
        for (unsigned cam = 0; cam < 2; ++cam) {
            if (frame > 0) {
                const uint32_t gap = sensor[cam] - last_sensor_frame_[cam] - 1;
                r.sensor_frames_dropped = std::max(r.sensor_frames_dropped, gap);
            }
            last_sensor_frame_[cam] = sensor[cam];
            r.overruns[cam] = hal_.read32(camera_base[cam] + camera_regs::OVERRUN_COUNT);
            if (r.overruns[cam])
                hal_.log(hal::level::warning, frame_name(frame) + ": " + side_name[cam] + " camera driver dropped " +
                                                  std::to_string(r.overruns[cam]) + " rows");
        }
        if (r.sensor_frames_dropped)
            hal_.log(hal::level::info, frame_name(frame) + ": " + std::to_string(r.sensor_frames_dropped) +
                                           " sensor frame(s) went by before it while no buffer was free");
        dropped_ += r.sensor_frames_dropped;
        armed_ = none;
        ++captured_;
        if (captured_ == cfg_.frames) drivers_off();  // no row of another frame waits in a BR
        try_arm();
    }
}

void pipelined_job::serve_display() {
    namespace dr = display_regs;
    const uint32_t st = hal_.read32(display.base + dr::STATUS);
    hal_.write32(display.base + dr::STATUS, st & dr::STATUS_STICKY);
    if (!showing_.valid)
        throw fw_error("the display's interrupt is high with no present pending (status " + std::to_string(st) + ")");
    const std::string what = frame_name(showing_.frame) + ", showing the " + side_name[showing_image_] + " image";
    if (!(st & dr::STATUS_PRESENTED))
        throw fw_error(what + " on the DVI: the DVI output refused the frame (display status " + std::to_string(st) +
                       ")");
    if (showing_image_ == 0) return present(1);
    showing_ = waiting_;
    waiting_.valid = false;
    if (showing_.valid) present(0);
}

// Frame f fills set f % 2, last used by frame f - 2: free once that frame's images
// were copied into its frame buffers.
bool pipelined_job::buffers_free(uint32_t frame) const { return frame < 2 || blitted_ >= frame - 1; }

void pipelined_job::try_arm() {
    if (armed_ == none && next_arm_ < cfg_.frames && buffers_free(next_arm_)) arm(next_arm_++);
}

void pipelined_job::arm(uint32_t frame) {
    using namespace cmod_regs;
    set_capture(image_set[frame & 1]);
    hal_.write32(cmod.base + STATUS, STATUS_DONE_CAPTURE);
    hal_.write32(cmod.base + CTRL, CTRL_CAPTURE | CTRL_IRQ_EN | CTRL_DISCARD_IDLE);
    hal_.work_begins("capture", frame);
    for (unsigned cam = 0; cam < 2; ++cam) hal_.write32(camera_base[cam] + camera_regs::OVERRUN_COUNT, 0);
    armed_ = frame;
    if (drivers_on_) return;
    // Once, after the CMOD is armed: the drivers start at the next VSYNC and stay on.
    for (unsigned cam = 0; cam < 2; ++cam) hal_.write32(camera_base[cam] + camera_regs::CTRL, camera_regs::CTRL_ENABLE);
    drivers_on_ = true;
}

void pipelined_job::drivers_off() {
    if (!drivers_on_) return;
    for (unsigned cam = 0; cam < 2; ++cam) hal_.write32(camera_base[cam] + camera_regs::CTRL, 0);
    drivers_on_ = false;
}

void pipelined_job::blit(uint32_t frame, unsigned image) {
    using namespace cmod_regs;
    const std::string what = frame_name(frame) + ", showing the " + side_name[image] + " image";
    set_blit(image);
    blit_done_ = false;
    hal_.write32(cmod.base + CTRL, CTRL_BLIT | CTRL_IRQ_EN | CTRL_DISCARD_IDLE);
    hal_.work_begins(std::string("blit ") + side_name[image], frame);
    wait_until([this] { return blit_done_; }, blit_timeout_us, what + ": frame buffer copy");
}

unsigned pipelined_job::free_fb_set() const {
    for (unsigned k = 0; k < 3; ++k)
        if (!(showing_.valid && showing_.fb_set == k) && !(waiting_.valid && waiting_.fb_set == k)) return k;
    throw fw_error("no free frame buffers");  // three sets, at most two in use
}

// Frame `frame`, composed in `fb_set`, goes on the display next; one that was waiting
// for it is not shown.
void pipelined_job::show(uint32_t frame, unsigned fb_set) {
    const shown_frame f{frame, fb_set, true};
    if (!showing_.valid) {
        showing_ = f;
        return present(0);
    }
    if (waiting_.valid) {
        ++not_shown_;
        hal_.log(hal::level::info, frame_name(waiting_.frame) + ": not shown, the display was still busy when " +
                                       frame_name(frame) + " was ready");
    }
    waiting_ = f;
}

void pipelined_job::present(unsigned image) {
    namespace dr = display_regs;
    showing_image_ = image;
    hal_.write32(display.base + dr::FB_ADDR, fb_sets[showing_.fb_set][image]);
    hal_.write32(display.base + dr::WIDTH, dr::default_width);  // 640x480 whatever the image size
    hal_.write32(display.base + dr::HEIGHT, dr::default_height);
    hal_.write32(display.base + dr::PIXCLK_KHZ, dr::default_pixclk_khz);
    hal_.write32(display.base + dr::CTRL, dr::CTRL_ENABLE | dr::CTRL_IRQ_EN);
    hal_.write32(display.base + dr::PRESENT, showing_.frame * 2 + image);
    hal_.work_begins(std::string("present ") + side_name[image], showing_.frame);
}

void pipelined_job::run(const std::function<void(const frame_result&)>& on_frame) {
    bring_up();
    for (unsigned k = 1; k < 3; ++k)  // bring_up cleared the first set
        for (uint32_t fb : fb_sets[k]) clear_framebuffer(fb);
    serving_ = true;
    namespace dr = display_regs;
    hal_.write32(display.base + dr::STATUS, dr::STATUS_STICKY);
    try_arm();
    for (uint32_t n = 0; n < cfg_.frames; ++n) {
        const std::string f = frame_name(n);
        hal_.step(f, true);
        wait_until([&] { return captured_ > n; }, cfg_.capture_timeout_us, f + ": stereo capture");
        const unsigned fb = free_fb_set();
        use_buffers(image_set[n & 1], fb_sets[fb]);
        frame_result& r = frames_[n];
        detect(r);
        r.corners_ns = hal_.now_ns();
        match(r);
        for (unsigned image = 0; image < 2; ++image) blit(n, image);
        blitted_ = n + 1;
        try_arm();  // the image buffers are free: the next capture may use them
        for (unsigned image = 0; image < 2; ++image) mark_image(fb_[image], image, r);
        show(n, fb);
        hal_.step(f, false);
        if (on_frame) on_frame(r);
        frames_.erase(n);
    }
    wait_until([&] { return !showing_.valid; }, 2 * show_timeout_us, "the last frames on the DVI");
    drivers_off();
    serving_ = false;
}

}  // namespace hvp::fw
