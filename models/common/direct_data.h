// Timed transfers whose bytes move in place, through a DMI pointer.
//
// The accelerator and the CMOD move ~16 MB a stereo frame between their row buffers
// and the DDR2 model. Copying each row through a payload into the DDR2's pages and
// back costs a memcpy a row on top of the packing; with DMI the rows are packed into,
// and unpacked from, the DDR2 pages themselves. The MIG must still see every access
// to keep its timing (banks, FIFOs, refresh, time order, statistics), so the access
// is still a b_transport, the same command, address and length as before, tagged
// `direct_data`: the target times it and copies nothing (ddr2_store::copy).
//
// Reads take the bytes from the page after the b_transport returns, writes put them
// there before it is called, at the same simulated time the copy would have been
// made. A target that does not know the tag would copy the data pointer's bytes onto
// themselves: the tag is only set with the pointer of a DMI grant of that target.
#pragma once

#include <tlm>

#include <array>
#include <cstdint>
#include <map>

namespace hvp {

// Asks the caches for n bytes at p ahead of their use (a hint: nothing faults). The DDR2
// rows an initiator moves in place lie 8 KB apart, or a frame-buffer row apart, a jump the
// hardware prefetchers do not make, and in the pipelined firmware they were last touched a
// frame earlier: asking for the next row while this one is worked on saves waiting for it.
inline void prefetch_bytes(const uint8_t* p, uint32_t n, bool for_write) {
    for (uint32_t off = 0; off < n; off += 64)
        for_write ? __builtin_prefetch(p + off, 1) : __builtin_prefetch(p + off, 0);
}

struct direct_data : tlm::tlm_extension<direct_data> {
    tlm::tlm_extension_base* clone() const override { return new direct_data(*this); }
    void copy_from(const tlm::tlm_extension_base&) override {}
};

// The DMI regions an initiator was granted, asked for on first use. Denied ranges are
// remembered too, so that a target without DMI is asked once per range. invalidate()
// is the socket's invalidate_direct_mem_ptr.
class dmi_cache {
public:
    // Pointer to the bytes of [addr, addr + len) if one granted region holds them all
    // for `cmd`, else nullptr (the caller then copies through the payload).
    template <typename Socket>
    uint8_t* find(Socket& socket, tlm::tlm_command cmd, uint64_t addr, uint32_t len) {
        const entry* e = lookup(addr);
        if (!e) {
            tlm::tlm_generic_payload tx;
            tx.set_command(cmd);
            tx.set_address(addr);
            tlm::tlm_dmi dmi;
            const bool ok = enabled_ && socket->get_direct_mem_ptr(tx, dmi);
            entry n{dmi.get_start_address(), dmi.get_end_address(), ok ? dmi.get_dmi_ptr() : nullptr,
                    ok && dmi.is_read_allowed(), ok && dmi.is_write_allowed()};
            if (n.start > addr || n.end < addr) n.start = n.end = addr;  // a target that says nothing usable
            e = &(regions_[n.start] = n);
        }
        const bool allowed = cmd == tlm::TLM_READ_COMMAND ? e->read : e->write;
        if (!e->ptr || !allowed || len == 0 || len - 1 > e->end - addr) return nullptr;
        return e->ptr + (addr - e->start);
    }
    void invalidate(uint64_t start, uint64_t end) {
        for (auto it = regions_.begin(); it != regions_.end();)
            it = (it->second.start <= end && start <= it->second.end) ? regions_.erase(it) : std::next(it);
        recent_.fill(nullptr);
    }
    // Off: every access copies through the payload (and nothing is asked for).
    void set_enabled(bool on) {
        enabled_ = on;
        regions_.clear();
        recent_.fill(nullptr);
    }

private:
    struct entry {
        uint64_t start, end;
        uint8_t* ptr;
        bool read, write;
    };
    // The region holding addr: first from `recent_`, the last region found in each 8 KB
    // slot (a DDR2 row, the grant's usual size) of 32 MB, which holds the board's image and
    // frame-buffer sets (memory_map.h) without two rows sharing a slot; else from the map.
    // The initiators look up a row or two a transfer, thousands of rows a frame, and
    // walking the map's cold nodes for each cost more than what the row's work then took.
    const entry* lookup(uint64_t addr) {
        const entry*& hint = recent_[(addr >> 13) % recent_.size()];
        if (hint && hint->start <= addr && addr <= hint->end) return hint;
        auto it = regions_.upper_bound(addr);
        if (it == regions_.begin()) return nullptr;
        --it;
        if (addr > it->second.end) return nullptr;
        return hint = &it->second;  // map nodes stay put until erased (invalidate clears these)
    }
    std::map<uint64_t, entry> regions_;  // by start address, disjoint
    std::array<const entry*, 4096> recent_{};
    bool enabled_ = true;
};

}  // namespace hvp
