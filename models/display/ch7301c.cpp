#include "ch7301c.h"
#include "hvp/hw/ch7301c_regs.h"

#include "imaging/rgb555.h"

#include <cstdio>
#include <utility>

namespace hvp {

using namespace ch7301c_regs;

namespace {
const char* const msg = "hvp/ch7301c";

std::string hex2(unsigned v) {
    char b[8];
    std::snprintf(b, sizeof b, "0x%02X", v & 0xFF);
    return b;
}
}  // namespace

ch7301c::ch7301c(sc_core::sc_module_name name)
    : sc_core::sc_module(name), i2c_register_device(register_addressing{RAB_AR_MASK, RAB_AUTOINC, AUTOINC_RELOAD}) {
    // Reset: powered down, every other register 0 (so IDF 0 and the PLL unset).
    regs_[PM] = PM_RESET;
    regs_[VID] = VID_VALUE;
    regs_[DID] = DID_VALUE;
}

namespace {
// Registers present() looks at; every other one is storage only.
bool modelled(uint8_t a) { return a == PM || a == IDF || a == TPCP || a == TPD || a == TPF || a == CD; }

const char* register_name(uint8_t a) {
    switch (a) {
    case CM: return "CM";
    case IC: return "IC";
    case GPIO: return "GPIO";
    case IDF: return "IDF";
    case CD: return "CD";
    case DC: return "DC";
    case HPD: return "HPD";
    case TCTL: return "TCTL";
    case TVCO: return "TVCO";
    case TPCP: return "TPCP";
    case TPD: return "TPD";
    case TPVT: return "TPVT";
    case TPF: return "TPF";
    case TCT: return "TCT";
    case TSTP: return "TSTP";
    case PM: return "PM";
    case VID: return "VID";
    case DID: return "DID";
    case DSP: return "DSP";
    default: return nullptr;
    }
}
std::string describe(uint8_t a) {
    const char* n = register_name(a);
    return "register " + hex2(a) + (n ? std::string(" (") + n + ")" : std::string());
}
}  // namespace

uint8_t ch7301c::read_register(uint8_t a) const { return a == CD ? uint8_t(regs_[a] | CD_DVI_ATTACHED) : regs_[a]; }

void ch7301c::write_register(uint8_t a, uint8_t v) {
    if (a == VID || a == DID) {
        SC_REPORT_WARNING(
            msg,
            (std::string(name()) + ": write " + hex2(v) + " to read-only ID " + describe(a) + ", ignored").c_str());
        return;
    }
    regs_[a] = v;
    if (!modelled(a) && first_note(a)) {
        stored_only_.push_back(a);
        SC_REPORT_INFO(msg, (std::string(name()) + ": " + describe(a) +
                             " is not modelled: what is written is stored and reads back, with no effect")
                                .c_str());
    }
}

std::string ch7301c::config_problem(uint32_t f) const {
    const uint8_t pm = regs_[PM];
    const std::string pm_is = "register 0x49 (PM) = " + hex2(pm) + ": ";
    if (pm & PM_FULL_POWER_DOWN) return pm_is + "full power down (bit 0) is set";
    if (!(pm & PM_DVI_POWER)) return pm_is + "DVI power (bit 7) is off";
    if (!(pm & PM_DVI_LINK)) return pm_is + "DVI link (bit 6) is off";
    if ((regs_[IDF] & IDF_MASK) != IDF_RGB24_12BIT_DDR)
        return "register 0x1F (IDF) = " + hex2(regs_[IDF]) + ": input format " + std::to_string(regs_[IDF] & IDF_MASK) +
               ", but the board's 12-bit bus carries IDF 0 (24-bit RGB on both clock edges)";
    if (f == 0 || f > max_pixel_clock_hz)
        return "pixel clock " + std::to_string(f) + " Hz is outside the CH7301C's range (up to 165 MHz)";
    const pll_setting want = pll_for(f);
    const std::string range = f <= pll_low_max_hz ? "up to 65 MHz" : "above 65 MHz";
    const std::pair<uint8_t, uint8_t> pll[] = {{TPCP, want.tpcp}, {TPD, want.tpd}, {TPF, want.tpf}};
    static const char* names[] = {"TPCP", "TPD", "TPF"};
    for (int i = 0; i < 3; ++i)
        if (regs_[pll[i].first] != pll[i].second)
            return "register " + hex2(pll[i].first) + " (" + names[i] + ", DVI PLL) = " + hex2(regs_[pll[i].first]) +
                   ", but a pixel clock of " + std::to_string(f) + " Hz (" + range + ") needs " + hex2(pll[i].second);
    return "";
}

const cv::Mat& ch7301c::last_frame() const {
    if (!bgr_made_ && !shown_.pixels.empty()) {
        last_ = imaging::to_bgr(shown_);
        bgr_made_ = true;
    }
    return last_;
}

bool ch7301c::present(const harris::image555& picture, uint32_t pixel_clock_hz, uint32_t tag) {
    harris::image555 copy = picture;
    return present_swap(copy, pixel_clock_hz, tag);
}

bool ch7301c::present_swap(harris::image555& picture, uint32_t pixel_clock_hz, uint32_t tag) {
    const std::string problem = config_problem(pixel_clock_hz);
    if (!problem.empty()) {
        SC_REPORT_WARNING(msg, (std::string(name()) + ": no DVI output: " + problem).c_str());
        return false;
    }
    std::swap(shown_, picture);
    bgr_made_ = false;
    if (on_frame_) on_frame_(frame{emitted_, tag, shown_});
    ++emitted_;
    return true;
}

}  // namespace hvp
