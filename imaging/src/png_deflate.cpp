#include "imaging/png_deflate.h"
#include "imaging/rgb555.h"

#include <libdeflate.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace imaging {
namespace {

// PNG's numbers are big-endian.
void put32(uint8_t* p, uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = uint8_t(v >> (24 - 8 * i));
}

// A chunk's length and type at p, its data after them; then its CRC-32 of type and
// data. Returns the end.
uint8_t* chunk_head(uint8_t* p, const char type[4], std::size_t n) {
    put32(p, uint32_t(n));
    std::memcpy(p + 4, type, 4);
    return p + 8;
}
uint8_t* chunk_tail(uint8_t* head, std::size_t n) {
    put32(head + 8 + n, libdeflate_crc32(0, head + 4, 4 + n));
    return head + 12 + n;
}

constexpr std::size_t signature_size = 8, ihdr_size = 13, chunk_overhead = 12;

// Each RGB555 value's three bytes widened as to_bgr widens them (c5 << 3 | c5 >> 2),
// in PNG's order (red, green, blue), and a fourth, 0.
const uint32_t* widened() {
    static const std::vector<uint32_t> t = [] {
        std::vector<uint32_t> t(1u << 15);
        auto widen = [](unsigned c5) { return uint32_t(c5 << 3 | c5 >> 2); };
        for (unsigned p = 0; p < t.size(); ++p) {
            const uint8_t b[4] = {uint8_t(widen(harris::red5(harris::rgb555(p)))),
                                  uint8_t(widen(harris::green5(harris::rgb555(p)))),
                                  uint8_t(widen(harris::blue5(harris::rgb555(p)))), 0};
            std::memcpy(&t[p], b, 4);
        }
        return t;
    }();
    return t.data();
}

}  // namespace

png_deflate_encoder::png_deflate_encoder(int level) : compressor_(libdeflate_alloc_compressor(level)) {
    if (!compressor_) throw image_error("libdeflate: no compressor for level " + std::to_string(level));
}

png_deflate_encoder::~png_deflate_encoder() { libdeflate_free_compressor(compressor_); }

void png_deflate_encoder::bytes::resize(std::size_t n) {
    if (n > capacity) {
        data.reset(new uint8_t[n]);  // default-initialised: not written, so not touched
        capacity = n;
    }
    size = n;
}

void png_deflate_encoder::encode(const harris::image555& frame, std::vector<uint8_t>& out) {
    const bytes& png = png_of(frame);
    out.assign(png.data.get(), png.data.get() + png.size);
}

const png_deflate_encoder::bytes& png_deflate_encoder::png_of(const harris::image555& frame) {
    if (frame.width == 0 || frame.height == 0 || frame.pixels.size() != std::size_t(frame.width) * frame.height)
        throw image_error("empty or inconsistent RGB555 frame");
    for (const encoded& e : recent_)
        if (e.frame.width == frame.width && e.frame.height == frame.height && e.frame.pixels == frame.pixels)
            return e.png;
    encoded& e = recent_[oldest_];
    oldest_ ^= 1;
    e.frame.width = e.frame.height = 0;  // matches nothing until its PNG is complete
    compress(frame, e.png);
    e.frame.width = frame.width;
    e.frame.height = frame.height;
    e.frame.pixels = frame.pixels;
    return e.png;
}

bool png_deflate_encoder::palette_rows(const harris::image555& frame) {
    // Indexed by the whole 16-bit pixel, so the hot loop needs no mask: a colour's two
    // values (top bit clear and set) are filled together.
    if (!slot_) slot_.reset(new uint16_t[1u << 16]());  // once: 128 KB, all "not seen"
    uint16_t* const slot = slot_.get();
    const std::size_t w = frame.width, h = frame.height, line = 1 + w;
    raw_.resize((1 + 3 * w) * h + 1);  // room for the RGB rows too: one buffer whichever way
    raw_.size = line * h;
    unsigned n = 0;
    // A pixel's index, its colour added to the palette on first sight; false at the 257th.
    auto index = [&](harris::rgb555 p, uint8_t& out) {
        unsigned k = slot[p];
        if (k == 0) {
            if (n == 256) return false;
            const unsigned v = p & 0x7FFFu;
            palette_[n] = uint16_t(v);
            k = 0x100 | n++;
            slot[v] = slot[v | 0x8000] = uint16_t(k);
        }
        out = uint8_t(k);
        return true;
    };
    bool few = true;
    for (std::size_t r = 0; r < h && few; ++r) {
        uint8_t* d = &raw_.data[r * line];
        *d++ = 0;  // filter type None: Up and Paeth cost more than they save deflate (docs/benchmarks.md)
        const harris::rgb555* s = &frame.pixels[r * w];
        std::size_t c = 0;
        // Four pixels at a time, one branch for the four: taken only when one of them is
        // a colour not seen yet (a few dozen times a frame), and then the four again one
        // by one. Each byte is stored as it is looked up: stores the compiler would
        // otherwise merge into one word at a cost of ten instructions.
        for (; c + 4 <= w; c += 4) {
            const unsigned k0 = slot[s[c]];
            d[c] = uint8_t(k0);
            const unsigned k1 = slot[s[c + 1]];
            d[c + 1] = uint8_t(k1);
            const unsigned k2 = slot[s[c + 2]];
            d[c + 2] = uint8_t(k2);
            const unsigned k3 = slot[s[c + 3]];
            d[c + 3] = uint8_t(k3);
            if (k0 & k1 & k2 & k3 & 0x100) [[likely]]
                continue;
            for (std::size_t i = c; i < c + 4 && few; ++i) few = index(s[i], d[i]);
            if (!few) break;
        }
        for (; c < w && few; ++c) few = index(s[c], d[c]);
    }
    colours_ = n;
    for (unsigned i = 0; i < n; ++i) slot[palette_[i]] = slot[palette_[i] | 0x8000] = 0;  // for the next frame
    return few;
}

