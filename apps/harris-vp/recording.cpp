#include "recording.h"

#include "harris_accel.h"
#include "hvp/hw/cmod_regs.h"
#include "ml501_board.h"
#include "timeline.h"  // irq_line_names, watch_irq_lines

#include <sqlite3.h>
#include <systemc>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

namespace hvp::app {
namespace {

// The schema (docs/observability.md explains each column). Times are simulated
// picoseconds, clocks the system clock's unless named otherwise.
constexpr const char* schema = R"sql(
CREATE TABLE run_info (key TEXT PRIMARY KEY, value);
CREATE TABLE config (name TEXT PRIMARY KEY, value TEXT, origin TEXT);
CREATE TABLE initiators (id INTEGER PRIMARY KEY, name TEXT);
CREATE TABLE regions (id INTEGER PRIMARY KEY, name TEXT, base INTEGER, size INTEGER);
CREATE TABLE transactions (id INTEGER PRIMARY KEY, initiator INTEGER, region INTEGER, command TEXT,
  address INTEGER, length INTEGER, begin_ps INTEGER, end_ps INTEGER, response TEXT);
CREATE TABLE ddr2_transfers (transaction_id INTEGER, command TEXT, address INTEGER, length INTEGER,
  arrival_ps INTEGER, first_cas_ps INTEGER, done_ps INTEGER, bursts INTEGER, row_hits INTEGER,
  row_misses INTEGER, row_empty INTEGER, activates INTEGER, precharges INTEGER, refreshes INTEGER,
  queue_clocks INTEGER, turnaround_clocks INTEGER, row_clocks INTEGER, refresh_clocks INTEGER,
  pacing_clocks INTEGER, data_clocks INTEGER, latency_clocks INTEGER);
CREATE TABLE ddr2_commands (time_ps INTEGER, command TEXT, bank INTEGER, row INTEGER, count INTEGER,
  interval_ps INTEGER);
CREATE TABLE steps (id INTEGER PRIMARY KEY, parent INTEGER, frame INTEGER, name TEXT,
  begin_ps INTEGER, end_ps INTEGER);
CREATE TABLE phases (id INTEGER PRIMARY KEY, frame INTEGER, phase TEXT, image TEXT, begin_ps INTEGER,
  end_ps INTEGER, clocks INTEGER, pixels INTEGER, drain INTEGER, initial_fill INTEGER, fill_wait INTEGER,
  mem_stall INTEGER, final_writes INTEGER, rows INTEGER, bytes_read INTEGER, bytes_written INTEGER,
  transactions INTEGER, occupancy REAL);
CREATE TABLE accel_rows (phase_id INTEGER, row INTEGER, begin_ps INTEGER, end_ps INTEGER,
  fill_wait INTEGER, compute INTEGER, drain INTEGER, stall INTEGER);
CREATE TABLE stereo_runs (frame INTEGER, algorithm TEXT, begin_ps INTEGER, end_ps INTEGER, clocks INTEGER,
  busy INTEGER, ddr2_wait INTEGER, rows_read INTEGER, bytes_read INTEGER, left_corners INTEGER,
  right_corners INTEGER, matches_found INTEGER, matches_stored INTEGER, occupancy REAL);
CREATE TABLE interrupts (time_ps INTEGER, line TEXT, level INTEGER);
CREATE TABLE windows (begin_ps INTEGER PRIMARY KEY, end_ps INTEGER, ddr2_read_bytes REAL,
  ddr2_write_bytes REAL, ddr2_read_mb_s REAL, ddr2_write_mb_s REAL, ddr2_utilisation REAL, ddr2_queue REAL,
  sogp_occupancy REAL, cm_occupancy REAL, nms_occupancy REAL);
)sql";

// Made after the rows are in (cheaper than keeping them up to date row by row); only
// those that time-range queries need: an index costs the run about as much as its table.
constexpr const char* indexes = R"sql(
CREATE INDEX transactions_begin ON transactions (begin_ps);
CREATE INDEX ddr2_transfers_arrival ON ddr2_transfers (arrival_ps);
CREATE INDEX ddr2_commands_time ON ddr2_commands (time_ps);
CREATE INDEX steps_begin ON steps (begin_ps);
CREATE INDEX phases_begin ON phases (begin_ps);
CREATE INDEX accel_rows_begin ON accel_rows (begin_ps);
CREATE INDEX interrupts_time ON interrupts (time_ps);
)sql";

