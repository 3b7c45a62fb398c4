#include "run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>

namespace hvp {
namespace {

using ojson = nlohmann::ordered_json;

const char* const phase_key[4] = {"sogp", "cm", "nms", "all"};
const char* const side_key[2] = {"left", "right"};

run_report::counters diff(const run_report::counters& a, const run_report::counters& b) {
    run_report::counters d;
    for (const auto& [k, v] : a) {
        auto it = b.find(k);
        d[k] = v - (it == b.end() ? 0.0 : it->second);
    }
    return d;
}

// A figure as the report has always given it: a whole number as an integer, any
// other to 10 significant digits.
ojson num(double v) {
    if (v == double(int64_t(v))) return int64_t(v);
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return std::stod(b);
}

}  // namespace

void run_report::phase_started(uint64_t clock, const counters& ddr2_now) {
    pending_start_ = clock;
    pending_ddr2_ = ddr2_now;
}

void run_report::phase_done(const phase_stats& st, uint64_t clock, const counters& ddr2_now) {
    phase_run r;
    r.st = st;
    r.start = pending_start_;
    r.end = clock;
    ddr2_current_.emplace_back(st.phase, diff(ddr2_now, pending_ddr2_));
    ddr2_current_.back().second.erase("efficiency");
    current_.phases.push_back(r);
}

void run_report::stereo_done(const stereo_stats& st, uint64_t clock) {
    current_.matched = true;
    current_.stereo = st;
    current_.stereo_start = stereo_pending_start_;
    current_.stereo_end = clock;
}

void run_report::frame_done(const fw::frame_result& r, uint64_t clock) {
    current_.corners = r;
    for (auto& im : current_.corners.image) im.corners = {};  // only the counts are reported
    current_.corners.stereo.matches = {};
    for (const auto& [phase, during] : ddr2_current_)
        for (const auto& [k, v] : during) ddr2_during_[phase][k] += v;
    ddr2_current_.clear();
    current_.start = frames_.empty() ? 0 : frames_.back().done;
    current_.done = clock;
    frames_.push_back(current_);
    current_ = {};
}

void run_report::set_totals(const counters& ddr2_whole_run, double wall_seconds, uint64_t sim_clocks) {
    ddr2_total_ = ddr2_whole_run;
    wall_seconds_ = wall_seconds;
    sim_clocks_ = sim_clocks;
}

void run_report::set_ending(uint64_t frames_requested, bool interrupted, const std::string& error) {
    frames_requested_ = frames_requested;
    interrupted_ = interrupted;
    error_ = error;
}

run_report::phase_sum run_report::sum_phase(uint32_t phase, const std::vector<frame_runs>& frames) const {
    phase_sum s;
    const uint32_t want = arch_ == accel_arch::dedicated ? 3 : phase;
    for (const auto& f : frames)
        for (const auto& p : f.phases) {
            if (p.st.phase != want) continue;
            s.cycles += double(p.st.cycles);
            s.pixels += double(p.st.pixels);
            s.drain += double(p.st.drain);
            s.initial_fill += double(p.st.initial_fill);
            s.fill_wait += double(p.st.fill_wait);
            s.mem_stall += double(p.st.mem_stall);
            s.final_writes += double(p.st.final_writes);
        }
    if (auto it = ddr2_during_.find(want); it != ddr2_during_.end()) s.ddr2 = it->second;
    const double n = frames.empty() ? 1.0 : double(frames.size());
    for (double* v : {&s.cycles, &s.pixels, &s.drain, &s.initial_fill, &s.fill_wait, &s.mem_stall, &s.final_writes})
        *v /= n;
    for (auto& [k, v] : s.ddr2) v /= n;
    return s;
}

double run_report::total_cycles() const {
    if (frames_.empty()) return 0;
    double sum = 0;
    for (const auto& f : frames_)
        if (!f.phases.empty()) sum += double(f.phases.back().end - f.phases.front().start);
    return sum / frames();
}

ojson run_report::frame_json(const frame_runs& f) const {
    const double ms_per_clock = ms_per_clock_;
    ojson j;
    j["frame"] = f.corners.frame;
    const uint64_t first = f.phases.empty() ? f.start : f.phases.front().start;
    const uint64_t last = f.phases.empty() ? f.start : f.phases.back().end;
    // The capture (and for the first frame the bring-up) runs from the frame's start
    // to the first phase, the processing to the last phase's end, then the marks
    // and the DVI show the two images.
    j["simulated_ms"] = {{"start", num(double(f.start) * ms_per_clock)},
                         {"processing_start", num(double(first) * ms_per_clock)},
                         {"processing_end", num(double(last) * ms_per_clock)},
                         {"presented", num(double(f.done) * ms_per_clock)},
                         {"capture", num(double(first - f.start) * ms_per_clock)},
                         {"processing", num(double(last - first) * ms_per_clock)},
                         {"present", num(double(f.done - last) * ms_per_clock)}};
    j["total_cycles"] = last - first;
    ojson phases = ojson::object();
    for (uint32_t p = 0; p < (arch_ == accel_arch::shared ? 3u : 1u); ++p) {
        const uint32_t want = arch_ == accel_arch::dedicated ? 3 : p;
        uint64_t cycles = 0, pixels = 0, drain = 0, fill = 0, wait = 0, stall = 0, final = 0, start = 0, end = 0;
        bool seen = false;
        for (const auto& r : f.phases) {
            if (r.st.phase != want) continue;
            if (!seen) start = r.start;
            seen = true;
            end = r.end;
            cycles += r.st.cycles;
            pixels += r.st.pixels;
            drain += r.st.drain;
            fill += r.st.initial_fill;
            wait += r.st.fill_wait;
            stall += r.st.mem_stall;
            final += r.st.final_writes;
        }
        phases[phase_key[want]] = {{"cycles", cycles},     {"start_clock", start},     {"end_clock", end},
                                   {"pixels", pixels},     {"pipeline_drain", drain},  {"initial_fill", fill},
                                   {"br_fill_wait", wait}, {"ddr2_port_stall", stall}, {"final_writes", final}};
    }
    j["phases"] = phases;
    if (f.matched) j["stereo"] = stereo_frame_json(f);
    for (unsigned i = 0; i < 2; ++i) {
        const auto& im = f.corners.image[i];
        j["images"][side_key[i]] = {
            {"corners_found", im.found}, {"corners_stored", im.stored}, {"corners_dropped", im.dropped}};
    }
    return j;
}

ojson run_report::summary_json() const {
    const double total = total_cycles();
    const double ms_per_clock = ms_per_clock_;
    ojson j;
    j["clock_mhz"] = num(clock_mhz_);
    j["arch"] = arch_ == accel_arch::shared ? "shared" : "dedicated";
    j["image_width"] = width_;
    j["image_height"] = height_;
    // The figures below are means per stereo frame over `frames` (the frames
    // completed) unless their name says total.
    j["frames"] = frames();
    j["frames_requested"] = std::max<uint64_t>(frames_requested_, frames());
    j["frames_completed"] = frames();
    j["interrupted"] = interrupted_;
    if (!error_.empty()) j["error"] = error_;
    // Warnings too, which --quiet does not print: a regression run can tell a clean run apart.
    j["warnings"] = {{"count", warning_count_}, {"first", warnings_}};
    j["mean_of_frames"] = frames();
    double phase_sum_cycles = 0;
    ojson phases, breakdown;
    for (uint32_t p = 0; p < 3; ++p) {
        const phase_sum s = sum_phase(p, frames_);
        phase_sum_cycles += arch_ == accel_arch::shared ? s.cycles : (p == 0 ? s.cycles : 0);
        phases[phase_key[p]] = {{"cycles", num(s.cycles)},
                                {"ms", num(s.cycles * ms_per_clock)},
                                {"occupancy_active", num(s.cycles ? s.pixels / s.cycles : 0)},
                                {"occupancy_total", num(total ? s.pixels / total : 0)}};
        ojson during;
        for (const char* k : {"row_clocks", "refresh_clocks", "turnaround_clocks", "queue_clocks", "data_clocks",
                              "row_misses", "refreshes"}) {
            auto it = s.ddr2.find(k);
            during[k] = num(it == s.ddr2.end() ? 0 : it->second);
        }
        breakdown[phase_key[p]] = {{"pixels", num(s.pixels)},
                                   {"pipeline_drain", num(s.drain)},
                                   {"initial_fill", num(s.initial_fill)},
                                   {"br_fill_wait", num(s.fill_wait)},
                                   {"ddr2_port_stall", num(s.mem_stall)},
                                   {"final_writes", num(s.final_writes)},
                                   {"ddr2_during_phase", during}};
    }
    breakdown["controller_between_phases"] = num(std::max(0.0, total - phase_sum_cycles));
    j["phases"] = phases;
    j["total_cycles"] = num(total);
    j["total_ms"] = num(total * ms_per_clock);
    j["pixels_per_clock"] = num(total ? 2.0 * width_ * height_ / total : 0);
    j["breakdown"] = breakdown;
    // Corner counts: whole numbers per frame, so min, max and the run's total are
    // integers; only the mean is not.
    for (unsigned i = 0; i < 2; ++i) {
        ojson side;
        using count = uint32_t fw::image_result::*;
        const std::pair<const char*, count> counts[] = {{"corners_found", &fw::image_result::found},
                                                        {"corners_stored", &fw::image_result::stored},
                                                        {"corners_dropped", &fw::image_result::dropped}};
        for (const auto& [what, member] : counts) {
            uint64_t lo = 0, hi = 0, sum = 0;
            bool first = true;
            for (const auto& f : frames_) {
                const uint64_t v = f.corners.image[i].*member;
                lo = first ? v : std::min(lo, v);
                hi = first ? v : std::max(hi, v);
                sum += v;
                first = false;
            }
            side[what] = {
                {"min", lo}, {"mean", num(frames() ? double(sum) / frames() : 0)}, {"max", hi}, {"total", sum}};
        }
        j["images"][side_key[i]] = side;
    }
    ojson ddr2;
    {
        counters during;
        for (uint32_t p = 0; p < (arch_ == accel_arch::shared ? 3u : 1u); ++p)
            for (const auto& [k, v] : sum_phase(p, frames_).ddr2) during[k] += v;
        for (const auto& [k, v] : during) ddr2[k] = num(v);
        ddr2["efficiency"] = num(during["busy_clocks"] ? during["data_clocks"] / during["busy_clocks"] : 0);
        ojson whole = ojson::object();
        for (const auto& [k, v] : ddr2_total_) whole[k] = num(v);
        ddr2["whole_run"] = whole;  // totals of the whole run, not means
    }
    j["ddr2"] = ddr2;
    j["simulated_clocks"] = sim_clocks_;
    j["wall_seconds"] = num(wall_seconds_);
    j["resources"] = resources_json();
    if (any_matching()) j["stereo"] = stereo_json();
    if (!system_.is_null()) j["system"] = system_;
    // How to make the run again: every parameter with where its value came from, the build, the inputs.
    if (!config_.is_null()) j["config"] = config_;
    if (!provenance_.is_null()) j["provenance"] = provenance_;
    return j;
}

ojson run_report::json() const {
    ojson j = summary_json();
    ojson per_frame = ojson::array();
    for (const auto& f : frames_) per_frame.push_back(frame_json(f));
    j["per_frame"] = per_frame;
    return j;
}

// json().dump(2), without the whole document in memory at once: the frames' entries
// are made and printed one at a time (a long run's per_frame would otherwise be a
// tree of some 70 values a frame, held with its text).
void run_report::write_json(std::ostream& out) const {
    ojson j = summary_json();
    j["per_frame"] = ojson::array();
    // Names come from the file system, which does not promise UTF-8 (a Latin-1 "caf\xe9.jpg"):
    // such bytes are written as U+FFFD rather than stopping the report.
    constexpr auto replace = ojson::error_handler_t::replace;
    std::string head = j.dump(2, ' ', false, replace);
    static const std::string empty_tail = "\"per_frame\": []\n}";
    head.resize(head.size() - empty_tail.size());  // the document ends with its last key
    out << head << "\"per_frame\": [";
    for (std::size_t i = 0; i < frames_.size(); ++i) {
        out << (i ? ",\n    " : "\n    ");
        const std::string entry = frame_json(frames_[i]).dump(2, ' ', false, replace);
        std::size_t from = 0;
        for (std::size_t nl; (nl = entry.find('\n', from)) != std::string::npos; from = nl + 1)
            out << std::string_view(entry).substr(from, nl + 1 - from) << "    ";  // one array level deeper
        out << std::string_view(entry).substr(from);
    }
    out << (frames_.empty() ? "]\n}" : "\n  ]\n}");
}

// Each kind's used and available, whether it all fits, and every line of the estimate.
ojson run_report::resources_json() const {
    const resource_estimate& e = resources_;
    auto kind = [](unsigned used, unsigned available) { return ojson{{"used", used}, {"available", available}}; };
    ojson r;
    r["device"] = "XC5VLX50";
    r["block_rams"] = kind(e.block_rams(), xc5vlx50_block_rams);  // sites: each RAMB18 on its own, as Table I
    r["ramb36"] = kind(e.ramb36, xc5vlx50_block_rams);
    r["ramb18"] = kind(e.ramb18, 2 * xc5vlx50_block_rams);
    r["dsp48e"] = kind(e.dsp48e, xc5vlx50_dsp48e);
    r["fits"] = e.fits();
    r["block_rams_if_ramb18_paired"] = e.block_rams_if_ramb18_paired();
    ojson lines = ojson::array();
    for (const auto& it : e.breakdown) {
        ojson l;
        l["part"] = it.part;
        l["count"] = it.count;
        if (it.depth) l["depth"] = it.depth;
        if (it.width_bits) l["width_bits"] = it.width_bits;
        if (it.width_b_bits) l["width_b_bits"] = it.width_b_bits;
        l["ramb36"] = it.ramb36;
        l["ramb18"] = it.ramb18;
        l["dsp48e"] = it.dsp48e;
        l["source"] = it.from_table_i ? "paper Table I" : "model";
        l["derivation"] = it.derivation;
        lines.push_back(l);
    }
    r["breakdown"] = lines;
    return r;
}

std::string run_report::table() const {
    std::ostringstream o;
    const double total = total_cycles();
    char line[256];
    std::snprintf(line, sizeof line, "harris-vp: %u stereo frame(s) of %ux%u at %.2f MHz, %s BRs%s\n", frames(), width_,
                  height_, clock_mhz_, arch_ == accel_arch::shared ? "shared" : "dedicated",
                  interrupted_ ? " (interrupted)" : "");
    o << line;
    std::snprintf(line, sizeof line, "figures per stereo frame, the mean of %u frame(s)\n", frames());
    o << line;
    o << "phase   cycles      ms       occ.active  occ.total | pixels   drain  init.fill  br.wait  ddr2.stall  "
         "final\n";
    for (uint32_t p = 0; p < 3; ++p) {
        const phase_sum s = sum_phase(p, frames_);
        std::snprintf(line, sizeof line,
                      "%-6s %9.0f  %8.3f   %7.2f %%  %7.2f %% | %7.0f %6.0f %9.0f %8.0f %10.0f %6.0f\n", phase_key[p],
                      s.cycles, s.cycles * ms_per_clock_, s.cycles ? 100 * s.pixels / s.cycles : 0,
                      total ? 100 * s.pixels / total : 0, s.pixels, s.drain, s.initial_fill, s.fill_wait, s.mem_stall,
                      s.final_writes);
        o << line;
    }
    std::snprintf(line, sizeof line, "total  %9.0f  %8.3f   (%.3f pixels per clock)\n", total, total * ms_per_clock_,
                  total ? 2.0 * width_ * height_ / total : 0);
    o << line;
    const ojson j = summary_json();
    for (unsigned i = 0; i < 2 && !frames_.empty(); ++i) {
        const auto& im = j["images"][side_key[i]];
        auto mmm = [&](const char* k) {
            const auto& c = im[k];
            std::ostringstream s;
            // The mean to one decimal (360.7, not 360.6666667); report.json keeps it whole.
            char mean[32];
            const double m = c["mean"].get<double>();
            std::snprintf(mean, sizeof mean, m == std::floor(m) ? "%.0f" : "%.1f", m);
            s << c["min"].dump() << "/" << mean << "/" << c["max"].dump();
            return s.str();
        };
        std::snprintf(line, sizeof line, "%-5s image corners (min/mean/max): %s found, %s stored, %s dropped\n",
                      side_key[i], mmm("corners_found").c_str(), mmm("corners_stored").c_str(),
                      mmm("corners_dropped").c_str());
        o << line;
    }
    if (any_matching()) o << stereo_table();
    std::snprintf(line, sizeof line, "XC5VLX50: %u of %u block RAMs, %u of %u DSP48E: %s\n", resources_.block_rams(),
                  xc5vlx50_block_rams, resources_.dsp48e, xc5vlx50_dsp48e, resources_.fits() ? "fits" : "does not fit");
    o << line;
    o << system_table_;
    std::snprintf(line, sizeof line, "wall time %.3f s (%.2f ms per stereo frame)\n", wall_seconds_,
                  frames() ? 1000 * wall_seconds_ / frames() : 0);
    o << line;
    return o.str();
}

bool run_report::any_matching() const {
    return std::any_of(frames_.begin(), frames_.end(), [](const frame_runs& f) { return f.matched; });
}

ojson run_report::stereo_frame_json(const frame_runs& f) const {
    const stereo_stats& s = f.stereo;
    const uint64_t first = f.phases.empty() ? f.start : f.phases.front().start;
    return {{"cycles", s.cycles},
            {"start_clock", f.stereo_start},
            {"end_clock", f.stereo_end},
            {"processing_cycles", f.stereo_end - first},
            {"matches_found", s.matches_found},
            {"matches_stored", s.matches_stored},
            {"matches_dropped", s.matches_dropped}};
}

// The matching phase, means per frame over the frames it ran in; the frame rate the
// processing allows with and without it (first Harris phase start to the last end).
ojson run_report::stereo_json() const {
    double n = 0, cycles = 0, busy = 0, fill = 0, drain = 0, coord = 0, scan = 0, accept = 0, wait = 0, rows = 0,
           bytes = 0, tx = 0, with = 0, cands = 0, terms = 0, divs = 0;
    uint64_t lo = 0, hi = 0, sum = 0;
    for (const auto& f : frames_) {
        if (!f.matched) continue;
        const stereo_stats& s = f.stereo;
        lo = n == 0 ? s.matches_found : std::min<uint64_t>(lo, s.matches_found);
        hi = std::max<uint64_t>(hi, s.matches_found);
        sum += s.matches_found;
        n += 1;
        cycles += double(s.cycles);
        busy += double(s.busy);
        fill += double(s.fill);
        drain += double(s.drain);
        coord += double(s.coord_reads);
        scan += double(s.scan);
        accept += double(s.accept);
        wait += double(s.mem_wait);
        rows += double(s.rows_read);
        bytes += double(s.bytes_read);
        tx += double(s.transactions);
        cands += double(s.work.candidates);
        terms += double(s.work.support_terms);
        divs += double(s.work.divisions);
        const uint64_t first = f.phases.empty() ? f.start : f.phases.front().start;
        with += double(f.stereo_end - first);
    }
    const double ms_per_clock = ms_per_clock_;
    const double harris = total_cycles();
    const bool relax = frames_.back().matched ? frames_.back().stereo.relaxation : false;
    ojson j;
    j["algorithm"] = relax ? "relaxation" : "search";
    j["frames"] = num(n);
    j["cycles"] = num(cycles / n);
    j["ms"] = num(cycles / n * ms_per_clock);
    j["occupancy_active"] = num(cycles ? busy / cycles : 0);
    j["breakdown"] = {{"busy", num(busy / n)},
                      {"window_fill", num(fill / n)},
                      {"pipeline_drain", num(drain / n)},
                      {"coordinate_reads", num(coord / n)},
                      {"candidate_scan", num(scan / n)},
                      {"label_accept", num(accept / n)},
                      {"ddr2_row_wait", num(wait / n)}};
    j["work"] = {{"candidates", num(cands / n)}, {"support_terms", num(terms / n)}, {"divisions", num(divs / n)}};
    j["ddr2"] = {{"rows_read", num(rows / n)}, {"bytes_read", num(bytes / n)}, {"transactions", num(tx / n)}};
    j["matches_found"] = {{"min", lo}, {"mean", num(double(sum) / n)}, {"max", hi}, {"total", sum}};
    // Harris phases then matching: from the first phase's start to the matcher's end.
    j["processing_cycles_with_matching"] = num(with / n);
    j["processing_fps_without_matching"] = num(harris ? 1e3 / ms_per_clock_ / harris : 0);
    j["processing_fps_with_matching"] = num(with ? 1e3 / ms_per_clock_ / (with / n) : 0);
    return j;
}

std::string run_report::stereo_table() const {
    const ojson j = stereo_json();
    char line[256];
    std::snprintf(line, sizeof line,
                  "stereo %9.0f  %8.3f   %7.2f %%  (%s; matches min/mean/max %s/%s/%s; %.1f fps with matching, %.1f "
                  "without)\n",
                  j["cycles"].get<double>(), j["ms"].get<double>(), 100 * j["occupancy_active"].get<double>(),
                  j["algorithm"].get<std::string>().c_str(), j["matches_found"]["min"].dump().c_str(),
                  j["matches_found"]["mean"].dump().c_str(), j["matches_found"]["max"].dump().c_str(),
                  j["processing_fps_with_matching"].get<double>(), j["processing_fps_without_matching"].get<double>());
    return line;
}

}  // namespace hvp
