// The pipelined Harris accelerator (SOGP, CM, NMS modules) with its feeding
// datapath: the part of the paper's controller (CMOD) that reads image rows from
// DDR2 into the feeding block RAMs, feeds the modules one column a clock, and
// writes the modules' 256-bit output data buffers back to DDR2.
//
// Ports: a register target (`socket`, from register_device), a memory initiator
// (`mem`, to the bus and the MIG), an interrupt line (`irq`), and the two
// coordinate BRs (`coord_br(i).port_b` for the bus). Register map:
// harris_accel_regs.h. DDR2 layout of an image: row_layout.h.
//
// The arithmetic is the core library's streaming stages; this model decides when
// each row moves, and charges each clock to the mechanism that spends it (see
// phase_stats). Rows move as single transactions; an output row is one paced write
// (paced_transfer.h) whose bursts become ready as the data buffer fills.
#pragma once

#include "accel_timing.h"
#include "block_ram.h"
#include "direct_data.h"
#include "harris/pipeline.h"
#include "hvp/hw/harris_accel_regs.h"
#include "payload.h"
#include "register_device.h"
#include "row_layout.h"
#include "row_scheduler.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace hvp {

class host_workers;  // host_workers.h

// Where the clocks of one phase on one image went. cycles = initial_fill + pixels
// + drain + fill_wait + mem_stall + final_writes (every clock is in exactly one bucket).
struct phase_stats {
    uint32_t phase = 0, image = 0;
    uint64_t cycles = 0;        // start to done
    uint64_t pixels = 0;        // a column entered the pipeline (width per computed row)
    uint64_t drain = 0;         // the pipeline emptied at the end of a row (depth per row)
    uint64_t initial_fill = 0;  // waiting for the first window of rows to reach the BRs
    uint64_t fill_wait = 0;     // a later row's feeding BR was not filled yet
    uint64_t mem_stall = 0;     // the output data buffer waited for the DDR2 port
    uint64_t final_writes = 0;  // after the last row: its last buffers and the zero border rows
    uint64_t rows = 0;          // rows that went through the pipeline
    uint64_t bytes_read = 0, bytes_written = 0, transactions = 0;
    uint64_t corners_found = 0, corners_stored = 0, corners_dropped = 0;
    uint64_t overflow = 0;  // values that did not fit their hardware width
    // Clocks the pipeline held valid data over clocks active (the paper's Table II).
    double occupancy() const { return cycles ? double(pixels) / double(cycles) : 0.0; }
};

class harris_accel : public register_device {
public:
    tlm_utils::simple_initiator_socket<harris_accel> mem;
    // irq (register_device's): CTRL.IRQ_EN and STATUS.DONE or ERROR

    harris_accel(sc_core::sc_module_name name, sc_core::sc_time clock_period, accel_arch arch = accel_arch::shared,
                 const accel_timing& timing = {});
    ~harris_accel() override;

    block_ram& coord_br(unsigned image) { return *coord_[image & 1]; }
    accel_arch arch() const { return arch_; }
    const accel_timing& timing() const { return timing_; }
    unsigned feeding_br_count() const { return unsigned(feeding_.size()); }
    unsigned block_ram_count() const;  // RAMB36 primitives: feeding + coordinate BRs

    // Host threads a shared phase's arithmetic may use (1: the simulation's own only).
    // Host-side only: bytes, corners, counts and clocks are the same for any number
    // (host_workers.h; the parts are bands of rows, harris_accel.cpp, precompute_parts).
    // `others_busy` (may be null): how many of the program's other threads are working, whose
    // cores the helpers then leave them (host_workers.h).
    void set_host_threads(unsigned threads, const std::atomic<int>* others_busy = nullptr);
    // Phases whose arithmetic was computed in bands on several threads (for tests).
    uint64_t banded_phases() const { return banded_phases_; }

    // Called when a phase finishes (in the model's thread, at the time it finishes).
    void on_phase_done(std::function<void(const phase_stats&)> fn) { phase_done_ = std::move(fn); }
    // Called when a phase starts (phase, image), before its first transfer.
    void on_phase_start(std::function<void(uint32_t, uint32_t)> fn) { phase_start_ = std::move(fn); }
    const phase_stats& last_stats() const { return last_; }
    // Bytes its memory port moved so far (every answered transfer, a phase cut short too).
    uint64_t bytes_moved() const { return bytes_moved_; }
    // Called with each row's clocks (row_scheduler.h's row_span, from the phase's start)
    // as the phase is scheduled, at its start. With --arch dedicated a row is a slot: the
    // raw row SOGP takes (4 .. height - 1), then height .. height + 4 as CM and NMS finish.
    void on_row(std::function<void(const row_span&)> fn) { row_done_ = std::move(fn); }

private:
    struct job {
        uint32_t phase, image, base, stride, width, height, threshold;
    };
    struct shared_phase;  // the rows and moves of a shared-architecture phase (harris_accel.cpp)
    struct workspace;     // the modules' stages and row buffers, kept from phase to phase
    // Part 0's is the phase's own (workspace_); parts 1.. of a phase split over host
    // threads have theirs.
    workspace& workspace_for(uint32_t width, uint32_t threshold, unsigned part = 0);
    void write_ctrl(uint32_t v);
    uint32_t check(const job& j) const;
    void thread();
    bool run_shared(const job& j, phase_stats& st);
    bool run_shared_phase(const job& j, phase_stats& st);
    bool run_dedicated(const job& j, phase_stats& st);
    // One timed DDR2 transfer issued `at` clocks after the phase started; returns the
    // clock at which it completes, or false on an error response. `in_place`: data is
    // the DDR2's own bytes (direct(), direct_data.h), timed but not copied.
    bool transfer(tlm::tlm_command cmd, uint64_t addr, uint8_t* data, uint32_t len, uint64_t at, uint64_t& done,
                  std::vector<sc_core::sc_time>* ready, phase_stats& st, bool in_place = false);
    // The DDR2's bytes [addr, addr + len) through DMI, or nullptr (then copy through a payload).
    uint8_t* direct(tlm::tlm_command cmd, uint64_t addr, uint32_t len) { return dmi_.find(mem, cmd, addr, len); }
    void invalidate_dmi(sc_dt::uint64 start, sc_dt::uint64 end) { dmi_.invalidate(start, end); }
    uint64_t to_clocks_ceil(const sc_core::sc_time& t) const;
    void store_corner(unsigned image, const harris::corner& c, phase_stats& st);
    void fail(uint32_t code, const std::string& why);