// The system bus's initiators by binding index, in the order ml501_board binds them.
const char* const initiator_names[] = {"controller", "harris_accel", "cmod", "display", "stereo_matcher"};
const char* const phase_names[4] = {"sogp", "cm", "nms", "all"};

// tlm_generic_payload::get_response_string() without its allocation.
const char* response_name(tlm::tlm_response_status s) {
    switch (s) {
    case tlm::TLM_OK_RESPONSE: return "TLM_OK_RESPONSE";
    case tlm::TLM_INCOMPLETE_RESPONSE: return "TLM_INCOMPLETE_RESPONSE";
    case tlm::TLM_GENERIC_ERROR_RESPONSE: return "TLM_GENERIC_ERROR_RESPONSE";
    case tlm::TLM_ADDRESS_ERROR_RESPONSE: return "TLM_ADDRESS_ERROR_RESPONSE";
    case tlm::TLM_COMMAND_ERROR_RESPONSE: return "TLM_COMMAND_ERROR_RESPONSE";
    case tlm::TLM_BURST_ERROR_RESPONSE: return "TLM_BURST_ERROR_RESPONSE";
    case tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE: return "TLM_BYTE_ENABLE_ERROR_RESPONSE";
    }
    return "TLM_UNKNOWN_RESPONSE";
}

uint64_t now_ps() { return uint64_t(sc_core::sc_time_stamp().to_seconds() * 1e12 + 0.5); }
uint64_t ps_of(const sc_core::sc_time& t) { return uint64_t(t.to_seconds() * 1e12 + 0.5); }

class database {
public:
    explicit database(const std::string& path) {
        if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                            nullptr) != SQLITE_OK) {
            const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
            sqlite3_close(db_);
            db_ = nullptr;
            throw std::runtime_error(path + ": cannot be created (" + why + ")");
        }
    }
    ~database() { sqlite3_close(db_); }
    database(const database&) = delete;
    database& operator=(const database&) = delete;
    sqlite3* handle() const { return db_; }
    void exec(const char* sql) {
        char* err = nullptr;
        if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
            const std::string why = err ? err : sqlite3_errmsg(db_);
            sqlite3_free(err);
            throw std::runtime_error("SQLite: " + why);
        }
    }

private:
    sqlite3* db_ = nullptr;
};

// The recording's SQLite work on a thread of its own: SQLite is some 60 % of a recorded run's
// time (docs/observability.md), and the machine's other core is mostly idle in a run. The
// simulation's thread hands it jobs (a batch of rows to insert, a COMMIT) in order and goes on;
// one thread runs them in that order, so every table gets its rows in the order they were made.
// At most `depth` jobs wait: a writer that falls behind holds the simulation back rather than
// hold the run's rows in memory. A job that fails (SQLite: the disk is full) stops the writer,
// and the next hand-over stops the simulation (sc_stop) instead of taking the job: the run then
// ends with failure() as its reason. Nothing is thrown: an exception on a SystemC coroutine's
// stack, or on the main one after the simulation ran, confuses AddressSanitizer's record of the
// stacks (cmake/HvpTesting.cmake) and reads as a finding.
class db_writer {
public:
    db_writer() : thread_([this] { loop(); }) {}
    ~db_writer() {
        {
            std::lock_guard<std::mutex> l(m_);
            stop_ = true;
        }
        changed_.notify_all();
        thread_.join();  // runs what is queued first: the statements it uses are still there
    }
    db_writer(const db_writer&) = delete;
    db_writer& operator=(const db_writer&) = delete;

