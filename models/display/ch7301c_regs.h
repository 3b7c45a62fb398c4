// I2C register map of the Chrontel CH7301C DVI transmitter, the part the model
// checks. Shared by the model and the firmware. No SystemC.
#pragma once

#include <cstdint>

namespace hvp::ch7301c_regs {

constexpr uint8_t i2c_address = 0x76;  // 0x75 with the address strap in its other state

constexpr uint8_t CM = 0x1C;    // clock mode
constexpr uint8_t IDF = 0x1F;   // input data format
constexpr uint8_t DC = 0x21;    // DAC control (the init sequence writes 0x09)
constexpr uint8_t TPCP = 0x33;  // DVI PLL charge pump
constexpr uint8_t TPD = 0x34;   // DVI PLL divider
constexpr uint8_t TPF = 0x36;   // DVI PLL filter
constexpr uint8_t PM = 0x49;    // power management
constexpr uint8_t VID = 0x4A;   // version ID, reads 0x95
constexpr uint8_t DID = 0x4B;   // device ID, reads 0x17

constexpr uint8_t VID_VALUE = 0x95;
constexpr uint8_t DID_VALUE = 0x17;

// PM
constexpr uint8_t PM_FULL_POWER_DOWN = 0x01;
constexpr uint8_t PM_DAC_POWER_DOWN = 0x0E;  // bits 1..3
constexpr uint8_t PM_DVI_LINK = 0x40;
constexpr uint8_t PM_DVI_POWER = 0x80;
constexpr uint8_t PM_RESET = 0x01;           // fully powered down until initialised
constexpr uint8_t PM_ON = PM_DVI_POWER | PM_DVI_LINK;  // 0xC0, the init value

// IDF [2:0]: 0 = 24-bit RGB as 12 bits on both clock edges (the ML501's 12-bit bus),
// 3 = 8-bit RGB555. The board's display controller sends IDF 0.
constexpr uint8_t IDF_MASK = 0x07;
constexpr uint8_t IDF_RGB24_12BIT_DDR = 0;
constexpr uint8_t IDF_RGB555_8BIT = 3;

// DVI PLL settings by pixel clock (the init sequence).
struct pll_setting {
    uint8_t tpcp, tpd, tpf;
};
constexpr uint32_t pll_low_max_hz = 65000000;      // up to 65 MHz:
constexpr pll_setting pll_low{0x08, 0x16, 0x60};
constexpr pll_setting pll_high{0x06, 0x26, 0xA0};  // above 65 MHz
constexpr uint32_t max_pixel_clock_hz = 165000000;
constexpr pll_setting pll_for(uint32_t pixel_clock_hz) {
    return pixel_clock_hz <= pll_low_max_hz ? pll_low : pll_high;
}
constexpr uint8_t DC_INIT = 0x09;

}  // namespace hvp::ch7301c_regs
