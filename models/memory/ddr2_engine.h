// The DDR2 command scheduler as pure C++: banks, rows, refresh and turnarounds in
// integer clock arithmetic, no SystemC call per burst.
//
// A transfer of many bursts (a whole image row) is one call: the engine walks the
// bursts, issues for each the commands the Virtex-5 MIG would (precharge and activate
// on a row change, one CAS per burst, precharge-all + AUTO REFRESH when the tREFI
// counter falls due, the read/write turnarounds) and returns the clock at which the
// last data word is on the bus. Bank state, the last direction and the refresh counter
// persist between calls, so transfers see each other's cost. Both the DDR2 model's own
// socket and the MIG (fast path and FIFO interface) drive this one engine.
//
// Time is in memory clocks from the engine's origin. A transfer arriving while the
// previous one is still issuing waits (counted as "queue"); refreshes fall due at
// origin + k * tREFI whether or not anyone is transferring.
#pragma once

#include "ddr2_grades.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace hvp {

// Byte address -> bank / row / column (64-bit columns) of the 256 MB single-rank module.
// The column address (byte >> 3) splits as column [9:0], row [22:10], bank [24:23]:
// byte bits [2:0] in a column, [12:3] column, [25:13] row, [27:26] bank. A linear
// stream stays in one bank and changes row every 8 KB (1024 columns x 8 bytes).
struct ddr2_geometry {
    static constexpr unsigned banks = 4, rows = 8192, columns = 1024, column_bytes = 8;
    static constexpr uint64_t row_bytes = uint64_t(columns) * column_bytes;  // 8 KB
    static constexpr uint64_t size_bytes = row_bytes * rows * banks;         // 256 MB
    static unsigned column(uint64_t byte) { return static_cast<unsigned>((byte >> 3) & 0x3ff); }
    static unsigned row(uint64_t byte) { return static_cast<unsigned>((byte >> 13) & 0x1fff); }
    static unsigned bank(uint64_t byte) { return static_cast<unsigned>((byte >> 26) & 0x3); }
};

// Where a transfer's clocks went. Every clock of every transfer's span (arrival to last
// data) lands in exactly one bucket, so the buckets add up to the summed transfer times.
struct ddr2_clock_split {
    uint64_t data = 0;        // data bursts on the bus (BL/2 clocks each)
    uint64_t row = 0;         // waiting for precharge / activate (row misses, idle banks)
    uint64_t refresh = 0;     // waiting for precharge-all + AUTO REFRESH
    uint64_t turnaround = 0;  // read-to-write and write-to-read gaps
    uint64_t queue = 0;       // waiting for the previous transfer to finish issuing
    uint64_t pacing = 0;      // waiting for the initiator to offer a paced burst's data
    uint64_t latency = 0;     // CAS / write latency of the last burst (pipeline fill)
    uint64_t total() const { return data + row + refresh + turnaround + queue + pacing + latency; }
};

struct ddr2_stats {
    uint64_t reads = 0, writes = 0;              // transfers
    uint64_t bytes_read = 0, bytes_written = 0;  // bytes asked for
    uint64_t bursts = 0;                         // CAS commands
    uint64_t row_hits = 0;                       // bursts to the open row
    uint64_t row_misses = 0;                     // bursts that closed another row first
    uint64_t row_empty = 0;                      // bursts that opened an idle bank
    uint64_t activates = 0, precharges = 0, refreshes = 0;
    uint64_t busy_clocks = 0;  // clocks in which some transfer was in progress (union)
    ddr2_clock_split clocks;   // per mechanism, summed over transfers
    // Data clocks over busy clocks: 1.0 would be a bus that never pauses.
    double efficiency() const { return busy_clocks ? double(clocks.data) / double(busy_clocks) : 0.0; }
    void reset() { *this = ddr2_stats{}; }
    // Every counter by name, for reports.
    void for_each(const std::function<void(const char*, double)>& fn) const;
    // {"reads": 1, ..., "efficiency": 0.98}: one flat JSON object.
    nlohmann::ordered_json json() const;  // every counter of for_each, by name
    std::string to_json() const;          // json(), printed
};

// How the controller drives the memory (the Virtex-5 MIG's policy by default).
struct ddr2_policy {
    unsigned max_open_rows = 4;  // at most this many banks open; least recently used closed first
    bool refresh = true;         // run the tREFI counter
};

class ddr2_observer;

class ddr2_engine {
public:
    struct result {
        uint64_t first_cas = 0, last_cas = 0;  // clocks of the first and last CAS
        uint64_t done = 0;                     // clock at which the last data beat is on the bus
        uint64_t accepted = 0;                 // posted write: all data taken by the FIFO; else done
    };

    ddr2_engine(const ddr2_clocks& clocks, ddr2_policy policy = {}, uint64_t origin = 0);

    // Paced transfers: granule k (bytes [k * granule_bytes, (k + 1) * granule_bytes) of the
    // transfer's data) is offered no earlier than clock max(at_least, offset + ready[k]); a
    // burst waits for every granule it carries. Granules past the end of `ready` are ready
    // at once. (`offset` and `at_least` let a caller reuse one array of relative clocks.)
    struct pacing {
        const uint64_t* ready = nullptr;
        size_t count = 0;
        unsigned granule_bytes = 32;
        uint64_t offset = 0, at_least = 0;
    };

