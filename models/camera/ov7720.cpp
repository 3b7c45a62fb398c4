#include "ov7720.h"
#include "hvp/hw/ov7720_regs.h"

#include "imaging/rgb555.h"

#include <opencv2/imgproc.hpp>

#if defined(__x86_64__) && defined(__GNUC__)
#include <tmmintrin.h>
#endif

#include <array>
#include <iomanip>
#include <sstream>

namespace hvp {

using namespace ov7720_regs;

namespace {
const char* const msg = "hvp/ov7720";

// Reset values of the OV7725 register map (the OV7720 shares it), as listed in the
// datasheet's register table; addresses not listed read 0x00. Only the registers
// ov7720_regs.h names are implemented; the rest are storage: they read back what
// was written (until a COM7 reset) and have no effect.
constexpr std::pair<uint8_t, uint8_t> reset_table[] = {
    {0x01, 0x80},           {0x02, 0x80},         {COM2, COM2_RESET},     {PID, PID_VALUE},
    {VER, VER_VALUE},       {COM3, COM3_RESET},   {COM4, COM4_RESET},     {0x0E, 0x01},
    {0x0F, 0x43},           {0x10, 0x40},         {CLKRC, CLKRC_RESET},   {COM7, COM7_RESET_VALUE},
    {0x13, 0x8F},           {0x14, 0x4A},         {HSTART, HSTART_RESET}, {HSIZE, HSIZE_RESET},
    {VSTART, VSTART_RESET}, {VSIZE, VSIZE_RESET}, {0x1B, 0x40},           {MIDH, 0x7F},
    {MIDL, 0xA2},           {0x20, 0x10},         {0x22, 0xFF},           {0x23, 0x01},
    {0x24, 0x75},           {0x25, 0x63},         {0x26, 0xD4},           {0x29, 0xA0},
    {0x2C, 0xF0},           {HREF, HREF_RESET},
};

bool implemented(uint8_t a) {
    switch (a) {
    case COM2:
    case COM3:
    case COM4:
    case CLKRC:
    case COM7:
    case HSTART:
    case HSIZE:
    case VSTART:
    case VSIZE:
    case HREF: return true;
    default: return false;
    }
}
bool read_only(uint8_t a) { return a == PID || a == VER || a == MIDH || a == MIDL; }

// Names (OV7725 datasheet, as Linux's ov772x driver spells them) of the registers
// drivers are known to write that the model does not implement.
const char* stored_register_name(uint8_t a) {
    switch (a) {
    case 0x00: return "GAIN";
    case 0x04: return "COM1";
    case 0x0E: return "COM5";
    case 0x0F: return "COM6";
    case 0x13: return "COM8";
    case 0x14: return "COM9";
    case 0x15: return "COM10";
    case 0x20: return "COM11";
    case 0x22: return "BDBASE";
    case 0x29: return "HOUTSIZE";
    case 0x2A: return "EXHCH";
    case 0x2B: return "EXHCL";
    case 0x2C: return "VOUTSIZE";
    case 0x3D: return "COM12";
    case 0x3E: return "COM13";
    case 0x64: return "DSP_CTRL1";
    case 0x65: return "DSP_CTRL2";
    case 0x66: return "DSP_CTRL3";
    case 0x67: return "DSP_CTRL4";
    case 0x8F: return "EDGE_STRNGT";
    case 0x90: return "EDGE_TRSHLD";
    case 0x92: return "EDGE_UPPER";
    case 0x93: return "EDGE_LOWER";
    case 0xAC: return "DSPAUTO";
    default: return nullptr;
    }
}

// The DSP's colour bars: 8 bars of width/8 columns, full-scale corners of the RGB cube.
uint16_t colour_bar(unsigned col, unsigned width, bool rgb565, bool swap_rb) {
    static const unsigned rgb[8][3] = {{1, 1, 1}, {1, 1, 0}, {0, 1, 1}, {0, 1, 0},
                                       {1, 0, 1}, {1, 0, 0}, {0, 0, 1}, {0, 0, 0}};
    const unsigned* c = rgb[std::min(7u, col * 8 / width)];
    const unsigned r = c[swap_rb ? 2 : 0], g = c[1], b = c[swap_rb ? 0 : 2];
    return rgb565 ? uint16_t((r * 31) << 11 | (g * 63) << 5 | b * 31)
                  : uint16_t((r * 31) << 10 | (g * 31) << 5 | b * 31);
}
// One row of BGR pixels as the sensor sends them: RGB555 is c8 >> 3 on each channel
// (imaging::to_rgb555), RGB565 keeps six green bits (g8 >> 2); COM3[5] puts blue in
// red's bits and red in blue's; the word goes MSB first unless COM3[3] swaps it.
struct pixel_format {
    bool rgb565, swap_rb, swap_bytes;
};

void convert_pixels(const uint8_t* bgr, unsigned n, uint8_t* out, pixel_format f) {
    for (unsigned c = 0; c < n; ++c) {
        const unsigned b = bgr[3 * c], g = bgr[3 * c + 1], r = bgr[3 * c + 2];
        const unsigned hi = (f.swap_rb ? b : r) >> 3, lo = (f.swap_rb ? r : b) >> 3;
        const unsigned p = f.rgb565 ? hi << 11 | (g >> 2) << 5 | lo : hi << 10 | (g >> 3) << 5 | lo;
        out[2 * c] = uint8_t(f.swap_bytes ? p : p >> 8);
        out[2 * c + 1] = uint8_t(f.swap_bytes ? p >> 8 : p);
    }
}

#if defined(__x86_64__) && defined(__GNUC__)
// The same, 16 pixels at a time with SSSE3 (every x86-64 made since 2008; the
// loader's CPU check picks it): the three channels gathered from 48 bytes by
// shuffles, each output byte made from its channels' bits (the word's high byte
// holds red and green's top bits, the low byte green's rest and blue), then the
// bytes interleaved in the order asked. Byte shifts are 16-bit shifts, masked.
using gather_masks = std::array<std::array<std::array<uint8_t, 16>, 3>, 3>;

// gather[k][j]: which byte of block j (bytes 16j..16j+15) is channel k of pixel i (else none).
const gather_masks& gather() {
    static const gather_masks g = [] {
        gather_masks m{};
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j)
                for (int i = 0; i < 16; ++i) {
                    const int at = 3 * i + k - 16 * j;
                    m[k][j][i] = at >= 0 && at < 16 ? uint8_t(at) : 0x80;
                }
        return m;
    }();
    return g;
}

__attribute__((target("ssse3"))) inline __m128i channel(const gather_masks& m, int k, __m128i a, __m128i b, __m128i c) {
    const auto mask = [&](int j) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(m[k][j].data())); };
    return _mm_or_si128(_mm_or_si128(_mm_shuffle_epi8(a, mask(0)), _mm_shuffle_epi8(b, mask(1))),
                        _mm_shuffle_epi8(c, mask(2)));
}

