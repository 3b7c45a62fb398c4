// The board's 256 MB DDR2 SODIMM (Micron MT4HTF3264HY) as a TLM-2.0 target.
//
// 4 banks x 8192 rows x 1024 columns x 64 bits behind one socket at local offset 0.
// The backing store is reserved at once and filled lazily by the host, a row counting as
// allocated on its first write (a fresh model touches no host memory; unwritten bytes read
// as zero), and the timing is
// ddr2_engine's: one b_transport of many bursts is one engine call.
//
// On the board the MIG is the memory's only user and drives its clock; mig.h uses this
// model's store and engine directly (no TLM hop between them) and sets the clock. The
// socket here is for tests and for platforms without a controller model.
//
// Timing over the socket: the transfer's command reaches the memory at sc_time_stamp() +
// the incoming delay (temporal decoupling); the returned delay is the time until the last
// data beat of the transfer is on the bus. A paced_transfer extension (burst k offered no
// earlier than its ready time) is honoured, as by the MIG. DMI: one 8 KB row per grant, with the latency of
// a row hit (CL + BL/2 reading, WL + BL/2 writing); DMI accesses bypass the bank state.
#pragma once

#include "ddr2_engine.h"
#include "ddr2_grades.h"

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace hvp {

// Sparse byte store over the whole 256 MB, reserved as one anonymous mapping: the host
// supplies a page only when a row is first written, so a fresh model touches no host memory
// and unwritten bytes read as zero. The mapping asks for transparent huge pages, because
// a frame writes about 8 MB of rows: in 4 KB pages that is some 2,000 page faults, which
// cost more than the frame's simulation on a virtualised host (docs/benchmarks.md). Rows
// are tracked as written, one flag an 8 KB row, for reads and allocated_bytes().
class ddr2_store {
public:
    static constexpr uint64_t page_bytes = ddr2_geometry::row_bytes;
    ddr2_store();
    ~ddr2_store();
    ddr2_store(const ddr2_store&) = delete;
    ddr2_store& operator=(const ddr2_store&) = delete;

    uint64_t size() const { return ddr2_geometry::size_bytes; }
    uint64_t allocated_bytes() const { return allocated_ * page_bytes; }
    // The page holding `addr`, or nullptr when never written (reads then see zeros).
    const uint8_t* page(uint64_t addr) const {
        const uint64_t i = addr / page_bytes;
        return written_[i] ? base_ + i * page_bytes : nullptr;
    }
    uint8_t* page_for_write(uint64_t addr) {
        const uint64_t i = addr / page_bytes;
        if (!written_[i]) {
            written_[i] = 1;
            ++allocated_;
        }
        return base_ + i * page_bytes;
    }

    // Copies between the payload and the store; the range must be valid (checked before).
    void copy(tlm::tlm_generic_payload& tx, uint64_t local_addr);
    void read(uint64_t addr, void* dst, uint64_t len) const;
    void write(uint64_t addr, const void* src, uint64_t len);

private:
    uint8_t* base_;
    std::vector<uint8_t> written_;  // a flag an 8 KB row
    uint64_t allocated_ = 0;
};

// The engine clocks of a paced transfer (pacing_of, below), with what they were derived from
// kept so that a transaction with the same offsets reuses them.
struct pacing_buffer {
    std::vector<uint64_t> clocks;           // ceil((rem + offsets[k]) / tck): the engine's ready[]
    std::vector<sc_core::sc_time> offsets;  // paced_transfer::ready they came from
    uint64_t tck = 0, rem = 0;              // the clock and arrival time % tck they were made for
};

struct ddr2_config {
    const ddr2_grade* grade = nullptr;               // nullptr: default_ddr2_grade() (DDR2-400)
    sc_core::sc_time clock = sc_core::SC_ZERO_TIME;  // zero: the grade's own tCK
    unsigned burst_length = 4;                       // 4 (the paper's MIG) or 8
    ddr2_policy policy;
};

class ddr2 : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<ddr2> socket;

    explicit ddr2(sc_core::sc_module_name name, const ddr2_config& cfg = {});

    const ddr2_grade& grade() const { return *grade_; }
    sc_core::sc_time clock_period() const { return clock_; }
    // Re-derives the clock counts for another clock (the MIG generates the memory clock),
    // burst length and policy, with the refresh counter starting at `origin`. Bank state
    // and statistics start afresh.
    void configure(sc_core::sc_time clock, unsigned burst_length, const ddr2_policy& policy,
                   sc_core::sc_time origin = sc_core::SC_ZERO_TIME);

    ddr2_engine& engine() { return engine_; }
    const ddr2_engine& engine() const { return engine_; }
    const ddr2_stats& stats() const { return engine_.stats(); }
    void reset_stats() { engine_.reset_stats(); }
    ddr2_store& store() { return store_; }
    const ddr2_store& store() const { return store_; }

    // sc_time <-> memory clocks (a command waits for the next clock edge).
    uint64_t clock_at_or_after(const sc_core::sc_time& t) const;
    sc_core::sc_time time_of(uint64_t clock) const;

private:
    void b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay);
    unsigned int transport_dbg(tlm::tlm_generic_payload& tx);
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi);

    const ddr2_grade* grade_;
    sc_core::sc_time clock_;
    pacing_buffer ready_;  // pacing clocks of the transfer in progress
    ddr2_engine engine_;
    ddr2_store store_;
};

// The paced_transfer extension of `tx` (models/common/paced_transfer.h), if any, as engine
// pacing: granule k ready at clock_at_or_after(arrival_time + ready[k]) + extra_clocks, no
// earlier than min_clock. `buf` holds the clocks relative to the arrival's (the pacing's
// offset and at_least carry the rest); it is kept by the caller, and reused while a run of
// transactions carries the same offsets at the same phase of the clock.
ddr2_engine::pacing pacing_of(const tlm::tlm_generic_payload& tx, const ddr2& mem, const sc_core::sc_time& arrival_time,
                              uint64_t extra_clocks, uint64_t min_clock, pacing_buffer& buf);

// Grants one 8 KB page of `store` holding `addr` (allocating it), read/write, with the
// row-hit latencies of `clocks` at `clock`. Shared by the DDR2 and MIG sockets.
void grant_ddr2_page(ddr2_store& store, uint64_t addr, const ddr2_clocks& clocks, const sc_core::sc_time& clock,
                     tlm::tlm_dmi& dmi);

}  // namespace hvp