    accel_arch arch_;
    accel_timing timing_;
    std::vector<std::unique_ptr<block_ram>> feeding_;
    std::unique_ptr<block_ram> coord_[2];
    std::function<void(const phase_stats&)> phase_done_;
    std::function<void(uint32_t, uint32_t)> phase_start_;
    std::function<void(const row_span&)> row_done_;
    phase_stats last_;
    uint64_t bytes_moved_ = 0;
    // Simulated time at the phase's clock 0: a phase's transfers are timed from it, as the
    // MIG may hold a call back (time order) and simulated time then moves during the phase.
    sc_core::sc_time phase_t0_;
    // What CORNERS_* read: the last NMS (or PHASE_ALL) phase's counts, kept apart
    // from last_ so that a later SOGP or CM phase does not clear them.
    struct corner_counts {
        uint32_t found = 0, stored = 0, dropped = 0;
    } corners_;
    sc_core::sc_event start_ev_;
    job pending_{};
    dmi_cache dmi_;           // the DDR2 rows, read and written in place
    thread_payload payload_;  // every transfer of the thread's
    std::unique_ptr<workspace> workspace_;
    std::vector<std::unique_ptr<workspace>> part_workspaces_;  // [0] unused: part 0 works in workspace_
    std::unique_ptr<host_workers> workers_;                    // null: one thread
    uint64_t banded_phases_ = 0;

    // Registers (harris_accel_regs.h). CTRL.START is a strobe: write_ctrl() acts on it.
    reg32 ctrl_{*this,
                "CTRL",
                accel_regs::CTRL,
                0,
                reg_rules::rw().strobe(accel_regs::CTRL_START),
                nullptr,
                [this](uint32_t v) { write_ctrl(v); }};
    reg32 status_{*this, "STATUS", accel_regs::STATUS, 0,
                  reg_rules::rw()
                      .w1c(accel_regs::STATUS_DONE | accel_regs::STATUS_ERROR)
                      .hw(~(accel_regs::STATUS_DONE | accel_regs::STATUS_ERROR))};
    reg32 error_{*this, "ERROR_CODE", accel_regs::ERROR_CODE, 0, reg_rules::ro()};
    reg32 base_{*this, "IMAGE_BASE", accel_regs::IMAGE_BASE};
    reg32 stride_{*this, "ROW_STRIDE", accel_regs::ROW_STRIDE, layout::ddr2_row_bytes};
    reg32 width_{*this, "WIDTH", accel_regs::WIDTH, 640};
    reg32 height_{*this, "HEIGHT", accel_regs::HEIGHT, 480};
    reg32 threshold_{*this, "THRESHOLD", accel_regs::THRESHOLD, 1024};
    reg32 cycles_total_{*this, "CYCLES_TOTAL",  accel_regs::CYCLES_TOTAL,
                        0,     reg_rules::ro(), [this] { return uint32_t(last_.cycles); }};
    reg32 cycles_busy_{*this, "CYCLES_BUSY",   accel_regs::CYCLES_BUSY,
                       0,     reg_rules::ro(), [this] { return uint32_t(last_.pixels); }};
    reg32 cycles_fill_{*this, "CYCLES_FILL",   accel_regs::CYCLES_FILL,
                       0,     reg_rules::ro(), [this] { return uint32_t(last_.initial_fill + last_.fill_wait); }};
    reg32 cycles_mem_{*this, "CYCLES_MEM",    accel_regs::CYCLES_MEM,
                      0,     reg_rules::ro(), [this] { return uint32_t(last_.mem_stall); }};
    reg32 corners_found_{*this, "CORNERS_FOUND", accel_regs::CORNERS_FOUND,
                         0,     reg_rules::ro(), [this] { return corners_.found; }};
    reg32 corners_stored_{*this, "CORNERS_STORED", accel_regs::CORNERS_STORED,
                          0,     reg_rules::ro(),  [this] { return corners_.stored; }};
    reg32 corners_dropped_{*this, "CORNERS_DROPPED", accel_regs::CORNERS_DROPPED,
                           0,     reg_rules::ro(),   [this] { return corners_.dropped; }};
    reg32 id_{*this, "ID", accel_regs::ID, accel_regs::id_value, reg_rules::ro()};
    reg32 coord_capacity_{*this, "COORD_CAPACITY", accel_regs::COORD_CAPACITY, timing_.coord_capacity, reg_rules::ro()};
    reg32 config_{*this, "CONFIG", accel_regs::CONFIG,
                  arch_ == accel_arch::dedicated ? accel_regs::CONFIG_DEDICATED : 0u, reg_rules::ro()};
};

}  // namespace hvp
