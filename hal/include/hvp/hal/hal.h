// The firmware's only way to the hardware: register reads and writes, block
// transfers, interrupt waits and time. On the virtual board every call is a bus
// transaction or a wait of the controller model's thread (platform/controller.h);
// a test may give the firmware a HAL of its own.
#pragma once

#include <cstdint>
#include <string>

namespace hvp::fw {

class hal {
public:
    virtual ~hal() = default;
    virtual uint32_t read32(uint32_t addr) = 0;
    virtual void write32(uint32_t addr, uint32_t value) = 0;
    virtual void read_block(uint32_t addr, void* dst, uint32_t len) = 0;
    virtual void write_block(uint32_t addr, const void* src, uint32_t len) = 0;
    // Waits until interrupt `line` is high or `timeout_us` passes; true if it is high.
    virtual bool wait_irq(unsigned line, uint64_t timeout_us) = 0;
    // Waits until one of the interrupt lines whose bits are set in `lines` (bit k: line
    // k) is high or `timeout_us` passes; returns the bits of those lines that are high
    // (0: timed out). A firmware that overlaps several devices' work waits on all of
    // them at once. A HAL without it supports a single line only.
    virtual uint32_t wait_irqs(uint32_t lines, uint64_t timeout_us) {
        for (unsigned k = 0; k < 32; ++k)
            if (lines == (1u << k)) return wait_irq(k, timeout_us) ? lines : 0;
        throw_unsupported("waiting on several interrupt lines at once");
        return 0;
    }
    virtual uint64_t now_ns() = 0;
    enum class level { debug, info, warning };
    virtual void log(level l, const std::string& msg) = 0;
    // Where one of the firmware's steps (bring-up, a frame, its capture, a phase, ...)
    // begins or ends, for a timeline (harris-vp --timeline); steps nest. No hardware
    // access: a HAL that keeps no timeline ignores it.
    virtual void step(const std::string& name, bool begin) {
        (void)name;
        (void)begin;
    }
    // Where work the firmware hands a device and does not wait for in a step of its own
    // begins: the pipelined firmware's captures, frame-buffer copies and presents, which run
    // beside its steps ("capture", "blit left", "present right", as the steps the sequential
    // firmware waits in are named), for stereo frame `frame`. The device says when it is done
    // (the CMOD's and the display's done hooks). No hardware access, as step().
    virtual void work_begins(const std::string& name, uint32_t frame) {
        (void)name;
        (void)frame;
    }

private:
    [[noreturn]] static void throw_unsupported(const char* what);
};

// Thrown by the firmware when the run cannot go on; what() says where and why.
struct fw_error : std::exception {
    std::string text;
    explicit fw_error(std::string t) : text(std::move(t)) {}
    const char* what() const noexcept override { return text.c_str(); }
};

inline void hal::throw_unsupported(const char* what) {
    throw fw_error(std::string("this HAL does not support ") + what);
}

}  // namespace hvp::fw
