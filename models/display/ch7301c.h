// The Chrontel CH7301C DVI transmitter: its I2C register file and what comes out
// of its DVI link. An I2C slave (attach it at ch7301c_regs::i2c_address) that the
// display controller hands each presented frame to; when the registers let it,
// the encoder emits the frame through its on_frame callback. Otherwise (powered
// down, wrong input format, PLL not set for the pixel clock) nothing comes out and
// a warning names the register.
//
// Only presented frames are emitted, not every 60 Hz refresh, so runs stay small.
// The model does no file I/O: saving PNGs and showing a window are sinks on the
// callback (imaging/frame_writer.h, apps/harris-vp).
#pragma once

#include "i2c_bus.h"

#include "harris/pipeline.h"

#include <opencv2/core.hpp>
#include <systemc>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace hvp {

class ch7301c : public sc_core::sc_module, public i2c_register_device {
public:
    struct frame {
        uint64_t index;  // emitted frames before this one
        uint32_t tag;    // what the firmware wrote to the controller's PRESENT register
        // The picture on the DVI link, RGB555; each channel goes out widened to 8 bits
        // (c5 << 3 | c5 >> 2, imaging::to_bgr). Valid during the callback.
        const harris::image555& picture;
    };
    using frame_fn = std::function<void(const frame&)>;

    explicit ch7301c(sc_core::sc_module_name name);

    // The register file (also what the I2C slave, at ch7301c_regs::i2c_address, calls;
    // the serial port's AutoInc addressing is in ch7301c_regs.h). Registers the model
    // does not use are stored and read back; the first write to each says so (info).
    uint8_t read_register(uint8_t address) const override;
    void write_register(uint8_t address, uint8_t value) override;
    // Registers written that the model only stores, in the order of their first write.
    const std::vector<uint8_t>& stored_only_registers() const { return stored_only_; }

    // "" when the registers let a frame of this pixel clock through, else what is
    // wrong, naming the register (the message of the warning present() raises).
    std::string config_problem(uint32_t pixel_clock_hz) const;
    // A presented frame from the display controller (RGB555 as the controller's
    // 12-bit data path widens it: c5 << 3 | c5 >> 2). False, with the warning, if refused.
    bool present(const harris::image555& picture, uint32_t pixel_clock_hz, uint32_t tag);
    // The same, taking the picture's pixels instead of copying them (a frame is 600 KB): when
    // the frame is emitted, `picture` is given the encoder's previous frame buffer back, its
    // contents and size unspecified (the display controller rewrites every row anyway).
    bool present_swap(harris::image555& picture, uint32_t pixel_clock_hz, uint32_t tag);

    void on_frame(frame_fn fn) { on_frame_ = std::move(fn); }
    uint64_t frames_emitted() const { return emitted_; }
    // The last emitted frame as 8-bit BGR (made when first asked for).
    const cv::Mat& last_frame() const;

private:
    std::array<uint8_t, 256> regs_{};
    std::vector<uint8_t> stored_only_;
    uint64_t emitted_ = 0;
    harris::image555 shown_;  // the last emitted frame
    mutable cv::Mat last_;    // shown_ as BGR, when bgr_made_
    mutable bool bgr_made_ = false;
    frame_fn on_frame_;
};

}  // namespace hvp
