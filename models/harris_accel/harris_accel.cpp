#include "harris_accel.h"
#include "direct_data.h"
#include "host_workers.h"
#include "hvp/hw/memory_map.h"
#include "row_scheduler.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <deque>
#include <sstream>

using namespace sc_core;

namespace hvp {

namespace {

constexpr uint64_t ddr2_bytes = board::ddr2.size;  // the SODIMM behind the MIG, as the memory map has it

struct phase_shape {
    unsigned window;       // rows the module's window spans
    unsigned brs_per_row;  // 16-bit feeding BRs one input row occupies
    unsigned depth;
    bool drains;  // the pipeline empties after each row (accel_timing.h)
    unsigned in_offset, in_bytes, out_offset, out_bytes, out_bits;
};

phase_shape shape_of(uint32_t phase, const layout::row_layout& l, const accel_timing& t) {
    switch (phase) {
    case accel_regs::PHASE_SOGP:
        return {5, 1, t.sogp_depth, t.sogp_drains_per_row, l.raw_offset, l.raw_bytes, l.sogp_offset, l.sogp_bytes, 45};
    case accel_regs::PHASE_CM:
        return {5, 3, t.cm_depth, t.cm_drains_per_row, l.sogp_offset, l.sogp_bytes, l.cm_offset, l.cm_bytes, 32};
    default: return {7, 2, t.nms_depth, t.nms_drains_per_row, l.cm_offset, l.cm_bytes, 0, 0, 0};
    }
}

unsigned feeding_brs_of(uint32_t phase, const accel_timing& t) {
    switch (phase) {
    case accel_regs::PHASE_SOGP: return t.sogp_feeding_brs;
    case accel_regs::PHASE_CM: return t.cm_feeding_brs;
    default: return t.nms_feeding_brs;
    }
}

}  // namespace

harris_accel::harris_accel(sc_module_name name, sc_time clock_period, accel_arch arch, const accel_timing& timing)
    : register_device(name, clock_period), mem("mem"), arch_(arch), timing_(timing) {
    using namespace accel_regs;
    set_msg_type("harris_accel");
    if (!valid_data_buffer_bits(timing_.data_buffer_bits)) {
        SC_REPORT_ERROR(msg_type(),
                        (std::string(this->name()) + ": data_buffer_bits " + std::to_string(timing_.data_buffer_bits) +
                         " is not a multiple of the 256-bit DDR2 burst; 256 taken")
                            .c_str());
        timing_.data_buffer_bits = burst_bits;
    }
    // The paper's feeding BRs: 18 written 128 bits a clock by the MIG side and read
    // 16 bits a clock by the modules (wider writes than reads keep the pipeline fed).
    // The dedicated architecture gives each module its own set: 6 + 18 + 16.
    const unsigned count = arch == accel_arch::shared
                               ? std::max({timing_.sogp_feeding_brs, timing_.cm_feeding_brs, timing_.nms_feeding_brs})
                               : timing_.sogp_feeding_brs + timing_.cm_feeding_brs + timing_.nms_feeding_brs;
    const uint64_t depth_a = (uint64_t(timing_.max_width) * 16 + 127) / 128;
    for (unsigned i = 0; i < count; ++i)
        feeding_.emplace_back(
            new block_ram(("feeding_br_" + std::to_string(i)).c_str(), 128, 16, depth_a, clock_period));
    coord_[0].reset(new block_ram("coord_br_left", 32, 32, timing_.coord_capacity, clock_period));
    coord_[1].reset(new block_ram("coord_br_right", 32, 32, timing_.coord_capacity, clock_period));

    irq_from(status_, STATUS_DONE | STATUS_ERROR, ctrl_, CTRL_IRQ_EN);

    mem.register_invalidate_direct_mem_ptr(this, &harris_accel::invalidate_dmi);
    SC_HAS_PROCESS(harris_accel);
    SC_THREAD(thread);
}

unsigned harris_accel::block_ram_count() const {
    unsigned n = 0;
    for (const auto& b : feeding_) n += b->ramb36_count();
    return n + coord_[0]->ramb36_count() + coord_[1]->ramb36_count();
}

void harris_accel::fail(uint32_t code, const std::string& why) {
    error_ = code;
    status_ |= accel_regs::STATUS_ERROR;
    SC_REPORT_WARNING(msg_type(), (std::string(name()) + ": " + accel_regs::error_name(code) + ": " + why).c_str());
}

uint32_t harris_accel::check(const job& j) const {
    using namespace accel_regs;
    if (status_ & STATUS_BUSY) return ERR_BUSY;
    if (arch_ == accel_arch::shared ? j.phase > PHASE_NMS : j.phase != PHASE_ALL) return ERR_BAD_PHASE;
    if (j.width < 7 || j.width > timing_.max_width || j.height < 7 || j.height > board::max_image_rows)
        return ERR_BAD_SIZE;
    if (j.base % layout::ddr2_row_bytes || j.stride % layout::ddr2_row_bytes || j.stride == 0) return ERR_BAD_ADDRESS;
    if (uint64_t(j.base) + uint64_t(j.height - 1) * j.stride + layout::ddr2_row_bytes > ddr2_bytes)
        return ERR_BAD_ADDRESS;
    return ERR_NONE;
}

// After the register stored the write (all but START).
void harris_accel::write_ctrl(uint32_t v) {
    using namespace accel_regs;
    if (!(v & CTRL_START)) return;
    const job j{(v & CTRL_PHASE_MASK) >> CTRL_PHASE_SHIFT,
                (v & CTRL_IMAGE) ? 1u : 0u,
                base_,
                stride_,
                width_,
                height_,
                threshold_};
    if (const uint32_t e = check(j)) {
        std::ostringstream why;
        why << "phase " << j.phase << " image " << j.image << ", width " << j.width << ", height " << j.height
            << ", base 0x" << std::hex << j.base << ", stride 0x" << j.stride;
        fail(e, why.str());
        return;
    }
    error_ = ERR_NONE;
    status_ = (status_ & ~(STATUS_DONE | STATUS_ERROR | STATUS_OVERFLOW)) | STATUS_BUSY;
    pending_ = j;
    start_ev_.notify(SC_ZERO_TIME);
}

uint64_t harris_accel::to_clocks_ceil(const sc_time& t) const {
    const double c = t / clock_period();
    const uint64_t n = uint64_t(c);
    return (double(n) < c - 1e-9) ? n + 1 : n;
}

bool harris_accel::transfer(tlm::tlm_command cmd, uint64_t addr, uint8_t* data, uint32_t len, uint64_t at,
                            uint64_t& done, std::vector<sc_time>* ready, phase_stats& st, bool in_place) {
    tlm::tlm_generic_payload& tx = payload_.plain(cmd, addr, data, len, in_place);
    if (ready) payload_.pacing().ready.swap(*ready);  // lent to the extension for the call, given back below
    // The phase's clock `at`, from the current simulated time (which a MIG that keeps
    // time order may move during the call).
    const sc_time arrival = phase_t0_ + clock_cycles(at);
    sc_time delay = arrival > sc_time_stamp() ? arrival - sc_time_stamp() : SC_ZERO_TIME;
    mem->b_transport(tx, delay);
    if (ready) payload_.pacing().ready.swap(*ready);
    ++st.transactions;
    (cmd == tlm::TLM_READ_COMMAND ? st.bytes_read : st.bytes_written) += len;
    if (!tx.is_response_ok()) {
        std::ostringstream why;
        why << (cmd == tlm::TLM_READ_COMMAND ? "read" : "write") << " of " << len << " bytes at 0x" << std::hex << addr
            << ": " << tx.get_response_string();
        fail(accel_regs::ERR_MEMORY, why.str());
        return false;
    }
    bytes_moved_ += len;
    done = std::max(at, to_clocks_ceil(sc_time_stamp() + delay - phase_t0_));
    return true;
}

void harris_accel::store_corner(unsigned image, const harris::corner& c, phase_stats& st) {
    ++st.corners_found;
    if (st.corners_stored < timing_.coord_capacity) {
        const uint32_t e = accel_regs::coord_entry(uint32_t(c.row), uint32_t(c.col));
        coord_[image]->write(st.corners_stored * 4, &e, 4);
        ++st.corners_stored;
    } else {
        ++st.corners_dropped;
    }
}

// The paper's second option: one phase on one image, with 6, 18 or 16 feeding BRs.
// row_scheduler.h says when each row moves; this holds the rows and does the moves:
// input row i is read into the BR slot i % (window + 1), unpacked there into the
// BRs' 16-bit words as the module reads them, and the module's output rows wait
// (packed, buffers reused) for their writes. Its output (SOGP, CM) leaves as
// 256-bit data buffers, each offered to the MIG as soon as it is full: one paced
// write per row (or, in accurate mode, one write per buffer).
// What a shared phase works in, kept from phase to phase while the width and threshold
// stay: allocating the stages and slots for each of the six phases of a frame cost more
// than the phases' copies (glibc gave the heap's top back and faulted it in again).
struct harris_accel::workspace {
    uint32_t width, threshold;
    harris::sogp_stage sogp;
    harris::cm_stage cms;
    harris::nms_stage nms;
    std::vector<std::vector<uint8_t>> slot_data;
    std::vector<std::array<std::vector<int32_t>, 3>> slot_planes;
    std::vector<std::vector<uint32_t>> slot_cm;
    std::vector<std::vector<uint8_t>> spare_out;
    std::vector<uint16_t> raw_row;  // a raw row unpacked for the SOGP stage (a part of a split phase)
    workspace(uint32_t w, const harris::params& p)
        : width(w), threshold(p.threshold), sogp(w, p), cms(w, p), nms(w, p) {}
};

harris_accel::~harris_accel() = default;

harris_accel::workspace& harris_accel::workspace_for(uint32_t width, uint32_t threshold, unsigned part) {
    if (part_workspaces_.size() < part + 1) part_workspaces_.resize(part + 1);
    std::unique_ptr<workspace>& ws = part ? part_workspaces_[part] : workspace_;
    if (!ws || ws->width != width || ws->threshold != threshold) {
        harris::params p;
        p.threshold = threshold;
        ws.reset(new workspace(width, p));
    }
    return *ws;
}

void harris_accel::set_host_threads(unsigned threads, const std::atomic<int>* others_busy) {
    workers_.reset(threads > 1 ? new host_workers(threads, others_busy) : nullptr);
}

struct harris_accel::shared_phase final : row_mover {
    harris_accel& acc;
    const job& j;
    phase_stats& st;
    const layout::row_layout l;
    const phase_shape sh;
    const unsigned slots;
    const uint32_t w;
    const harris::params p;
    workspace& ws;
    harris::sogp_stage& sogp;
    harris::cm_stage& cms;
    harris::nms_stage& nms;
    // The input rows in their slots (when DMI is refused); the unpacked rows the CM and
    // NMS modules read in place.
    std::vector<std::vector<uint8_t>>& slot_data;
    std::vector<std::array<std::vector<int32_t>, 3>>& slot_planes;
    std::vector<std::vector<uint32_t>>& slot_cm;
    // Output rows the stage emitted, waiting for their write. `data` is where the row
    // was packed: its DDR2 row itself (DMI), or a buffer (reused).
    struct output_row {
        int row;
        uint8_t* data;
        std::vector<uint8_t> buffer;
    };
    std::deque<output_row> emitted;
    std::vector<std::vector<uint8_t>>& spare_out;
    // precompute(): the output rows in the order the module emitted them, how many each fed
    // row (and, last, the frame's end) emitted, and each input row's bytes in its DDR2 page.
    bool precomputed = false;
    std::deque<output_row> computed;
    std::vector<uint32_t> emitted_by_feed;
    std::vector<uint8_t*> computed_in;
    // When each 256-bit burst of a row's output can go to DDR2: depth + the pixels that fill
    // its data buffer (accel_timing.h, burst_ready_pixels).
    std::vector<sc_time> ready;
    bool widths_ok = true;
    const uint64_t overflow_before;
    uint64_t parts_overflow = 0;  // the overflow counted by the other parts' stages (precompute_parts)
    // Where output row `row` is packed: straight into DDR2 when DMI allows (its write,
    // timed in write_outputs, then copies nothing), else into a buffer.
    uint8_t* output_for(int row) {
        output_row o{row, acc.direct(tlm::TLM_WRITE_COMMAND, out_addr(row), sh.out_bytes), {}};
        if (!o.data) {
            o.buffer = out_buffer();
            o.data = o.buffer.data();
        }
        emitted.push_back(std::move(o));
        return emitted.back().data;
    }
    const harris::sogp_row_sink on_sogp = [this](int row, const harris::sogp_row& v) {
        widths_ok &= layout::pack_sogp(v.xx, v.yy, v.xy, w, output_for(row));
    };
    const harris::cm_row_sink on_cm = [this](int row, const uint32_t* v) { layout::pack_cm(v, w, output_for(row)); };
    const harris::corner_sink on_corner = [this](const harris::corner& c) { acc.store_corner(j.image, c, st); };

