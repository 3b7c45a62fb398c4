#include "controller.h"
#include "payload.h"

#include <sstream>

using namespace sc_core;

namespace hvp {

controller::controller(sc_module_name name, sc_time clock_period, program prog)
    : sc_module(name), bus("bus"), clock_(clock_period), program_(std::move(prog)) {
    SC_HAS_PROCESS(controller);
    SC_THREAD(thread);
}

void controller::thread() {
    try {
        program_(*this);
    } catch (const fw::fw_error& e) {
        failure_ = e.text;
    }
    finished_ = true;
    sc_stop();
}

void controller::access(tlm::tlm_command cmd, uint32_t addr, void* data, uint32_t len) {
    tlm::tlm_generic_payload tx;
    sc_time delay = clock_;  // the controller's own clock to issue the access
    set_plain_payload(tx, cmd, addr, data, len);
    bus->b_transport(tx, delay);
    ++accesses_;
    wait(delay);
    if (!tx.is_response_ok()) {
        std::ostringstream m;
        m << "bus " << (cmd == tlm::TLM_READ_COMMAND ? "read" : "write") << " of " << len << " bytes at 0x" << std::hex
          << addr << " failed: " << tx.get_response_string();
        throw fw::fw_error(m.str());
    }
}

uint32_t controller::read32(uint32_t addr) {
    uint32_t v = 0;
    access(tlm::TLM_READ_COMMAND, addr, &v, 4);
    return v;
}
void controller::write32(uint32_t addr, uint32_t value) { access(tlm::TLM_WRITE_COMMAND, addr, &value, 4); }
void controller::read_block(uint32_t addr, void* dst, uint32_t len) { access(tlm::TLM_READ_COMMAND, addr, dst, len); }
void controller::write_block(uint32_t addr, const void* src, uint32_t len) {
    access(tlm::TLM_WRITE_COMMAND, addr, const_cast<void*>(src), len);
}

bool controller::wait_irq(unsigned line, uint64_t timeout_us) {
    if (line >= board::IRQ_COUNT) throw fw::fw_error("wait on interrupt line " + std::to_string(line) + ", which does not exist");
    if (irq[line].read()) return true;
    wait(sc_time(double(timeout_us), SC_US), irq[line].posedge_event());
    return irq[line].read();
}

uint64_t controller::now_ns() { return uint64_t(sc_time_stamp().to_seconds() * 1e9); }

void controller::log(level l, const std::string& msg) {
    if (log_) return log_(l, msg);
    if (l == level::warning)
        SC_REPORT_WARNING("hvp/firmware", msg.c_str());
    else
        SC_REPORT_INFO_VERB("hvp/firmware", msg.c_str(), l == level::debug ? SC_DEBUG : SC_MEDIUM);
}

}  // namespace hvp