    // False, and the simulation asked to stop (once), when an earlier job failed.
    bool run(std::function<void()> job) {
        std::unique_lock<std::mutex> l(m_);
        changed_.wait(l, [&] { return failed_ || jobs_.size() < depth; });
        if (failed_) {
            if (!stop_asked_ && sc_core::sc_is_running()) sc_core::sc_stop();
            stop_asked_ = true;
            return false;
        }
        jobs_.push_back(std::move(job));
        l.unlock();
        changed_.notify_all();
        return true;
    }
    // What a failed job threw (its what()), or empty.
    std::string failure() {
        std::lock_guard<std::mutex> l(m_);
        return failure_;
    }
    // Returns once every job handed over has run (true), or one failed (false).
    bool drain() {
        std::unique_lock<std::mutex> l(m_);
        changed_.wait(l, [&] { return failed_ || (jobs_.empty() && !busy_); });
        return !failed_;
    }

private:
    static constexpr std::size_t depth = 256;
    void loop() {
        std::unique_lock<std::mutex> l(m_);
        for (;;) {
            changed_.wait(l, [&] { return stop_ || !jobs_.empty(); });
            if (jobs_.empty() || failed_) {
                if (stop_) return;
                jobs_.clear();  // after a failure nothing more goes in
                continue;
            }
            std::function<void()> job = std::move(jobs_.front());
            jobs_.pop_front();
            busy_ = true;
            l.unlock();
            changed_.notify_all();
            std::string why;
            bool failed = false;
            try {
                job();
            } catch (const std::exception& e) {
                failed = true, why = e.what();
            } catch (...) {
                failed = true, why = "unknown error";
            }
            l.lock();
            busy_ = false;
            if (failed && !failed_) failed_ = true, failure_ = why;
            changed_.notify_all();
        }
    }

    std::mutex m_;
    std::condition_variable changed_;
    std::deque<std::function<void()>> jobs_;
    bool stop_ = false, busy_ = false, stop_asked_ = false, failed_ = false;
    std::string failure_;
    std::thread thread_;  // last: started once the rest is there
};

