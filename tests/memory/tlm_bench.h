// An initiator for the memory suites: one socket, helpers that build a payload,
// call b_transport / transport_dbg and hand back status and delay.
#pragma once

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include <cstdint>
#include <vector>

namespace hvp::testing {

struct initiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<initiator> out{"out"};
    sc_core::sc_time last_delay;
    uint64_t invalidated_start = 0, invalidated_end = 0;
    int invalidations = 0;

    explicit initiator(sc_core::sc_module_name n) : sc_module(n) {
        out.register_invalidate_direct_mem_ptr(this, &initiator::invalidate);
    }

    // delay_in: the initiator's local time offset (temporal decoupling).
    tlm::tlm_response_status access(tlm::tlm_command cmd, uint64_t addr, uint8_t* data, unsigned len,
                                    sc_core::sc_time delay_in = sc_core::SC_ZERO_TIME,
                                    const uint8_t* byte_enables = nullptr, unsigned be_len = 0,
                                    unsigned streaming_width = 0) {
        tlm::tlm_generic_payload tx;
        sc_core::sc_time delay = delay_in;
        tx.set_command(cmd);
        tx.set_address(addr);
        tx.set_data_ptr(data);
        tx.set_data_length(len);
        tx.set_streaming_width(streaming_width ? streaming_width : len);
        tx.set_byte_enable_ptr(const_cast<uint8_t*>(byte_enables));
        tx.set_byte_enable_length(be_len);
        tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        out->b_transport(tx, delay);
        last_delay = delay;
        return tx.get_response_status();
    }
    tlm::tlm_response_status write(uint64_t addr, std::vector<uint8_t> v, sc_core::sc_time d = sc_core::SC_ZERO_TIME) {
        return access(tlm::TLM_WRITE_COMMAND, addr, v.data(), static_cast<unsigned>(v.size()), d);
    }
    tlm::tlm_response_status read(uint64_t addr, std::vector<uint8_t>& v, sc_core::sc_time d = sc_core::SC_ZERO_TIME) {
        return access(tlm::TLM_READ_COMMAND, addr, v.data(), static_cast<unsigned>(v.size()), d);
    }
    unsigned debug(tlm::tlm_command cmd, uint64_t addr, uint8_t* data, unsigned len) {
        tlm::tlm_generic_payload tx;
        tx.set_command(cmd);
        tx.set_address(addr);
        tx.set_data_ptr(data);
        tx.set_data_length(len);
        tx.set_streaming_width(len);
        return out->transport_dbg(tx);
    }
    bool dmi(uint64_t addr, tlm::tlm_dmi& d) {
        tlm::tlm_generic_payload tx;
        tx.set_command(tlm::TLM_READ_COMMAND);
        tx.set_address(addr);
        return out->get_direct_mem_ptr(tx, d);
    }

private:
    void invalidate(sc_dt::uint64 s, sc_dt::uint64 e) {
        ++invalidations;
        invalidated_start = s;
        invalidated_end = e;
    }
};

}  // namespace hvp::testing
