#include "mig.h"

#include "memory_access.h"

#include <algorithm>
#include <sstream>

namespace hvp {
namespace {
constexpr const char* msg_type = "hvp/mig";
}  // namespace

nlohmann::ordered_json mig_stats::json() const {
    return {{"transfers", transfers},
            {"ui_commands", ui_commands},
            {"ui_write_words", ui_write_words},
            {"ui_read_words", ui_read_words},
            {"refused_pushes", refused_pushes},
            {"init_wait_clocks", init_wait_clocks},
            {"syncs", syncs}};
}

std::string mig_stats::to_json() const { return json().dump(); }

mig::mig(sc_core::sc_module_name name, ddr2& memory, const mig_config& cfg)
    : sc_core::sc_module(name), socket("socket"), memory_port("memory_port"), cfg_(cfg), memory_(memory) {
    memory_port.bind(memory_.socket);
    if (cfg_.clock_ratio == 0) {
        SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": clock ratio must be at least 1").c_str());
        cfg_.clock_ratio = 1;
    }
    if (cfg_.burst_length != 4 && cfg_.burst_length != 8) {
        SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": burst length " + std::to_string(cfg_.burst_length) +
                                   " is not 4 or 8 (DDR2 BL4 or BL8)")
                                      .c_str());
        cfg_.burst_length = 4;
    }
    if (cfg_.cmd_fifo_depth == 0) cfg_.cmd_fifo_depth = 1;
    if (cfg_.wdf_depth < words_per_burst()) cfg_.wdf_depth = words_per_burst();
    // The MIG generates the memory clock; the refresh counter starts with calibration done.
    memory_.configure(cfg_.controller_clock / double(cfg_.clock_ratio), cfg_.burst_length, cfg_.policy,
                      cfg_.init_delay);
    memory_.engine().set_write_fifo(cfg_.posted_writes ? cfg_.wdf_depth : 0);
    init_clock_ = memory_.clock_at_or_after(cfg_.init_delay);
    socket.register_b_transport(this, &mig::b_transport);
    socket.register_transport_dbg(this, &mig::transport_dbg);
    socket.register_get_direct_mem_ptr(this, &mig::get_direct_mem_ptr);
    SC_THREAD(init_thread);
    SC_THREAD(ui_thread);
}

std::string mig::stats_json() const {
    const nlohmann::ordered_json j = {
        {"mig", stats_.json()},
        {"ddr2", memory_.stats().json()},
        {"memory_clock_ps", static_cast<uint64_t>(memory_clock().to_seconds() * 1e12 + 0.5)},
        {"controller_clock_ps", static_cast<uint64_t>(cfg_.controller_clock.to_seconds() * 1e12 + 0.5)}};
    return j.dump();
}

void mig::init_thread() {
    phy_init_done.write(false);
    wait(memory_.time_of(init_clock_));
    phy_init_done.write(true);
}

uint64_t mig::ready_clock(uint64_t arrival) {
    if (arrival >= init_clock_) return arrival;
    stats_.init_wait_clocks += init_clock_ - arrival;
    return init_clock_;
}

void mig::keep_time_order(sc_core::sc_time& delay) {
    const sc_core::sc_time now = sc_core::sc_time_stamp(), at = now + delay;
    const sc_core::sc_time hold = delay - cfg_.sync_quantum;  // until the access is a quantum ahead
    // When nothing else in the simulation is due before then, no other initiator can issue
    // an earlier access: serve at once. (A method cannot wait; it is served in call order.)
    if (sc_core::sc_time_to_pending_activity() > hold) return;
    const sc_core::sc_process_b* caller = sc_core::sc_get_current_process_b();  // no handle to count
    if (!caller || caller->proc_kind() != sc_core::SC_THREAD_PROC_) return;
    sc_core::wait(hold);
    ++stats_.syncs;
    delay = at - sc_core::sc_time_stamp();
}

bool mig::initiator_knows_order(const tlm::tlm_generic_payload& tx, const sc_core::sc_time& delay) const {
    const time_order_horizon* h = tx.get_extension<time_order_horizon>();
    return h && h->covers(sc_core::sc_time_stamp() + delay, cfg_.sync_quantum);
}

sc_core::sc_time mig::at_ui_edge(const sc_core::sc_time& t) const {
    // At ratio 1 the memory clock is the user clock: its edges are already the user's.
    if (cfg_.clock_ratio == 1) return t;
    const uint64_t p = cfg_.controller_clock.value();
    return sc_core::sc_time::from_value((t.value() + p - 1) / p * p);
}

void mig::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
    if (!check_memory_access(tx, memory_.store().size(), msg_type, name(), false)) return;
    if (delay > cfg_.sync_quantum && cfg_.sync_quantum != sc_core::SC_ZERO_TIME && !initiator_knows_order(tx, delay))
        keep_time_order(delay);
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    // The command is taken at the user side's next clock edge (with a ratio above 1 the
    // memory clock has edges between those), then crosses into the memory clock.
    const uint64_t arrival = ready_clock(memory_.clock_at_or_after(at_ui_edge(now + delay)) + cfg_.cmd_latency);
    const auto pace = pacing_of(tx, memory_, now + delay, cfg_.cmd_latency, arrival, ready_);
    const auto r = memory_.engine().transfer(tx.is_write(), tx.get_address(), tx.get_data_length(), arrival, pace,
                                             cfg_.posted_writes);
    memory_.store().copy(tx, tx.get_address());
    const uint64_t done = tx.is_read() ? r.done + cfg_.read_latency : r.accepted;
    delay = at_ui_edge(memory_.time_of(done)) - now;
    tx.set_dmi_allowed(dmi_enabled_);
    ++stats_.transfers;
}