    void row_done(const row_span& s) override {
        if (acc.row_done_) acc.row_done_(s);
    }

    static harris::params params_for(uint32_t threshold) {
        harris::params p;
        p.threshold = threshold;
        return p;
    }

    shared_phase(harris_accel& a, const job& jb, phase_stats& s)
        : acc(a),
          j(jb),
          st(s),
          l(layout::layout_for(jb.width)),
          sh(shape_of(jb.phase, l, a.timing_)),
          slots(feeding_brs_of(jb.phase, a.timing_) / sh.brs_per_row),
          w(jb.width),
          p(params_for(jb.threshold)),
          ws(a.workspace_for(jb.width, jb.threshold)),
          sogp(ws.sogp),
          cms(ws.cms),
          nms(ws.nms),
          slot_data(ws.slot_data),
          slot_planes(ws.slot_planes),
          slot_cm(ws.slot_cm),
          spare_out(ws.spare_out),
          overflow_before(sogp.overflow().total() + cms.overflow().total()) {
        slot_data.resize(slots);
        for (auto& d : slot_data) d.resize(sh.in_bytes);
        if (jb.phase == accel_regs::PHASE_CM) {
            slot_planes.resize(std::max<std::size_t>(slot_planes.size(), slots));
            for (auto& pl : slot_planes)
                for (auto& v : pl) v.resize(w);
        }
        if (jb.phase == accel_regs::PHASE_NMS) {
            slot_cm.resize(std::max<std::size_t>(slot_cm.size(), slots));
            for (auto& v : slot_cm) v.resize(w);
        }
        if (sh.out_bytes) {
            const unsigned bursts = (sh.out_bytes + layout::burst_bytes - 1) / layout::burst_bytes;
            for (unsigned k = 0; k < bursts; ++k)
                ready.push_back(
                    acc.clock_cycles(sh.depth + burst_ready_pixels(k, acc.timing_.data_buffer_bits, sh.out_bits, w)));
        }
    }