// A prepared INSERT: bind the columns in order with add(), then insert(). With `batch` above 1
// the rows are kept and go in `batch` at a time, as one INSERT of that many rows: SQLite runs a
// statement's program once a row either way, but stepping and resetting it once a batch takes
// the bulk tables (transactions, DDR2 transfers and commands: some 60,000 rows a stereo frame)
// from ~2.9 to ~1.8 us a row. flush() puts in the rows kept; the owner calls it before each
// COMMIT, so that every commit holds every row inserted before it, as without batching. With a
// writer, the rows go in on the writer's thread (db_writer): the statement's SQLite handle is then
// the writer's alone, the kept rows the caller's.
class statement {
public:
    statement(database& db, const char* sql, unsigned batch = 1, db_writer* writer = nullptr)
        : db_(db.handle()), batch_(batch), writer_(writer) {
        one_ = prepare(sql);
        cols_ = sqlite3_bind_parameter_count(one_);
        if (batch_ > 1) {
            // "INSERT INTO t VALUES (?,?)" -> "INSERT INTO t VALUES (?,?),(?,?),...".
            const std::string single = sql, tuple = single.substr(single.rfind('('));
            std::string many = single;
            for (unsigned k = 1; k < batch_; ++k) many += "," + tuple;
            many_ = prepare(many.c_str());
        }
        // With a writer, several batches go over at once: a hand-over costs a wake-up of its thread.
        keep_rows_ = writer_ ? batch_ * (batch_ > 1 ? batches_a_job : 1) : batch_;
        kept_.resize(std::size_t(keep_rows_) * cols_);
    }
    ~statement() {
        sqlite3_finalize(one_);
        sqlite3_finalize(many_);
    }
    statement(const statement&) = delete;
    statement& operator=(const statement&) = delete;
    template <typename T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
    statement& add(T v) {
        return keep().set_int(int64_t(v)), *this;
    }
    statement& add(double v) { return keep().set_real(v), *this; }
    statement& add(const std::string& v) { return keep().set_text(v), *this; }
    // Static text (a literal, a name from a static table): kept as the pointer, which must stay
    // valid until the writer has run the row; any other text goes in as a std::string.
    statement& add(const char* v) { return keep().set_static(v), *this; }
    statement& null() { return keep().set_null(), *this; }
    void insert() {
        n_ = 0;
        if (++rows_ == keep_rows_) put();
    }
    // The rows kept so far.
    void flush() {
        if (rows_) put();
    }

private:
    struct value {
        enum kind { null_value, integer, real, static_text, own_text } k = null_value;
        int64_t i = 0;
        double d = 0;
        const char* p = nullptr;
        std::string text;
        void set_int(int64_t v) { k = integer, i = v; }
        void set_real(double v) { k = real, d = v; }
        void set_static(const char* v) { k = static_text, p = v; }
        void set_text(const std::string& v) { k = own_text, text = v; }
        void set_null() { k = null_value; }
        void bind(sqlite3_stmt* st, int at) const {  // kept until the statement runs: not copied
            switch (k) {
            case integer: sqlite3_bind_int64(st, at, i); break;
            case real: sqlite3_bind_double(st, at, d); break;
            case static_text: sqlite3_bind_text(st, at, p, -1, SQLITE_STATIC); break;
            case own_text: sqlite3_bind_text(st, at, text.data(), int(text.size()), SQLITE_STATIC); break;
            case null_value: sqlite3_bind_null(st, at); break;
            }
        }
    };
    sqlite3_stmt* prepare(const char* sql) {
        sqlite3_stmt* st = nullptr;
        if (sqlite3_prepare_v3(db_, sql, -1, SQLITE_PREPARE_PERSISTENT, &st, nullptr) != SQLITE_OK)
            throw std::runtime_error(std::string("SQLite: ") + sqlite3_errmsg(db_));
        return st;
    }
    value& keep() { return kept_[std::size_t(rows_) * cols_ + std::size_t(n_++)]; }
    // The kept rows into the database: `batch_` at a time, the rest one by one.
    void put() {
        const unsigned rows = rows_, full = batch_ > 1 ? rows / batch_ * batch_ : 0;
        rows_ = 0;
        auto run = [db = db_, one = one_, many = many_, batch = batch_, cols = unsigned(cols_), rows,
                    full](const std::vector<value>& v) {
            for (unsigned r = 0; r < rows;) {
                const unsigned per = r < full ? batch : 1;
                sqlite3_stmt* st = r < full ? many : one;
                for (unsigned k = 0; k < per * cols; ++k) v[std::size_t(r) * cols + k].bind(st, int(k) + 1);
                const int rc = sqlite3_step(st);
                sqlite3_reset(st);
                if (rc != SQLITE_DONE) throw std::runtime_error(std::string("SQLite: ") + sqlite3_errmsg(db));
                r += per;
            }
        };
        if (!writer_) return run(kept_);
        std::vector<value> rows_kept(kept_.size());
        rows_kept.swap(kept_);
        writer_->run([run, v = std::move(rows_kept)] { run(v); });
    }
    static constexpr unsigned batches_a_job = 8;

    sqlite3* db_;
    sqlite3_stmt *one_ = nullptr, *many_ = nullptr;
    unsigned batch_, keep_rows_ = 1, rows_ = 0;
    int cols_ = 0, n_ = 0;
    std::vector<value> kept_;
    db_writer* writer_;
};

// The counters a transfer added (after minus before).
ddr2_stats minus(const ddr2_stats& a, const ddr2_stats& b) {
    ddr2_stats d;
    d.bursts = a.bursts - b.bursts;
    d.row_hits = a.row_hits - b.row_hits;
    d.row_misses = a.row_misses - b.row_misses;
    d.row_empty = a.row_empty - b.row_empty;
    d.activates = a.activates - b.activates;
    d.precharges = a.precharges - b.precharges;
    d.refreshes = a.refreshes - b.refreshes;
    d.clocks.data = a.clocks.data - b.clocks.data;
    d.clocks.row = a.clocks.row - b.clocks.row;
    d.clocks.refresh = a.clocks.refresh - b.clocks.refresh;
    d.clocks.turnaround = a.clocks.turnaround - b.clocks.turnaround;
    d.clocks.queue = a.clocks.queue - b.clocks.queue;
    d.clocks.pacing = a.clocks.pacing - b.clocks.pacing;
    d.clocks.latency = a.clocks.latency - b.clocks.latency;
    return d;
}

}  // namespace

