#include "controller.h"
#include "bus.h"
#include "payload.h"
#include "register_device.h"

#include <cstdio>
#include <cstring>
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
    sync();
    finished_ = true;
    sc_stop();
}

void controller::access(tlm::tlm_command cmd, uint32_t addr, void* data, uint32_t len) {
    // DDR2 accesses may run ahead of simulated time (see ahead_); anything else is issued at
    // the program's own time, as is every access at --log-level debug (its lines carry the time).
    const bool debug = sc_core::sc_report_handler::get_verbosity_level() >= SC_DEBUG;
    const bool memory = uint64_t(addr) - board::ddr2.base < board::ddr2.size && !debug;
    if (!memory) sync();
    tlm::tlm_generic_payload& tx = payload_.plain(cmd, addr, data, len);
    // Running ahead, the controller asked after its last access that nothing is due up to
    // ahead_ (below) and has done nothing others could see since: the MIG need not ask again.
    if (ahead_ != SC_ZERO_TIME) payload_.no_activity_until(sc_core::sc_time_stamp() + ahead_);
    sc_time delay = ahead_ + clock_;  // the controller's own clock to issue the access
    bus->b_transport(tx, delay);
    ++accesses_;
    if (uint64_t(addr) - board::ddr2.base < board::ddr2.size) ddr2_bytes_ += len;
    // The program goes on when the access is done. When no other process has anything to do
    // until after then, no one can see the controller reach that time: the next DDR2 access
    // is issued from here, `delay` ahead (the MIG times it from sc_time_stamp() + delay, as
    // it would from the later time, and serves it at once), and the wait is left for later.
    if (memory && sc_core::sc_time_to_pending_activity() > delay) {
        ahead_ = delay;
    } else {
        ahead_ = SC_ZERO_TIME;
        wait(delay);
    }
    // At --log-level debug only: the check is all it costs otherwise.
    if (debug) log_access(cmd, addr, data, len, tx);
    if (!tx.is_response_ok()) {
        sync();
        std::ostringstream m;
        m << "bus " << (cmd == tlm::TLM_READ_COMMAND ? "read" : "write") << " of " << len << " bytes at 0x" << std::hex
          << addr << " failed: " << tx.get_response_string();
        throw fw::fw_error(m.str());
    }
}

void controller::sync() {
    if (ahead_ == SC_ZERO_TIME) return;
    const sc_time t = ahead_;
    ahead_ = SC_ZERO_TIME;
    wait(t);
}

std::string controller::describe_address(uint32_t addr) {
    // The bus and the register devices are the controller's siblings on the board;
    // a device is the target that the bus's region forwards to. Found once.
    if (!named_) {
        named_ = true;
        hvp::bus* b = nullptr;
        std::vector<register_device*> devices;
        if (sc_object* parent = get_parent_object())
            for (sc_object* c : parent->get_child_objects()) {
                if (auto* x = dynamic_cast<hvp::bus*>(c)) b = x;
                if (auto* d = dynamic_cast<register_device*>(c)) devices.push_back(d);
            }
        if (b)
            for (const auto& r : b->regions()) {
                const register_device* dev = nullptr;
                tlm::tlm_fw_transport_if<>* target = b->out[int(r.target)];
                for (auto* d : devices)
                    if (&static_cast<tlm::tlm_fw_transport_if<>&>(d->socket) == target) dev = d;
                regions_.push_back({r.name, r.base, r.size, dev});
            }
    }
    for (const auto& r : regions_)
        if (addr >= r.base && addr - r.base < r.size) {
            const std::string reg = r.device ? r.device->register_name(uint32_t(addr - r.base)) : "";
            char off[16];
            std::snprintf(off, sizeof off, "+0x%x", unsigned(addr - r.base));
            return r.name + " " + (reg.empty() ? off : reg);
        }
    return "unmapped";
}

void controller::log_access(tlm::tlm_command cmd, uint32_t addr, const void* data, uint32_t len,
                            const tlm::tlm_generic_payload& tx) {
    const bool rd = cmd == tlm::TLM_READ_COMMAND;
    char m[160];
    if (len == 4) {
        uint32_t v;
        std::memcpy(&v, data, 4);
        std::snprintf(m, sizeof m, rd ? ": read 0x%08x from 0x%08x (%s)" : ": write 0x%08x to 0x%08x (%s)", v, addr,
                      describe_address(addr).c_str());
    } else {
        std::snprintf(m, sizeof m, rd ? ": read %u bytes from 0x%08x (%s)" : ": write %u bytes to 0x%08x (%s)", len,
                      addr, describe_address(addr).c_str());
    }
    std::string line = name() + std::string(m);
    if (!tx.is_response_ok()) line += ": " + tx.get_response_string();
    SC_REPORT_INFO_VERB("hvp/firmware", line.c_str(), SC_DEBUG);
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
    sync();
    if (line >= board::IRQ_COUNT)
        throw fw::fw_error("wait on interrupt line " + std::to_string(line) + ", which does not exist");
    if (irq[line].read()) return true;
    wait(sc_time(double(timeout_us), SC_US), irq[line].posedge_event());
    return irq[line].read();
}

uint32_t controller::wait_irqs(uint32_t lines, uint64_t timeout_us) {
    sync();
    if (lines == 0 || (lines >> board::IRQ_COUNT))
        throw fw::fw_error("wait on the interrupt lines of mask " + std::to_string(lines) +
                           ", which names no line or one that does not exist");
    auto high = [&] {
        uint32_t h = 0;
        for (unsigned k = 0; k < board::IRQ_COUNT; ++k)
            if ((lines >> k & 1) && irq[k].read()) h |= 1u << k;
        return h;
    };
    if (const uint32_t h = high()) return h;
    sc_event_or_list any;
    for (unsigned k = 0; k < board::IRQ_COUNT; ++k)
        if (lines >> k & 1) any |= irq[k].posedge_event();
    wait(sc_time(double(timeout_us), SC_US), any);
    return high();
}

uint64_t controller::now_ns() {
    sync();
    return uint64_t(sc_time_stamp().to_seconds() * 1e9);
}

void controller::log(level l, const std::string& msg) {
    sync();
    if (log_) return log_(l, msg);
    // As the models' messages: the instance name first.
    const std::string m = std::string(name()) + ": firmware: " + msg;
    if (l == level::warning)
        SC_REPORT_WARNING("hvp/firmware", m.c_str());
    else
        SC_REPORT_INFO_VERB("hvp/firmware", m.c_str(), l == level::debug ? SC_DEBUG : SC_MEDIUM);
}

}  // namespace hvp