    row_schedule_shape schedule_shape() const {
        row_schedule_shape s;
        s.width = w;
        s.height = j.height;
        s.window = sh.window;
        s.spare = slots - sh.window;
        s.depth = sh.depth;
        s.drains = sh.drains;
        s.columns_per_clock = acc.timing_.columns_per_clock;
        s.has_output = sh.out_bytes != 0;
        s.buffer_fill = sh.out_bits ? (acc.timing_.data_buffer_bits + sh.out_bits - 1) / sh.out_bits : 0;
        return s;
    }

    uint64_t row_addr(uint32_t r) const { return uint64_t(j.base) + uint64_t(r) * j.stride; }
    uint64_t out_addr(int r) const { return row_addr(uint32_t(r)) + sh.out_offset; }

    std::vector<uint8_t> out_buffer() {
        if (spare_out.empty()) return std::vector<uint8_t>(sh.out_bytes);
        std::vector<uint8_t> b = std::move(spare_out.back());
        spare_out.pop_back();
        b.resize(sh.out_bytes);  // a spare may come from the other phase
        return b;
    }
    // The stages' overflow counts go on from phase to phase: this phase's are the growth.
    uint64_t overflow() const {
        return sogp.overflow().total() + cms.overflow().total() - overflow_before + parts_overflow;
    }