struct run_recording::state {
    hvp::ml501_board& board;
    std::string path;
    database db;
    bool created;               // the pragmas and the schema, before the statements that need them
    uint64_t clock_ps, tck_ps;  // system and memory clock periods
    statement tx_row, ddr2_row, command_row, step_row, phase_row, accel_row, stereo_row, irq_row, window_row;
    static constexpr unsigned bulk = 16;  // rows an INSERT of the tables with thousands a frame
    // Every row inserted so far into the database (before a COMMIT).
    void flush_rows() {
        for (statement* t : {&tx_row, &ddr2_row, &command_row, &accel_row, &window_row}) t->flush();
    }
    window_counters windows;
    ddr2_window_feed feed;
    ddr2_stats last_ddr2;  // the engine's counters after the last transfer
    // The bus transactions in progress, by the process that issued each. More than one is open
    // when the MIG holds one for time order (mig.h) and another initiator's runs meanwhile, as
    // the pipelined firmware's captures do during phases; a DDR2 transfer belongs to the one
    // its caller opened (none: the MIG's own user-interface FIFOs).
    using open_transaction = std::pair<const sc_core::sc_process_b*, int64_t>;
    std::vector<open_transaction> open_transactions;
    int64_t transactions = 0;
    // The transaction the current process has open (end() if none).
    std::vector<open_transaction>::iterator transaction_of_caller() {
        const sc_core::sc_process_b* by = sc_core::sc_get_current_process_b();
        return std::find_if(open_transactions.begin(), open_transactions.end(),
                            [by](const open_transaction& o) { return o.first == by; });
    }
    struct open_step {
        int64_t id;
        std::string name;
        uint64_t begin;
    };
    std::vector<open_step> steps;
    // Work the pipelined firmware handed a device: capture, copy, present (at most one each).
    struct open_work {
        int64_t id = 0, frame = 0;
        std::string name;
        uint64_t begin = 0;
    };
    open_work work[3];
    void end_work(int k, uint64_t t) {
        open_work& w = work[k];
        if (!w.id) return;  // nothing handed over: the sequential firmware's work is in its steps
        step_row.add(w.id).null().add(w.frame).add(w.name).add(w.begin).add(t).insert();
        w.id = 0;
    }
    int64_t step_ids = 0, frame = -1;
    int64_t phase_id = 0;
    uint32_t phase = 0, image = 0;
    uint64_t phase_begin = 0, stereo_begin = 0;
    bool irq_high[hvp::board::IRQ_COUNT] = {};
    // Runs the statements above (their jobs use them): the last member, so that it is joined
    // (what was handed over run) before they go.
    db_writer writer;

    state(const std::string& p, hvp::ml501_board& b, uint64_t window_ps)
        : board(b),
          path(p),
          db(p),
          created(create(db)),
          clock_ps(ps_of(b.clock_period())),
          tck_ps(b.memory.engine().clocks().tck_ps),
          tx_row(db, "INSERT INTO transactions VALUES (?,?,?,?,?,?,?,?,?)", bulk, &writer),
          ddr2_row(db, "INSERT INTO ddr2_transfers VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)", bulk, &writer),
          command_row(db, "INSERT INTO ddr2_commands VALUES (?,?,?,?,?,?)", bulk, &writer),
          step_row(db, "INSERT INTO steps VALUES (?,?,?,?,?,?)", 1, &writer),
          phase_row(db, "INSERT INTO phases VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)", 1, &writer),
          accel_row(db, "INSERT INTO accel_rows VALUES (?,?,?,?,?,?,?,?)", bulk, &writer),
          stereo_row(db, "INSERT INTO stereo_runs VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?)", 1, &writer),
          irq_row(db, "INSERT INTO interrupts VALUES (?,?,?)", 1, &writer),
          window_row(db, "INSERT INTO windows VALUES (?,?,?,?,?,?,?,?,?,?,?)", bulk, &writer),
          windows(window_ps),
          feed(b.memory.engine(), windows),
          last_ddr2(b.memory.stats()) {}

    static bool create(database& d) {
        // The file is rebuilt from nothing if the run is lost: no journal, no syncs.
        d.exec(
            "PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; "
            "PRAGMA locking_mode=EXCLUSIVE; PRAGMA cache_size=-32768;");
        d.exec(schema);
        return true;
    }

