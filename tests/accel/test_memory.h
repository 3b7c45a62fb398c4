// A memory for accelerator tests whose timing is simple enough to compute by hand:
// transfers are served one after another (busy-until), a read costs
// `read_clocks_per_byte` a byte, a write `write_clocks_per_byte` a byte (both may be
// 0), and a paced write's burst k starts no earlier than its ready time.
#pragma once

#include "paced_transfer.h"

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <cstring>
#include <vector>

struct test_memory : sc_core::sc_module {
    tlm_utils::simple_target_socket<test_memory> socket{"socket"};
    std::vector<uint8_t> bytes;
    sc_core::sc_time clock;
    uint64_t read_clocks_per_byte = 0, write_clocks_per_byte = 0;
    sc_core::sc_time busy_until = sc_core::SC_ZERO_TIME;
    uint64_t reads = 0, writes = 0, paced_writes = 0;

    test_memory(sc_core::sc_module_name n, std::size_t size, sc_core::sc_time clk)
        : sc_module(n), bytes(size, 0), clock(clk) {
        socket.register_b_transport(this, &test_memory::b_transport);
    }

    void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
        const uint64_t a = tx.get_address(), len = tx.get_data_length();
        if (a + len > bytes.size()) {
            tx.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
            return;
        }
        const sc_core::sc_time arrive = sc_core::sc_time_stamp() + delay;
        sc_core::sc_time t = std::max(arrive, busy_until);
        if (tx.is_read()) {
            std::memcpy(tx.get_data_ptr(), &bytes[a], len);
            t += clock * double(len * read_clocks_per_byte);
            ++reads;
        } else {
            std::memcpy(&bytes[a], tx.get_data_ptr(), len);
            ++writes;
            hvp::paced_transfer* pace = nullptr;
            tx.get_extension(pace);
            if (pace && !pace->ready.empty()) ++paced_writes;  // an empty one paces nothing (paced_transfer.h)
            for (uint64_t off = 0, k = 0; off < len; off += 32, ++k) {
                if (pace && k < pace->ready.size()) t = std::max(t, arrive + pace->ready[k]);
                t += clock * double(std::min<uint64_t>(32, len - off) * write_clocks_per_byte);
            }
        }
        busy_until = t;
        delay = t - sc_core::sc_time_stamp();
        tx.set_response_status(tlm::TLM_OK_RESPONSE);
    }
};