    // A read or write of `len` bytes at byte `addr` whose command reaches the controller at
    // clock `arrival`. Bursts are aligned: every 32-byte (BL4) block the range touches is one.
    //
    // `posted` (writes, with a write-data FIFO set): the data crosses a 128-bit user
    // interface one word a clock from `arrival` into a FIFO of set_write_fifo() words, a
    // word entering no earlier than the word `depth` before it left (at its burst's CAS);
    // a burst issues no earlier than the clock after its last word entered, and
    // result::accepted is the clock after the transfer's last word entered: when a posted
    // write is done for the initiator. The memory keeps working after that (free_at()).
    result transfer(bool write, uint64_t addr, uint64_t len, uint64_t arrival, const pacing& pace, bool posted = false);
    result transfer(bool write, uint64_t addr, uint64_t len, uint64_t arrival) {
        return transfer(write, addr, len, arrival, pacing());
    }
    // The MIG's write-data FIFO depth in 128-bit words for posted writes (0: none).
    void set_write_fifo(unsigned depth_words);
    // Paced bursts in an open row computed in a tight loop (default) or through the general
    // per-burst path; the two give the same clocks and statistics (tests compare them).
    void set_paced_runs(bool on) { paced_runs_ = on; }

    // Someone watching the commands and transfers (harris-vp --record, --trace); null (the
    // default) for none; the engine does not own it.
    void set_observer(ddr2_observer* o) { observer_ = o; }
    ddr2_observer* observer() const { return observer_; }

    const ddr2_clocks& clocks() const { return c_; }
    const ddr2_policy& policy() const { return policy_; }
    const ddr2_stats& stats() const { return stats_; }
    void reset_stats() { stats_.reset(); }
    uint64_t burst_bytes() const { return uint64_t(c_.bl) * ddr2_geometry::column_bytes; }
    // Clock at which the controller can issue the next CAS (the end of the last burst slot).
    uint64_t free_at() const { return free_at_; }
    uint64_t next_refresh() const { return next_refresh_; }
    // Runs the refreshes due at or before `clock` that no transfer has run yet: a refresh falls
    // due whether or not anyone transfers, and a run's totals (and an observer) should count
    // those of its idle end too. Changes nothing a later transfer would see differently.
    void settle(uint64_t clock) { refresh_until(clock); }
    bool row_open(unsigned bank, unsigned* row = nullptr) const;

private:
    struct bank_state {
        bool open = false;
        bool activated = false;  // ever activated (tRC applies)
        unsigned row = 0;
        uint64_t act = 0;           // clock of the last ACTIVATE
        uint64_t earliest_pre = 0;  // tRAS, tWR and tRTP folded in
        uint64_t earliest_act = 0;  // tRP after a precharge, tRFC after a refresh
        uint64_t last_use = 0;      // for least-recently-used closing
    };

    // Runs the refreshes due at or before `cursor`; returns the clock the controller is free.
    uint64_t refresh_until(uint64_t cursor);
    uint64_t activate_time(unsigned bank, uint64_t ready);
    uint64_t precharge(bank_state& b, uint64_t at);

    ddr2_clocks c_;
    ddr2_policy policy_;
    std::array<bank_state, ddr2_geometry::banks> banks_{};
    std::array<uint64_t, 4> recent_acts_{};  // ring of the last four ACTIVATEs (tFAW)
    unsigned act_count_ = 0;                 // ACTIVATEs so far (fills the ring)
    uint64_t last_act_ = 0;
    uint64_t last_cas_ = 0;
    bool any_cas_ = false, last_write_ = false;
    uint64_t free_at_ = 0, busy_until_ = 0, use_counter_ = 0;
    uint64_t next_refresh_;
    ddr2_stats stats_;
    // Posted writes: the write-data FIFO.
    static constexpr unsigned ui_word_bytes = 16;
    std::vector<uint64_t> wdf_exit_;  // ring: the clock each of the last depth words left
    uint64_t wdf_words_ = 0;          // words entered so far
    size_t wdf_slot_ = 0;             // wdf_words_ % depth: the ring slot of the next word
    uint64_t wdf_last_entry_ = 0;     // clock the last word entered
    bool paced_runs_ = true;
    ddr2_observer* observer_ = nullptr;
};

// What an observer of the engine is told, in memory clocks, as the engine decides it. It
// only watches: it may read the engine but must not change it (harris-vp's recording is one).
class ddr2_observer {
public:
    virtual void activate(unsigned bank, unsigned row, uint64_t clock) = 0;
    // One bank closed (`row` was open); a refresh's PRECHARGE ALL comes with refresh().
    virtual void precharge(unsigned bank, unsigned row, uint64_t clock) = 0;
    // `count` PRECHARGE ALL + AUTO REFRESH pairs, the first AUTO REFRESH at `clock`, the
    // others `interval` clocks apart (the refreshes of an idle gap come at once).
    virtual void refresh(uint64_t clock, uint64_t count, uint64_t interval) = 0;
    // A transfer is done; stats() already counts it.
    virtual void transfer(bool write, uint64_t addr, uint64_t len, uint64_t arrival, const ddr2_engine::result& r) = 0;

protected:
    ~ddr2_observer() = default;
};

}  // namespace hvp