    void irq_changed() {
        const uint64_t t = now_ps();
        for (unsigned i = 0; i < hvp::board::IRQ_COUNT; ++i) {
            const bool high = board.irq_lines[i]->read();
            if (high != irq_high[i]) irq_row.add(t).add(irq_line_names[i]).add(high ? 1 : 0).insert();
            irq_high[i] = high;
        }
    }

    void write_windows(uint64_t now, bool all) {
        windows.take_finished(
            now,
            [&](const counter_window& w) {
                if (w.empty()) return;  // nothing happened: left out (docs/observability.md)
                window_row.add(w.begin_ps)
                    .add(w.end_ps)
                    .add(w.read_bytes)
                    .add(w.write_bytes)
                    .add(w.read_mb_s())
                    .add(w.write_mb_s())
                    .add(w.utilisation())
                    .add(w.queue())
                    .add(w.occupancy(0))
                    .add(w.occupancy(1))
                    .add(w.occupancy(2))
                    .insert();
            },
            all);
    }
};

namespace {

// Opening: the schema and the run's facts, written before any row of the run.
void write_facts(database& db, hvp::ml501_board& board, uint64_t window_ps, const run_recording::run_facts& f,
                 uint64_t clock_ps, uint64_t tck_ps) {
    statement info(db, "INSERT INTO run_info VALUES (?,?)");
    auto put = [&](const char* k, auto v) { info.add(k).add(v).insert(); };
    put("schema_version", 1);
    put("version", f.provenance.value("version", std::string()));
    put("git_revision", f.provenance.value("git_revision", std::string()));
    // File names need not be UTF-8: their other bytes are written as U+FFFD, as report.json does.
    constexpr auto replace = nlohmann::ordered_json::error_handler_t::replace;
    put("inputs",
        f.provenance.contains("inputs") ? f.provenance.at("inputs").dump(-1, ' ', false, replace) : std::string("{}"));
    put("provenance", f.provenance.dump(-1, ' ', false, replace));
    put("clock_mhz", 1e6 / double(clock_ps));
    put("clock_ps", clock_ps);
    put("memory_clock_ps", tck_ps);
    put("ddr2_grade", std::string(board.memory.grade().speed));
    put("window_ps", window_ps);
    put("frames_requested", f.frames_requested);
    statement cfg(db, "INSERT INTO config VALUES (?,?,?)");
    for (const auto& [name, e] : f.config.items())
        cfg.add(name).add(e.at("value").dump()).add(e.value("origin", std::string())).insert();
    statement ini(db, "INSERT INTO initiators VALUES (?,?)");
    for (unsigned i = 0; i < board.system_bus.in.size(); ++i)
        ini.add(i)
            .add(i < std::size(initiator_names) ? std::string(initiator_names[i]) : "initiator " + std::to_string(i))
            .insert();
    statement reg(db, "INSERT INTO regions VALUES (?,?,?,?)");
    for (const auto& r : board.system_bus.regions()) reg.add(r.target).add(r.name).add(r.base).add(r.size).insert();
}

}  // namespace

run_recording::run_recording(const std::string& path, hvp::ml501_board& board, uint64_t window_ps,
                             const run_facts& facts) {
    std::error_code ec;
    std::filesystem::remove(path, ec);  // a new database, not rows added to an old one
    if (ec) throw std::runtime_error(path + ": the old file cannot be removed (" + ec.message() + ")");
    s_ = std::make_unique<state>(path, board, window_ps);
    s_->db.exec("BEGIN");
    write_facts(s_->db, board, window_ps, facts, s_->clock_ps, s_->tck_ps);
    board.system_bus.set_observer(this);
    watch_irq_lines(board, "record_irq_watch", [st = s_.get()] { st->irq_changed(); });
}

run_recording::~run_recording() {
    if (s_) s_->board.system_bus.set_observer(nullptr);
}

