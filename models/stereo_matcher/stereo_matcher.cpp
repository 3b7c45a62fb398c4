#include "stereo_matcher.h"

#include "hvp/hw/harris_accel_regs.h"
#include "hvp/hw/memory_map.h"
#include "payload.h"
#include "row_layout.h"

#include <algorithm>
#include <sstream>
#include <utility>

using namespace sc_core;

namespace hvp {

namespace {

uint64_t ceil_div(uint64_t a, uint64_t b) { return (a + b - 1) / b; }

// Raster order, inside the image: what the coordinate BRs hold after NMS.
bool valid_list(const std::vector<harris::corner>& cs, uint32_t w, uint32_t h) {
    for (std::size_t i = 0; i < cs.size(); ++i) {
        if (uint32_t(cs[i].row) >= h || uint32_t(cs[i].col) >= w) return false;
        if (i && (cs[i].row < cs[i - 1].row || (cs[i].row == cs[i - 1].row && cs[i].col <= cs[i - 1].col)))
            return false;
    }
    return true;
}

}  // namespace

stereo_matcher::stereo_matcher(sc_module_name name, sc_time clock_period, const stereo_timing& timing)
    : register_device(name, clock_period), mem("mem"), timing_(timing) {
    using namespace stereo_regs;
    set_msg_type("stereo_matcher");
    timing_.result_entries = std::clamp(timing_.result_entries, 1u, max_result_entries);
    result_.reset(new block_ram("result_br", 32, 32, uint64_t(timing_.result_entries) * result_words, clock_period));
    capacity_ = timing_.result_entries;
    limit_ = timing_.result_entries;
    irq_from(status_, STATUS_DONE | STATUS_ERROR, ctrl_, CTRL_IRQ_EN);
    SC_HAS_PROCESS(stereo_matcher);
    SC_THREAD(thread);
}

void stereo_matcher::fail(uint32_t code, const std::string& why) {
    error_ = code;
    status_ |= stereo_regs::STATUS_ERROR;
    SC_REPORT_WARNING(msg_type(), (std::string(name()) + ": " + stereo_regs::error_name(code) + ": " + why).c_str());
}

uint32_t stereo_matcher::check(job& j) const {
    using namespace stereo_regs;
    if (status_ & STATUS_BUSY) return ERR_BUSY;
    if (j.width < 7 || j.width > std::min(timing_.max_width, layout::max_width()) || j.height < 7 ||
        j.height > board::max_image_rows)
        return ERR_BAD_SIZE;
    const uint64_t last_row = uint64_t(j.height - 1) * j.stride + layout::ddr2_row_bytes;
    for (uint32_t base : {j.left_base, j.right_base})
        if (base % layout::ddr2_row_bytes || j.stride % layout::ddr2_row_bytes || j.stride == 0 ||
            base + last_row > board::ddr2.size)
            return ERR_BAD_ADDRESS;
    try {
        j.p.validate();
    } catch (const std::invalid_argument&) {
        return ERR_BAD_PARAMS;
    }
    if (j.limit < 1 || j.limit > timing_.result_entries) return ERR_BAD_PARAMS;
    if (j.left_count > accel_regs::coord_entries || j.right_count > accel_regs::coord_entries) return ERR_BAD_CORNERS;
    if ((j.left_count || j.right_count) && !(coord_[0] && coord_[1])) return ERR_BAD_CORNERS;
    // The lists themselves, as a refused start too (nothing of the last run is lost): counts
    // within the BRs as built, corners inside the image and in raster order.
    const bool relax = j.p.algo == stereo::algorithm::relaxation;
    const uint32_t count[2] = {j.left_count, relax ? j.right_count : 0};
    std::vector<harris::corner>* list[2] = {&j.left, &j.right};
    for (unsigned i = 0; i < 2; ++i) {
        if (!count[i]) continue;
        if (uint64_t(count[i]) * 4 > coord_[i]->size_bytes()) return ERR_BAD_CORNERS;
        *list[i] = corners_of(i, count[i]);
        if (!valid_list(*list[i], j.width, j.height)) return ERR_BAD_CORNERS;
    }
    return ERR_NONE;
}

void stereo_matcher::write_ctrl(uint32_t v) {
    using namespace stereo_regs;
    if (!(v & CTRL_START)) return;
    job j{};
    stereo::params& p = j.p;
    p.algo = (v & CTRL_RELAXATION) ? stereo::algorithm::relaxation : stereo::algorithm::search;
    p.cost = (v & CTRL_CENSUS) ? stereo::cost_kind::census : stereo::cost_kind::sad;
    p.subpixel = (v & CTRL_SUBPIXEL) != 0;
    p.window = int(window_.get());
    p.min_disparity = int(disparity_ & 0xFF);
    p.max_disparity = int((disparity_ >> 8) & 0xFF);
    p.uniqueness_q8 = int(search_ & 0x1FF);
    const uint32_t lr = (search_ >> 16) & 0xF;
    p.lr_tolerance = lr == lr_off ? -1 : int(lr);
    p.row_tolerance = int(relax_a_ & 7);
    p.max_candidates = int((relax_a_ >> 8) & 0x3F);
    p.cost_shift = int((relax_a_ >> 16) & 0xF);
    p.support_tolerance = int((relax_a_ >> 24) & 7);
    p.iterations = int(relax_b_ & 0x7F);
    p.radius = int((relax_b_ >> 8) & 0x3F);
    p.a_q4 = int((relax_b_ >> 16) & 0xFF);
    p.b_q4 = int(relax_b_ >> 24);
    p.accept_q15 = int(accept_.get());
    j.left_base = left_base_;
    j.right_base = right_base_;
    j.stride = stride_;
    j.width = width_;
    j.height = height_;
    j.left_count = left_count_;
    j.right_count = right_count_;
    j.limit = limit_;
    if (const uint32_t e = check(j)) {
        std::ostringstream why;
        why << stereo::to_string(p.algo) << ", " << j.width << "x" << j.height << ", corners " << j.left_count << "/"
            << j.right_count << ", window " << p.window << ", disparities " << p.min_disparity << ".."
            << p.max_disparity << ", result limit " << j.limit;
        if (e == ERR_BAD_PARAMS) try {
                p.validate();
            } catch (const std::invalid_argument& x) {
                why << " (" << x.what() << ")";
            }
        if (e == ERR_BAD_CORNERS)
            why << " (a count above a coordinate BR's entries, a corner outside the image or out of raster order)";
        fail(e, why.str());
        return;
    }
    error_ = ERR_NONE;
    status_ = (status_ & ~(STATUS_DONE | STATUS_ERROR | STATUS_DROPPED)) | STATUS_BUSY;
    pending_ = j;
    start_ev_.notify(SC_ZERO_TIME);
}

std::vector<harris::corner> stereo_matcher::corners_of(unsigned image, uint32_t count) const {
    std::vector<uint32_t> entries(count);
    if (count) coord_[image]->read(0, entries.data(), uint64_t(count) * 4);
    std::vector<harris::corner> out;
    out.reserve(count);
    for (uint32_t e : entries) out.push_back({int32_t(accel_regs::coord_row(e)), int32_t(accel_regs::coord_col(e)), 0});
    return out;
}

// One raw row of one image from DDR2 into the band (here: into the whole picture,
// of which the matcher only ever touches the band's rows), issued `at` clocks after
// the start; `done` is the clock its data is in.
bool stereo_matcher::read_row(const job& j, unsigned image, uint32_t row, uint64_t at, uint64_t& done,
                              harris::image555& img, stereo_stats& st) {
    const layout::row_layout l = layout::layout_for(j.width);
    std::vector<uint8_t> raw(l.raw_bytes);
    tlm::tlm_generic_payload tx;
    const uint64_t addr = uint64_t(image ? j.right_base : j.left_base) + uint64_t(row) * j.stride + l.raw_offset;
    set_plain_payload(tx, tlm::TLM_READ_COMMAND, addr, raw.data(), l.raw_bytes);
    // The run's clock `at`, from the current simulated time (which a MIG that keeps
    // time order may move during the call).
    const sc_time arrival = run_t0_ + clock_cycles(at);
    sc_time delay = arrival > sc_time_stamp() ? arrival - sc_time_stamp() : SC_ZERO_TIME;
    mem->b_transport(tx, delay);
    ++st.transactions;
    st.bytes_read += l.raw_bytes;
    if (!tx.is_response_ok()) {
        std::ostringstream why;
        why << "read of " << l.raw_bytes << " bytes at 0x" << std::hex << addr << ": " << tx.get_response_string();
        fail(stereo_regs::ERR_MEMORY, why.str());
        return false;
    }
    bytes_read_ += l.raw_bytes;
    const double c = (sc_time_stamp() + delay - run_t0_) / clock_period();
    done = std::max<uint64_t>(at, uint64_t(c) + (double(uint64_t(c)) < c - 1e-9 ? 1 : 0));
    layout::unpack_raw(raw.data(), j.width, &img.pixels[std::size_t(row) * j.width]);
    return true;
}

// The run, clock by clock in buckets (stereo_stats). Left corners are taken in the
// order of their BR (raster order), one at a time:
//  - the rows a corner's windows may touch (its row +- half the window, +- the row
//    tolerance for relaxation) must be in the band BRs of both images: rows are read
//    from DDR2 in order, left then right, back to back, skipping rows no corner needs;
//    the band holds 2 (half + tolerance) + 2 rows an image, so a row is read only once
//    the row `band` above it is no longer needed (the last corner that could use it is done);
//  - 1 clock reads the corner from its coordinate BR;
//  - search: each scan (left to right, then right to left for the consistency check)
//    takes `window` clocks to fill the sliding window's columns, one clock per
//    `cost_lanes` costs, then `cost_depth` clocks before its minimum is known;
//  - relaxation: the right BR is read one entry a clock from the first entry of the
//    corner's row band to its last, each candidate's cost takes `window` clocks (one
//    column a clock: corner-to-corner windows do not slide), then `cost_depth` clocks
//    and one clock per label for its initial-probability division; each sweep takes one
//    clock per `support_lanes` support terms, one per division, then `update_depth`;
//    after the sweeps one clock per left corner picks its label.
// Matches go to the result BR as they are decided, in the shadow of the next corner.
bool stereo_matcher::run(const job& j, stereo_stats& st) {
    const bool relax = j.p.algo == stereo::algorithm::relaxation;
    st.relaxation = relax;
    const std::vector<harris::corner>& left = j.left;  // checked at START (check)
    const std::vector<harris::corner>& right = j.right;
    st.left_corners = left.size();
    st.right_corners = right.size();
    const int half = j.p.window / 2, reach = half + (relax ? j.p.row_tolerance : 0);
    const int band = 2 * reach + 2;
    const int h = int(j.height);
    std::vector<bool> needed(j.height, false);
    for (const auto& c : left)
        for (int r = std::max(0, c.row - reach); r <= std::min(h - 1, c.row + reach); ++r)
            needed[std::size_t(r)] = true;

    harris::image555 limg(j.width, j.height), rimg(j.width, j.height);
    // Rows in flight: the next to read, when the port is free, the clock the last one landed.
    int next_row = 0;
    uint64_t port_free = 0;
    std::vector<std::pair<int, uint64_t>> finished;  // (row, finish clock) of each corner done
    auto release = [&](int row) -> uint64_t {        // when band row `row` may be overwritten
        if (row < 0) return 0;
        uint64_t t = 0;
        for (auto it = finished.rbegin(); it != finished.rend(); ++it)
            if (it->first <= row + reach) {
                t = it->second;
                break;
            }
        return t;
    };
    auto rows_up_to = [&](int last) -> bool {
        for (; next_row <= std::min(last, h - 1); ++next_row) {
            if (!needed[std::size_t(next_row)]) continue;
            uint64_t at = std::max(port_free, release(next_row - band)), d = 0;
            if (!read_row(j, 0, uint32_t(next_row), at, d, limg, st)) return false;
            if (!read_row(j, 1, uint32_t(next_row), d, port_free, rimg, st)) return false;
            ++st.rows_read;
        }
        return true;
    };
    uint64_t t = 0;
    auto wait_rows = [&](const harris::corner& c) -> bool {
        if (!rows_up_to(c.row + reach)) return false;
        if (port_free > t) {
            st.mem_wait += port_free - t;
            t = port_free;
        }
        return true;
    };
    const uint64_t w = uint64_t(j.p.window);
    std::vector<stereo::match> matches;
    if (!relax) {
        const stereo::search_matcher m(limg, rimg, j.p);
        for (const auto& c : left) {
            if (!wait_rows(c)) return false;
            t += 1;
            st.coord_reads += 1;
            const uint64_t before = st.work.candidates;
            if (auto r = m.match_corner(c.row, c.col, st.work)) matches.push_back(*r);
            // The left-to-right scan's length; the rest were the consistency check's.
            const bool fits = c.row >= half && c.col >= half && c.row + half < h && c.col + half < int(j.width);
            const uint64_t n = st.work.candidates - before;
            const uint64_t n1 =
                fits ? uint64_t(std::max(0, std::min(j.p.max_disparity, c.col - half) - j.p.min_disparity + 1)) : 0;
            for (uint64_t scan : {std::min(n, n1), n - std::min(n, n1)}) {
                if (!scan) continue;
                const uint64_t costs = ceil_div(scan, timing_.cost_lanes);
                st.fill += w;
                st.busy += costs;
                st.drain += timing_.cost_depth;
                t += w + costs + timing_.cost_depth;
            }
            finished.emplace_back(c.row, t);
        }
    } else {
        stereo::relaxation_matcher m(limg, rimg, right, j.p);
        std::size_t first = 0;  // the right BR's read pointer: rows above the band are passed once
        for (const auto& c : left) {
            if (!wait_rows(c)) return false;
            t += 1;
            st.coord_reads += 1;
            uint64_t scanned = 0;
            for (; first < right.size() && right[first].row < c.row - j.p.row_tolerance; ++first) ++scanned;
            for (std::size_t k = first; k < right.size() && right[k].row <= c.row + j.p.row_tolerance; ++k) ++scanned;
            const stereo::work_counts before = st.work;
            m.add_left(c, st.work);
            const uint64_t cands = st.work.candidates - before.candidates;
            const uint64_t divs = st.work.divisions - before.divisions;
            st.scan += scanned;
            t += scanned;
            if (cands) {
                const uint64_t costs = ceil_div(cands * w, timing_.cost_lanes);
                st.busy += costs + divs;
                st.drain += timing_.cost_depth;
                t += costs + divs + timing_.cost_depth;
            }
            finished.emplace_back(c.row, t);
        }
        for (int i = 0; i < j.p.iterations; ++i) {
            const stereo::work_counts before = st.work;
            m.iterate(st.work);
            const uint64_t terms = st.work.support_terms - before.support_terms;
            const uint64_t divs = st.work.divisions - before.divisions;
            const uint64_t clocks = ceil_div(terms, timing_.support_lanes) + divs;
            if (!clocks) continue;  // no corner has a label: nothing enters the update pipeline to drain
            st.busy += clocks;
            st.drain += timing_.update_depth;
            t += clocks + timing_.update_depth;
        }
        st.accept = left.size();
        t += left.size();
        matches = m.accepted();
    }
    // The result BR: the first `limit` matches, in the order of the left corners.
    st.matches_found = matches.size();
    for (const auto& mt : matches) {
        if (st.matches_stored >= j.limit) {
            ++st.matches_dropped;
            continue;
        }
        using namespace stereo_regs;
        const uint32_t e[result_words] = {accel_regs::coord_entry(uint32_t(mt.left_row), uint32_t(mt.left_col)),
                                          accel_regs::coord_entry(uint32_t(mt.right_row), uint32_t(mt.right_col)),
                                          result_word2(uint32_t(mt.disparity_q4), mt.score)};
        result_->write(st.matches_stored * result_entry_bytes, e, sizeof e);
        ++st.matches_stored;
    }
    st.cycles = t;
    return true;
}

void stereo_matcher::thread() {
    using namespace stereo_regs;
    for (;;) {
        wait(start_ev_);
        const job j = std::move(pending_);
        stereo_stats st;
        if (run_start_) run_start_();
        run_t0_ = sc_time_stamp();
        const bool ok = run(j, st);
        const sc_time end = run_t0_ + clock_cycles(st.cycles);
        if (ok && end > sc_time_stamp()) wait(end - sc_time_stamp());
        last_ = st;
        status_ &= ~STATUS_BUSY;
        if (ok) {
            status_ |= STATUS_DONE;
            if (st.matches_dropped) {
                status_ |= STATUS_DROPPED;
                SC_REPORT_WARNING(msg_type(),
                                  (std::string(name()) + ": " + std::to_string(st.matches_found) + " matches found, " +
                                   std::to_string(st.matches_dropped) + " did not fit the result BR")
                                      .c_str());
            }
            if (run_done_) run_done_(st);
        }
    }
}

}  // namespace hvp