    // The row lands in its slot's BRs as the transfer delivers it, unpacked from the DDR2 row
    // (DMI) or from the payload's buffer: the SOGP module reads its BR's 16-bit words, the CM
    // and NMS modules the unpacked planes in place. Those planes are what their BRs' words
    // (a 15-bit field in each, or the two halves of a CM) would hold; the words themselves
    // are not written, as nothing reads them (the feeding BRs have no bus port), which saves
    // three narrowing passes a CM row and two a NMS row. The slot's previous row was fed
    // long before (slots = window + 1).
    bool read_row(uint32_t i, uint64_t at, uint64_t& done) override {
        const uint64_t addr = row_addr(i) + sh.in_offset;
        if (precomputed)  // the module has had the row (precompute()): only its transfer is left
            return acc.transfer(tlm::TLM_READ_COMMAND, addr, computed_in[i], sh.in_bytes, at, done, nullptr, st, true);
        uint8_t* in = acc.direct(tlm::TLM_READ_COMMAND, addr, sh.in_bytes);
        const bool in_place = in != nullptr;
        if (!in_place) in = slot_data[i % slots].data();
        if (!acc.transfer(tlm::TLM_READ_COMMAND, addr, in, sh.in_bytes, at, done, nullptr, st, in_place)) return false;
        unpack_row(i, in);
        return true;
    }

    void unpack_row(uint32_t i, const uint8_t* in) {
        switch (j.phase) {
        case accel_regs::PHASE_SOGP:
            layout::unpack_raw(in, w, reinterpret_cast<uint16_t*>(acc.feeding_[(i % slots) * sh.brs_per_row]->data()));
            break;
        case accel_regs::PHASE_CM: {
            auto& pl = slot_planes[i % slots];
            layout::unpack_sogp(in, w, pl[0].data(), pl[1].data(), pl[2].data());
            break;
        }
        default: layout::unpack_cm(in, w, slot_cm[i % slots].data());
        }
    }

