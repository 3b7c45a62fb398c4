// How an image lives in DDR2, shared by the accelerator, the controller datapath,
// the firmware and the tools. No SystemC.
//
// The paper stores "the processed and raw data of the pixels in consecutive columns
// of the same image row ... into the same row of the memory in column order" so
// that a phase opens as few DDR2 rows as it can. Here each image row owns one DDR2
// row (8 KB: the MIG's column bits [9:0] x 64-bit columns) and holds, at fixed
// offsets aligned to the 32-byte burst (BL4 x 64 bits):
//
//   raw   RGB555, 15 bits a pixel, packed LSB first          (640 px: 1200 B)
//   sogp  SOGPxx, SOGPyy, SOGPxy, 15 bits signed each: 45 b  (640 px: 3600 B)
//   cm    CM, 32 bits a pixel, little-endian                 (640 px: 2560 B)
//
// At 640 columns that is 1216 + 3616 + 2560 = 7392 bytes, inside the 8 KB row.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hvp::layout {

constexpr uint32_t burst_bytes = 32;       // one BL4 burst on the 64-bit DDR2 bus
constexpr uint32_t ddr2_row_bytes = 8192;  // one DDR2 row of the rank
constexpr unsigned raw_bits = 15, sogp_bits = 45, cm_bits = 32;

constexpr uint32_t align_up(uint64_t v, uint32_t a) { return uint32_t((v + a - 1) / a * a); }
constexpr uint32_t packed_bytes(uint32_t width, unsigned bits) { return uint32_t((uint64_t(width) * bits + 7) / 8); }

struct row_layout {
    uint32_t width = 0;
    uint32_t raw_offset = 0, raw_bytes = 0;
    uint32_t sogp_offset = 0, sogp_bytes = 0;
    uint32_t cm_offset = 0, cm_bytes = 0;
    uint32_t used_bytes = 0;  // end of the cm field
};

constexpr row_layout layout_for(uint32_t width) {
    row_layout l;
    l.width = width;
    l.raw_offset = 0;
    l.raw_bytes = packed_bytes(width, raw_bits);
    l.sogp_offset = align_up(l.raw_offset + l.raw_bytes, burst_bytes);
    l.sogp_bytes = packed_bytes(width, sogp_bits);
    l.cm_offset = align_up(l.sogp_offset + l.sogp_bytes, burst_bytes);
    l.cm_bytes = packed_bytes(width, cm_bits);
    l.used_bytes = l.cm_offset + l.cm_bytes;
    return l;
}

// The widest image whose row fits one DDR2 row.
constexpr uint32_t max_width() {
    uint32_t w = 1;
    while (layout_for(w + 1).used_bytes <= ddr2_row_bytes) ++w;
    return w;
}

static_assert(layout_for(640).used_bytes == 7392, "VGA row layout");
// The fields and the frame buffer are little-endian, and the models move them as host words.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "harris-vp models a little-endian host");

// Packing of the fields (little-endian bit streams: pixel i occupies bits
// [i*bits, (i+1)*bits) of the field, bit 0 being bit 0 of its first byte).
void pack_raw(const uint16_t* rgb555, std::size_t n, uint8_t* out);
void unpack_raw(const uint8_t* in, std::size_t n, uint16_t* rgb555);
// Returns false (and packs the low 15 bits) when a value does not fit 15 signed bits.
bool pack_sogp(const int32_t* xx, const int32_t* yy, const int32_t* xy, std::size_t n, uint8_t* out);
void unpack_sogp(const uint8_t* in, std::size_t n, int32_t* xx, int32_t* yy, int32_t* xy);
void pack_cm(const uint32_t* cm, std::size_t n, uint8_t* out);
void unpack_cm(const uint8_t* in, std::size_t n, uint32_t* cm);

// The implementations behind the functions above. They use the AVX2 one when the
// processor has it (chosen once, at the first call), else the portable one; both
// give the same bytes and values. Exposed so that the tests can compare the two on
// any machine and the benchmark can time each.
struct codec {
    void (*pack_raw)(const uint16_t* rgb555, std::size_t n, uint8_t* out);
    void (*unpack_raw)(const uint8_t* in, std::size_t n, uint16_t* rgb555);
    bool (*pack_sogp)(const int32_t* xx, const int32_t* yy, const int32_t* xy, std::size_t n, uint8_t* out);
    void (*unpack_sogp)(const uint8_t* in, std::size_t n, int32_t* xx, int32_t* yy, int32_t* xy);
};
const codec& portable_codec();  // plain C++, any processor
const codec* avx2_codec();      // nullptr when this processor or this build has no AVX2

}  // namespace hvp::layout
