// The Xilinx Virtex-5 MIG DDR2 controller in front of the DDR2 model.
//
// Two ways in, one timing engine (the DDR2's ddr2_engine, so both see the same bank
// state, refresh counter and statistics):
//
//  - `socket`, the fast loosely-timed path the platform uses: one b_transport moves a
//    whole image row (or a 32-byte BL4 burst) at byte offsets 0..256 MB. The command
//    reaches the MIG at sc_time_stamp() + the incoming delay (+ cmd_latency); if the
//    previous transfer is still issuing it waits (statistics: queue); refresh falls due
//    from absolute time; the returned delay runs to the last data word delivered (read,
//    + read_latency) or accepted by the write-data FIFO (write, posted: the data crosses
//    the UI one 128-bit word a clock and waits when the FIFO is full; with posted_writes
//    off, until the memory has taken it). The memory works on after a posted write:
//    the next transfer may find the controller busy. Before phy_init_done a command
//    waits for it. A paced_transfer extension (models/common/paced_transfer.h) holds
//    burst k back until its ready time: an output buffer's row written as one call.
//  - The user interface (UI) the paper's controller sees, for tests and for an accurate
//    mode: an address/command FIFO (app_af: command 000 write, 001 read, address in
//    64-bit columns), a write-data FIFO of 128-bit words with 16-bit byte masks (app_wdf,
//    mask bit 1 = byte not written, as in the MIG), almost-full flags, a read-data path
//    with a valid event. A thread issues each command through the same engine when it
//    reaches the FIFO's head; a command leaves the FIFO when its CAS issues, so a user
//    pushing faster than the memory serves sees the FIFOs fill. Pushing into a full FIFO
//    refuses the entry with a warning (the hardware would lose it).
// Given the same commands at the same times, the two paths return the same data times:
// the fast path runs the row's bursts back to back, the FIFO path issues each burst when
// the previous burst's slot ends, which is the same schedule.
//
// Clocks: the MIG drives the memory clock. controller_clock is the user side's clock
// (the paper's 100 MHz system clock) and clock_ratio the memory clocks per controller
// clock: the memory runs at controller clock x ratio and the grade's timings are clocks of
// that clock; the user side moves 128 x ratio bits a controller clock (one 128-bit word a
// memory clock, twice the 64-bit memory width: DDR); commands are taken and results
// delivered at controller clock edges. Ratio 1 (default) is the paper: DDR2 at 100 MHz,
// 128 bits a clock. Ratio 2 is the ML501 reference build's 200 MHz DDR2-400; 4 runs
// DDR2-800 at its 400 MHz. docs/memory.md gives each knob's effect.
//
// Time order: a fast-path call whose access lies more than sync_quantum ahead of its
// caller's simulated time waits inside b_transport (when other processes are due first)
// until it is that close, so that other initiators' earlier accesses are served before it;
// the returned delay then counts from the later time. Initiators must take completion as
// sc_time_stamp() + delay after the call.
#pragma once

#include "ddr2.h"
#include "time_order_horizon.h"

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <array>
#include <cstdint>
#include <deque>
#include <string>

namespace hvp {

struct mig_config {
    sc_core::sc_time controller_clock{10, sc_core::SC_NS};  // the paper's 100 MHz
    unsigned clock_ratio = 1;                               // memory clocks per controller clock
    unsigned burst_length = 4;
    sc_core::sc_time init_delay{200, sc_core::SC_US};  // calibration until phy_init_done
    unsigned cmd_fifo_depth = 16;                      // app_af entries
    unsigned wdf_depth = 64;                           // app_wdf 128-bit words
    unsigned almost_full_margin = 4;                   // afull when this few entries are free
    unsigned cmd_latency = 0;                          // memory clocks from UI to the controller
    unsigned read_latency = 0;                         // memory clocks from the bus to rd_data_valid
    bool posted_writes = true;                         // fast-path writes return once the FIFO has the data
    // Time order across initiators (fast path): an access arriving more than this far
    // ahead of the caller's simulated time waits inside b_transport until it is this close,
    // so that the other initiators' earlier accesses are served first. Zero: call order.
    // docs/memory.md, "Serving in simulated-time order", gives the choice and its error bound.
    sc_core::sc_time sync_quantum{1, sc_core::SC_US};
    ddr2_policy policy;  // up to 4 open rows (LRU), refresh on
};

// 128-bit user word and its mask.
struct mig_word {
    std::array<uint8_t, 16> data{};
    uint16_t mask = 0;  // bit i set: byte i is not written
};

struct mig_stats {
    uint64_t transfers = 0;    // b_transport calls served
    uint64_t ui_commands = 0;  // commands through the FIFOs
    uint64_t ui_write_words = 0, ui_read_words = 0;
    uint64_t refused_pushes = 0;    // pushes into a full FIFO
    uint64_t init_wait_clocks = 0;  // memory clocks commands waited for phy_init_done
    uint64_t syncs = 0;             // fast-path calls held back to keep time order (sync_quantum)
    void reset() { *this = mig_stats{}; }
    nlohmann::ordered_json json() const;
    std::string to_json() const;  // json(), printed
};

class mig : public sc_core::sc_module {
public:
    enum command : uint8_t { cmd_write = 0b000, cmd_read = 0b001 };

