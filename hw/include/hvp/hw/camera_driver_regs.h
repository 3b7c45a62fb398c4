// Register map of hvp::camera_driver, the FPGA's OV7720 driver with its two row
// block RAMs (BR0, BR1). Shared by the model and the firmware. No SystemC.
//
// Rows go alternately to BR0 and BR1 (row 0 of a frame to BR0); a BR stays full
// until the firmware (or the controller's datapath) writes its bit to RELEASE. A
// row that arrives while both BRs are full is dropped whole (never mixed into a
// BR that holds another row), counted in OVERRUN_COUNT and flagged in STATUS.
// Capture starts at the first VSYNC after CTRL.ENABLE is set.
#pragma once

#include <cstdint>

namespace hvp::camera_regs {

constexpr uint32_t CTRL = 0x00;           // RW
constexpr uint32_t STATUS = 0x04;         // RO bits + write-1-to-clear sticky bits
constexpr uint32_t FRAME_COUNT = 0x08;    // RO: frames begun while capturing
constexpr uint32_t ROW_COUNT = 0x0C;      // RO: rows stored in the current frame
constexpr uint32_t OVERRUN_COUNT = 0x10;  // RW: rows dropped; any write clears it
constexpr uint32_t BR0_INFO = 0x14;       // RO: the row BR0 holds (see INFO_*)
constexpr uint32_t BR1_INFO = 0x18;       // RO: the row BR1 holds
constexpr uint32_t RELEASE = 0x1C;        // WO (reads 0): bit k frees BR k
constexpr uint32_t ROW_BYTES = 0x20;      // RO: bytes of the last stored row (2 a pixel); 1280 before any

// CTRL
constexpr uint32_t CTRL_ENABLE = 1u << 0;
constexpr uint32_t CTRL_IRQ_EN = 1u << 1;

// STATUS
constexpr uint32_t STATUS_BR0_FULL = 1u << 0;
constexpr uint32_t STATUS_BR1_FULL = 1u << 1;
constexpr uint32_t STATUS_OVERRUN = 1u << 2;     // sticky: a row was dropped
constexpr uint32_t STATUS_FRAME_END = 1u << 3;   // sticky: a captured frame ended (VSYNC)
constexpr uint32_t STATUS_CAPTURING = 1u << 4;   // inside a captured frame
constexpr uint32_t STATUS_OLDEST_BR1 = 1u << 5;  // BR1 holds the oldest full row (also when it is the only one)
constexpr uint32_t STATUS_STICKY = STATUS_OVERRUN | STATUS_FRAME_END;
// irq = CTRL.IRQ_EN and (a BR full, OVERRUN or FRAME_END)

// BRk_INFO: [15:0] row number in its frame, [31:16] frame number (low 16 bits, from 0)
constexpr uint32_t info_row(uint32_t info) { return info & 0xFFFF; }
constexpr uint32_t info_frame(uint32_t info) { return info >> 16; }

constexpr uint32_t row_br_bytes = 1280;  // a BR holds one 640-pixel row of 2 bytes
constexpr unsigned row_brs = 2;

}  // namespace hvp::camera_regs
