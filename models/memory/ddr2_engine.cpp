#include "ddr2_engine.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

namespace hvp {

void ddr2_stats::for_each(const std::function<void(const char*, double)>& fn) const {
    fn("reads", double(reads));
    fn("writes", double(writes));
    fn("bytes_read", double(bytes_read));
    fn("bytes_written", double(bytes_written));
    fn("bursts", double(bursts));
    fn("row_hits", double(row_hits));
    fn("row_misses", double(row_misses));
    fn("row_empty", double(row_empty));
    fn("activates", double(activates));
    fn("precharges", double(precharges));
    fn("refreshes", double(refreshes));
    fn("busy_clocks", double(busy_clocks));
    fn("data_clocks", double(clocks.data));
    fn("row_clocks", double(clocks.row));
    fn("refresh_clocks", double(clocks.refresh));
    fn("turnaround_clocks", double(clocks.turnaround));
    fn("queue_clocks", double(clocks.queue));
    fn("pacing_clocks", double(clocks.pacing));
    fn("latency_clocks", double(clocks.latency));
    fn("efficiency", efficiency());
}

nlohmann::ordered_json ddr2_stats::json() const {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for_each([&](const char* k, double v) {
        // Counts print as whole numbers, ratios (efficiency) as they are.
        if (v == double(int64_t(v)))
            j[k] = int64_t(v);
        else
            j[k] = v;
    });
    return j;
}

std::string ddr2_stats::to_json() const { return json().dump(); }

namespace {

// Posted BL4 bursts of one paced run (the open row, same direction, no refresh due), with a
// write-data FIFO of an even number of words past its first fill: the general path's per-word
// rule, folded. A burst's two words enter one after the other and leave together at its CAS,
// so both slots of a burst's pair in the ring hold the same exit X; word 0 enters at
// e0 = max(arrival + 2j, ready, last entry + 1, X), word 1 at e0 + 1 (its own X and the word
// rate are covered), and the CAS issues at max(cur, ready, e0 + 2) = max(cur, e0 + 2).
// `ne`, the earliest entry of the next word 0, carries both the word before's entry + 1 and
// the UI's word rate: arrival + 2j is at most e0 + 2 of the burst before. A ready time is
// max(at_least, offset + ready[j]); at_least can only bind the run's first burst (every later
// CAS and entry is past the first's), so the caller folds it into cur and ne.
struct bl4_run {
    uint64_t cur;  // the end of the last burst slot: the earliest next CAS
    uint64_t ne;   // the earliest entry of the next burst's first word
    size_t slot;   // ring slot of that word (even)
};

// Bursts j, j + 1, ... (at most n_max) of the transfer; stops before a burst whose CAS would
// not come before `due` (a refresh first). Returns the bursts issued; `s` is updated.
__attribute__((noinline)) uint64_t bl4_posted_run(bl4_run& s, const uint64_t* ready, uint64_t count, uint64_t offset,
                                                  uint64_t j, uint64_t n_max, uint64_t due, uint64_t* ring,
                                                  size_t depth) {
    uint64_t cur = s.cur, ne = s.ne;
    size_t slot = s.slot;
    uint64_t k = 0;
    const uint64_t paced = j < count ? std::min(n_max, count - j) : 0;
    const uint64_t* const rd = ready + j;
    auto burst = [&](uint64_t at) {
        const uint64_t e0 = std::max(std::max(at, ne), ring[slot]);
        ne = e0 + 2;
        const uint64_t c = std::max(cur, ne);
        ring[slot] = c;
        ring[slot + 1] = c;
        slot = slot + 2 == depth ? 0 : slot + 2;
        cur = c + 2;
    };
    for (; k < paced; ++k) {
        const uint64_t at = offset + rd[k];
        if (std::max(cur, at) >= due) break;
        burst(at);
    }
    if (k == paced)  // past the ready times: offered at once
        for (; k < n_max && cur < due; ++k) burst(0);
    s.cur = cur;
    s.ne = ne;
    s.slot = slot;
    return k;
}

}  // namespace

ddr2_engine::ddr2_engine(const ddr2_clocks& clocks, ddr2_policy policy, uint64_t origin)
    : c_(clocks), policy_(policy), free_at_(origin), busy_until_(origin), next_refresh_(origin + clocks.trefi) {
    if (policy_.max_open_rows == 0) policy_.max_open_rows = 1;
}

bool ddr2_engine::row_open(unsigned bank, unsigned* row) const {
    if (bank >= banks_.size() || !banks_[bank].open) return false;
    if (row) *row = banks_[bank].row;
    return true;
}

uint64_t ddr2_engine::precharge(bank_state& b, uint64_t at) {
    const uint64_t pre = std::max(at, b.earliest_pre);
    b.open = false;
    b.earliest_act = std::max(b.earliest_act, pre + c_.trp);
    ++stats_.precharges;
    if (observer_) observer_->precharge(unsigned(&b - banks_.data()), b.row, pre);
    return pre;
}

uint64_t ddr2_engine::refresh_until(uint64_t cursor) {
    if (!policy_.refresh || c_.trefi == 0) return cursor;
    while (next_refresh_ <= cursor) {
        // The MIG raises its refresh flag at next_refresh_, finishes the burst in flight,
        // precharges all banks, waits tRP + 1, issues AUTO REFRESH and waits tRFC.
        uint64_t pre_all = std::max(next_refresh_, free_at_);
        for (auto& b : banks_)
            if (b.open) pre_all = std::max(pre_all, b.earliest_pre);
        for (auto& b : banks_) b.open = false;
        ++stats_.precharges;  // one PRECHARGE ALL
        const uint64_t ref = pre_all + c_.trp + 1;
        const uint64_t done = ref + c_.trfc;
        for (auto& b : banks_) b.earliest_act = std::max(b.earliest_act, done);
        ++stats_.refreshes;
        if (observer_) observer_->refresh(ref, 1, c_.trefi);
        free_at_ = std::max(free_at_, done);
        next_refresh_ += c_.trefi;
        // A long idle gap: the refreshes that fell wholly inside it change nothing but
        // the count (banks are already closed), so skip them in one step.
        if (next_refresh_ + c_.trefi <= cursor && free_at_ <= next_refresh_) {
            const uint64_t n = (cursor - next_refresh_) / c_.trefi;
            if (observer_ && n) observer_->refresh(next_refresh_ + c_.trp + 1, n, c_.trefi);
            stats_.refreshes += n;
            stats_.precharges += n;
            next_refresh_ += n * c_.trefi;
            const uint64_t last_done = next_refresh_ - c_.trefi + c_.trp + 1 + c_.trfc;
            for (auto& b : banks_) b.earliest_act = std::max(b.earliest_act, last_done);
            free_at_ = std::max(free_at_, last_done);
        }
        cursor = std::max(cursor, free_at_);
    }
    return cursor;
}

uint64_t ddr2_engine::activate_time(unsigned bank, uint64_t ready) {
    bank_state& b = banks_[bank];
    uint64_t act = std::max(ready, b.earliest_act);
    if (b.activated) act = std::max(act, b.act + c_.trc);
    if (act_count_ > 0) act = std::max(act, last_act_ + c_.trrd);
    if (act_count_ >= 4) act = std::max(act, recent_acts_[act_count_ % 4] + c_.tfaw);
    recent_acts_[act_count_ % 4] = act;
    ++act_count_;
    last_act_ = act;
    b.open = true;
    b.activated = true;
    b.act = act;
    b.earliest_pre = act + c_.tras;
    ++stats_.activates;
    if (observer_) observer_->activate(bank, b.row, act);
    return act;
}

void ddr2_engine::set_write_fifo(unsigned depth_words) {
    // A burst's words must fit: the FIFO holds at least one burst.
    wdf_exit_.assign(depth_words ? std::max<uint64_t>(depth_words, burst_bytes() / ui_word_bytes) : 0, 0);
    wdf_words_ = 0;
    wdf_slot_ = 0;
    wdf_last_entry_ = 0;
}

ddr2_engine::result ddr2_engine::transfer(bool write, uint64_t addr, uint64_t len, uint64_t arrival, const pacing& pace,
                                          bool posted) {
    result r;
    if (len == 0) return r;
    const uint64_t bb = burst_bytes();
    const unsigned half = c_.burst_clocks();
    posted = posted && write && !wdf_exit_.empty();
    const uint64_t depth = wdf_exit_.size(), words_per_burst = bb / ui_word_bytes;
    const uint64_t first_block = addr / bb;
    // Entry clocks of the words of transfer burst j (0-based), not before `ready`; returns
    // the last word's entry. Reads the FIFO ring; `g`, `last` are the running word count
    // and last entry (locals, so a tentative run can be dropped).
    auto enter = [&](uint64_t j, uint64_t ready, uint64_t& g, uint64_t& last, size_t& slot) {
        for (uint64_t w = 0; w < words_per_burst; ++w, ++g) {
            const uint64_t i = j * words_per_burst + w;
            uint64_t e = std::max(arrival + i, ready);
            if (g > 0) e = std::max(e, last + 1);
            if (g >= depth) e = std::max(e, wdf_exit_[slot]);  // the slot of word g - depth
            last = e;
            if (++slot == depth) slot = 0;
        }
        return last;
    };
    auto leave = [&](size_t slot_end, uint64_t cas) {  // the burst's words left at its CAS
        for (uint64_t w = 0; w < words_per_burst; ++w) {
            slot_end = slot_end ? slot_end - 1 : depth - 1;
            wdf_exit_[slot_end] = cas;
        }
    };
    const int granule_shift = (pace.granule_bytes && !(pace.granule_bytes & (pace.granule_bytes - 1)))
                                  ? __builtin_ctzll(pace.granule_bytes)
                                  : -1;
    // Paced runs take the loop below when each burst carries exactly one granule.
    const bool paced_runs = paced_runs_ && pace.ready && pace.granule_bytes == bb && addr % bb == 0;
    uint64_t cursor = std::max(arrival, free_at_);
    stats_.clocks.queue += cursor - arrival;
    const uint64_t service_start = cursor;

    for (uint64_t block = addr / bb, last = (addr + len - 1) / bb; block <= last; ++block) {
        const uint64_t byte = block * bb;
        const unsigned bank = ddr2_geometry::bank(byte), row = ddr2_geometry::row(byte);

        // Paced bursts in the open row, same direction, the refresh counter not yet due: each
        // CAS is its own ready time, its FIFO words' entry or the end of the previous slot,
        // whichever is latest. The same arithmetic as the general path below, kept in locals;
        // it hands back to that path at the first burst where anything else could apply.
        if (paced_runs && banks_[bank].open && banks_[bank].row == row && !(any_cas_ && last_write_ != write)) {
            bank_state& b = banks_[bank];
            const uint64_t row_last = (byte / ddr2_geometry::row_bytes + 1) * ddr2_geometry::row_bytes / bb - 1;
            const uint64_t end = std::min(last, row_last);
            const uint64_t due = policy_.refresh && c_.trefi ? next_refresh_ : UINT64_MAX;
            uint64_t cur = cursor, j = block - first_block, g = wdf_words_, le = wdf_last_entry_;
            size_t slot = wdf_slot_;
            uint64_t* const ring = wdf_exit_.data();
            uint64_t blk = block;
            if (posted && words_per_burst == 2 && half == 2 && depth % 2 == 0 && slot % 2 == 0 && g >= depth) {
                // BL4, an even FIFO past its first fill (the platform's case): bl4_posted_run.
                bl4_run run{cur, std::max(le + 1, arrival + 2 * j), slot};
                if (j < pace.count) {  // at_least binds the run's first burst only (see bl4_run)
                    run.ne = std::max(run.ne, pace.at_least);
                    run.cur = std::max(run.cur, pace.at_least);
                }
                const uint64_t first_ready = j < pace.count ? pace.offset + pace.ready[j] : 0;
                const uint64_t first_exit = ring[slot], cur0 = run.cur, ne0 = run.ne;
                const uint64_t n =
                    bl4_posted_run(run, pace.ready, pace.count, pace.offset, j, end - blk + 1, due, ring, depth);
                if (n) {
                    // The first burst's CAS, from what it saw (the run may have refilled its slot).
                    if (j == 0) r.first_cas = std::max(cur0, std::max(std::max(first_ready, ne0), first_exit) + 2);
                    blk += n;
                    j += n;
                    cur = run.cur;
                    le = run.ne - 1;
                    g += 2 * n;
                    slot = run.slot;
                }
            } else {
                // The general case (BL8, not posted, the FIFO's first fill): enter() and leave(), inline.
                for (; blk <= end; ++blk, ++j) {
                    const uint64_t ready = j < pace.count ? std::max(pace.at_least, pace.offset + pace.ready[j]) : 0;
                    uint64_t c = std::max(cur, ready);
                    if (due <= c) break;  // a refresh first: the general path
                    if (posted) {
                        size_t s = slot;
                        for (uint64_t w = 0, i = j * words_per_burst; w < words_per_burst; ++w, ++i, ++g) {
                            uint64_t e = std::max(arrival + i, ready);
                            if (g > 0) e = std::max(e, le + 1);
                            if (g >= depth) e = std::max(e, ring[s]);
                            le = e;
                            if (++s == depth) s = 0;
                        }
                        c = std::max(c, le + 1);
                        for (uint64_t w = 0; w < words_per_burst; ++w) {
                            ring[slot] = c;
                            if (++slot == depth) slot = 0;
                        }
                    }
                    if (j == 0) r.first_cas = c;
                    cur = c + half;
                }
            }
            const uint64_t n = blk - block;
            if (n) {
                stats_.clocks.pacing += cur - cursor - n * half;
                stats_.clocks.data += n * half;
                stats_.row_hits += n;
                stats_.bursts += n;
                const uint64_t cas = cur - half;
                r.last_cas = cas;
                last_cas_ = cas;
                any_cas_ = true;
                last_write_ = write;
                use_counter_ += n;
                b.last_use = use_counter_;
                b.earliest_pre = std::max(b.earliest_pre, cas + (write ? c_.wr_to_pre : c_.rd_to_pre));
                cursor = cur;
                free_at_ = cur;
                if (posted) {
                    wdf_words_ = g;
                    wdf_last_entry_ = le;
                    wdf_slot_ = slot;
                }
                block = blk - 1;
                continue;
            }
        }

        uint64_t ready = 0;
        if (pace.ready && pace.granule_bytes) {
            // The burst carries the transfer's bytes [lo, hi); it waits for the latest of them.
            // (Granules are powers of two in practice: shift rather than divide, per burst.)
            const uint64_t lo = std::max(byte, addr) - addr, hi = std::min(byte + bb, addr + len) - addr;
            const uint64_t g0 = granule_shift >= 0 ? lo >> granule_shift : lo / pace.granule_bytes;
            const uint64_t g1 = granule_shift >= 0 ? (hi - 1) >> granule_shift : (hi - 1) / pace.granule_bytes;
            for (uint64_t g = g0; g <= g1 && g < pace.count; ++g) ready = std::max(ready, pace.ready[g]);
            if (g0 < pace.count) ready = std::max(pace.at_least, pace.offset + ready);
        }
        const uint64_t offered = ready;
        if (ready > cursor) {
            stats_.clocks.pacing += ready - cursor;
            cursor = ready;
        }

        // Refresh first: the counter may have fallen due while the last burst ran.
        const uint64_t after_refresh = next_refresh_ > cursor ? cursor : refresh_until(cursor);
        stats_.clocks.refresh += after_refresh - cursor;
        cursor = after_refresh;

        bank_state& b = banks_[bank];
        uint64_t cas_ready = cursor;
        if (b.open && b.row == row) {
            ++stats_.row_hits;
        } else {
            uint64_t act_ready = cursor;
            if (b.open) {
                ++stats_.row_misses;
                act_ready = precharge(b, cursor) + c_.trp;
            } else {
                ++stats_.row_empty;
                unsigned open = 0;
                bank_state* lru = nullptr;
                for (auto& o : banks_)
                    if (o.open) {
                        ++open;
                        if (!lru || o.last_use < lru->last_use) lru = &o;
                    }
                if (open >= policy_.max_open_rows && lru) precharge(*lru, cursor);
            }
            b.row = row;
            cas_ready = activate_time(bank, act_ready) + c_.trcd;
        }
        if (cas_ready > cursor) {
            stats_.clocks.row += cas_ready - cursor;
            cursor = cas_ready;
        }
        if (posted) {
            // The command was there at arrival (the row could open); the WRITE needs its data,
            // which crosses the UI a word a clock into the FIFO.
            const uint64_t data_in = enter(block - first_block, offered, wdf_words_, wdf_last_entry_, wdf_slot_) + 1;
            if (data_in > cursor) {
                stats_.clocks.pacing += data_in - cursor;
                cursor = data_in;
            }
        }
        if (any_cas_ && last_write_ != write) {
            const uint64_t ta = last_cas_ + (last_write_ ? c_.wr_to_rd : c_.rd_to_wr);
            if (ta > cursor) {
                stats_.clocks.turnaround += ta - cursor;
                cursor = ta;
            }
        }
        if (block == addr / bb) r.first_cas = cursor;
        // The bursts after this one in the same row, same direction, before the refresh
        // counter fires, are row hits issued back to back (CAS every BL/2): one step for
        // the run instead of one iteration each.
        const uint64_t row_last = (byte / ddr2_geometry::row_bytes + 1) * ddr2_geometry::row_bytes / bb - 1;
        uint64_t run = pace.ready ? 0 : std::min(last, row_last) - block;  // paced: burst by burst
        if (run && policy_.refresh && c_.trefi)
            run = std::min(run, next_refresh_ > cursor ? (next_refresh_ - cursor + half - 1) / half - 1 : 0);
        if (posted) {
            leave(wdf_slot_, cursor);
            // A run burst must find its data in the FIFO by its CAS; stop the run at the
            // first that would not (it then goes through the loop and waits).
            auto step = [&](uint64_t k) {
                uint64_t g = wdf_words_, last_entry = wdf_last_entry_;
                size_t slot = wdf_slot_;
                if (enter(block - first_block + k, 0, g, last_entry, slot) + 1 > cursor + k * half) return false;
                wdf_words_ = g;
                wdf_last_entry_ = last_entry;
                wdf_slot_ = slot;
                leave(slot, cursor + k * half);
                return true;
            };
            uint64_t placed = 0;
            if (run && step(1)) placed = 1;
            if (placed && run > 1) {
                // Bursts 2..run. Data enters and leaves a word a clock (BL/2 words a burst,
                // BL/2 clocks apart), so after burst 1 the entries follow the chain
                // max(arrival + i, last + 1) unless an exit holds one back; every exit of a
                // word `depth` earlier is at most m + BL/2 + n - 1 - depth for the last word
                // (m: burst 1's CAS, n: words left). When that cannot bind, skip the words.
                const uint64_t n = (run - 1) * words_per_burst;
                const uint64_t i_last = (block - first_block + run + 1) * words_per_burst - 1;
                const uint64_t m = cursor + half, c2 = cursor + 2 * half;
                const uint64_t chain = std::max(arrival + i_last, wdf_last_entry_ + n);
                if (m + half + n - 1 <= chain + depth) {
                    const uint64_t t0 = n > depth ? n - depth : 0;  // only the last `depth` exits matter
                    size_t slot = (wdf_slot_ + t0) % depth;
                    // Word t leaves with its burst, t / words_per_burst (counted, not divided).
                    uint64_t exit = c2 + half * (t0 / words_per_burst), w = t0 % words_per_burst;
                    uint64_t* const ring = wdf_exit_.data();
                    if (words_per_burst == 2 && w == 0 && slot % 2 == 0 && depth % 2 == 0) {
                        for (uint64_t t = t0; t < n; t += 2, exit += half) {  // a burst's pair at once
                            ring[slot] = exit;
                            ring[slot + 1] = exit;
                            slot = slot + 2 == depth ? 0 : slot + 2;
                        }
                    } else {
                        for (uint64_t t = t0; t < n; ++t) {
                            ring[slot] = exit;
                            if (++slot == depth) slot = 0;
                            if (++w == words_per_burst) {
                                w = 0;
                                exit += half;
                            }
                        }
                    }
                    wdf_words_ += n;
                    wdf_slot_ = (wdf_slot_ + n) % depth;
                    wdf_last_entry_ = chain;
                    placed = run;
                } else {
                    for (uint64_t k = 2; k <= run && step(k); ++k) placed = k;
                }
            }
            run = placed;
        }
        const uint64_t cas = cursor + run * half;  // the run's last CAS
        block += run;
        stats_.row_hits += run;
        r.last_cas = cas;
        last_cas_ = cas;
        any_cas_ = true;
        last_write_ = write;
        b.last_use = ++use_counter_;
        b.earliest_pre = std::max(b.earliest_pre, cas + (write ? c_.wr_to_pre : c_.rd_to_pre));
        stats_.bursts += run + 1;
        stats_.clocks.data += (run + 1) * half;
        cursor = cas + half;
        free_at_ = cursor;
    }
    r.done = r.last_cas + (write ? c_.wl : c_.cl) + half;
    r.accepted = posted ? wdf_last_entry_ + 1 : r.done;
    stats_.clocks.latency += r.done - cursor;
    stats_.busy_clocks += r.done - std::max(service_start, std::min(busy_until_, r.done));
    busy_until_ = std::max(busy_until_, r.done);
    if (write) {
        ++stats_.writes;
        stats_.bytes_written += len;
    } else {
        ++stats_.reads;
        stats_.bytes_read += len;
    }
    if (observer_) observer_->transfer(write, addr, len, arrival, r);
    return r;
}

}  // namespace hvp
