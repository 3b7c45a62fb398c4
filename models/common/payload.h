// A plain TLM transfer, the way every initiator of the board issues one: a single
// read or write of `len` bytes, no byte enables, no streaming.
#pragma once

#include "direct_data.h"
#include "paced_transfer.h"
#include "time_order_horizon.h"

#include <tlm>

#include <cstdint>

namespace hvp {

inline void set_plain_payload(tlm::tlm_generic_payload& tx, tlm::tlm_command cmd, uint64_t addr, void* data,
                              unsigned len) {
    tx.set_command(cmd);
    tx.set_address(addr);
    tx.set_data_ptr(static_cast<unsigned char*>(data));
    tx.set_data_length(len);
    tx.set_streaming_width(len);
    tx.set_byte_enable_ptr(nullptr);
    tx.set_dmi_allowed(false);
    tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
}

// The payload one initiator thread issues all its transfers with, one at a time.
// Constructing a tlm_generic_payload allocates its extension array and destroying one
// walks and frees it: a payload a transfer cost more than the bus and the MIG's own
// checks (tens of thousands of transfers a stereo frame). Every field a transfer sets is
// set again by the next (set_plain_payload), and the extensions stay attached while they
// apply: the direct_data tag while transfers are in place, the paced_transfer extension
// from the first paced transfer on, with no ready times (that is, not paced: a target
// offers every burst at once) when a transfer is not paced.
//
// A thread's payload must not be shared with another thread: a b_transport may wait
// (the MIG keeps time order), and another thread's transfer would then overwrite it.
class thread_payload {
public:
    thread_payload() = default;
    thread_payload(const thread_payload&) = delete;
    thread_payload& operator=(const thread_payload&) = delete;
    // The extensions are members: the payload must not free() them.
    ~thread_payload() {
        if (moved_on_) tx_.clear_extension(&moved_);
        if (paced_on_) tx_.clear_extension(&paced_);
        if (horizon_on_) tx_.clear_extension(&horizon_);
    }

    // The payload for a plain transfer; `in_place`: data is the target's own bytes through
    // DMI (direct_data.h), timed but not copied.
    tlm::tlm_generic_payload& plain(tlm::tlm_command cmd, uint64_t addr, void* data, unsigned len,
                                    bool in_place = false) {
        set_plain_payload(tx_, cmd, addr, data, len);
        if (in_place != moved_on_) {
            if (in_place)
                tx_.set_extension(&moved_);
            else
                tx_.clear_extension(&moved_);
            moved_on_ = in_place;
        }
        if (paced_on_ && !paced_.ready.empty()) paced_.ready.clear();
        horizon_.known = false;
        return tx_;
    }
    // The pacing of the transfer plain() prepared (paced_transfer.h); its ready times apply
    // to that transfer only (the next plain() clears them).
    paced_transfer& pacing() {
        if (!paced_on_) {
            tx_.set_extension(&paced_);
            paced_on_ = true;
        }
        return paced_;
    }

    // For the transfer plain() prepared: no other process has anything to do at or before
    // `until` (time_order_horizon.h); the next plain() withdraws the claim.
    void no_activity_until(const sc_core::sc_time& until) {
        if (!horizon_on_) {
            tx_.set_extension(&horizon_);
            horizon_on_ = true;
        }
        horizon_.known = true;
        horizon_.until = until;
    }

private:
    tlm::tlm_generic_payload tx_;
    direct_data moved_;
    paced_transfer paced_;
    time_order_horizon horizon_;
    bool moved_on_ = false, paced_on_ = false, horizon_on_ = false;
};

}  // namespace hvp