void run_recording::step(const std::string& name, bool begin) {
    const uint64_t t = now_ps();
    auto& st = *s_;
    if (begin) {
        if (name.rfind("frame ", 0) == 0) st.frame = std::stoll(name.substr(6));
        st.steps.push_back({++st.step_ids, name, t});
        return;
    }
    if (st.steps.empty()) return;
    const auto s = st.steps.back();
    st.steps.pop_back();
    st.step_row.add(s.id);
    if (st.steps.empty())
        st.step_row.null();
    else
        st.step_row.add(st.steps.back().id);
    if (st.frame < 0 || s.name == "bring-up")
        st.step_row.null();
    else
        st.step_row.add(st.frame);
    st.step_row.add(s.name).add(s.begin).add(t).insert();
}

namespace {
enum work_kind { capture_work, copy_work, present_work };
}

void run_recording::work_begins(const std::string& name, uint32_t frame) {
    const int k = name == "capture" ? capture_work : name.rfind("blit ", 0) == 0 ? copy_work : present_work;
    s_->work[k] = {++s_->step_ids, int64_t(frame), name, now_ps()};
}

void run_recording::cmod_done(uint32_t done_bit) {
    s_->end_work(done_bit == hvp::cmod_regs::STATUS_DONE_CAPTURE ? capture_work : copy_work, now_ps());
}

void run_recording::present_done(uint32_t) { s_->end_work(present_work, now_ps()); }

void run_recording::phase_started(uint32_t phase, uint32_t image) {
    s_->phase = phase & 3;
    s_->image = image;
    s_->phase_begin = now_ps();
    ++s_->phase_id;
}

void run_recording::row_done(const hvp::row_span& r) {
    auto& st = *s_;
    const uint64_t b = st.phase_begin + r.begin * st.clock_ps;
    st.accel_row.add(st.phase_id)
        .add(r.row)
        .add(b)
        .add(st.phase_begin + r.end() * st.clock_ps)
        .add(r.fill_wait)
        .add(r.compute)
        .add(r.drain)
        .add(r.stall)
        .insert();
    // The module takes the row's columns after its wait.
    const uint64_t from = b + r.fill_wait * st.clock_ps, to = from + r.compute * st.clock_ps;
    for (unsigned m = 0; m < 3; ++m)
        if (st.phase == m || st.phase == 3) st.windows.module_busy(m, from, to);
}

void run_recording::phase_done(const hvp::phase_stats& p) {
    auto& st = *s_;
    st.phase_row.add(st.phase_id);
    if (st.frame < 0)
        st.phase_row.null();
    else
        st.phase_row.add(st.frame);
    st.phase_row.add(phase_names[p.phase & 3])
        .add(p.image ? "right" : "left")
        .add(st.phase_begin)
        .add(now_ps())
        .add(p.cycles)
        .add(p.pixels)
        .add(p.drain)
        .add(p.initial_fill)
        .add(p.fill_wait)
        .add(p.mem_stall)
        .add(p.final_writes)
        .add(p.rows)
        .add(p.bytes_read)
        .add(p.bytes_written)
        .add(p.transactions)
        .add(p.occupancy())
        .insert();
}

void run_recording::stereo_started() { s_->stereo_begin = now_ps(); }

void run_recording::stereo_done(const hvp::stereo_stats& r) {
    auto& st = *s_;
    if (st.frame < 0)
        st.stereo_row.null();
    else
        st.stereo_row.add(st.frame);
    st.stereo_row.add(r.relaxation ? "relaxation" : "search")
        .add(st.stereo_begin)
        .add(now_ps())
        .add(r.cycles)
        .add(r.busy)
        .add(r.mem_wait)
        .add(r.rows_read)
        .add(r.bytes_read)
        .add(r.left_corners)
        .add(r.right_corners)
        .add(r.matches_found)
        .add(r.matches_stored)
        .add(r.occupancy())
        .insert();
}

void run_recording::frame_done(uint64_t) {
    s_->write_windows(now_ps(), false);
    s_->flush_rows();
    s_->writer.run([db = &s_->db] { db->exec("COMMIT; BEGIN"); });
}

std::string run_recording::failure() const { return s_ ? s_->writer.failure() : failure_; }

