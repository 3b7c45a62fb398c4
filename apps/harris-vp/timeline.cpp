#include "timeline.h"

#include "hvp/hw/cmod_regs.h"
#include "ml501_board.h"
#include "row_scheduler.h"

#include <nlohmann/json.hpp>
#include <systemc>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hvp::app {

const char* const irq_line_names[board::IRQ_COUNT] = {"irq_accel",        "irq_cmod",      "irq_camera_left",
                                                      "irq_camera_right", "irq_sccb_left", "irq_sccb_right",
                                                      "irq_i2c_dvi",      "irq_display",   "irq_stereo"};

namespace {

// Simulated time in picoseconds as microseconds with six decimals: exact, so that a
// slice's duration is a whole number of clocks when read back.
std::string micros(uint64_t ps) {
    char b[32];
    std::snprintf(b, sizeof b, "%llu.%06llu", (unsigned long long)(ps / 1000000), (unsigned long long)(ps % 1000000));
    return b;
}

std::string quoted(const std::string& s) {
    return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

trace_event_writer::trace_event_writer(const std::string& path) : f_(std::fopen(path.c_str(), "w")) {
    if (!f_) throw std::runtime_error(path + ": cannot be created (" + std::strerror(errno) + ")");
    std::fputs("{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n", f_);
    event(R"("ph":"M","pid":1,"name":"process_name","args":{"name":"ml501 board, simulated time"})");
}

trace_event_writer::~trace_event_writer() {
    if (f_) std::fclose(f_);
}

void trace_event_writer::event(const std::string& body) {
    std::fputs(first_ ? "{" : ",\n{", f_);
    std::fputs(body.c_str(), f_);
    std::fputc('}', f_);
    first_ = false;
}

void trace_event_writer::name_track(int tid, const std::string& name, int sort) {
    const std::string t = std::to_string(tid);
    event(R"("ph":"M","pid":1,"tid":)" + t + R"(,"name":"thread_name","args":{"name":)" + quoted(name) + "}");
    event(R"("ph":"M","pid":1,"tid":)" + t + R"(,"name":"thread_sort_index","args":{"sort_index":)" +
          std::to_string(sort < 0 ? tid : sort) + "}");
}

void trace_event_writer::begin(int tid, const std::string& name, uint64_t ps) {
    if (open_.size() <= size_t(tid)) open_.resize(tid + 1);
    open_[tid].push_back({name, ps});
}

bool trace_event_writer::open(int tid) const { return size_t(tid) < open_.size() && !open_[tid].empty(); }

void trace_event_writer::end(int tid, uint64_t ps, const std::string& args) {
    if (!open(tid)) return;
    const open_slice s = open_[tid].back();
    open_[tid].pop_back();
    complete(tid, s.name, s.ps, ps - s.ps, args);
}

void trace_event_writer::complete(int tid, const std::string& name, uint64_t ps, uint64_t dur_ps,
                                  const std::string& args) {
    event(R"("ph":"X","pid":1,"tid":)" + std::to_string(tid) + ",\"ts\":" + micros(ps) + ",\"dur\":" + micros(dur_ps) +
          ",\"name\":" + quoted(name) + (args.empty() ? "" : ",\"args\":" + args));
}

void trace_event_writer::instant(int tid, const std::string& name, uint64_t ps) {
    event(R"("ph":"i","s":"t","pid":1,"tid":)" + std::to_string(tid) + ",\"ts\":" + micros(ps) +
          ",\"name\":" + quoted(name));
}

void trace_event_writer::counter(const std::string& name, uint64_t ps, const std::string& values) {
    event(R"("ph":"C","pid":1,"ts":)" + micros(ps) + ",\"name\":" + quoted(name) + ",\"args\":" + values);
}

void trace_event_writer::flow(char ph, uint64_t id, int tid, uint64_t ps) {
    event("\"ph\":\"" + std::string(1, ph) + "\",\"pid\":1,\"tid\":" + std::to_string(tid) + ",\"ts\":" + micros(ps) +
          ",\"id\":" + std::to_string(id) + ",\"cat\":\"frame\",\"name\":\"frame " + std::to_string(id - 1) + "\"" +
          (ph == 'f' ? ",\"bp\":\"e\"" : ""));
}

uint64_t trace_event_writer::finish(uint64_t ps) {
    for (size_t tid = 0; tid < open_.size(); ++tid)
        while (open(int(tid))) end(int(tid), ps);
    std::fputs("\n]}\n", f_);
    std::fflush(f_);
    const long size = std::ftell(f_);
    const bool failed = std::ferror(f_) != 0;
    std::fclose(f_);
    f_ = nullptr;
    if (failed) throw std::runtime_error(std::string("writing failed (") + std::strerror(errno) + ")");
    return uint64_t(size);
}

namespace {

enum track : int { firmware = 1, accelerator, cmod, display, interrupts, accelerator_rows, cmod_copies, stereo };

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

struct board_timeline::state {
    trace_event_writer w;
    hvp::ml501_board& board;
    int64_t frame = -1;  // the frame the firmware is in
    // The DDR2 bandwidth counter: bytes since the last boundary (a step's or a phase's).
    uint64_t window_ps = 0, window_read = 0, window_written = 0;
    bool irq_high[hvp::board::IRQ_COUNT] = {};
    const bool rows;
    bool stereo_named = false;
    uint64_t phase_begin = 0, clock_ps;
    std::string phase;           // "SOGP left", for the rows' names
    int64_t capture_frame = -1;  // the frame of the capture in progress, for its flow's start

    state(const std::string& path, hvp::ml501_board& b, bool with_rows)
        : w(path), board(b), rows(with_rows), clock_ps(uint64_t(b.clock_period().to_seconds() * 1e12 + 0.5)) {}

    static uint64_t now() { return uint64_t(sc_core::sc_time_stamp().to_seconds() * 1e12 + 0.5); }

    // The mean read and write bandwidth since the last boundary, as a counter value
    // that holds from that boundary on.
    void sample_ddr2(uint64_t t, bool last = false) {
        if (t <= window_ps && !last) return;
        const auto& st = board.memory.stats();
        if (t > window_ps) {
            const double per_ps_to_mb_s = 1e6 / double(t - window_ps);
            nlohmann::json v = {{"read", double(st.bytes_read - window_read) * per_ps_to_mb_s},
                                {"write", double(st.bytes_written - window_written) * per_ps_to_mb_s}};
            w.counter("DDR2 MB/s", window_ps, v.dump());
        }
        if (last) w.counter("DDR2 MB/s", t, R"({"read":0,"write":0})");
        window_ps = t;
        window_read = st.bytes_read;
        window_written = st.bytes_written;
    }

    void step(const std::string& name, bool begin) {
        const uint64_t t = now();
        sample_ddr2(t);
        if (begin) {
            if (starts_with(name, "frame ")) frame = std::stoll(name.substr(6));
            w.begin(firmware, name, t);
            if (frame >= 0) work_begins(name, uint32_t(frame), t);
            return;
        }
        w.end(firmware, t);
    }

    // The CMOD and the display work from the firmware's command to their done hooks: the
    // sequential firmware's steps of those names, the pipelined firmware's work_begins.
    void work_begins(const std::string& name, uint32_t f, uint64_t t) {
        if (name == "capture") {
            capture_frame = f;
            w.begin(cmod, "capture frame " + std::to_string(f), t);
        } else if (starts_with(name, "blit ")) {
            w.begin(cmod_copies, name + " frame " + std::to_string(f), t);
        } else if (starts_with(name, "present ")) {
            w.begin(display, name + " frame " + std::to_string(f), t);
        }
    }

    // A frame's flow point inside the innermost open slice of `tid`, which ends at `t`.
    void flow_point(char ph, int tid, uint64_t t) { flow_point(ph, tid, t, frame); }
    void flow_point(char ph, int tid, uint64_t t, int64_t of_frame);

    void irq_changed() {
        const uint64_t t = now();
        for (unsigned i = 0; i < hvp::board::IRQ_COUNT; ++i) {
            const bool high = board.irq_lines[i]->read();
            if (high && !irq_high[i]) w.instant(interrupts, irq_line_names[i], t);
            irq_high[i] = high;
        }
    }
};

// Midway through the slice, so that the flow binds to it and to none of its neighbours.
void board_timeline::state::flow_point(char ph, int tid, uint64_t t, int64_t of_frame) {
    if (of_frame < 0 || !w.open(tid)) return;
    const uint64_t since = w.open_since(tid);
    w.flow(ph, uint64_t(of_frame) + 1, tid, since + (t - since) / 2);
}

board_timeline::board_timeline(const std::string& path, hvp::ml501_board& board, bool rows)
    : s_(std::make_unique<state>(path, board, rows)) {
    s_->w.name_track(firmware, "controller: firmware steps");
    s_->w.name_track(accelerator, "Harris accelerator: phases");
    s_->w.name_track(cmod, "CMOD: captures");
    s_->w.name_track(cmod_copies, "CMOD: frame-buffer copies", cmod);
    s_->w.name_track(display, "display: presents");
    s_->w.name_track(interrupts, "interrupt lines");
    if (rows) s_->w.name_track(accelerator_rows, "Harris accelerator: rows");
    watch_irq_lines(board, "timeline_irq_watch", [st = s_.get()] { st->irq_changed(); });
}

void watch_irq_lines(hvp::ml501_board& board, const char* name, std::function<void()> fn) {
    sc_core::sc_spawn_options opts;
    opts.spawn_method();
    opts.dont_initialize();
    for (unsigned i = 0; i < hvp::board::IRQ_COUNT; ++i)
        opts.set_sensitivity(&board.irq_lines[i]->value_changed_event());
    sc_core::sc_spawn(std::move(fn), name, &opts);
}

board_timeline::~board_timeline() = default;

void board_timeline::step(const std::string& name, bool begin) { s_->step(name, begin); }

void board_timeline::work_begins(const std::string& name, uint32_t frame) {
    const uint64_t t = state::now();
    s_->sample_ddr2(t);
    s_->work_begins(name, frame, t);
}

// A frame's flow starts in its capture and ends in the present of its right image.
void board_timeline::cmod_done(uint32_t done_bit) {
    const uint64_t t = state::now();
    const int tid = done_bit == hvp::cmod_regs::STATUS_DONE_CAPTURE ? cmod : cmod_copies;
    if (tid == cmod) s_->flow_point('s', cmod, t, s_->capture_frame);
    s_->w.end(tid, t);
}

void board_timeline::present_done(uint32_t tag) {
    const uint64_t t = state::now();
    if (tag % 2 == 1) s_->flow_point('f', display, t, int64_t(tag / 2));
    s_->w.end(display, t);
}

void board_timeline::phase_started(uint32_t phase, uint32_t image) {
    static const char* const phase_name[4] = {"SOGP", "CM", "NMS", "SOGP+CM+NMS"};
    const uint64_t t = state::now();
    s_->sample_ddr2(t);
    s_->phase = std::string(phase_name[phase & 3]) + (image ? " right" : " left");
    s_->phase_begin = t;
    s_->w.begin(accelerator, s_->phase, t);
}

bool board_timeline::wants_rows() const { return s_->rows; }

void board_timeline::row_done(const hvp::row_span& r) {
    if (!s_->rows) return;
    const nlohmann::json args = {
        {"row", r.row}, {"fill_wait", r.fill_wait}, {"compute", r.compute}, {"drain", r.drain}, {"stall", r.stall}};
    const uint64_t c = s_->clock_ps;
    s_->w.complete(accelerator_rows, s_->phase + " row " + std::to_string(r.row), s_->phase_begin + r.begin * c,
                   (r.end() - r.begin) * c, args.dump());
}

void board_timeline::phase_done(const hvp::phase_stats& st) {
    const uint64_t t = state::now();
    s_->sample_ddr2(t);
    if (!s_->w.open(accelerator)) return;
    const uint64_t since = s_->w.open_since(accelerator);
    s_->flow_point('t', accelerator, t);
    nlohmann::json occ = {{"percent", 100.0 * st.occupancy()}};
    s_->w.counter("accelerator occupancy", since, occ.dump());
    s_->w.counter("accelerator occupancy", t, R"({"percent":0})");
    const nlohmann::json args = {{"frame", s_->frame},
                                 {"clocks", st.cycles},
                                 {"rows", st.rows},
                                 {"occupancy", st.occupancy()},
                                 {"pipeline_drain", st.drain},
                                 {"initial_fill", st.initial_fill},
                                 {"br_fill_wait", st.fill_wait},
                                 {"ddr2_port_stall", st.mem_stall},
                                 {"final_writes", st.final_writes},
                                 {"bytes_read", st.bytes_read},
                                 {"bytes_written", st.bytes_written}};
    s_->w.end(accelerator, t, args.dump());
}

void board_timeline::stereo_started() {
    const uint64_t t = state::now();
    s_->sample_ddr2(t);
    if (!s_->stereo_named) s_->w.name_track(stereo, "stereo matcher: runs", accelerator);
    s_->stereo_named = true;
    s_->w.begin(stereo, "stereo matching", t);
}

void board_timeline::stereo_done(const hvp::stereo_stats& st) {
    const uint64_t t = state::now();
    s_->sample_ddr2(t);
    if (!s_->w.open(stereo)) return;
    s_->flow_point('t', stereo, t);
    const nlohmann::json args = {{"frame", s_->frame},
                                 {"algorithm", st.relaxation ? "relaxation" : "search"},
                                 {"clocks", st.cycles},
                                 {"occupancy", st.occupancy()},
                                 {"ddr2_wait", st.mem_wait},
                                 {"left_corners", st.left_corners},
                                 {"right_corners", st.right_corners},
                                 {"matches_found", st.matches_found},
                                 {"matches_stored", st.matches_stored},
                                 {"bytes_read", st.bytes_read}};
    s_->w.end(stereo, t, args.dump());
}

uint64_t board_timeline::finish() {
    const uint64_t t = state::now();
    s_->sample_ddr2(t, true);
    return s_->w.finish(t);
}

}  // namespace hvp::app
