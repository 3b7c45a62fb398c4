// Register map of hvp::harris_accel, the pipelined Harris accelerator with its
// feeding datapath (the part of the paper's CMOD that moves rows between DDR2 and
// the feeding block RAMs). Shared by the model and the firmware. No SystemC.
//
// Programming a phase: write IMAGE_BASE, ROW_STRIDE, WIDTH, HEIGHT, THRESHOLD, then
// CTRL = START | phase | image. STATUS.BUSY stays set until the phase ends; then
// STATUS.DONE is set and, with CTRL.IRQ_EN, the interrupt line rises until DONE is
// cleared (write 1 to it). A bad setting does not start the phase: STATUS.ERROR is
// set with ERROR_CODE saying why, and the model logs a warning. The line is high for
// DONE or ERROR (with IRQ_EN), so a driver waiting for it checks ERROR first. Which
// architecture the accelerator was built with (phases 0..2, or PHASE_ALL only) is the
// board's build option; CONFIG says which, so that a driver can check it or follow it.
#pragma once

#include <cstdint>

namespace hvp::accel_regs {

constexpr uint32_t CTRL = 0x00;          // RW: START (self-clearing), PHASE, IMAGE, IRQ_EN
constexpr uint32_t STATUS = 0x04;        // RO + W1C for DONE and ERROR
constexpr uint32_t ERROR_CODE = 0x08;    // RO: why the last start was refused
constexpr uint32_t IMAGE_BASE = 0x0C;    // RW: DDR2 byte address of the image's row 0 (8 KB aligned)
constexpr uint32_t ROW_STRIDE = 0x10;    // RW: bytes from one image row to the next (multiple of 8 KB)
constexpr uint32_t WIDTH = 0x14;         // RW: pixels a row (7 .. 704, the widest whose fields fit one 8 KB DDR2 row)
constexpr uint32_t HEIGHT = 0x18;        // RW: rows (7 .. board::max_image_rows, memory_map.h)
constexpr uint32_t THRESHOLD = 0x1C;     // RW: CM threshold
constexpr uint32_t CYCLES_TOTAL = 0x20;  // RO: clocks of the last phase, start to done
constexpr uint32_t CYCLES_BUSY = 0x24;   // RO: clocks the pipeline held valid data
constexpr uint32_t CYCLES_FILL = 0x28;   // RO: clocks waiting for a feeding BR to fill
constexpr uint32_t CYCLES_MEM = 0x2C;    // RO: clocks stalled because the DDR2 port was busy
// The corner counters belong to the last NMS phase (PHASE_ALL in the dedicated
// architecture), whichever image it ran on: SOGP and CM phases leave them alone, and
// the next NMS phase, on either image, replaces them. There is one set for both
// coordinate BRs, so firmware reads an image's counters after its NMS phase and
// before it starts the other image's.
constexpr uint32_t CORNERS_FOUND = 0x30;    // RO: corners the last NMS phase found
constexpr uint32_t CORNERS_STORED = 0x34;   // RO: of those, kept in its image's coordinate BR (<= coord_entries)
constexpr uint32_t CORNERS_DROPPED = 0x38;  // RO: found - stored (the BR was full)
constexpr uint32_t ID = 0x3C;               // RO: id_value ("HR", version 1)
constexpr uint32_t COORD_CAPACITY = 0x40;   // RO: entries of each coordinate BR (coord_entries by default)
constexpr uint32_t CONFIG = 0x44;           // RO: how the accelerator was built (CONFIG_*)

constexpr uint32_t id_value = 0x48520001;

// CTRL
constexpr uint32_t CTRL_START = 1u << 0;
constexpr uint32_t CTRL_IRQ_EN = 1u << 1;
constexpr uint32_t CTRL_PHASE_SHIFT = 4;  // [5:4]
constexpr uint32_t CTRL_PHASE_MASK = 3u << CTRL_PHASE_SHIFT;
constexpr uint32_t CTRL_IMAGE = 1u << 8;  // 0 left, 1 right
// The shared architecture runs one module's phase at a time (SOGP, CM, NMS); the dedicated
// one (feeding BRs per module) runs all three at once, as PHASE_ALL, and only that.
enum phase : uint32_t { PHASE_SOGP = 0, PHASE_CM = 1, PHASE_NMS = 2, PHASE_ALL = 3 };
constexpr uint32_t ctrl_start(phase p, unsigned image) {
    return CTRL_START | (uint32_t(p) << CTRL_PHASE_SHIFT) | (image ? CTRL_IMAGE : 0u);
}

// STATUS
constexpr uint32_t STATUS_BUSY = 1u << 0;
constexpr uint32_t STATUS_DONE = 1u << 1;
constexpr uint32_t STATUS_ERROR = 1u << 2;
constexpr uint32_t STATUS_OVERFLOW = 1u << 3;  // a value did not fit its hardware width (last phase)

// CONFIG
constexpr uint32_t CONFIG_DEDICATED = 1u << 0;  // 1: dedicated BRs per module (PHASE_ALL only); 0: shared (phases 0..2)

// ERROR_CODE
enum error : uint32_t {
    ERR_NONE = 0,
    ERR_BUSY = 1,         // START while a phase runs
    ERR_BAD_PHASE = 2,    // a phase the architecture does not run: PHASE_ALL on the shared one, 0..2 on the dedicated
    ERR_BAD_SIZE = 3,     // WIDTH or HEIGHT outside the limits
    ERR_BAD_ADDRESS = 4,  // IMAGE_BASE / ROW_STRIDE misaligned, or the image leaves DDR2
    ERR_MEMORY = 5,       // DDR2 answered a transfer with an error
};
constexpr const char* error_name(uint32_t e) {
    switch (e) {
    case ERR_NONE: return "none";
    case ERR_BUSY: return "started while busy";
    case ERR_BAD_PHASE: return "bad phase";
    case ERR_BAD_SIZE: return "bad image size";
    case ERR_BAD_ADDRESS: return "bad DDR2 address";
    case ERR_MEMORY: return "DDR2 transfer error";
    default: return "unknown";
    }
}

// Coordinate BR entries (one 32-bit word per corner): row in [25:16], column in [9:0].
// 1024 is the paper's capacity and the most the coordinate regions of memory_map.h
// hold; a board built with fewer (accel.coord_capacity) says so in COORD_CAPACITY.
constexpr uint32_t coord_entries = 1024;
constexpr uint32_t coord_row(uint32_t e) { return (e >> 16) & 0x3FF; }
constexpr uint32_t coord_col(uint32_t e) { return e & 0x3FF; }
constexpr uint32_t coord_entry(uint32_t row, uint32_t col) { return ((row & 0x3FF) << 16) | (col & 0x3FF); }

}  // namespace hvp::accel_regs