__attribute__((target("ssse3"))) void convert_pixels_ssse3(const uint8_t* bgr, unsigned n, uint8_t* out,
                                                           pixel_format f) {
    const gather_masks& m = gather();
    const auto bits = [](int v) { return _mm_set1_epi8(char(v)); };
    unsigned c = 0;
    for (; c + 16 <= n; c += 16) {
        const uint8_t* s = bgr + 3 * std::size_t(c);
        const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s));
        const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 16));
        const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 32));
        const __m128i hi = channel(m, f.swap_rb ? 0 : 2, a, b, d), g = channel(m, 1, a, b, d),
                      lo = channel(m, f.swap_rb ? 2 : 0, a, b, d);
        __m128i high, low;
        const __m128i lo5 = _mm_and_si128(_mm_srli_epi16(lo, 3), bits(0x1F));  // lo >> 3
        if (f.rgb565) {
            // hi5 << 3 | g >> 5 ; (g >> 2 & 7) << 5 | lo5
            high = _mm_or_si128(_mm_and_si128(hi, bits(0xF8)), _mm_and_si128(_mm_srli_epi16(g, 5), bits(0x07)));
            low = _mm_or_si128(_mm_and_si128(_mm_slli_epi16(g, 3), bits(0xE0)), lo5);
        } else {
            // hi5 << 2 | g >> 6 ; (g >> 3 & 7) << 5 | lo5
            high = _mm_or_si128(_mm_and_si128(_mm_srli_epi16(hi, 1), bits(0x7C)),
                                _mm_and_si128(_mm_srli_epi16(g, 6), bits(0x03)));
            low = _mm_or_si128(_mm_and_si128(_mm_slli_epi16(g, 2), bits(0xE0)), lo5);
        }
        const __m128i first = f.swap_bytes ? low : high, second = f.swap_bytes ? high : low;
        uint8_t* o = out + 2 * std::size_t(c);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(o), _mm_unpacklo_epi8(first, second));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(o + 16), _mm_unpackhi_epi8(first, second));
    }
    convert_pixels(bgr + 3 * std::size_t(c), n - c, out + 2 * std::size_t(c), f);
}
#endif