void png_deflate_encoder::rgb_rows(const harris::image555& frame) {
    // Each RGB555 value's three widened bytes in PNG order, looked up, and a fourth
    // that the next pixel overwrites: one 4-byte store a pixel (the row's last spills
    // into the next row's filter byte, written after it, or the byte past the end).
    const std::size_t w = frame.width, h = frame.height, line = 1 + 3 * w;
    raw_.resize(line * h + 1);
    const uint32_t* const wide = widened();
    for (std::size_t r = 0; r < h; ++r) {
        uint8_t* d = &raw_.data[r * line];
        *d++ = 0;  // filter type None: at level 1 the Sub and Up filters give larger files
        const harris::rgb555* s = &frame.pixels[r * w];
        for (std::size_t c = 0; c < w; ++c, d += 3) std::memcpy(d, &wide[s[c] & 0x7FFF], 4);
    }
    raw_.size = line * h;
}

void png_deflate_encoder::compress(const harris::image555& frame, bytes& out) {
    const bool palette = palette_rows(frame);
    if (!palette) rgb_rows(frame);
    // Signature, IHDR, [PLTE,] IDAT with the zlib stream compressed straight into it, IEND.
    const std::size_t w = frame.width, h = frame.height, plte_size = palette ? 3 * std::size_t(colours_) : 0;
    const std::size_t bound = libdeflate_zlib_compress_bound(compressor_, raw_.size);
    out.resize(signature_size + 4 * chunk_overhead + ihdr_size + plte_size + bound);
    static const uint8_t signature[signature_size] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    uint8_t* p = out.data.get();
    std::memcpy(p, signature, signature_size);
    uint8_t* ihdr = p + signature_size;
    uint8_t* d = chunk_head(ihdr, "IHDR", ihdr_size);
    put32(d, uint32_t(w));
    put32(d + 4, uint32_t(h));
    d[8] = 8;                // bits per channel, or per palette index
    d[9] = palette ? 3 : 2;  // colour type palette or RGB
    d[10] = 0;               // deflate
    d[11] = 0;               // adaptive filtering (every row uses None)
    d[12] = 0;               // not interlaced
    uint8_t* idat = chunk_tail(ihdr, ihdr_size);
    if (palette) {
        uint8_t* plte = idat;
        d = chunk_head(plte, "PLTE", plte_size);
        for (unsigned i = 0; i < colours_; ++i, d += 3) std::memcpy(d, &widened()[palette_[i]], 3);
        idat = chunk_tail(plte, plte_size);
    }
    uint8_t* z_at = idat + 8;
    const std::size_t z = libdeflate_zlib_compress(compressor_, raw_.data.get(), raw_.size, z_at, bound);
    if (z == 0) throw image_error("libdeflate: compression failed");  // cannot happen with the bound's buffer
    chunk_head(idat, "IDAT", z);
    uint8_t* iend = chunk_tail(idat, z);
    chunk_head(iend, "IEND", 0);
    out.size = std::size_t(chunk_tail(iend, 0) - p);
}

void png_deflate_encoder::write(const std::string& path, const harris::image555& frame) {
    const bytes& png = png_of(frame);
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw image_error(path + ": cannot be written (" + std::strerror(errno) + ")");
    const bool ok = std::fwrite(png.data.get(), 1, png.size, f) == png.size;
    const int err = errno;
    if (std::fclose(f) != 0 || !ok)
        throw image_error(path + ": cannot be written (" + std::strerror(ok ? errno : err) + ")");
}

}  // namespace imaging
