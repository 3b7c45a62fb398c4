// Register map of hvp::cmod_datapath: the parts of the paper's controller (CMOD)
// that move image data outside the Harris phases: capture (camera row BRs -> DDR2)
// and composing a frame buffer (raw image in DDR2 -> RGB555 frame buffer for the
// DVI). Shared by the model and the firmware. No SystemC.
//
// Capture: set LEFT_BASE, RIGHT_BASE (images in the board's row layout: each image row
// in its own DDR2 row, raw RGB555 15 bits a pixel at offset 0, docs/platform.md),
// ROW_STRIDE, WIDTH, HEIGHT, then CTRL = CAPTURE (| LSB_FIRST when the sensors send
// the low byte first). The datapath takes the next whole frame of each camera: each
// row its driver reports full is copied into DDR2 and its BR released. DONE_CAPTURE
// rises when both images are complete.
//
// Blit: set BLIT_SRC (an image's base in DDR2) and BLIT_DST (frame buffer address),
// then CTRL = BLIT: every row is unpacked from 15-bit raw to 16-bit little-endian
// RGB555 words in the frame buffer, WIDTH x HEIGHT, source row r at BLIT_SRC + r x
// ROW_STRIDE, frame-buffer row r at BLIT_DST + r x BLIT_STRIDE (0: WIDTH x 2, rows back
// to back; else a multiple of 16 of at least that: an image placed inside a larger frame
// buffer). DONE_BLIT follows.
//
// Refused (STATUS.ERROR, the interrupt line with IRQ_EN, a warning naming the reason):
//   - WIDTH outside 1..2048 or HEIGHT outside 1..board::max_image_rows;
//   - a capture whose ROW_STRIDE leaves no room for the row's SOGP and CM fields
//     (7392 bytes at WIDTH 640: the accelerator works in the same rows, and takes only
//     strides that are multiples of 8192), or whose WIDTH is wider than a camera row
//     BR (640 pixels);
//   - a blit whose ROW_STRIDE is shorter than the raw field (1200 bytes at 640: a blit
//     reads nothing else), whose BLIT_DST is not 16-byte aligned, or whose BLIT_STRIDE
//     is not as above;
//   - CAPTURE while a capture runs, BLIT while a blit runs;
//   - a camera row of another length than WIDTH x 2 (the sensor runs another resolution):
//     the capture stops there.
// The interrupt line is high while CTRL.IRQ_EN and any of STATUS's sticky bits
// (DONE_CAPTURE, DONE_BLIT, ERROR) are set; write them 1 to clear.
//
// Each takes the registers it uses (and LSB_FIRST) when CTRL starts it: the next one's
// may be written while it runs. Both images of a capture come from the same sensor
// frame period (a capture armed between the two cameras' frame starts takes the next
// period on both). CTRL.ABORT is a strobe, as CAPTURE and BLIT: it reads back 0.
#pragma once

#include <cstdint>

namespace hvp::cmod_regs {

constexpr uint32_t CTRL = 0x00;         // RW: CAPTURE and BLIT self-clear
constexpr uint32_t STATUS = 0x04;       // RO + W1C sticky bits
constexpr uint32_t LEFT_BASE = 0x08;    // RW
constexpr uint32_t RIGHT_BASE = 0x0C;   // RW
constexpr uint32_t ROW_STRIDE = 0x10;   // RW, default 8192
constexpr uint32_t WIDTH = 0x14;        // RW, default 640
constexpr uint32_t HEIGHT = 0x18;       // RW, default 480 (1 .. board::max_image_rows, memory_map.h)
constexpr uint32_t BLIT_SRC = 0x1C;     // RW
constexpr uint32_t BLIT_DST = 0x20;     // RW
constexpr uint32_t ROWS_LEFT = 0x24;    // RO: rows of the left image captured so far
constexpr uint32_t ROWS_RIGHT = 0x28;   // RO
constexpr uint32_t FRAME_LEFT = 0x2C;   // RO: the driver's frame number the left image came from
constexpr uint32_t FRAME_RIGHT = 0x30;  // RO
constexpr uint32_t BLIT_STRIDE = 0x34;  // RW, default 0 (WIDTH x 2): frame-buffer bytes from one row to the next

// CTRL
constexpr uint32_t CTRL_CAPTURE = 1u << 0;
constexpr uint32_t CTRL_BLIT = 1u << 1;
constexpr uint32_t CTRL_IRQ_EN = 1u << 2;     // the interrupt line = any sticky STATUS bit while set
constexpr uint32_t CTRL_LSB_FIRST = 1u << 3;  // camera bytes arrive low byte first
// Rows the camera drivers fill outside a capture are released at once instead of kept
// for the firmware: for drivers left enabled between captures (the pipelined firmware).
constexpr uint32_t CTRL_DISCARD_IDLE = 1u << 4;
// Self-clearing: a capture in progress (armed, waiting for its frame or part taken) is
// abandoned, CAPTURING cleared, no DONE_CAPTURE; the rows it wrote stay. Firmware
// writes it at bring-up so that it starts from a known CMOD, as drivers reset a device
// at probe. A blit in progress runs to its end.
constexpr uint32_t CTRL_ABORT = 1u << 5;

// STATUS
constexpr uint32_t STATUS_CAPTURING = 1u << 0;
constexpr uint32_t STATUS_BLITTING = 1u << 1;
constexpr uint32_t STATUS_DONE_CAPTURE = 1u << 2;  // sticky
constexpr uint32_t STATUS_DONE_BLIT = 1u << 3;     // sticky
constexpr uint32_t STATUS_ERROR = 1u << 4;         // sticky: refused or a transfer failed
constexpr uint32_t STATUS_STICKY = STATUS_DONE_CAPTURE | STATUS_DONE_BLIT | STATUS_ERROR;

}  // namespace hvp::cmod_regs