uint64_t run_recording::finish(uint64_t frames_done) {
    auto& st = *s_;
    const uint64_t t = now_ps();
    while (!st.steps.empty()) step(st.steps.back().name, false);  // a run stopped inside a step
    for (int k = 0; k < 3; ++k) st.end_work(k, t);                // or with a device's work under way
    st.write_windows(t, true);
    st.flush_rows();
    if (!st.writer.drain()) {  // the database could not be written: failure() says why, the run has it
        failure_ = st.writer.failure();
        st.board.system_bus.set_observer(nullptr);
        s_.reset();
        return 0;
    }
    // The connection is this thread's again.
    statement info(st.db, "INSERT INTO run_info VALUES (?,?)");
    info.add("frames_done").add(frames_done).insert();
    info.add("end_ps").add(t).insert();
    info.add("transactions").add(st.transactions).insert();
    st.db.exec("COMMIT");
    st.db.exec(indexes);
    st.board.system_bus.set_observer(nullptr);
    const std::string path = st.path;
    s_.reset();  // closes the database
    std::error_code ec;
    return uint64_t(std::filesystem::file_size(path, ec));
}

void run_recording::transaction_begins(int, const tlm::tlm_generic_payload&) {
    s_->open_transactions.emplace_back(sc_core::sc_get_current_process_b(), ++s_->transactions);
}

void run_recording::transaction_ends(int initiator, const hvp::bus::region* target, const tlm::tlm_generic_payload& tx,
                                     const sc_core::sc_time& begin, const sc_core::sc_time& end) {
    auto& st = *s_;
    const auto open = st.transaction_of_caller();
    if (open == st.open_transactions.end())
        throw std::logic_error("recording: a bus transaction ended that never began");
    const int64_t id = open->second;
    st.open_transactions.erase(open);
    st.tx_row.add(id).add(initiator);
    if (target)
        st.tx_row.add(target->target);
    else
        st.tx_row.null();
    st.tx_row.add(tx.is_write() ? "write" : "read")
        .add(uint64_t(tx.get_address()))
        .add(tx.get_data_length())
        .add(ps_of(begin))
        .add(ps_of(end))
        .add(response_name(tx.get_response_status()))
        .insert();
}

void run_recording::activate(unsigned bank, unsigned row, uint64_t clock) {
    s_->command_row.add(clock * s_->tck_ps).add("ACT").add(bank).add(row).add(1).add(0).insert();
}

void run_recording::precharge(unsigned bank, unsigned row, uint64_t clock) {
    s_->command_row.add(clock * s_->tck_ps).add("PRE").add(bank).add(row).add(1).add(0).insert();
}

void run_recording::refresh(uint64_t clock, uint64_t count, uint64_t interval) {
    // The refreshes of an idle gap are one row: `count` of them, `interval_ps` apart.
    s_->command_row.add(clock * s_->tck_ps)
        .add("REF")
        .null()
        .null()
        .add(count)
        .add(count > 1 ? interval * s_->tck_ps : 0)
        .insert();
}

void run_recording::transfer(bool write, uint64_t addr, uint64_t len, uint64_t arrival,
                             const hvp::ddr2_engine::result& r) {
    auto& st = *s_;
    st.feed.transfer(write, addr, len, arrival, r);
    const ddr2_stats& now = st.board.memory.stats();
    const ddr2_stats d = minus(now, st.last_ddr2);
    st.last_ddr2 = now;
    if (const auto open = st.transaction_of_caller(); open != st.open_transactions.end())
        st.ddr2_row.add(open->second);
    else
        st.ddr2_row.null();  // from the MIG's user-interface FIFOs
    st.ddr2_row.add(write ? "write" : "read")
        .add(addr)
        .add(len)
        .add(arrival * st.tck_ps)
        .add(r.first_cas * st.tck_ps)
        .add(r.done * st.tck_ps)
        .add(d.bursts)
        .add(d.row_hits)
        .add(d.row_misses)
        .add(d.row_empty)
        .add(d.activates)
        .add(d.precharges)
        .add(d.refreshes)
        .add(d.clocks.queue)
        .add(d.clocks.turnaround)
        .add(d.clocks.row)
        .add(d.clocks.refresh)
        .add(d.clocks.pacing)
        .add(d.clocks.data)
        .add(d.clocks.latency)
        .insert();
}

}  // namespace hvp::app
