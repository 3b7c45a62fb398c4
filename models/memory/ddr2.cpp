#include "ddr2.h"

#include "direct_data.h"
#include "memory_access.h"
#include "paced_transfer.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>

namespace hvp {
namespace {
constexpr const char* msg_type = "hvp/ddr2";

// Above the grade's fastest clock (its tCK) the datasheet's timings are not met: the run goes
// on, and says so with both clocks.
void warn_if_faster_than_grade(const std::string& who, uint64_t period_ps, const ddr2_grade& g) {
    if (period_ps >= static_cast<uint64_t>(g.tck_ns * 1000.0 + 0.5)) return;
    char m[200];
    std::snprintf(m, sizeof m, "%s: memory clock %.6g MHz is faster than %s allows (%.6g MHz, tCK %.6g ns)",
                  who.c_str(), 1e6 / double(period_ps), g.speed, 1e3 / g.tck_ns, g.tck_ns);
    SC_REPORT_WARNING(msg_type, m);
}

uint64_t clock_ps(const sc_core::sc_time& t) { return static_cast<uint64_t>(t.to_seconds() * 1e12 + 0.5); }
}  // namespace

ddr2_store::ddr2_store() : written_(ddr2_geometry::size_bytes / page_bytes, 0) {
    // MAP_NORESERVE: 256 MB of address space, of which only the written rows become memory.
    void* p = mmap(nullptr, ddr2_geometry::size_bytes, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    // Advice only: where the host has no transparent huge pages the store works in 4 KB pages.
    madvise(p, ddr2_geometry::size_bytes, MADV_HUGEPAGE);
#endif
    base_ = static_cast<uint8_t*>(p);
}

ddr2_store::~ddr2_store() { munmap(base_, ddr2_geometry::size_bytes); }

void ddr2_store::read(uint64_t addr, void* dst, uint64_t len) const {
    auto* out = static_cast<uint8_t*>(dst);
    while (len) {
        const uint64_t off = addr % page_bytes, n = std::min(len, page_bytes - off);
        const uint8_t* p = page(addr);
        if (p)
            std::memcpy(out, p + off, n);
        else
            std::memset(out, 0, n);
        out += n, addr += n, len -= n;
    }
}

void ddr2_store::write(uint64_t addr, const void* src, uint64_t len) {
    auto* in = static_cast<const uint8_t*>(src);
    while (len) {
        const uint64_t off = addr % page_bytes, n = std::min(len, page_bytes - off);
        std::memcpy(page_for_write(addr) + off, in, n);
        in += n, addr += n, len -= n;
    }
}

void ddr2_store::copy(tlm::tlm_generic_payload& tx, uint64_t addr) {
    if (tx.get_extension<direct_data>()) {  // the initiator moved the bytes itself, through DMI
        tx.set_response_status(tlm::TLM_OK_RESPONSE);
        return;
    }
    uint64_t len = tx.get_data_length(), done = 0;
    while (done < len) {
        const uint64_t off = addr % page_bytes, n = std::min(len - done, page_bytes - off);
        if (tx.is_read())
            copy_read_data(tx, page(addr) ? page(addr) + off : nullptr, done, n);
        else
            copy_write_data(tx, page_for_write(addr) + off, done, n);
        done += n, addr += n;
    }
    tx.set_response_status(tlm::TLM_OK_RESPONSE);
}

ddr2_engine::pacing pacing_of(const tlm::tlm_generic_payload& tx, const ddr2& mem, const sc_core::sc_time& arrival_time,
                              uint64_t extra_clocks, uint64_t min_clock, pacing_buffer& buf) {
    paced_transfer* pace = nullptr;
    tx.get_extension(pace);
    if (!pace || pace->ready.empty()) return {};
    // clock_at_or_after(a + r) = ceil((a + r) / tck) = a / tck + ceil((a % tck + r) / tck): the
    // second term depends on the offsets and a % tck only, which repeat from row to row, so
    // it is kept, and the engine adds a / tck + extra_clocks and the floor min_clock itself.
    const uint64_t tck = mem.time_of(1).value();
    const uint64_t a = arrival_time.value(), rem = a % tck;
    const size_t n = pace->ready.size();
    static_assert(sizeof(sc_core::sc_time) == sizeof(uint64_t), "sc_time is its value");
    if (rem != buf.rem || tck != buf.tck || buf.offsets.size() != n ||
        std::memcmp(buf.offsets.data(), pace->ready.data(), n * sizeof(sc_core::sc_time)) != 0) {
        buf.offsets = pace->ready;
        buf.tck = tck;
        buf.rem = rem;
        buf.clocks.resize(n);
        for (size_t k = 0; k < n; ++k) buf.clocks[k] = (rem + pace->ready[k].value() + tck - 1) / tck;
    }
    ddr2_engine::pacing p{buf.clocks.data(), n, pace->burst_bytes};
    p.offset = a / tck + extra_clocks;
    p.at_least = min_clock;
    return p;
}

void grant_ddr2_page(ddr2_store& store, uint64_t addr, const ddr2_clocks& c, const sc_core::sc_time& clock,
                     tlm::tlm_dmi& dmi) {
    const uint64_t start = addr / ddr2_store::page_bytes * ddr2_store::page_bytes;
    dmi.set_dmi_ptr(store.page_for_write(start));
    dmi.set_start_address(start);
    dmi.set_end_address(start + ddr2_store::page_bytes - 1);
    dmi.allow_read_write();
    dmi.set_read_latency(clock * double(c.cl + c.burst_clocks()));
    dmi.set_write_latency(clock * double(c.wl + c.burst_clocks()));
}

ddr2::ddr2(sc_core::sc_module_name name, const ddr2_config& cfg)
    : sc_core::sc_module(name),
      socket("socket"),
      grade_(cfg.grade ? cfg.grade : &default_ddr2_grade()),
      clock_(cfg.clock != sc_core::SC_ZERO_TIME ? cfg.clock : sc_core::sc_time(grade_->tck_ns, sc_core::SC_NS)),
      engine_(ddr2_clocks::derive(*grade_, clock_ps(clock_), cfg.burst_length), cfg.policy) {
    if (cfg.burst_length != 4 && cfg.burst_length != 8)
        SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": burst length must be 4 or 8").c_str());
    warn_if_faster_than_grade(this->name(), clock_ps(clock_), *grade_);
    socket.register_b_transport(this, &ddr2::b_transport);
    socket.register_transport_dbg(this, &ddr2::transport_dbg);
    socket.register_get_direct_mem_ptr(this, &ddr2::get_direct_mem_ptr);
}

