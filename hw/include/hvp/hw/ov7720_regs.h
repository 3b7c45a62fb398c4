// SCCB register map of the OmniVision OV7720 (the OV7725's map; VER differs), the
// part the model implements. Shared by the model and the firmware. No SystemC.
#pragma once

#include <cstdint>

namespace hvp::ov7720_regs {

constexpr uint8_t sccb_address = 0x21;  // 7-bit (0x42 write / 0x43 read on the wire)

constexpr uint8_t COM2 = 0x09;  // [4] soft sleep: no output while set
constexpr uint8_t PID = 0x0A;   // product ID MSB, reads 0x77
constexpr uint8_t VER = 0x0B;   // product ID LSB, reads 0x20 on the OV7720 (0x21 on the OV7725)
constexpr uint8_t COM3 = 0x0C;
constexpr uint8_t COM4 = 0x0D;
constexpr uint8_t CLKRC = 0x11;
constexpr uint8_t COM7 = 0x12;
constexpr uint8_t HSTART = 0x17;
constexpr uint8_t HSIZE = 0x18;
constexpr uint8_t VSTART = 0x19;
constexpr uint8_t VSIZE = 0x1A;
constexpr uint8_t MIDH = 0x1C;  // manufacturer ID, reads 0x7F
constexpr uint8_t MIDL = 0x1D;  // reads 0xA2
constexpr uint8_t HREF = 0x32;  // window LSBs: [5:4] HSTART, [1:0] HSIZE, [6] VSTART, [2] VSIZE
// The DSP's output size (storage only in the model: it scales nothing). Drivers set
// them to the window's size, as Linux's ov772x does for both VGA and QVGA.
constexpr uint8_t HOUTSIZE = 0x29;  // width / 4
constexpr uint8_t VOUTSIZE = 0x2C;  // height / 2

constexpr uint8_t PID_VALUE = 0x77;
constexpr uint8_t VER_VALUE = 0x20;

// COM7
constexpr uint8_t COM7_RESET = 0x80;     // all registers to reset values; self-clearing
constexpr uint8_t COM7_QVGA = 0x40;      // 320x240: the array 2x2-averaged, with its own line and frame timing
constexpr uint8_t COM7_FMT_MASK = 0x0C;  // RGB format, [3:2]
constexpr uint8_t COM7_FMT_GBR422 = 0x00;
constexpr uint8_t COM7_FMT_RGB565 = 0x04;
constexpr uint8_t COM7_FMT_RGB555 = 0x08;
constexpr uint8_t COM7_FMT_RGB444 = 0x0C;
constexpr uint8_t COM7_OUT_MASK = 0x03;  // output, [1:0]: 00 YUV, 10 RGB, 01 / 11 raw
constexpr uint8_t COM7_OUT_YUV = 0x00;
constexpr uint8_t COM7_OUT_RGB = 0x02;
constexpr uint8_t COM7_VGA_RGB555 = COM7_FMT_RGB555 | COM7_OUT_RGB;  // 0x0A
constexpr uint8_t COM7_VGA_RGB565 = COM7_FMT_RGB565 | COM7_OUT_RGB;  // 0x06

// COM2
constexpr uint8_t COM2_SOFT_SLEEP = 0x10;
constexpr uint8_t COM2_RESET = 0x01;

// COM3
constexpr uint8_t COM3_VFLIP = 0x80;
constexpr uint8_t COM3_MIRROR = 0x40;
constexpr uint8_t COM3_SWAP_RB = 0x20;     // RGB: blue in red's place and red in blue's
constexpr uint8_t COM3_SWAP_BYTES = 0x08;  // LSB first on the bus (default: MSB first)
constexpr uint8_t COM3_COLOUR_BAR = 0x01;

// COM4 [7:6]: PLL bypass / 4x / 6x / 8x
constexpr uint8_t COM4_PLL_MASK = 0xC0;
constexpr uint8_t COM4_PLL_BYPASS = 0x00;
constexpr uint8_t COM4_PLL_4X = 0x40;
constexpr uint8_t COM4_PLL_6X = 0x80;
constexpr uint8_t COM4_PLL_8X = 0xC0;
// The PLL's factor COM4 selects: 1 (bypassed), 4, 6 or 8.
constexpr unsigned pll_factor(uint8_t com4) { return (com4 >> 6) == 0 ? 1u : 2u * (com4 >> 6) + 2u; }
static_assert(pll_factor(COM4_PLL_BYPASS) == 1 && pll_factor(COM4_PLL_4X) == 4 && pll_factor(COM4_PLL_6X) == 6 &&
                  pll_factor(COM4_PLL_8X) == 8,
              "COM4 [7:6]");

// CLKRC: the internal clock is the PLL's output / (2 x ([5:0] + 1)); [6] set: the PLL's
// output undivided; [7] reserved (set at reset)
constexpr uint8_t CLKRC_DIV_MASK = 0x3F;
constexpr uint8_t CLKRC_NO_PRESCALE = 0x40;
// What CLKRC divides the PLL's output by: f_PCLK = XCLK x pll_factor(COM4) / clkrc_divider(CLKRC).
constexpr unsigned clkrc_divider(uint8_t clkrc) {
    return (clkrc & CLKRC_NO_PRESCALE) ? 1u : 2u * ((clkrc & CLKRC_DIV_MASK) + 1u);
}
static_assert(clkrc_divider(0x80) == 2 && clkrc_divider(0x3F) == 128 && clkrc_divider(0x7F) == 1, "CLKRC");

// Reset values of the registers above.
constexpr uint8_t COM3_RESET = 0x10;
constexpr uint8_t COM4_RESET = 0x41;        // PLL 4x
constexpr uint8_t CLKRC_RESET = 0x80;       // [5:0] = 0: the PLL's output / 2 (24 MHz x 4 / 2 = 48 MHz)
constexpr uint8_t COM7_RESET_VALUE = 0x00;  // YUV: no RGB output until configured
constexpr uint8_t HSTART_RESET = 0x23, HSIZE_RESET = 0xA0, VSTART_RESET = 0x07, VSIZE_RESET = 0xF0, HREF_RESET = 0x00;

// Frame timing in PCLK periods for the 2-byte formats at VGA.
constexpr unsigned pclk_per_line = 1568;    // 784 pixel times x 2 bytes (640 active + 144 blanking)
constexpr unsigned lines_per_frame = 510;   // 480 active
constexpr unsigned vsync_lines = 4;         // VSYNC high at the start of the frame
constexpr unsigned first_active_line = 22;  // line of row 0 (VSYNC + back porch), in both resolutions
constexpr unsigned width = 640, height = 480;

// The two output resolutions COM7[6] selects. A window register (HSTART..VSIZE, HREF)
// counts in the resolution's own pixels and lines; `hstart` / `vstart` are the values
// that put the window's first pixel on the image's first (the reset values at VGA,
// the ones Linux's ov772x writes for QVGA: its QVGA rectangle at 252, 6).
struct resolution {
    unsigned width, height;                   // output pixels and rows
    unsigned pclk_per_line, lines_per_frame;  // for the 2-byte formats
    uint8_t hstart, hsize, vstart, vsize;     // the full-image window
};
// VGA: 784 pixel times a line (board spec), 510 lines.
constexpr resolution vga{width,        height,      pclk_per_line, lines_per_frame,
                         HSTART_RESET, HSIZE_RESET, VSTART_RESET,  VSIZE_RESET};
// QVGA: 576 pixel times a line, 278 lines (Linux ov772x's QVGA frame size, 278 x 576,
// which its frame-rate code multiplies by the frame rate and 2 bytes to get PCLK).
constexpr resolution qvga{320, 240, 576 * 2, 278, 0x3F, 0x50, 0x03, 0x78};
constexpr const resolution& resolution_of(uint8_t com7) { return (com7 & COM7_QVGA) ? qvga : vga; }

}  // namespace hvp::ov7720_regs
