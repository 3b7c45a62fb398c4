#include "hvp/fw/harris_job.h"

#include "hvp/hw/camera_driver_regs.h"
#include "hvp/hw/ch7301c_regs.h"
#include "hvp/hw/cmod_regs.h"
#include "hvp/hw/display_regs.h"
#include "hvp/hw/harris_accel_regs.h"
#include "hvp/hw/i2c_master_regs.h"
#include "hvp/hw/memory_map.h"
#include "hvp/hw/ov7720_regs.h"

#include <cstdio>
#include <optional>
#include <string>

namespace hvp::fw {
namespace {

using namespace hvp::board;

const char* const side_name[2] = {"left", "right"};
constexpr uint32_t i2c_base[3] = {sccb_left.base, sccb_right.base, i2c_dvi.base};
constexpr unsigned i2c_irq[3] = {IRQ_SCCB_LEFT, IRQ_SCCB_RIGHT, IRQ_I2C_DVI};
const char* const i2c_name[3] = {"left sensor's SCCB", "right sensor's SCCB", "DVI encoder's I2C"};
constexpr uint32_t camera_base[2] = {camera_left.base, camera_right.base};
constexpr uint32_t image_base[2] = {image_left, image_right};
constexpr uint32_t fb_base[2] = {framebuffer_left, framebuffer_right};
constexpr uint32_t coord_base[2] = {coord_left.base, coord_right.base};
constexpr uint64_t i2c_timeout_us = 2000;  // the longest command is 10 SCL periods: 100 us at 100 kHz
constexpr uint64_t blit_timeout_us = 100000;
constexpr uint64_t present_timeout_us = 200000;  // a present waits for the next refresh (16.7 ms at 60 Hz)
constexpr uint16_t mark_colour = 0x7C00;         // RGB555 red

std::string hex(uint32_t v) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%02X", v);
    return b;
}

// How messages about one frame begin: "frame 3" (frames count from 0, as the
// output folders frame0000, frame0001, ... do).
std::string frame_name(uint32_t frame) { return "frame " + std::to_string(frame); }

// One of the firmware's steps, from here to the end of the scope, for a timeline.
class step_scope {
public:
    step_scope(hal& h, std::string name) : hal_(h), name_(std::move(name)) { hal_.step(name_, true); }
    ~step_scope() { hal_.step(name_, false); }
    step_scope(const step_scope&) = delete;
    step_scope& operator=(const step_scope&) = delete;

private:
    hal& hal_;
    std::string name_;
};

}  // namespace

harris_job::harris_job(hal& h, const job_config& cfg) : hal_(h), cfg_(cfg) { use_buffers(image_base, fb_base); }

void harris_job::use_buffers(const uint32_t image[2], const uint32_t fb[2]) {
    for (unsigned k = 0; k < 2; ++k) {
        image_[k] = image[k];
        fb_[k] = fb[k];
    }
}

void harris_job::expect_irq(unsigned line, uint64_t timeout_us, const std::string& what) {
    if (!hal_.wait_irq(line, timeout_us))
        throw fw_error(what + ": timed out after " + std::to_string(timeout_us) + " us waiting for its interrupt");
}

void harris_job::i2c_cmd(unsigned bus, uint32_t cmd, const char* what) {
    using namespace i2c_regs;
    const uint32_t base = i2c_base[bus];
    hal_.write32(base + STATUS, STATUS_STICKY);
    hal_.write32(base + CMD, cmd);
    expect_irq(i2c_irq[bus], i2c_timeout_us, std::string(i2c_name[bus]) + " " + what);
    const uint32_t st = hal_.read32(base + STATUS);
    hal_.write32(base + STATUS, STATUS_STICKY);
    if (st & (STATUS_NACK | STATUS_DIR_ERR | STATUS_CMD_ERR)) {
        if (cmd != CMD_STOP) {  // free the bus before giving up
            hal_.write32(base + CMD, CMD_STOP);
            hal_.wait_irq(i2c_irq[bus], i2c_timeout_us);
            hal_.write32(base + STATUS, STATUS_STICKY);
        }
        // A wrong direction comes with NACK too (i2c_master_regs.h): named first.
        const std::string why = (st & STATUS_DIR_ERR) ? "wrong direction"
                                : (st & STATUS_NACK)  ? "not acknowledged"
                                                      : "refused";
        throw fw_error(std::string(i2c_name[bus]) + " " + what + ": " + why);
    }
}

