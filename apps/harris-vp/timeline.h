// harris-vp --timeline FILE.json: the run over simulated time as Chrome's trace-event
// JSON (its "JSON Object Format"), which ui.perfetto.dev and chrome://tracing open.
// One track per model and initiator: the firmware's steps on the controller's track,
// the accelerator's phases, the stereo matcher's runs, the CMOD's captures and its frame-buffer copies (two tracks:
// the pipelined firmware copies one frame while the next is captured), the display's presents, the
// interrupt lines as instants; counters for the DDR2's bandwidth and the accelerator's
// occupancy; a flow per frame from its capture through its phases to its present.
// docs/observability.md says how to read it.
//
// The timeline only watches: hooks and a method process that reads the interrupt
// lines, none of which waits or touches a model, so no figure of the run changes.
#pragma once

#include "hvp/hw/memory_map.h"
#include "run_observer.h"

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hvp {
class ml501_board;
struct phase_stats;
struct row_span;
struct stereo_stats;
}  // namespace hvp

namespace hvp::app {

// The board's interrupt lines by number (hvp/hw/memory_map.h's IRQ_*), as the VCD
// (--trace) and the timeline name them.
extern const char* const irq_line_names[board::IRQ_COUNT];

// Spawns a method, `name`, that calls `fn` whenever an interrupt line changes. It only
// reads the lines: it changes no other process's timing.
void watch_irq_lines(hvp::ml501_board& board, const char* name, std::function<void()> fn);

// Writes trace events to a file as they happen; the slices of a track are closed in
// the order they were opened, so that they nest.
class trace_event_writer {
public:
    // Throws std::runtime_error naming the file if it cannot be created.
    explicit trace_event_writer(const std::string& path);
    ~trace_event_writer();
    // `sort`: where the track is listed (default: by its number).
    void name_track(int tid, const std::string& name, int sort = -1);
    void begin(int tid, const std::string& name, uint64_t ps);
    // Closes the track's innermost open slice as a complete event ("X"), with `args`
    // (a JSON object's text, or empty).
    void end(int tid, uint64_t ps, const std::string& args = "");
    // A slice known whole (it need not be open): an accelerator row, told at its phase's start.
    void complete(int tid, const std::string& name, uint64_t ps, uint64_t dur_ps, const std::string& args = "");
    bool open(int tid) const;
    // When the track's innermost open slice began (it must have one).
    uint64_t open_since(int tid) const { return open_[size_t(tid)].back().ps; }
    void instant(int tid, const std::string& name, uint64_t ps);
    // `values`: a JSON object's text, {"read": 1.5, ...}.
    void counter(const std::string& name, uint64_t ps, const std::string& values);
    // ph: 's' starts flow `id`, 't' steps it, 'f' ends it, each bound to the slice of
    // track `tid` that encloses `ps`.
    void flow(char ph, uint64_t id, int tid, uint64_t ps);
    // Closes what is still open at `ps` and the JSON; returns the file's size in bytes.
    uint64_t finish(uint64_t ps);

private:
    struct open_slice {
        std::string name;
        uint64_t ps;
    };
    void event(const std::string& body);
    std::FILE* f_ = nullptr;
    bool first_ = true;
    std::vector<std::vector<open_slice>> open_;  // by track
};

// Hooks the writer to a board: the interrupt lines, and the firmware's steps and the
// accelerator's phases, which main passes on from the controller's and the
// accelerator's hooks.
class board_timeline final : public run_observer {
public:
    // `rows`: a track of the accelerator's rows too (--timeline-rows), a slice each.
    board_timeline(const std::string& path, hvp::ml501_board& board, bool rows = false);
    ~board_timeline() override;
    void step(const std::string& name, bool begin) override;
    void work_begins(const std::string& name, uint32_t frame) override;
    // Where the CMOD's and the display's slices end.
    void cmod_done(uint32_t done_bit) override;
    void present_done(uint32_t tag) override;
    void phase_started(uint32_t phase, uint32_t image) override;
    // A slice of the rows' track, when the timeline has one.
    void row_done(const hvp::row_span& row) override;
    bool wants_rows() const override;
    void phase_done(const hvp::phase_stats& st) override;
    // The stereo matcher's runs: a track of their own, named at the first.
    void stereo_started() override;
    void stereo_done(const hvp::stereo_stats& st) override;
    // Writes the end of the file; returns its size in bytes.
    uint64_t finish();

private:
    struct state;
    std::unique_ptr<state> s_;
};

}  // namespace hvp::app