void convert_row(const uint8_t* bgr, unsigned n, uint8_t* out, pixel_format f) {
#if defined(__x86_64__) && defined(__GNUC__)
    static const bool ssse3 = __builtin_cpu_supports("ssse3");
    if (ssse3) return convert_pixels_ssse3(bgr, n, out, f);
#endif
    convert_pixels(bgr, n, out, f);
}
}  // namespace

ov7720::ov7720(sc_core::sc_module_name name, std::unique_ptr<frame_source> source, ov7720_config config)
    : sc_core::sc_module(name), dvp("dvp"), source_(std::move(source)), config_(config) {
    if (!source_) throw frame_source_error(std::string(this->name()) + ": no frame source");
    if (config_.xclk_hz < 10000000 || config_.xclk_hz > 48000000)
        throw frame_source_error(std::string(this->name()) + ": XCLK " + std::to_string(config_.xclk_hz) +
                                 " Hz is outside the sensor's 10..48 MHz");
    reset_registers();
    SC_HAS_PROCESS(ov7720);
    SC_THREAD(run);
}

void ov7720::reset_registers() {
    regs_.fill(0);
    for (const auto& [a, v] : reset_table) regs_[a] = v;
}

uint8_t ov7720::read_register(uint8_t a) const { return regs_[a]; }

void ov7720::write_register(uint8_t a, uint8_t v) {
    std::ostringstream m;
    m << name() << ": SCCB write 0x" << std::hex << unsigned(v) << " to register 0x" << unsigned(a);
    if (read_only(a)) {
        SC_REPORT_WARNING(msg, (m.str() + ": read-only ID register, ignored").c_str());
        return;
    }
    if (!implemented(a)) {
        // Storage, so that a driver's read-modify-write sees what it wrote; said once
        // per register: the firmware may rely on a setting the model does not have.
        regs_[a] = v;
        ignored_writes_.emplace_back(a, v);
        if (first_note(a)) {
            std::ostringstream n;
            n << name() << ": register 0x" << std::hex << std::uppercase << std::setw(2) << std::setfill('0')
              << unsigned(a);
            if (const char* rn = stored_register_name(a)) n << " (" << rn << ")";
            n << " is not modelled: what is written is stored and reads back, with no effect";
            SC_REPORT_INFO(msg, n.str().c_str());
        }
        return;
    }
    if (a == COM7 && (v & COM7_RESET)) {
        reset_registers();  // the reset bit clears itself
        return;
    }
    regs_[a] = v;
    if (a == COM7) {
        const uint8_t fmt = v & COM7_FMT_MASK, out = v & COM7_OUT_MASK;
        if (out == COM7_OUT_RGB && fmt != COM7_FMT_RGB555 && fmt != COM7_FMT_RGB565)
            SC_REPORT_WARNING(msg, (m.str() + ": only RGB555 and RGB565 are modelled; no output").c_str());
        else if (out == COM7_OUT_YUV && !warned_yuv_) {
            warned_yuv_ = true;
            SC_REPORT_WARNING(msg, (m.str() + ": YUV output is not modelled; no output until COM7 selects RGB555 or "
                                              "RGB565")
                                       .c_str());
        } else if (out != COM7_OUT_RGB && out != COM7_OUT_YUV)
            SC_REPORT_WARNING(msg, (m.str() + ": raw Bayer output is not modelled; no output").c_str());
    }
}

double ov7720::pclk_hz() const {
    return double(config_.xclk_hz) * pll_factor(regs_[COM4]) / clkrc_divider(regs_[CLKRC]);
}

sc_core::sc_time ov7720::pclk_time(uint64_t pclk) const {
    // ps = pclk x 1e12 / f_PCLK, in integers so that row times are exact.
    const unsigned __int128 num = static_cast<unsigned __int128>(pclk) * 1000000000000ull * clkrc_divider(regs_[CLKRC]);
    const uint64_t den = config_.xclk_hz * pll_factor(regs_[COM4]);
    return sc_core::sc_time(double(static_cast<uint64_t>(num / den)), sc_core::SC_PS);
}

const resolution& ov7720::output_resolution() const { return resolution_of(regs_[COM7]); }
sc_core::sc_time ov7720::line_time() const { return pclk_time(output_resolution().pclk_per_line); }
sc_core::sc_time ov7720::frame_time() const {
    const resolution& res = output_resolution();
    return pclk_time(uint64_t(res.pclk_per_line) * res.lines_per_frame);
}