// Debug access goes on to the DDR2 through the wired port (the DDR2 checks and copies,
// touching no bank state); only the timed paths bypass the TLM hop.
unsigned int mig::transport_dbg(tlm::tlm_generic_payload& tx) { return memory_port->transport_dbg(tx); }

bool mig::get_direct_mem_ptr(tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi) {
    if (!dmi_enabled_ || tx.get_address() >= memory_.store().size()) return false;
    grant_ddr2_page(memory_.store(), tx.get_address(), memory_.engine().clocks(), memory_clock(), dmi);
    return true;
}

void mig::set_dmi_enabled(bool on) {
    if (dmi_enabled_ && !on) socket->invalidate_direct_mem_ptr(0, memory_.store().size() - 1);
    dmi_enabled_ = on;
}

bool mig::app_af_afull() const { return cmd_fifo_.size() + cfg_.almost_full_margin >= cfg_.cmd_fifo_depth; }
bool mig::app_wdf_afull() const { return wdf_.size() + cfg_.almost_full_margin >= cfg_.wdf_depth; }

bool mig::push_command(uint8_t cmd, uint64_t column_address) {
    auto refuse = [&](const char* why) {
        ++stats_.refused_pushes;
        std::ostringstream m;
        m << name() << ": command " << unsigned(cmd) << " at column 0x" << std::hex << column_address << ": " << why;
        SC_REPORT_WARNING(msg_type, m.str().c_str());
        return false;
    };
    if (!phy_init_done.read()) return refuse("before phy_init_done");
    if (cmd != cmd_write && cmd != cmd_read) return refuse("not a read (001) or write (000)");
    if (column_address % cfg_.burst_length) return refuse("address not aligned to the burst");
    if (column_address >= memory_.store().size() / ddr2_geometry::column_bytes) return refuse("outside the memory");
    if (cmd_fifo_.size() >= cfg_.cmd_fifo_depth) return refuse("command FIFO full");
    cmd_fifo_.push_back({cmd == cmd_write, column_address * ddr2_geometry::column_bytes, now_clock()});
    pushed_.notify(sc_core::SC_ZERO_TIME);
    return true;
}

bool mig::push_write_data(const mig_word& w) {
    // Refused like a command: a word kept from before calibration would become the data of
    // the first write pushed after it.
    const char* why = !phy_init_done.read()           ? "before phy_init_done"
                      : wdf_.size() >= cfg_.wdf_depth ? "write-data FIFO full"
                                                      : nullptr;
    if (why) {
        ++stats_.refused_pushes;
        SC_REPORT_WARNING(msg_type, (std::string(name()) + ": write data: " + why).c_str());
        return false;
    }
    wdf_.emplace_back(w, now_clock());
    pushed_.notify(sc_core::SC_ZERO_TIME);
    return true;
}

bool mig::pop_read_data(mig_word& w) {
    if (rd_queue_.empty() || rd_queue_.front().ready_clock > now_clock()) return false;
    w = rd_queue_.front().word;
    rd_queue_.pop_front();
    ++stats_.ui_read_words;
    return true;
}

void mig::ui_thread() {
    const unsigned words = words_per_burst();
    const uint64_t burst_bytes = memory_.engine().burst_bytes();
    for (;;) {
        while (cmd_fifo_.empty() || (cmd_fifo_.front().write && wdf_.size() < words)) wait(pushed_);
        const ui_command c = cmd_fifo_.front();
        uint64_t arrival = c.push_clock;
        if (c.write) arrival = std::max(arrival, wdf_[words - 1].second);
        arrival = ready_clock(arrival + cfg_.cmd_latency);
        const auto r = memory_.engine().transfer(c.write, c.byte_addr, burst_bytes, arrival);
        ++stats_.ui_commands;
        if (c.write) {
            // Data moves when the command is taken; masked bytes keep their old value.
            for (unsigned i = 0; i < words; ++i) {
                const mig_word& w = wdf_[i].first;
                for (unsigned b = 0; b < 16; ++b)
                    if (!(w.mask >> b & 1)) memory_.store().write(c.byte_addr + 16 * i + b, &w.data[b], 1);
            }
            stats_.ui_write_words += words;
        } else {
            // Word i of the burst is on the bus i + 1 clocks after CAS latency.
            const uint64_t first_ready = r.done - words + 1 + cfg_.read_latency;
            for (unsigned i = 0; i < words; ++i) {
                pending_word p{first_ready + i, {}};
                memory_.store().read(c.byte_addr + 16 * i, p.word.data.data(), 16);
                const sc_core::sc_time at = memory_.time_of(p.ready_clock);
                rd_valid_.notify(at > sc_core::sc_time_stamp() ? at - sc_core::sc_time_stamp() : sc_core::SC_ZERO_TIME);
                rd_queue_.push_back(p);
            }
        }
        // The entry leaves the FIFO when its CAS issues: the next command is taken then.
        const sc_core::sc_time issue = memory_.time_of(r.last_cas);
        if (issue > sc_core::sc_time_stamp()) wait(issue - sc_core::sc_time_stamp());
        cmd_fifo_.pop_front();
        if (c.write) wdf_.erase(wdf_.begin(), wdf_.begin() + words);
        space_.notify(sc_core::SC_ZERO_TIME);
    }
}

}  // namespace hvp
