// The stereo-matching accelerator of the paper's future work (issue 14). After both
// NMS phases it reads the left (and, for relaxation, the right) corners from the
// Harris accelerator's coordinate BRs, reads the rows of both raw images its corners
// need from DDR2 (through the bus and the MIG) into band BRs, matches them with the
// core's fixed-point matcher (harris/stereo.h: bit for bit what stereo-ref computes)
// and writes the matches to its result BR, which the firmware reads over the bus.
//
// Ports: a register target (`socket`), a memory initiator (`mem`), an interrupt line
// (`irq`), the result BR (`result_br().port_b` for the bus); the coordinate BRs are
// read through attach_coordinate_brs() (the BRs' second port, one entry a clock).
// Register map: stereo_matcher_regs.h. Timing: stereo_timing.h, and run()'s comments.
#pragma once

#include "block_ram.h"
#include "harris/stereo.h"
#include "hvp/hw/stereo_matcher_regs.h"
#include "register_device.h"
#include "stereo_timing.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <functional>
#include <memory>
#include <vector>

namespace hvp {

// Where the clocks of one run went, and what it did.
// cycles = busy + fill + drain + coord_reads + scan + accept + mem_wait (every clock in one bucket).
struct stereo_stats {
    bool relaxation = false;
    uint64_t cycles = 0;       // start to done
    uint64_t busy = 0;         // a cost (or a support term, a division) entered the pipeline
    uint64_t fill = 0;         // a search scan filling the window's first columns
    uint64_t drain = 0;        // the cost or update pipeline emptied (each scan, corner or sweep)
    uint64_t coord_reads = 0;  // clocks reading left corners from the coordinate BR (and the results)
    uint64_t scan = 0;         // relaxation: right corners read from their BR and tested as candidates
    uint64_t accept = 0;       // relaxation: each left corner's best label tested after the sweeps
    uint64_t mem_wait = 0;     // waiting for image rows from DDR2
    uint64_t rows_read = 0, bytes_read = 0, transactions = 0;
    uint64_t left_corners = 0, right_corners = 0;
    uint64_t matches_found = 0, matches_stored = 0, matches_dropped = 0;
    stereo::work_counts work;
    // Clocks the pipeline took an input over clocks active.
    double occupancy() const { return cycles ? double(busy) / double(cycles) : 0.0; }
};

class stereo_matcher : public register_device {
public:
    tlm_utils::simple_initiator_socket<stereo_matcher> mem;

    stereo_matcher(sc_core::sc_module_name name, sc_core::sc_time clock_period, const stereo_timing& timing = {});

    void attach_coordinate_brs(const block_ram& left, const block_ram& right) {
        coord_[0] = &left;
        coord_[1] = &right;
    }
    block_ram& result_br() { return *result_; }
    const stereo_timing& timing() const { return timing_; }

    void on_run_start(std::function<void()> fn) { run_start_ = std::move(fn); }
    void on_run_done(std::function<void(const stereo_stats&)> fn) { run_done_ = std::move(fn); }
    const stereo_stats& last_stats() const { return last_; }
    // Bytes it read from memory so far (every answered read, a run cut short too).
    uint64_t bytes_read() const { return bytes_read_; }

private:
    struct job {
        stereo::params p;
        uint32_t left_base, right_base, stride, width, height, left_count, right_count, limit;
        // The corner lists as the coordinate BRs held them at START, checked there (the
        // right one only for relaxation, which reads it).
        std::vector<harris::corner> left, right;
    };
    void write_ctrl(uint32_t v);
    uint32_t check(job& j) const;  // also reads the corner lists into j
    void thread();
    bool run(const job& j, stereo_stats& st);
    bool read_row(const job& j, unsigned image, uint32_t row, uint64_t at, uint64_t& done, harris::image555& img,
                  stereo_stats& st);
    std::vector<harris::corner> corners_of(unsigned image, uint32_t count) const;
    void fail(uint32_t code, const std::string& why);

    stereo_timing timing_;
    const block_ram* coord_[2] = {nullptr, nullptr};
    std::unique_ptr<block_ram> result_;
    std::function<void()> run_start_;
    sc_core::sc_time run_t0_;  // the run's clock 0: its transfers are timed from it
    std::function<void(const stereo_stats&)> run_done_;
    stereo_stats last_;
    uint64_t bytes_read_ = 0;
    sc_core::sc_event start_ev_;
    job pending_{};