bool ov7720::output_enabled() const {
    const uint8_t c = regs_[COM7];
    const uint8_t fmt = c & COM7_FMT_MASK;
    return (c & COM7_OUT_MASK) == COM7_OUT_RGB && (fmt == COM7_FMT_RGB555 || fmt == COM7_FMT_RGB565) &&
           !(regs_[COM2] & COM2_SOFT_SLEEP);
}

ov7720::window ov7720::current_window() {
    // The window registers count in the output resolution's pixels and lines, from
    // the values that put the window on the image's first pixel (ov7720_regs::resolution).
    const resolution& res = output_resolution();
    const uint8_t href = regs_[HREF];
    const int x = int((regs_[HSTART] << 2) | ((href >> 4) & 3)) - (res.hstart << 2);
    const int y = int((regs_[VSTART] << 1) | ((href >> 6) & 1)) - (res.vstart << 1);
    const int w = (regs_[HSIZE] << 2) | (href & 3);
    const int h = (regs_[VSIZE] << 1) | ((href >> 2) & 1);
    const int rw = int(res.width), rh = int(res.height);
    window win{unsigned(std::clamp(x, 0, rw - 1)), unsigned(std::clamp(y, 0, rh - 1)), 0, 0};
    win.w = unsigned(std::clamp(w, 1, rw - int(win.x)));
    win.h = unsigned(std::clamp(h, 1, rh - int(win.y)));
    if ((int(win.x) != x || int(win.y) != y || int(win.w) != w || int(win.h) != h) && !warned_window_) {
        warned_window_ = true;
        std::ostringstream m;
        m << name() << ": window " << w << "x" << h << " at (" << x << ", " << y << ") leaves the " << rw << "x" << rh
          << (&res == &qvga ? " QVGA image" : " array") << "; clipped to " << win.w << "x" << win.h << " at (" << win.x
          << ", " << win.y << ")";
        SC_REPORT_WARNING(msg, m.str().c_str());
    }
    return win;
}

bool ov7720::prepare_frame(const window& win, bool rgb565, bool swap) {
    const uint8_t com3 = regs_[COM3];
    conversion want;
    want.valid = true;
    want.colour_bars = com3 & COM3_COLOUR_BAR;
    want.rgb565 = rgb565;
    want.swap = swap;
    want.swap_rb = com3 & COM3_SWAP_RB;
    want.x = win.x, want.y = win.y, want.w = win.w, want.h = win.h;
    want.qvga = regs_[COM7] & COM7_QVGA;
    if (!want.colour_bars) {
        if (source_frame_ >= source_->frame_count()) return false;
        want.picture = source_->picture_id(source_frame_);
        want.mirror = com3 & COM3_MIRROR;
        want.flip = com3 & COM3_VFLIP;
    }
    if (want.colour_bars) {
        const auto put = [swap](uint8_t* d, uint16_t p) {
            d[0] = uint8_t(swap ? p & 0xFF : p >> 8);
            d[1] = uint8_t(swap ? p >> 8 : p & 0xFF);
        };
        if (converted_ == want) return true;
        // The bars come from the DSP, after the array: mirror and flip do not move them.
        bytes_.resize(2 * std::size_t(win.w) * win.h);
        for (unsigned r = 0; r < win.h; ++r)
            for (unsigned c = 0; c < win.w; ++c)
                put(&bytes_[2 * (std::size_t(r) * win.w + c)], colour_bar(c, win.w, rgb565, want.swap_rb));
        converted_ = want;
        ++conversions_;
        return true;
    }
    const uint64_t n = source_frame_++;
    if (converted_ == want) return true;  // the same picture as last time, the same settings
    converted_.valid = false;             // until this conversion is complete
    cv::Mat pic = source_->frame(n);
    if (pic.cols != int(width) || pic.rows != int(height)) {
        if (!warned_resize_) {
            warned_resize_ = true;
            std::ostringstream m;
            m << name() << ": " << source_->describe() << " is " << pic.cols << "x" << pic.rows
              << ", resized to 640x480 (INTER_AREA)";
            SC_REPORT_WARNING(msg, m.str().c_str());
        }
        pic = imaging::fit_to(pic, width, height);
    }
    // As imaging::to_rgb555 takes them: 8-bit grey, BGR or BGRA.
    if (pic.depth() != CV_8U) throw imaging::image_error("picture is not 8 bits per channel");
    if (pic.channels() == 1) cv::cvtColor(pic, pic, cv::COLOR_GRAY2BGR);
    if (pic.channels() == 4) cv::cvtColor(pic, pic, cv::COLOR_BGRA2BGR);
    if (pic.channels() != 3) throw imaging::image_error("picture has " + std::to_string(pic.channels()) + " channels");
    // QVGA reads the array 2x2-averaged (imaging::qvga_view does the same for harris-ref).
    if (want.qvga) pic = imaging::average_2x2(pic);
    const unsigned iw = unsigned(pic.cols), ih = unsigned(pic.rows);
    bytes_.resize(2 * std::size_t(win.w) * win.h);
    const pixel_format format{rgb565, want.swap_rb, swap};
    // Mirror reads the window's columns from the array's other side: the same pixels, in reverse order.
    const unsigned first_col = want.mirror ? iw - win.x - win.w : win.x;
    for (unsigned r = 0; r < win.h; ++r) {
        // Flip and mirror act on the array readout, so on the whole window.
        const unsigned sr = want.flip ? ih - 1 - (win.y + r) : win.y + r;
        uint8_t* d = &bytes_[2 * std::size_t(r) * win.w];
        convert_row(pic.ptr<uint8_t>(int(sr)) + 3 * std::size_t(first_col), win.w, d, format);
        if (want.mirror)
            for (unsigned a = 0, b = win.w - 1; a < b; ++a, --b) {
                std::swap(d[2 * a], d[2 * b]);
                std::swap(d[2 * a + 1], d[2 * b + 1]);
            }
    }
    converted_ = want;
    ++conversions_;
    return true;
}