// START for writing to `dev`, then the register address: how both accesses begin.
void harris_job::i2c_select(unsigned bus, uint8_t dev, uint8_t reg) {
    using namespace i2c_regs;
    const uint32_t base = i2c_base[bus];
    hal_.write32(base + ADDR, dev);
    i2c_cmd(bus, CMD_START, ("address " + hex(dev)).c_str());
    hal_.write32(base + TXDATA, reg);
    i2c_cmd(bus, CMD_WRITE, ("register " + hex(reg)).c_str());
}

void harris_job::i2c_write(unsigned bus, uint8_t dev, uint8_t reg, uint8_t value) {
    using namespace i2c_regs;
    i2c_select(bus, dev, reg);
    hal_.write32(i2c_base[bus] + TXDATA, value);
    i2c_cmd(bus, CMD_WRITE, ("value for register " + hex(reg)).c_str());
    i2c_cmd(bus, CMD_STOP, "stop");
}

uint8_t harris_job::i2c_read(unsigned bus, uint8_t dev, uint8_t reg) {
    using namespace i2c_regs;
    const uint32_t base = i2c_base[bus];
    // SCCB has no repeated start: write the register address, stop, then read.
    i2c_select(bus, dev, reg);
    i2c_cmd(bus, CMD_STOP, "stop");
    hal_.write32(base + ADDR, dev | ADDR_READ);
    i2c_cmd(bus, CMD_START, ("address " + hex(dev) + " for reading").c_str());
    i2c_cmd(bus, CMD_READ_LAST, ("read of register " + hex(reg)).c_str());
    const uint8_t v = uint8_t(hal_.read32(base + RXDATA));
    i2c_cmd(bus, CMD_STOP, "stop");
    return v;
}

void harris_job::probe_sensor(unsigned cam) {
    using namespace ov7720_regs;
    uint8_t pid = 0, ver = 0;
    try {
        pid = i2c_read(cam, sccb_address, PID);
        ver = i2c_read(cam, sccb_address, VER);
    } catch (const fw_error& e) {
        throw fw_error(std::string(side_name[cam]) + " sensor missing: no answer at SCCB address " + hex(sccb_address) +
                       " (" + e.text + ")");
    }
    if (pid != PID_VALUE || ver != VER_VALUE)
        throw fw_error(std::string(side_name[cam]) + " sensor is not an OV7720: PID " + hex(pid) + " VER " + hex(ver) +
                       ", expected " + hex(PID_VALUE) + " " + hex(VER_VALUE));
    hal_.log(hal::level::info,
             std::string(side_name[cam]) + " sensor: OV7720 (PID " + hex(pid) + ", VER " + hex(ver) + ")");
}