    reg32 ctrl_{*this,
                "CTRL",
                stereo_regs::CTRL,
                stereo_regs::CTRL_SUBPIXEL,
                reg_rules::rw().strobe(stereo_regs::CTRL_START),
                nullptr,
                [this](uint32_t v) { write_ctrl(v); }};
    reg32 status_{*this, "STATUS", stereo_regs::STATUS, 0,
                  reg_rules::rw()
                      .w1c(stereo_regs::STATUS_DONE | stereo_regs::STATUS_ERROR)
                      .hw(~(stereo_regs::STATUS_DONE | stereo_regs::STATUS_ERROR))};
    reg32 error_{*this, "ERROR_CODE", stereo_regs::ERROR_CODE, 0, reg_rules::ro()};
    reg32 left_base_{*this, "LEFT_BASE", stereo_regs::LEFT_BASE};
    reg32 right_base_{*this, "RIGHT_BASE", stereo_regs::RIGHT_BASE};
    reg32 stride_{*this, "ROW_STRIDE", stereo_regs::ROW_STRIDE, 8192};
    reg32 width_{*this, "WIDTH", stereo_regs::WIDTH, 640};
    reg32 height_{*this, "HEIGHT", stereo_regs::HEIGHT, 480};
    reg32 left_count_{*this, "LEFT_COUNT", stereo_regs::LEFT_COUNT};
    reg32 right_count_{*this, "RIGHT_COUNT", stereo_regs::RIGHT_COUNT};
    reg32 window_{*this, "WINDOW", stereo_regs::WINDOW, 5};
    reg32 disparity_{*this, "DISPARITY", stereo_regs::DISPARITY, stereo_regs::disparity_field(0, 112)};
    reg32 search_{*this, "SEARCH", stereo_regs::SEARCH, stereo_regs::search_field(210, 1)};
    reg32 relax_a_{*this, "RELAX_A", stereo_regs::RELAX_A, stereo_regs::relax_a_field(1, 8, 6, 1)};
    reg32 relax_b_{*this, "RELAX_B", stereo_regs::RELAX_B, stereo_regs::relax_b_field(10, 15, 5, 48)};
    reg32 accept_{*this, "ACCEPT_Q15", stereo_regs::ACCEPT_Q15, 22938};
    reg32 limit_{*this, "RESULT_LIMIT", stereo_regs::RESULT_LIMIT, 0};  // reset: the capacity (constructor)
    reg32 found_{*this, "MATCHES_FOUND", stereo_regs::MATCHES_FOUND,
                 0,     reg_rules::ro(), [this] { return uint32_t(last_.matches_found); }};
    reg32 stored_{*this, "MATCHES_STORED", stereo_regs::MATCHES_STORED,
                  0,     reg_rules::ro(),  [this] { return uint32_t(last_.matches_stored); }};
    reg32 dropped_{*this, "MATCHES_DROPPED", stereo_regs::MATCHES_DROPPED,
                   0,     reg_rules::ro(),   [this] { return uint32_t(last_.matches_dropped); }};
    reg32 cycles_total_{*this, "CYCLES_TOTAL",  stereo_regs::CYCLES_TOTAL,
                        0,     reg_rules::ro(), [this] { return uint32_t(last_.cycles); }};
    reg32 cycles_busy_{*this, "CYCLES_BUSY",   stereo_regs::CYCLES_BUSY,
                       0,     reg_rules::ro(), [this] { return uint32_t(last_.busy); }};
    reg32 cycles_mem_{*this, "CYCLES_MEM",    stereo_regs::CYCLES_MEM,
                      0,     reg_rules::ro(), [this] { return uint32_t(last_.mem_wait); }};
    reg32 capacity_{*this, "RESULT_CAPACITY", stereo_regs::RESULT_CAPACITY, 0, reg_rules::ro()};
    reg32 id_{*this, "ID", stereo_regs::ID, stereo_regs::id_value, reg_rules::ro()};
};

}  // namespace hvp
