// What the run's watchers (--timeline, --record, --trace) are told: the firmware's steps and
// the devices' work it starts, the accelerator's phases and rows, the stereo matcher's runs.
// main wires each model's and the controller's hook once and passes every event to each
// watcher in turn; a watcher overrides what it shows and leaves the rest as they are here.
// Like the models' hooks, a watcher only watches: it never waits or touches a model.
#pragma once

#include <cstdint>
#include <string>

namespace hvp {
struct phase_stats;
struct row_span;
struct stereo_stats;
}  // namespace hvp

namespace hvp::app {

class run_observer {
public:
    virtual ~run_observer() = default;
    // A firmware step begins or ends (the controller's step hook, fw::hal::step).
    virtual void step(const std::string& /*name*/, bool /*begin*/) {}
    // The pipelined firmware's captures, copies and presents (fw::hal::work_begins), which end
    // at the CMOD's done hook (its STATUS done bit) or the display's (the present's tag).
    virtual void work_begins(const std::string& /*name*/, uint32_t /*frame*/) {}
    virtual void cmod_done(uint32_t /*done_bit*/) {}
    virtual void present_done(uint32_t /*tag*/) {}
    virtual void phase_started(uint32_t /*phase*/, uint32_t /*image*/) {}
    // One of the phase's rows: sent only while some watcher wants_rows(), since a frame has
    // thousands.
    virtual void row_done(const hvp::row_span& /*row*/) {}
    virtual bool wants_rows() const { return false; }
    virtual void phase_done(const hvp::phase_stats& /*st*/) {}
    virtual void stereo_started() {}
    virtual void stereo_done(const hvp::stereo_stats& /*st*/) {}

protected:
    run_observer() = default;
    run_observer(const run_observer&) = default;
    run_observer& operator=(const run_observer&) = default;
};

}  // namespace hvp::app