    // The module reads the row where it lies (it stays until the slot is reused).
    void feed_row(uint32_t i) override {
        if (precomputed) return release(emitted_by_feed[i]);
        push_row(i);
    }

    void push_row(uint32_t i) {
        switch (j.phase) {
        case accel_regs::PHASE_SOGP:
            sogp.push_row(reinterpret_cast<const uint16_t*>(acc.feeding_[(i % slots) * sh.brs_per_row]->data()), w,
                          on_sogp);
            break;
        case accel_regs::PHASE_CM: {
            const auto& pl = slot_planes[i % slots];
            cms.push_row_in_place(harris::sogp_row{pl[0].data(), pl[1].data(), pl[2].data()}, w, on_cm);
            break;
        }
        default: nms.push_row_in_place(slot_cm[i % slots].data(), w, on_corner);
        }
    }

    void end_frame() override {
        if (precomputed) return release(emitted_by_feed[j.height]);
        end_module_frame();
    }

    void end_module_frame() {
        switch (j.phase) {
        case accel_regs::PHASE_SOGP: sogp.end_frame(on_sogp); break;
        case accel_regs::PHASE_CM: cms.end_frame(on_cm); break;
        default: nms.end_frame();
        }
    }

    // The module's arithmetic for the whole phase first, when every input and output row lies
    // in a DMI grant: row after row, in the order the schedule feeds them (row i into slot
    // i % slots, then fed), unpacked from and packed into the DDR2 pages. schedule_rows then
    // only times the transfers, and hands each output row to its write when the schedule feeds
    // the row that produced it. Bytes, corners and clocks are those of computing row by row:
    // the rows, their order and the stage are the same, the transfers are the same calls, a
    // transfer to a granted page cannot fail, and nothing else writes a phase's input fields or
    // reads its output field while it runs (the firmware gives each phase its own buffers).
    // What changes is the host's work: the arithmetic runs in one stretch instead of being cut,
    // mid-row, by each of the MIG's time-order holds (mig.h), which switched the other
    // initiators in and out and cost a refill of the caches with this code and these rows.
    // Without the grants (accurate mode, a target without DMI) the phase computes row by row.
    bool precompute() {
        computed_in.assign(j.height, nullptr);
        std::vector<uint8_t*> out(j.height, nullptr);
        for (uint32_t i = 0; i < j.height; ++i) {
            computed_in[i] = acc.direct(tlm::TLM_READ_COMMAND, row_addr(i) + sh.in_offset, sh.in_bytes);
            if (!computed_in[i]) return false;
            if (sh.out_bytes && !(out[i] = acc.direct(tlm::TLM_WRITE_COMMAND, out_addr(int(i)), sh.out_bytes)))
                return false;
        }
        emitted_by_feed.assign(j.height + 1, 0);
        // With host threads, twice as many bands as threads, taken by whichever thread is free
        // (host_workers.h): a thread the host runs late then leaves its share to the others.
        // Without, the whole frame is one band.
        const unsigned parts =
            acc.workers_ ? std::max(1u, std::min(2 * acc.workers_->threads(), j.height / min_part_rows)) : 1;
        return precompute_parts(parts, out);
    }

    // precompute() in bands, on several host threads (host_workers.h,
    // harris_accel::set_host_threads): the phase's rows cut into `parts` bands, each computed by a stage of its own
    // from the input rows its window needs (sh.window / 2 more on each side of the band, as a window reaches no
    // further), keeping only the band's own outputs and corners. A stage's output row depends on the rows in its window
    // alone, so every kept row is the one the whole frame gives; it is emitted at the same feed (a band starts with the
    // rows before it, the last band ends the frame as the whole frame does), and the bands joined in order are the
    // whole frame's output and corner order. Overflow is counted in the rows a stage computes, which are its band's
    // (the extra rows are only fed, or emitted as the border's zeros and dropped). So bytes, corners, counts and clocks
    // are those of one thread, whatever the number of threads.
    static constexpr uint32_t min_part_rows = 32;
    struct part_output {
        std::vector<std::pair<int, uint32_t>> rows;  // kept output rows, each with the feed that emitted it
        std::vector<harris::corner> corners;
        bool widths_ok = true;
        uint64_t overflow = 0;
    };