bool ov7720::skip_frame() {
    if (regs_[COM3] & COM3_COLOUR_BAR) return true;
    if (source_frame_ >= source_->frame_count()) return false;
    ++source_frame_;
    return true;
}

void ov7720::wait_until(const sc_core::sc_time& t) {
    if (t > sc_core::sc_time_stamp()) wait(t - sc_core::sc_time_stamp());
}

void ov7720::run() {
    wait(config_.phase_offset);
    for (;;) {
        // Everything a frame depends on is latched at its VSYNC, as the sensor does.
        const sc_core::sc_time t0 = sc_core::sc_time_stamp();
        const resolution& res = output_resolution();
        const uint64_t frame_pclk = uint64_t(res.pclk_per_line) * res.lines_per_frame;
        const sc_core::sc_time t_end = t0 + pclk_time(frame_pclk);
        bool active = output_enabled() && !done_;
        const window win = current_window();
        const bool rgb565 = (regs_[COM7] & COM7_FMT_MASK) == COM7_FMT_RGB565;
        const bool swap = regs_[COM3] & COM3_SWAP_BYTES;
        // Rows only for a listener that looks at them (asked now, just before the VSYNC call).
        const bool sampled = active && dvp->dvp_samples_frame();
        if (active) {
            bool have = false;
            std::string failure;
            try {
                have = sampled ? prepare_frame(win, rgb565, swap) : skip_frame();
            } catch (const std::exception& e) {
                failure = e.what();  // a file gone or a video that stops decoding mid-run
            }
            if (!have) {
                active = false;
                done_ = true;
                source_done_.notify(sc_core::SC_ZERO_TIME);
                const std::string m = std::string(name()) + ": " + source_->describe();
                if (failure.empty())
                    SC_REPORT_INFO(msg, (m + " has no frame left").c_str());
                else
                    SC_REPORT_ERROR(msg, (m + ": " + failure + "; the sensor stops").c_str());
            }
        }
        if (!active) {
            wait_until(t_end);
            ++periods_;
            continue;
        }
        const uint64_t n = frames_sent_;
        dvp->dvp_frame_start(n, periods_);
        if (on_output_) on_output_(n, 0);
        if (sampled) {
            // Members, not locals: this thread never returns, and its locals would never be freed.
            row_end_.resize(win.h);
            for (unsigned r = 0; r < win.h; ++r)
                row_end_[r] = t0 + pclk_time(uint64_t(first_active_line + win.y + r) * res.pclk_per_line +
                                             2ull * (win.x + win.w));
            const std::size_t row_size = 2 * std::size_t(win.w);
            for (unsigned r = 0; r < win.h; ++r) {
                wait_until(row_end_[r]);
                dvp->dvp_row_done(dvp_row{n, r, &bytes_[r * row_size], row_size, periods_});
                if (on_output_) on_output_(n, r + 1);
            }
        }
        wait_until(t_end);
        ++frames_sent_;
        ++periods_;
        dvp->dvp_frame_end(n);
    }
}

}  // namespace hvp
