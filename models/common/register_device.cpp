#include "register_device.h"

#include <cstring>
#include <sstream>

namespace hvp {

register_device::register_device(sc_core::sc_module_name name, sc_core::sc_time clock_period)
    : sc_core::sc_module(name), socket("socket"), clock_period_(clock_period) {
    socket.register_b_transport(this, &register_device::b_transport);
    socket.register_transport_dbg(this, &register_device::transport_dbg);
}

void register_device::add_register(const std::string& name, uint32_t offset, read_fn read,
                                   write_fn write, read_fn peek) {
    if (offset % 4 != 0 || regs_.count(offset)) {
        std::ostringstream m;
        m << name << ": register offset 0x" << std::hex << offset << " is unaligned or taken";
        SC_REPORT_FATAL(msg_type(), m.str().c_str());
    }
    if (!peek) peek = read;
    regs_[offset] = reg{name, std::move(read), std::move(write), std::move(peek)};
}

std::string register_device::register_name(uint32_t offset) const {
    auto it = regs_.find(offset);
    return it == regs_.end() ? std::string() : it->second.name;
}

register_device::reg* register_device::decode(tlm::tlm_generic_payload& tx, bool debug) {
    const uint64_t addr = tx.get_address();
    std::ostringstream m;
    m << name() << ": " << (tx.is_write() ? "write" : "read") << " at offset 0x" << std::hex << addr;
    auto fail = [&](tlm::tlm_response_status status, const char* why) -> reg* {
        tx.set_response_status(status);
        if (!debug) SC_REPORT_WARNING(msg_type(), (m.str() + ": " + why).c_str());
        return nullptr;
    };
    if (tx.get_command() == tlm::TLM_IGNORE_COMMAND) return fail(tlm::TLM_COMMAND_ERROR_RESPONSE, "ignore command");
    if (tx.get_byte_enable_ptr()) return fail(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE, "byte enables not supported");
    if (tx.get_streaming_width() < tx.get_data_length())
        return fail(tlm::TLM_BURST_ERROR_RESPONSE, "streaming not supported");
    if (tx.get_data_length() != 4) return fail(tlm::TLM_BURST_ERROR_RESPONSE, "registers take 4-byte accesses");
    if (addr % 4 != 0) return fail(tlm::TLM_ADDRESS_ERROR_RESPONSE, "unaligned register access");
    auto it = regs_.find(static_cast<uint32_t>(addr));
    if (it == regs_.end()) return fail(tlm::TLM_ADDRESS_ERROR_RESPONSE, "no register at this offset");
    if (tx.is_write() && !it->second.write && !debug)
        return fail(tlm::TLM_COMMAND_ERROR_RESPONSE, ("register " + it->second.name + " is read-only").c_str());
    return &it->second;
}

void register_device::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
    reg* r = decode(tx, false);
    if (!r) return;
    uint32_t value = 0;
    if (tx.is_read()) {
        value = r->read();
        std::memcpy(tx.get_data_ptr(), &value, 4);
    } else {
        std::memcpy(&value, tx.get_data_ptr(), 4);
        r->write(value);
    }
    delay += clock_cycles(access_cycles_);
    tx.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned int register_device::transport_dbg(tlm::tlm_generic_payload& tx) {
    reg* r = decode(tx, true);
    if (!r || !tx.is_read()) return 0;  // debug writes never change device state
    const uint32_t value = r->peek();
    std::memcpy(tx.get_data_ptr(), &value, 4);
    tx.set_response_status(tlm::TLM_OK_RESPONSE);
    return 4;
}

}  // namespace hvp