    // Rows [from, to) of the phase with workspace `pw`: no SystemC, no DMI lookup (the
    // pointers are in computed_in and out), nothing shared with the other parts but the
    // input rows, which every part only reads.
    void compute_part(workspace& pw, uint32_t from, uint32_t to, const std::vector<uint8_t*>& out, part_output& po) {
        const uint32_t halo = sh.window / 2;
        const uint32_t first = from >= halo ? from - halo : 0;
        const uint32_t end = to == j.height ? j.height : std::min(j.height, to + halo);
        const uint64_t overflow_at_start = pw.sogp.overflow().total() + pw.cms.overflow().total();
        uint32_t feed = first;
        auto kept = [&](int stage_row) {
            const int row = stage_row + int(first);
            return row >= int(from) && row < int(to) ? row : -1;
        };
        const harris::sogp_row_sink on_part_sogp = [&](int r, const harris::sogp_row& v) {
            const int row = kept(r);
            if (row < 0) return;
            po.widths_ok &= layout::pack_sogp(v.xx, v.yy, v.xy, w, out[row]);
            po.rows.emplace_back(row, feed);
        };
        const harris::cm_row_sink on_part_cm = [&](int r, const uint32_t* v) {
            const int row = kept(r);
            if (row < 0) return;
            layout::pack_cm(v, w, out[row]);
            po.rows.emplace_back(row, feed);
        };
        const harris::corner_sink on_part_corner = [&](const harris::corner& c) {
            harris::corner at = c;
            at.row += int(first);
            if (at.row >= int(from) && at.row < int(to)) po.corners.push_back(at);
        };
        pw.raw_row.resize(w);
        if (j.phase == accel_regs::PHASE_CM) {
            pw.slot_planes.resize(std::max<std::size_t>(pw.slot_planes.size(), slots));
            for (auto& pl : pw.slot_planes)
                for (auto& v : pl) v.resize(w);
        }
        if (j.phase == accel_regs::PHASE_NMS) {
            pw.slot_cm.resize(std::max<std::size_t>(pw.slot_cm.size(), slots));
            for (auto& v : pw.slot_cm) v.resize(w);
        }
        for (; feed < end; ++feed) {
            // The next input row, and the output row the next feed emits, while this one is
            // computed (direct_data.h).
            if (feed + 1 < end) prefetch_bytes(computed_in[feed + 1], sh.in_bytes, false);
            if (sh.out_bytes && feed + 1 >= from + halo && feed + 1 - halo < to)
                prefetch_bytes(out[feed + 1 - halo], sh.out_bytes, true);
            const uint8_t* in = computed_in[feed];
            switch (j.phase) {
            case accel_regs::PHASE_SOGP:
                layout::unpack_raw(in, w, pw.raw_row.data());
                pw.sogp.push_row(pw.raw_row.data(), w, on_part_sogp);
                break;
            case accel_regs::PHASE_CM: {
                auto& pl = pw.slot_planes[feed % slots];
                layout::unpack_sogp(in, w, pl[0].data(), pl[1].data(), pl[2].data());
                pw.cms.push_row_in_place(harris::sogp_row{pl[0].data(), pl[1].data(), pl[2].data()}, w, on_part_cm);
                break;
            }
            default: {
                uint32_t* cm = pw.slot_cm[feed % slots].data();
                layout::unpack_cm(in, w, cm);
                pw.nms.push_row_in_place(cm, w, on_part_corner);
            }
            }
        }
        // The frame's end: the last band's bottom border, and for the others a reset of
        // the stage (what it emits then lies past the band).
        feed = j.height;
        switch (j.phase) {
        case accel_regs::PHASE_SOGP: pw.sogp.end_frame(on_part_sogp); break;
        case accel_regs::PHASE_CM: pw.cms.end_frame(on_part_cm); break;
        default: pw.nms.end_frame();
        }
        po.overflow = pw.sogp.overflow().total() + pw.cms.overflow().total() - overflow_at_start;
    }

    bool precompute_parts(unsigned parts, const std::vector<uint8_t*>& out) {
        std::vector<part_output> po(parts);
        std::vector<workspace*> pws(parts);
        for (unsigned k = 0; k < parts; ++k) pws[k] = k ? &acc.workspace_for(w, j.threshold, k) : &ws;
        const auto band = [&](unsigned k) {
            compute_part(*pws[k], uint32_t(uint64_t(j.height) * k / parts),
                         uint32_t(uint64_t(j.height) * (k + 1) / parts), out, po[k]);
        };
        if (parts > 1)
            acc.workers_->run(parts, band);
        else
            band(0);
        for (unsigned k = 0; k < parts; ++k) {
            for (const auto& [row, feed] : po[k].rows) {
                computed.push_back(output_row{row, out[row], {}});
                ++emitted_by_feed[feed];
            }
            for (const auto& c : po[k].corners) acc.store_corner(j.image, c, st);
            widths_ok &= po[k].widths_ok;
            if (k) parts_overflow += po[k].overflow;  // part 0's stages are ws's, which overflow() reads
        }
        if (parts > 1) ++acc.banded_phases_;
        precomputed = true;
        return true;
    }