void harris_job::configure_sensor(unsigned cam) {
    using namespace ov7720_regs;
    const uint8_t com7 = COM7_VGA_RGB555 | (cfg_.qvga ? COM7_QVGA : 0);
    i2c_write(cam, sccb_address, COM7, COM7_RESET);
    i2c_write(cam, sccb_address, COM7, com7);
    if (cfg_.qvga) {
        // The reset window is VGA's; QVGA needs its own, as Linux's ov772x writes it
        // (window and DSP output size; HREF's low bits stay 0).
        i2c_write(cam, sccb_address, HSTART, qvga.hstart);
        i2c_write(cam, sccb_address, HSIZE, qvga.hsize);
        i2c_write(cam, sccb_address, VSTART, qvga.vstart);
        i2c_write(cam, sccb_address, VSIZE, qvga.vsize);
        i2c_write(cam, sccb_address, HOUTSIZE, qvga.hsize);
        i2c_write(cam, sccb_address, VOUTSIZE, qvga.vsize);
    }
    i2c_write(cam, sccb_address, CLKRC, cfg_.clkrc);
    // COM3_SWAP_BYTES clear: high byte first, as the CMOD takes them without CTRL_LSB_FIRST;
    // no mirror, flip or colour bars.
    constexpr uint8_t com3 = 0;  // none of COM3_SWAP_BYTES, COM3_MIRROR, COM3_VFLIP, COM3_COLOUR_BAR
    i2c_write(cam, sccb_address, COM3, com3);
    if (i2c_read(cam, sccb_address, COM7) != com7)
        throw fw_error(std::string(side_name[cam]) + " sensor: COM7 did not take RGB555 " +
                       (cfg_.qvga ? "QVGA" : "VGA"));
}

uint32_t harris_job::image_offset_bytes() const {
    using namespace display_regs;
    const uint32_t x = cfg_.width < default_width ? (default_width - cfg_.width) / 2 : 0;
    const uint32_t y = cfg_.height < default_height ? (default_height - cfg_.height) / 2 : 0;
    return (y * default_width + x) * 2;
}

// Black around an image smaller than the display: once, as the blits never write there.
void harris_job::clear_framebuffers() {
    using namespace display_regs;
    for (uint32_t fb : fb_base) clear_framebuffer(fb);
}

void harris_job::clear_framebuffer(uint32_t fb) {
    using namespace display_regs;
    if (cfg_.width >= default_width && cfg_.height >= default_height) return;
    const std::vector<uint16_t> black(default_width, 0);
    for (uint32_t y = 0; y < default_height; ++y)
        hal_.write_block(fb + y * default_width * 2, black.data(), default_width * 2);
}

void harris_job::init_dvi() {
    using namespace ch7301c_regs;
    uint8_t vid = 0, did = 0;
    try {
        vid = i2c_read(2, i2c_address, VID);
        did = i2c_read(2, i2c_address, DID);
    } catch (const fw_error& e) {
        throw fw_error(std::string("DVI encoder missing: no answer at I2C address ") + hex(i2c_address) + " (" +
                       e.text + ")");
    }
    if (vid != VID_VALUE || did != DID_VALUE)
        throw fw_error("DVI encoder is not a CH7301C: VID " + hex(vid) + " DID " + hex(did));
    const pll_setting pll = pll_for(display_regs::default_pixclk_khz * 1000u);
    i2c_write(2, i2c_address, PM, PM_ON);
    i2c_write(2, i2c_address, DC, DC_INIT);
    i2c_write(2, i2c_address, TPCP, pll.tpcp);
    i2c_write(2, i2c_address, TPD, pll.tpd);
    i2c_write(2, i2c_address, TPF, pll.tpf);
    i2c_write(2, i2c_address, IDF, IDF_RGB24_12BIT_DDR);  // the ML501 wires the encoder's 12-bit bus
    hal_.log(hal::level::info,
             "DVI encoder: CH7301C up for a " + std::to_string(display_regs::default_pixclk_khz) + " kHz pixel clock");
}

void harris_job::bring_up() {
    const step_scope step(hal_, "bring-up");
    for (unsigned bus = 0; bus < 3; ++bus)
        hal_.write32(i2c_base[bus] + i2c_regs::CTRL,
                     i2c_regs::CTRL_IRQ_EN | (cfg_.sccb_fast ? i2c_regs::CTRL_FAST : 0));
    if (hal_.read32(accel.base + accel_regs::ID) != accel_regs::id_value)
        throw fw_error("Harris accelerator: wrong ID register");
    coord_capacity_ = hal_.read32(accel.base + accel_regs::COORD_CAPACITY);
    // Phases 0..2 or PHASE_ALL: a firmware set up for the other architecture would have every
    // phase refused (ERR_BAD_PHASE) after the sensors were brought up, so say so here.
    const bool built_dedicated = hal_.read32(accel.base + accel_regs::CONFIG) & accel_regs::CONFIG_DEDICATED;
    if (built_dedicated != cfg_.dedicated)
        throw fw_error(std::string("Harris accelerator: CONFIG says it was built with the ") +
                       (built_dedicated ? "dedicated" : "shared") + " architecture, the firmware is set up for the " +
                       (cfg_.dedicated ? "dedicated" : "shared") + " one");
    hal_.write32(cmod.base + cmod_regs::CTRL, cmod_regs::CTRL_ABORT);  // no capture left from before
    for (unsigned cam = 0; cam < 2; ++cam) {
        probe_sensor(cam);
        configure_sensor(cam);
    }
    init_dvi();
    clear_framebuffers();
}

