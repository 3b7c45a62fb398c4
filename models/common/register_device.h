// A memory-mapped device seen through 32-bit registers.
//
// Every register-mapped model of the board (camera drivers, the SCCB/I2C master,
// the display controller, the Harris accelerator) derives from this: it owns the
// TLM target socket, the device clock, and the decoding of register accesses, so
// a model's body holds only behaviour. Registers are declared in the constructor
// with a name, an offset and read/write callbacks, after VCML's style.
//
// Access rules, identical for every device so firmware sees one behaviour:
//  - only aligned 4-byte single accesses; other lengths give TLM_BURST_ERROR_RESPONSE,
//    misalignment TLM_ADDRESS_ERROR_RESPONSE, byte enables and streaming
//    TLM_BYTE_ENABLE_ERROR_RESPONSE / TLM_BURST_ERROR_RESPONSE;
//  - an offset with no register: TLM_ADDRESS_ERROR_RESPONSE;
//  - a write to a read-only register: TLM_COMMAND_ERROR_RESPONSE.
// Each of these also raises an SC_REPORT_WARNING naming the device and the offset.
// transport_dbg reads registers without side effects (debuggers must not clear
// status bits) and does not write at all.
#pragma once

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace hvp {

class register_device : public sc_core::sc_module {
public:
    using read_fn = std::function<uint32_t()>;
    using write_fn = std::function<void(uint32_t)>;

    tlm_utils::simple_target_socket<register_device> socket;

    register_device(sc_core::sc_module_name name, sc_core::sc_time clock_period);

    sc_core::sc_time clock_period() const { return clock_period_; }
    void set_clock_period(sc_core::sc_time t) { clock_period_ = t; }
    sc_core::sc_time clock_cycles(uint64_t n) const { return clock_period_ * static_cast<double>(n); }

    // Clocks a register access costs on the device side (decode + register read).
    void set_access_cycles(unsigned n) { access_cycles_ = n; }

    // Name of the register at an offset, or "" (for traces and messages).
    std::string register_name(uint32_t offset) const;

protected:
    // read: called for a bus read (may have side effects, e.g. clear-on-read).
    // peek: called for debug reads; defaults to read when not given.
    void add_register(const std::string& name, uint32_t offset, read_fn read,
                      write_fn write = nullptr, read_fn peek = nullptr);

    // Read-only register that simply shows a value.
    void add_status(const std::string& name, uint32_t offset, read_fn read) {
        add_register(name, offset, std::move(read), nullptr);
    }

    // Message type for SC_REPORT_*: "hvp/<kind>".
    const char* msg_type() const { return msg_type_.c_str(); }
    void set_msg_type(const std::string& kind) { msg_type_ = "hvp/" + kind; }

private:
    struct reg {
        std::string name;
        read_fn read;
        write_fn write;
        read_fn peek;
    };

    void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
    unsigned int transport_dbg(tlm::tlm_generic_payload& tx);
    // Returns the register for a legal access, or sets the error response.
    reg* decode(tlm::tlm_generic_payload& tx, bool debug);

    std::map<uint32_t, reg> regs_;
    sc_core::sc_time clock_period_;
    unsigned access_cycles_ = 1;
    std::string msg_type_ = "hvp/device";
};

}  // namespace hvp
