// A TLM extension by which an initiator tells a target that keeps simulated-time order (the
// MIG, docs/memory.md) what it already knows: no other process has anything to do at or
// before `until` (absolute simulated time).
//
// The MIG holds a call whose access lies more than its quantum q ahead of the caller's time,
// unless sc_time_to_pending_activity() says nothing else is due before the access - q. The
// controller asks the same question after each DDR2 access, to decide whether it may issue
// the next one without waiting (platform/controller.h): a run of corner marks is some 6,600
// accesses a stereo frame, and each was asked twice. The second answer follows from the
// first, as the controller does nothing others could see between two such accesses (it
// waits its time out first) and simulated time stands still: with this extension the MIG
// takes the controller's answer when it covers the access (until >= access - q), and asks,
// and holds, as before when it does not.
//
// A claim is the initiator's promise: it may only claim what it asked SystemC since its
// last wait, with nothing done since that could make another process runnable (an event
// notified, a register written). A target that does not know the extension loses nothing:
// it asks itself.
#pragma once

#include <systemc>
#include <tlm>

namespace hvp {

struct time_order_horizon : tlm::tlm_extension<time_order_horizon> {
    bool known = false;  // false: the initiator claims nothing for this transfer
    sc_core::sc_time until;

    // Does the claim cover an access at `access` (at least `quantum`), for a target that
    // serves at once what lies within `quantum` of the next activity?
    bool covers(const sc_core::sc_time& access, const sc_core::sc_time& quantum) const {
        return known && access - quantum <= until;
    }
    tlm::tlm_extension_base* clone() const override { return new time_order_horizon(*this); }
    void copy_from(const tlm::tlm_extension_base& other) override {
        *this = static_cast<const time_order_horizon&>(other);
    }
};

}  // namespace hvp
