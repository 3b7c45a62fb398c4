// harris-vp --record FILE.db: the run as an SQLite database to query. It holds the
// run's facts (configuration, version, inputs, clocks), every timed transaction on the
// system bus, the DDR2 side of each (bursts, row hits and misses, queue and turnaround
// clocks) and its commands (activates and precharges with bank and row, refreshes),
// the firmware's steps, the accelerator's phases and rows as spans, the interrupt
// lines' edges, and counters over windows of `record.window_us`. docs/observability.md
// gives the schema and queries that read it.
//
// The recording only watches: observers of the bus and the DDR2 engine, the
// accelerator's and the controller's hooks (which main passes on) and a method that
// reads the interrupt lines; none waits or touches a model, so no figure changes.
// Rows are inserted through prepared statements, one SQL transaction a frame.
#pragma once

#include "bus.h"
#include "ddr2_engine.h"
#include "row_scheduler.h"
#include "run_observer.h"
#include "window_counters.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace hvp {
class ml501_board;
struct phase_stats;
struct stereo_stats;
}  // namespace hvp

namespace hvp::app {

class run_recording final : public run_observer, public hvp::bus_observer, public hvp::ddr2_observer {
public:
    struct run_facts {
        nlohmann::ordered_json config;      // report.json's "config": each parameter's value and origin
        nlohmann::ordered_json provenance;  // report.json's "provenance": version, git revision, inputs
        uint64_t frames_requested = 0;
    };
    // Creates the database at `path` (replacing a file there) and hooks the bus and
    // the interrupt lines; the DDR2 engine's observer is main's to set (ddr2_fanout.h).
    // Throws std::runtime_error naming the problem.
    run_recording(const std::string& path, hvp::ml501_board& board, uint64_t window_ps, const run_facts& facts);
    ~run_recording() override;

    // run_observer: the firmware's steps; the pipelined firmware's captures, copies and
    // presents, steps of their own with no parent; the accelerator's phases and every row;
    // the stereo matcher's runs, a row of stereo_runs each.
    void step(const std::string& name, bool begin) override;
    void work_begins(const std::string& name, uint32_t frame) override;
    void cmod_done(uint32_t done_bit) override;
    void present_done(uint32_t tag) override;
    void phase_started(uint32_t phase, uint32_t image) override;
    void row_done(const hvp::row_span& row) override;
    bool wants_rows() const override { return true; }
    void phase_done(const hvp::phase_stats& st) override;
    void stereo_started() override;
    void stereo_done(const hvp::stereo_stats& st) override;
    // A frame is done: its rows are committed (one SQL transaction a frame).
    void frame_done(uint64_t frame);
    // Closes what is open, writes the counters left, the run's end and the indexes;
    // returns the file's size in bytes. Returns 0 when the database could not be written
    // during the run (failure() says why); throws std::runtime_error if these last writes fail.
    uint64_t finish(uint64_t frames_done);
    // Why writing the database failed during the run (SQLite's message: a full disk, ...), or
    // empty: a failure stops the run where the recording next hands rows over.
    std::string failure() const;

    // hvp::bus_observer
    void transaction_begins(int initiator, const tlm::tlm_generic_payload& tx) override;
    void transaction_ends(int initiator, const hvp::bus::region* target, const tlm::tlm_generic_payload& tx,
                          const sc_core::sc_time& begin, const sc_core::sc_time& end) override;
    // hvp::ddr2_observer
    void activate(unsigned bank, unsigned row, uint64_t clock) override;
    void precharge(unsigned bank, unsigned row, uint64_t clock) override;
    void refresh(uint64_t clock, uint64_t count, uint64_t interval) override;
    void transfer(bool write, uint64_t addr, uint64_t len, uint64_t arrival,
                  const hvp::ddr2_engine::result& r) override;

private:
    struct state;
    std::unique_ptr<state> s_;
    std::string failure_;  // failure() once the database is closed
};

}  // namespace hvp::app
