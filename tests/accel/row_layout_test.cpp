// The DDR2 row layout: field offsets, and bit-exact packing (pixel i of a field
// occupies bits [i*bits, (i+1)*bits), LSB first).
#include "row_layout.h"

#include <gtest/gtest.h>

#include <random>

using namespace hvp::layout;

TEST(row_layout, vga_fields_sit_at_burst_aligned_offsets_inside_one_ddr2_row) {
    const row_layout l = layout_for(640);
    EXPECT_EQ(l.raw_offset, 0u);
    EXPECT_EQ(l.raw_bytes, 1200u);
    EXPECT_EQ(l.sogp_offset, 1216u);
    EXPECT_EQ(l.sogp_bytes, 3600u);
    EXPECT_EQ(l.cm_offset, 4832u);
    EXPECT_EQ(l.cm_bytes, 2560u);
    EXPECT_LE(l.used_bytes, ddr2_row_bytes);
    EXPECT_LE(layout_for(max_width()).used_bytes, ddr2_row_bytes);
    EXPECT_GT(layout_for(max_width() + 1).used_bytes, ddr2_row_bytes);
}

TEST(row_layout, raw_pixels_pack_lsb_first_at_15_bits) {
    const uint16_t px[3] = {0x7FFF, 0x0001, 0x4000};
    uint8_t out[6] = {0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA};
    pack_raw(px, 3, out);  // 45 bits: 6 bytes, the last 3 bits zero
    // bits 0..14 all ones; bit 15 = pixel 1's bit 0; bit 44 = pixel 2's bit 14.
    EXPECT_EQ(out[0], 0xFF);
    EXPECT_EQ(out[1], 0xFF);  // bits 8..14 of pixel 0, bit 15 = 1
    EXPECT_EQ(out[2], 0x00);
    EXPECT_EQ(out[3], 0x00);
    EXPECT_EQ(out[4], 0x00);
    EXPECT_EQ(out[5], 0x10);  // bit 44
}

TEST(row_layout, fields_round_trip_for_every_width) {
    std::mt19937 rng(1);
    for (uint32_t w : {1u, 2u, 7u, 8u, 9u, 63u, 640u, 703u}) {
        std::vector<uint16_t> px(w), back(w);
        std::vector<int32_t> xx(w), yy(w), xy(w), xx2(w), yy2(w), xy2(w);
        for (uint32_t i = 0; i < w; ++i) {
            px[i] = uint16_t(rng() & 0x7FFF);
            xx[i] = int32_t(rng() % 16384);
            yy[i] = int32_t(rng() % 16384);
            xy[i] = int32_t(rng() % 32768) - 16384;
        }
        std::vector<uint8_t> raw(packed_bytes(w, raw_bits) + 8, 0xEE), sogp(packed_bytes(w, sogp_bits) + 8, 0xEE);
        pack_raw(px.data(), w, raw.data());
        unpack_raw(raw.data(), w, back.data());
        EXPECT_EQ(back, px) << w;
        EXPECT_TRUE(pack_sogp(xx.data(), yy.data(), xy.data(), w, sogp.data()));
        unpack_sogp(sogp.data(), w, xx2.data(), yy2.data(), xy2.data());
        EXPECT_EQ(xx2, xx) << w;
        EXPECT_EQ(yy2, yy) << w;
        EXPECT_EQ(xy2, xy) << w;
        // Nothing past the field is touched.
        EXPECT_EQ(raw[packed_bytes(w, raw_bits)], 0xEE) << w;
        EXPECT_EQ(sogp[packed_bytes(w, sogp_bits)], 0xEE) << w;
    }
}

TEST(row_layout, a_sogp_outside_15_signed_bits_is_reported) {
    const int32_t big[1] = {16384}, ok[1] = {0};
    uint8_t out[6];
    EXPECT_FALSE(pack_sogp(big, ok, ok, 1, out));
    EXPECT_FALSE(pack_sogp(ok, ok, big, 1, out));
    const int32_t neg[1] = {-16384};
    EXPECT_TRUE(pack_sogp(ok, ok, neg, 1, out));
}