// Where and at what size the CMOD captures the next stereo frame.
void harris_job::set_capture(const uint32_t image[2]) {
    using namespace cmod_regs;
    hal_.write32(cmod.base + LEFT_BASE, image[0]);
    hal_.write32(cmod.base + RIGHT_BASE, image[1]);
    hal_.write32(cmod.base + ROW_STRIDE, image_row_stride);
    hal_.write32(cmod.base + WIDTH, cfg_.width);
    hal_.write32(cmod.base + HEIGHT, cfg_.height);
}

void harris_job::capture(uint32_t frame) {
    using namespace cmod_regs;
    const std::string f = frame_name(frame);
    const step_scope step(hal_, "capture");
    set_capture(image_);
    hal_.write32(cmod.base + STATUS, STATUS_STICKY);
    hal_.write32(cmod.base + CTRL, CTRL_CAPTURE | CTRL_IRQ_EN);
    // The drivers start at the next VSYNC; between captures they are off, so no row
    // waits in a BR that nobody takes.
    for (unsigned cam = 0; cam < 2; ++cam) {
        hal_.write32(camera_base[cam] + camera_regs::OVERRUN_COUNT, 0);
        hal_.write32(camera_base[cam] + camera_regs::CTRL, camera_regs::CTRL_ENABLE);
    }
    expect_irq(IRQ_CMOD, cfg_.capture_timeout_us, f + ": stereo capture");
    const uint32_t st = hal_.read32(cmod.base + STATUS);
    hal_.write32(cmod.base + STATUS, STATUS_STICKY);
    for (unsigned cam = 0; cam < 2; ++cam) hal_.write32(camera_base[cam] + camera_regs::CTRL, 0);
    if (!(st & STATUS_DONE_CAPTURE)) throw fw_error(f + ": stereo capture failed (CMOD status " + hex(st) + ")");
    for (unsigned cam = 0; cam < 2; ++cam) {
        const uint32_t overruns = hal_.read32(camera_base[cam] + camera_regs::OVERRUN_COUNT);
        if (overruns)
            hal_.log(hal::level::warning,
                     f + ": " + side_name[cam] + " camera driver dropped " + std::to_string(overruns) + " rows");
    }
}

void harris_job::run_phase(uint32_t frame, uint32_t phase, unsigned image) {
    using namespace accel_regs;
    static const char* const phase_name[4] = {"SOGP", "CM", "NMS", "SOGP+CM+NMS"};
    const std::string what =
        frame_name(frame) + ", " + phase_name[phase & 3] + " phase on the " + side_name[image] + " image";
    const step_scope step(hal_, std::string(phase_name[phase & 3]) + " " + side_name[image]);
    hal_.write32(accel.base + IMAGE_BASE, image_[image]);
    hal_.write32(accel.base + ROW_STRIDE, image_row_stride);
    hal_.write32(accel.base + WIDTH, cfg_.width);
    hal_.write32(accel.base + HEIGHT, cfg_.height);
    hal_.write32(accel.base + THRESHOLD, cfg_.threshold);
    hal_.write32(accel.base + CTRL, CTRL_START | CTRL_IRQ_EN | (phase << CTRL_PHASE_SHIFT) | (image ? CTRL_IMAGE : 0));
    expect_irq(IRQ_ACCEL, cfg_.phase_timeout_us, what);
    const uint32_t st = hal_.read32(accel.base + STATUS);
    hal_.write32(accel.base + STATUS, STATUS_DONE | STATUS_ERROR);
    if (st & STATUS_ERROR)
        throw fw_error(what + ": accelerator error: " + error_name(hal_.read32(accel.base + ERROR_CODE)));
    if (st & STATUS_OVERFLOW) hal_.log(hal::level::warning, what + ": values exceeded their hardware widths");
}

