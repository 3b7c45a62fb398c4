// A TLM extension for a transfer whose data is produced (or consumed) while it is
// under way: burst k of the transaction may not start before ready[k], an offset
// from the time the transaction reaches the target (sc_time_stamp() + delay).
//
// The accelerator's output data buffers fill at one pixel a clock and are written
// to DDR2 "only when full" (paper, section IV): one image row of SOGP output is 113
// such 256-bit buffers. Sending the row as one paced write keeps the transaction
// count at one per row while the memory controller still sees each burst no earlier
// than the hardware would have offered it.
#pragma once

#include <tlm>

#include <vector>

namespace hvp {

struct paced_transfer : tlm::tlm_extension<paced_transfer> {
    unsigned burst_bytes = 32;  // the granule that ready[] counts
    // Per burst; missing entries: ready at once. Empty: the transfer is not paced (an
    // initiator may leave the extension attached between transfers, payload.h).
    std::vector<sc_core::sc_time> ready;

    tlm::tlm_extension_base* clone() const override { return new paced_transfer(*this); }
    void copy_from(const tlm::tlm_extension_base& other) override { *this = static_cast<const paced_transfer&>(other); }
};

}  // namespace hvp