void ddr2::configure(sc_core::sc_time clock, unsigned burst_length, const ddr2_policy& policy,
                     sc_core::sc_time origin) {
    clock_ = clock;
    ddr2_observer* const watching = engine_.observer();  // an observer stays across a new clock
    engine_ =
        ddr2_engine(ddr2_clocks::derive(*grade_, clock_ps(clock), burst_length), policy, clock_at_or_after(origin));
    engine_.set_observer(watching);
    warn_if_faster_than_grade(name(), clock_ps(clock_), *grade_);
}

uint64_t ddr2::clock_at_or_after(const sc_core::sc_time& t) const {
    const uint64_t v = t.value(), tck = clock_.value();
    return (v + tck - 1) / tck;
}

sc_core::sc_time ddr2::time_of(uint64_t clock) const { return sc_core::sc_time::from_value(clock * clock_.value()); }

void ddr2::b_transport(tlm::tlm_generic_payload& tx, sc_core::sc_time& delay) {
    if (!check_memory_access(tx, store_.size(), msg_type, name(), false)) return;
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    const auto r = engine_.transfer(tx.is_write(), tx.get_address(), tx.get_data_length(),
                                    clock_at_or_after(now + delay), pacing_of(tx, *this, now + delay, 0, 0, ready_));
    store_.copy(tx, tx.get_address());
    delay = time_of(r.done) - now;
    tx.set_dmi_allowed(true);
}

unsigned int ddr2::transport_dbg(tlm::tlm_generic_payload& tx) {
    if (!check_memory_access(tx, store_.size(), msg_type, name(), true)) return 0;
    store_.copy(tx, tx.get_address());
    return tx.get_data_length();
}

bool ddr2::get_direct_mem_ptr(tlm::tlm_generic_payload& tx, tlm::tlm_dmi& dmi) {
    if (tx.get_address() >= store_.size()) return false;
    grant_ddr2_page(store_, tx.get_address(), engine_.clocks(), clock_, dmi);
    return true;
}

}  // namespace hvp
