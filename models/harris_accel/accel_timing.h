// The timing parameters of the Harris accelerator and where each comes from.
// docs/timing.md lists them with the figures they produce.
#pragma once

#include <cstdint>

namespace hvp {

// The paper's "second option" (one set of feeding BRs, the phases one after the
// other: what the board runs) or its "first option" (separate BRs for each module,
// all three running at once; about 3x faster and 3x the BRs: the board could not fit it).
enum class accel_arch { shared, dedicated };

struct accel_timing {
    // Pipeline stages, one clock each (paper, section IV): SOGP 10 (5 for the
    // gradients, 5 for products and sums), CM 11 (6 for A, B, C and 5 for CM).
    unsigned sogp_depth = 10;
    unsigned cm_depth = 11;
    // NMS: not given by the paper. Derived here: 1 clock to load the new column into
    // the 7x7 shift registers, 1 for the 48 parallel comparators, 3 for the AND of
    // their 48 results in 6-input LUTs (48 -> 8 -> 2 -> 1), 1 to register the
    // coordinate for its BR: 6.
    unsigned nms_depth = 6;
    // The shift registers take one column of the window a clock (paper, section IV).
    unsigned columns_per_clock = 1;
    // Output data buffers of 256 bits, written to DDR2 only when full (paper, IV). A
    // multiple of the 256-bit BL4 burst of the 64-bit DDR2 bus (valid_data_buffer_bits):
    // a smaller buffer would write parts of a burst, several masked bursts each.
    unsigned data_buffer_bits = 256;
    // Whether a module's pipeline empties at the end of each row before the next row
    // enters (true), or takes the next row's first column right after the last one
    // (false: the row change then falls in the border columns, whose outputs are zero
    // anyway, and the pipeline drains once at the end of the phase). Read from the
    // paper's Table II:
    //  - SOGP: 3.12 ms an image = 312,000 clocks = 480 x (640 + 10): a drain each row;
    //  - CM: 99.24 % occupancy leaves about 2,300 idle clocks an image, fewer than the
    //    476 x 11 a drain each row would cost: its rows stream back to back;
    //  - NMS: 308,500 clocks = 474 rows x (640 + 6) + the fill of its first 7 rows: drains.
    bool sogp_drains_per_row = true;
    bool cm_drains_per_row = false;
    bool nms_drains_per_row = true;
    // Accurate mode: each 256-bit data buffer goes to the MIG as its own transaction
    // at the clock it fills, instead of one paced write a row. Same clocks, many more
    // transactions (a check of the fast path, and per-burst detail in traces).
    bool per_buffer_writes = false;
    // Widest row the feeding BRs hold (a RAMB36 of 16-bit words holds 2304 pixels;
    // the DDR2 row layout limits the width to what fits one 8 KB row).
    unsigned max_width = 704;
    // Entries of each image's coordinate BR: the first corners an NMS phase finds are
    // kept, the rest counted as dropped (paper: 1024; a RAMB36 of 32-bit words).
    unsigned coord_capacity = 1024;
    // Feeding BRs each module reads its window from (paper, section IV: 6, 18, 16). An
    // input row takes 1 BR for SOGP (15-bit pixels), 3 for CM (one SOGP component
    // each), 2 for NMS (a CM's halves), so these are 6, 6 and 8 row slots: the window
    // (5, 5, 7 rows) and one spare, which fills with the next row while the module
    // works. More BRs are more spare slots (rows read further ahead); with none
    // (5, 15, 14) the next row is read only once the row before has gone through.
    // The shared architecture instantiates the largest, the dedicated one all three.
    unsigned sogp_feeding_brs = 6, cm_feeding_brs = 18, nms_feeding_brs = 16;
};

constexpr unsigned burst_bits = 256;  // one BL4 burst of the 64-bit DDR2 bus
constexpr bool valid_data_buffer_bits(unsigned bits) { return bits >= burst_bits && bits % burst_bits == 0; }

// How many of a row's `width` output pixels (`out_bits` each, packed) the module has put
// out when burst k of the row's output field can go to DDR2: the data buffer holding the
// burst is full then (`buffer_bits`, a multiple of the burst), or, for the row's last,
// partial buffer, the row is done.
constexpr uint64_t burst_ready_pixels(uint64_t k, unsigned buffer_bits, unsigned out_bits, uint64_t width) {
    const uint64_t buffer_end_bits = (k * burst_bits / buffer_bits + 1) * buffer_bits;
    const uint64_t px = (buffer_end_bits + out_bits - 1) / out_bits;
    return px < width ? px : width;
}

}  // namespace hvp