// The counters describe the last NMS phase only (harris_accel_regs.h), so they are
// read right after the image's own NMS phase, before anything else runs.
void harris_job::read_corners(uint32_t frame, unsigned image, image_result& r) {
    using namespace accel_regs;
    const step_scope step(hal_, std::string("coordinates ") + side_name[image]);
    r.found = hal_.read32(accel.base + CORNERS_FOUND);
    r.stored = hal_.read32(accel.base + CORNERS_STORED);
    r.dropped = hal_.read32(accel.base + CORNERS_DROPPED);
    const std::string what = frame_name(frame) + ", " + side_name[image] + " image";
    if (r.stored > coord_capacity_ || uint64_t(r.stored) + r.dropped != r.found)
        throw fw_error(what + ": the accelerator's corner counters disagree (" + std::to_string(r.found) + " found, " +
                       std::to_string(r.stored) + " stored, " + std::to_string(r.dropped) +
                       " dropped, the coordinate BR holds " + std::to_string(coord_capacity_) + ")");
    if (r.dropped)
        hal_.log(hal::level::warning, what + ": " + std::to_string(r.found) + " corners found, " +
                                          std::to_string(r.stored) + " stored in the coordinate BR, " +
                                          std::to_string(r.dropped) + " dropped");
    std::vector<uint32_t> entries(r.stored);
    if (r.stored) hal_.read_block(coord_base[image], entries.data(), r.stored * 4);
    r.corners.clear();
    for (uint32_t e : entries) r.corners.push_back({coord_row(e), coord_col(e)});
}

void harris_job::detect(frame_result& out) {
    using namespace accel_regs;
    if (cfg_.dedicated) {
        for (unsigned image = 0; image < 2; ++image) {
            run_phase(out.frame, PHASE_ALL, image);
            read_corners(out.frame, image, out.image[image]);
        }
        return;
    }
    // The paper's order: each phase on the left and then the right image.
    for (uint32_t phase : {PHASE_SOGP, PHASE_CM}) {
        run_phase(out.frame, phase, 0);
        run_phase(out.frame, phase, 1);
    }
    for (unsigned image = 0; image < 2; ++image) {
        run_phase(out.frame, PHASE_NMS, image);
        read_corners(out.frame, image, out.image[image]);
    }
}

// A 5x5 square outline around each corner, drawn into the frame buffer, clipped to the image.
void harris_job::mark(uint32_t fb, const std::vector<corner_xy>& corners) {
    const int w = int(cfg_.width), h = int(cfg_.height), stride = int(display_regs::default_width);
    fb += image_offset_bytes();
    uint16_t span[5];
    for (auto& s : span) s = mark_colour;
    auto put = [&](int r, int c0, int c1) {  // one row of the outline, clipped
        c0 = std::max(c0, 0);
        c1 = std::min(c1, w - 1);
        if (r < 0 || r >= h || c0 > c1) return;
        hal_.write_block(fb + uint32_t(r * stride + c0) * 2, span, uint32_t(c1 - c0 + 1) * 2);
    };
    for (const auto& c : corners) {
        const int r = int(c.row), x = int(c.col);
        put(r - 2, x - 2, x + 2);
        put(r + 2, x - 2, x + 2);
        for (int y = r - 1; y <= r + 1; ++y) {
            put(y, x - 2, x - 2);
            put(y, x + 2, x + 2);
        }
    }
}