    // The next n precomputed output rows wait for their write.
    void release(uint32_t n) {
        for (; n; --n) {
            emitted.push_back(std::move(computed.front()));
            computed.pop_front();
        }
    }

    bool write_outputs(uint64_t at, bool paced, uint64_t& done) override {
        done = at;
        while (!emitted.empty()) {
            output_row& o = emitted.front();
            const bool in_place = o.buffer.empty();
            uint64_t d = 0;
            const uint64_t addr = out_addr(o.row);
            if (paced && acc.timing_.per_buffer_writes) {
                // One write a data buffer: its bursts are ready together.
                const std::size_t per_buffer = acc.timing_.data_buffer_bits / burst_bits;
                for (std::size_t k = 0; k < ready.size(); k += per_buffer) {
                    const uint32_t off = uint32_t(k) * layout::burst_bytes;
                    const uint32_t len =
                        std::min<uint32_t>(uint32_t(per_buffer) * layout::burst_bytes, sh.out_bytes - off);
                    if (!acc.transfer(tlm::TLM_WRITE_COMMAND, addr + off, o.data + off, len,
                                      at + acc.to_clocks_ceil(ready[k]), d, nullptr, st, in_place))
                        return false;
                    done = std::max(done, d);
                }
            } else {
                if (!acc.transfer(tlm::TLM_WRITE_COMMAND, addr, o.data, sh.out_bytes, at, d, paced ? &ready : nullptr,
                                  st, in_place))
                    return false;
                done = std::max(done, d);
            }
            if (!in_place) spare_out.push_back(std::move(o.buffer));
            emitted.pop_front();
        }
        return true;
    }
};

bool harris_accel::run_shared(const job& j, phase_stats& st) {
    const bool ok = run_shared_phase(j, st);
    if (!ok) workspace_.reset();  // a phase that stopped half-way left its stage in mid-frame
    return ok;
}

bool harris_accel::run_shared_phase(const job& j, phase_stats& st) {
    shared_phase phase(*this, j, st);
    phase.precompute();
    row_schedule_clocks c;
    const bool ok = schedule_rows(phase.schedule_shape(), phase, c);
    st.cycles = c.cycles;
    st.pixels = c.pixels;
    st.drain = c.drain;
    st.initial_fill = c.initial_fill;
    st.fill_wait = c.fill_wait;
    st.mem_stall = c.mem_stall;
    st.final_writes = c.final_writes;
    st.rows = c.rows;
    if (!ok) return false;
    if (!phase.widths_ok) st.overflow = 1;
    st.overflow += phase.overflow();
    return true;
}

// The paper's first option: SOGP, CM and NMS each with their own BRs, all running
// at once on one image. Only the raw rows come from DDR2; SOGPs and CMs pass from
// module to module through BRs. A row slot lasts as long as the slowest module's
// row (width + deepest pipeline); the modules trail each other by the rows their
// windows need.
bool harris_accel::run_dedicated(const job& j, phase_stats& st) {
    const layout::row_layout l = layout::layout_for(j.width);
    const uint32_t w = j.width, h = j.height;
    harris::params p;
    p.threshold = j.threshold;
    harris::sogp_stage sogp(w, p);
    harris::cm_stage cms(w, p);
    harris::nms_stage nms(w, p);
    const harris::corner_sink on_corner = [&](const harris::corner& c) { store_corner(j.image, c, st); };
    const harris::cm_row_sink on_cm = [&](int, const uint32_t* v) { nms.push_row(v, w, on_corner); };
    const harris::sogp_row_sink on_sogp = [&](int, const harris::sogp_row& v) { cms.push_row(v, w, on_cm); };

    // The raw rows go through the SOGP module's own BRs (feeding_[0 .. sogp_feeding_brs - 1]).
    std::vector<std::vector<uint8_t>> raw(h, std::vector<uint8_t>(l.raw_bytes));
    std::vector<uint64_t> filled(h, 0);
    auto read_row = [&](uint32_t i, uint64_t at) {
        return transfer(tlm::TLM_READ_COMMAND, uint64_t(j.base) + uint64_t(i) * j.stride + l.raw_offset, raw[i].data(),
                        l.raw_bytes, at, filled[i], nullptr, st);
    };
    auto feed = [&](uint32_t i) {
        uint16_t* br = reinterpret_cast<uint16_t*>(feeding_[i % timing_.sogp_feeding_brs]->data());
        layout::unpack_raw(raw[i].data(), w, br);
        sogp.push_row(br, w, on_sogp);
        std::vector<uint8_t>().swap(raw[i]);
    };
    // A slot lasts the columns plus the longest drain of the modules that drain each
    // row; a module that streams rows back to back drains once, after the last slot.
    const accel_timing& tm = timing_;
    const unsigned depth =
        std::max({tm.sogp_drains_per_row ? tm.sogp_depth : 0u, tm.cm_drains_per_row ? tm.cm_depth : 0u,
                  tm.nms_drains_per_row ? tm.nms_depth : 0u});
    const unsigned final_drain =
        std::max({tm.sogp_drains_per_row ? 0u : tm.sogp_depth, tm.cm_drains_per_row ? 0u : tm.cm_depth,
                  tm.nms_drains_per_row ? 0u : tm.nms_depth});
    const uint64_t columns = w / timing_.columns_per_clock;
    const uint64_t slot = columns + depth;

    uint64_t t = 0;
    for (uint32_t i = 0; i < 5; ++i) {
        if (!read_row(i, 0)) return false;
        t = std::max(t, filled[i]);
    }
    st.initial_fill = t;
    for (uint32_t i = 0; i < 4; ++i) feed(i);
    // One slot per SOGP row (raw rows 4 .. h-1 complete one window each), then the
    // slots in which CM (2 rows behind SOGP) and NMS (3 rows behind CM) finish.
    for (uint32_t i = 4; i < h; ++i) {
        const uint64_t start = std::max(t, filled[i]);
        st.fill_wait += start - t;
        if (i + 1 < h && !read_row(i + 1, start)) return false;
        feed(i);
        if (row_done_) row_done_({i, i == 4 ? 0 : t, i == 4 ? start : start - t, columns, depth, 0});
        t = start + slot;
        ++st.rows;
    }
    sogp.end_frame(on_sogp);
    cms.end_frame(on_cm);
    nms.end_frame();
    const uint64_t slots = st.rows + 2 + 3;
    for (uint32_t k = 0; row_done_ && k < 5; ++k)  // CM and NMS finish the frame
        row_done_({h + k, t + k * slot, 0, columns, depth + (k == 4 ? final_drain : 0), 0});
    t += 5 * slot + final_drain;
    st.pixels = slots * columns;
    st.drain = slots * depth + final_drain;
    st.cycles = t;
    st.overflow = sogp.overflow().total() + cms.overflow().total();
    return true;
}

void harris_accel::thread() {
    using namespace accel_regs;
    for (;;) {
        wait(start_ev_);
        const job j = pending_;
        phase_stats st;
        st.phase = j.phase;
        st.image = j.image;
        if (j.phase == PHASE_NMS || j.phase == PHASE_ALL) {
            // A new NMS run refills the image's coordinate BR from entry 0.
            std::vector<uint8_t> zero(std::size_t(timing_.coord_capacity) * 4, 0);
            coord_[j.image]->write(0, zero.data(), zero.size());
        }
        if (phase_start_) phase_start_(j.phase, j.image);
        phase_t0_ = sc_time_stamp();
        const bool ok = arch_ == accel_arch::shared ? run_shared(j, st) : run_dedicated(j, st);
        const sc_time end = phase_t0_ + clock_cycles(st.cycles);
        if (ok && end > sc_time_stamp()) wait(end - sc_time_stamp());
        last_ = st;
        if (j.phase == PHASE_NMS || j.phase == PHASE_ALL)  // its coordinate BR was refilled, even if it failed
            corners_ = {uint32_t(st.corners_found), uint32_t(st.corners_stored), uint32_t(st.corners_dropped)};
        status_ &= ~STATUS_BUSY;
        if (ok) {
            status_ |= STATUS_DONE;
            if (st.overflow) {
                status_ |= STATUS_OVERFLOW;
                SC_REPORT_WARNING(msg_type(), (std::string(name()) + ": " + std::to_string(st.overflow) +
                                               " values did not fit their hardware widths")
                                                  .c_str());
            }
            if (phase_done_) phase_done_(st);
        }
    }
}

}  // namespace hvp