    tlm_utils::simple_target_socket<mig> socket;
    // Wired to the DDR2's socket by the constructor (the MIG is its only user). The fast
    // path and the FIFOs call the DDR2's engine and store directly, no TLM hop; debug
    // access (transport_dbg) goes through this port to the DDR2's socket.
    tlm_utils::simple_initiator_socket<mig> memory_port;
    sc_core::sc_signal<bool> phy_init_done{"phy_init_done"};

    mig(sc_core::sc_module_name name, ddr2& memory, const mig_config& cfg = {});
    SC_HAS_PROCESS(mig);

    const mig_config& config() const { return cfg_; }
    sc_core::sc_time memory_clock() const { return memory_.clock_period(); }
    ddr2& memory() { return memory_; }
    const ddr2_engine& engine() const { return memory_.engine(); }

    // Statistics: the memory's (shared by both paths) and the MIG's own.
    const ddr2_stats& memory_stats() const { return memory_.stats(); }
    const mig_stats& stats() const { return stats_; }
    void reset_stats() {
        stats_.reset();
        memory_.reset_stats();
    }
    // {"mig": {...}, "ddr2": {...}, "memory_clock_ps": N, "controller_clock_ps": N}
    std::string stats_json() const;

    // DMI on or off; turning it off revokes every pointer granted (e.g. for accurate runs).
    void set_dmi_enabled(bool on);

    // The FIFO-level user interface.
    bool app_af_afull() const;
    bool app_wdf_afull() const;
    size_t cmd_fifo_level() const { return cmd_fifo_.size(); }
    size_t wdf_level() const { return wdf_.size(); }
    // False (and a warning) when full, before phy_init_done, or for a bad command/address.
    // `column_address`: byte address / 8, aligned to the burst (multiple of BL).
    bool push_command(uint8_t cmd, uint64_t column_address);
    bool push_write_data(const mig_word& w);
    // A read word whose time has come, in command order; false when none yet.
    bool pop_read_data(mig_word& w);
    size_t read_words_pending() const { return rd_queue_.size(); }
    // Fires whenever a read word becomes valid.
    const sc_core::sc_event& read_data_event() const { return rd_valid_.default_event(); }
    // Fires when a FIFO entry frees.
    const sc_core::sc_event& space_event() const { return space_; }

private:
    struct ui_command {
        bool write;
        uint64_t byte_addr;
        uint64_t push_clock;
    };
    struct pending_word {
        uint64_t ready_clock;
        mig_word word;
    };

    void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
    unsigned int transport_dbg(tlm::tlm_generic_payload& tx);
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi);
    void init_thread();
    void ui_thread();
    uint64_t now_clock() const { return memory_.clock_at_or_after(sc_core::sc_time_stamp()); }
    uint64_t ready_clock(uint64_t arrival);  // arrival held back until phy_init_done
    // Holds the calling thread until its access is at most sync_quantum ahead (delay adjusted).
    void keep_time_order(sc_core::sc_time& delay);
    // The initiator says (time_order_horizon.h) that nothing else is due before the access
    // would be let go: keep_time_order() would serve it at once.
    bool initiator_knows_order(const tlm::tlm_generic_payload& tx, const sc_core::sc_time& delay) const;
    // `t` rounded up to the next user-side (controller) clock edge: what the user sees.
    sc_core::sc_time at_ui_edge(const sc_core::sc_time& t) const;
    unsigned words_per_burst() const { return cfg_.burst_length / 2; }

    mig_config cfg_;
    ddr2& memory_;
    uint64_t init_clock_;
    bool dmi_enabled_ = true;
    std::deque<ui_command> cmd_fifo_;
    std::deque<std::pair<mig_word, uint64_t>> wdf_;  // word and the clock it was pushed
    std::deque<pending_word> rd_queue_;
    sc_core::sc_event_queue rd_valid_{"rd_valid"};
    sc_core::sc_event pushed_, space_;
    mig_stats stats_;
    pacing_buffer ready_;  // pacing clocks of the transfer in progress
};

}  // namespace hvp