// The CMOD's copy of an image into its frame buffer: a smaller image goes in the middle
// of the 640x480 frame, into rows of the frame buffer's width.
void harris_job::set_blit(unsigned image) {
    using namespace cmod_regs;
    hal_.write32(cmod.base + BLIT_SRC, image_[image]);
    hal_.write32(cmod.base + BLIT_DST, fb_[image] + image_offset_bytes());
    if (cfg_.width != display_regs::default_width)  // into the wider frame buffer's rows
        hal_.write32(cmod.base + BLIT_STRIDE, display_regs::default_width * 2);
}

// An image's corners, and its matches when the matching step ran, on its frame buffer.
void harris_job::mark_image(uint32_t fb, unsigned image, const frame_result& res) {
    mark(fb, res.image[image].corners);
    if (res.stereo.ran) mark_matches(hal_, fb, image, cfg_.width, cfg_.height, res.stereo, cfg_.stereo.max_disparity);
}

// The matching step after NMS (stereo_step.cpp), on the images this frame was captured into.
void harris_job::match(frame_result& r) {
    if (!cfg_.stereo.enabled) return;
    run_stereo_step(hal_, cfg_.stereo,
                    {r.frame, cfg_.width, cfg_.height, image_[0], image_[1], image_row_stride, r.image[0].stored,
                     r.image[1].stored},
                    r.stereo);
}

void harris_job::show(const frame_result& res) {
    using namespace cmod_regs;
    for (unsigned image = 0; image < 2; ++image) {
        const std::string what = frame_name(res.frame) + ", showing the " + side_name[image] + " image";
        std::optional<step_scope> step(std::in_place, hal_, std::string("blit ") + side_name[image]);
        set_blit(image);
        hal_.write32(cmod.base + STATUS, STATUS_STICKY);
        hal_.write32(cmod.base + CTRL, CTRL_BLIT | CTRL_IRQ_EN);
        expect_irq(IRQ_CMOD, blit_timeout_us, what + ": frame buffer copy");
        const uint32_t st = hal_.read32(cmod.base + STATUS);
        hal_.write32(cmod.base + STATUS, STATUS_STICKY);
        if (!(st & STATUS_DONE_BLIT)) throw fw_error(what + ": frame buffer copy failed");
        step.emplace(hal_, std::string("marks ") + side_name[image]);
        mark_image(fb_[image], image, res);
        step.emplace(hal_, std::string("present ") + side_name[image]);

        namespace dr = display_regs;
        hal_.write32(display.base + dr::FB_ADDR, fb_[image]);
        hal_.write32(display.base + dr::WIDTH, dr::default_width);  // 640x480 whatever the image size
        hal_.write32(display.base + dr::HEIGHT, dr::default_height);
        hal_.write32(display.base + dr::PIXCLK_KHZ, dr::default_pixclk_khz);
        hal_.write32(display.base + dr::STATUS, dr::STATUS_STICKY);
        hal_.write32(display.base + dr::CTRL, dr::CTRL_ENABLE | dr::CTRL_IRQ_EN);
        hal_.write32(display.base + dr::PRESENT, res.frame * 2 + image);
        expect_irq(IRQ_DISPLAY, present_timeout_us, what + " on the DVI");
        const uint32_t ds = hal_.read32(display.base + dr::STATUS);
        hal_.write32(display.base + dr::STATUS, dr::STATUS_STICKY);
        if (!(ds & dr::STATUS_PRESENTED))
            throw fw_error(what + ": the DVI output refused the frame (display status " + hex(ds) + ")");
    }
}

void harris_job::run(const std::function<void(const frame_result&)>& on_frame) {
    bring_up();
    for (uint32_t frame = 0; frame < cfg_.frames; ++frame) {
        frame_result r;
        r.frame = frame;
        const step_scope step(hal_, frame_name(frame));
        capture(frame);
        r.captured_ns = hal_.now_ns();
        detect(r);
        r.corners_ns = hal_.now_ns();
        match(r);
        show(r);
        if (on_frame) on_frame(r);
    }
}

}  // namespace hvp::fw
