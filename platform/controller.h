// The controller the firmware runs on: a bus initiator with the board's interrupt
// lines, whose thread runs the firmware program. Each HAL call is a bus
// transaction (b_transport, then the thread waits out its delay) or a wait on an
// interrupt line, so the firmware spends simulated time the way code on the FPGA's
// controller would. A run of DDR2 accesses (the marks drawn on a frame) is issued without
// a wait each while no other process has anything to do before the access is done: the
// thread then runs ahead of sc_time_stamp() (the next access carries the difference in
// its delay) and waits the time out before anything else others could see (sync()); the
// accesses' times, and what the MIG makes of them, are those of a wait after each.
#pragma once

#include "hvp/hal/hal.h"
#include "hvp/hw/memory_map.h"
#include "payload.h"

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include <functional>
#include <string>
#include <vector>

namespace hvp {

class register_device;

class controller : public sc_core::sc_module, private fw::hal {
public:
    tlm_utils::simple_initiator_socket<controller> bus;
    sc_core::sc_in<bool> irq[board::IRQ_COUNT];

    using program = std::function<void(fw::hal&)>;
    controller(sc_core::sc_module_name name, sc_core::sc_time clock_period, program prog);

    bool finished() const { return finished_; }
    // Set when the program threw: what it said.
    const std::string& failure() const { return failure_; }
    uint64_t bus_accesses() const { return accesses_; }
    // Bytes the firmware read and wrote in DDR2 (the marks it draws, ...), for the
    // report's DDR2 use by initiator.
    uint64_t ddr2_bytes() const { return ddr2_bytes_; }
    // The firmware's own messages go through this (default: SC_REPORT_INFO).
    void on_log(std::function<void(fw::hal::level, const std::string&)> fn) { log_ = std::move(fn); }
    // The firmware's steps (fw::hal::step) go to this; none by default.
    void on_step(std::function<void(const std::string&, bool)> fn) { step_ = std::move(fn); }
    void on_work(std::function<void(const std::string&, uint32_t)> fn) { work_ = std::move(fn); }

private:
    void thread();
    void access(tlm::tlm_command cmd, uint32_t addr, void* data, uint32_t len);
    // At SC_DEBUG verbosity (--log-level debug): every access, with its value and the
    // register or region it went to ("harris_accel CTRL", "ddr2 +0x400000").
    void log_access(tlm::tlm_command cmd, uint32_t addr, const void* data, uint32_t len,
                    const tlm::tlm_generic_payload& tx);
    std::string describe_address(uint32_t addr);

    // fw::hal
    uint32_t read32(uint32_t addr) override;
    void write32(uint32_t addr, uint32_t value) override;
    void read_block(uint32_t addr, void* dst, uint32_t len) override;
    void write_block(uint32_t addr, const void* src, uint32_t len) override;
    bool wait_irq(unsigned line, uint64_t timeout_us) override;
    uint32_t wait_irqs(uint32_t lines, uint64_t timeout_us) override;
    uint64_t now_ns() override;
    void log(level l, const std::string& msg) override;
    void step(const std::string& name, bool begin) override {
        sync();
        if (step_) step_(name, begin);
    }
    void work_begins(const std::string& name, uint32_t frame) override {
        sync();
        if (work_) work_(name, frame);
    }
    // Waits out the time the program's DDR2 accesses ran ahead (ahead_), before anything that
    // others could see: a register or BR access, an interrupt wait, the time, a message, a step.
    void sync();

    sc_core::sc_time clock_;
    program program_;
    bool finished_ = false;
    std::string failure_;
    uint64_t accesses_ = 0, ddr2_bytes_ = 0;
    thread_payload payload_;  // every access of the program's
    // How far the program's time is past sc_time_stamp(): DDR2 accesses issued while no other
    // process had anything to do before they were done (access()); zero after any sync().
    sc_core::sc_time ahead_ = sc_core::SC_ZERO_TIME;
    std::function<void(fw::hal::level, const std::string&)> log_;
    std::function<void(const std::string&, bool)> step_;
    std::function<void(const std::string&, uint32_t)> work_;
    struct named_region {
        std::string name;
        uint64_t base, size;
        const register_device* device;  // nullptr: memory, not registers
    };
    std::vector<named_region> regions_;
    bool named_ = false;
};

}  // namespace hvp
