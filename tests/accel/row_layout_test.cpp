// The DDR2 row layout: field offsets, and bit-exact packing (pixel i of a field
// occupies bits [i*bits, (i+1)*bits), LSB first).
#include "row_layout.h"

#include <gtest/gtest.h>

#include <climits>
#include <random>
#include <string>
#include <vector>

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

// The codecs this machine runs: the portable one always (forced here even where the
// public functions take the AVX2 one), the AVX2 one where the processor has it.
std::vector<const codec*> codecs() {
    std::vector<const codec*> c{&portable_codec()};
    if (avx2_codec()) c.push_back(avx2_codec());
    return c;
}

TEST(row_layout, fields_round_trip_for_every_width) {
    for (const codec* k : codecs()) {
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
            k->pack_raw(px.data(), w, raw.data());
            k->unpack_raw(raw.data(), w, back.data());
            EXPECT_EQ(back, px) << w;
            EXPECT_TRUE(k->pack_sogp(xx.data(), yy.data(), xy.data(), w, sogp.data()));
            k->unpack_sogp(sogp.data(), w, xx2.data(), yy2.data(), xy2.data());
            EXPECT_EQ(xx2, xx) << w;
            EXPECT_EQ(yy2, yy) << w;
            EXPECT_EQ(xy2, xy) << w;
            // Nothing past the field is touched.
            EXPECT_EQ(raw[packed_bytes(w, raw_bits)], 0xEE) << w;
            EXPECT_EQ(sogp[packed_bytes(w, sogp_bits)], 0xEE) << w;
        }
    }
}

TEST(row_layout, a_sogp_outside_15_signed_bits_is_reported) {
    for (const codec* k : codecs()) {
        const int32_t big[1] = {16384}, ok[1] = {0};
        uint8_t out[6];
        EXPECT_FALSE(k->pack_sogp(big, ok, ok, 1, out));
        EXPECT_FALSE(k->pack_sogp(ok, ok, big, 1, out));
        const int32_t neg[1] = {-16384};
        EXPECT_TRUE(k->pack_sogp(ok, ok, neg, 1, out));
    }
}

// The public functions are the codec the processor allows.
TEST(row_layout, the_public_functions_use_avx2_where_the_processor_has_it) {
    const codec& k = avx2_codec() ? *avx2_codec() : portable_codec();
    std::mt19937 rng(7);
    const uint32_t w = 640;
    std::vector<uint16_t> px(w);
    std::vector<int32_t> v(w);
    for (uint32_t i = 0; i < w; ++i) px[i] = uint16_t(rng()), v[i] = int32_t(rng() % 32768) - 16384;
    std::vector<uint8_t> a(packed_bytes(w, sogp_bits)), b(a.size());
    pack_raw(px.data(), w, a.data());
    k.pack_raw(px.data(), w, b.data());
    EXPECT_EQ(a, b);
    EXPECT_EQ(pack_sogp(v.data(), v.data(), v.data(), w, a.data()),
              k.pack_sogp(v.data(), v.data(), v.data(), w, b.data()));
    EXPECT_EQ(a, b);
#if defined(__x86_64__) && defined(__GNUC__)
    EXPECT_EQ(avx2_codec() != nullptr, bool(__builtin_cpu_supports("avx2")));
#endif
}

// AVX2 against portable, bit for bit, at every width up to the widest row: packed
// bytes (with guard bytes after the field that neither may touch), the misfit flag,
// and unpacked values of arbitrary field contents. The inputs to unpack are exactly
// the field's size, so that a sanitizer build catches any read past it.
namespace {

constexpr uint8_t guard = 0xA5;
constexpr std::size_t guard_bytes = 64;

// A SOGP value: mostly in range, often at its edges; a misfit with probability `bad`.
int32_t sogp_value(std::mt19937& rng, double bad) {
    static const int32_t edges[] = {-16384, -16383, -1, 0, 1, 16382, 16383};
    static const int32_t misfits[] = {16384, -16385, 32767, -32768, 1 << 20, INT32_MIN, INT32_MAX};
    std::uniform_real_distribution<double> u(0, 1);
    if (u(rng) < bad) return u(rng) < 0.5 ? misfits[rng() % 7] : int32_t(rng());
    return u(rng) < 0.3 ? edges[rng() % 7] : int32_t(rng() % 32768) - 16384;
}

struct packed {
    std::vector<uint8_t> bytes;  // field + guard
    bool fits = true;
};

packed pack_raw_with(const codec& k, const std::vector<uint16_t>& px) {
    const uint32_t w = uint32_t(px.size());
    packed p{std::vector<uint8_t>(packed_bytes(w, raw_bits) + guard_bytes, guard)};
    k.pack_raw(px.data(), w, p.bytes.data());
    return p;
}

packed pack_sogp_with(const codec& k, const std::vector<int32_t> (&v)[3]) {
    const uint32_t w = uint32_t(v[0].size());
    packed p{std::vector<uint8_t>(packed_bytes(w, sogp_bits) + guard_bytes, guard)};
    p.fits = k.pack_sogp(v[0].data(), v[1].data(), v[2].data(), w, p.bytes.data());
    return p;
}

}  // namespace

TEST(row_layout, avx2_and_portable_codecs_agree_bit_for_bit_at_every_width) {
    if (!avx2_codec()) GTEST_SKIP() << "no AVX2 on this processor or in this build";
    const codec &s = portable_codec(), &v = *avx2_codec();
    std::mt19937 rng(13);
    const std::vector<uint8_t> guard_only(guard_bytes, guard);
    for (uint32_t w = 1; w <= max_width(); ++w) {
        const std::string at = "width " + std::to_string(w);
        // raw: all 16 bits random (bit 15 is not part of the field and must be dropped).
        std::vector<uint16_t> px(w);
        for (auto& p : px) p = uint16_t(rng());
        const packed rs = pack_raw_with(s, px), rv = pack_raw_with(v, px);
        ASSERT_EQ(rv.bytes, rs.bytes) << at;
        EXPECT_TRUE(std::equal(guard_only.begin(), guard_only.end(), rv.bytes.end() - guard_bytes)) << at;
        // sogp: rows without misfits, and rows with some.
        for (double bad : {0.0, 0.02}) {
            std::vector<int32_t> planes[3];
            for (auto& p : planes) {
                p.resize(w);
                for (auto& x : p) x = sogp_value(rng, bad);
            }
            const packed ss = pack_sogp_with(s, planes), sv = pack_sogp_with(v, planes);
            ASSERT_EQ(sv.bytes, ss.bytes) << at << ", misfits " << bad;
            EXPECT_EQ(sv.fits, ss.fits) << at;
            EXPECT_TRUE(std::equal(guard_only.begin(), guard_only.end(), sv.bytes.end() - guard_bytes)) << at;
        }
        // unpack of arbitrary contents, from buffers of exactly the field's size.
        std::vector<uint8_t> raw(packed_bytes(w, raw_bits)), sogp(packed_bytes(w, sogp_bits));
        for (auto& b : raw) b = uint8_t(rng());
        for (auto& b : sogp) b = uint8_t(rng());
        std::vector<uint16_t> ps(w), pv(w);
        s.unpack_raw(raw.data(), w, ps.data());
        v.unpack_raw(raw.data(), w, pv.data());
        ASSERT_EQ(pv, ps) << at;
        std::vector<int32_t> os[3], ov[3];
        for (int c = 0; c < 3; ++c) os[c].assign(w, 0x5A5A5A5A), ov[c].assign(w, 0x5A5A5A5A);
        s.unpack_sogp(sogp.data(), w, os[0].data(), os[1].data(), os[2].data());
        v.unpack_sogp(sogp.data(), w, ov[0].data(), ov[1].data(), ov[2].data());
        for (int c = 0; c < 3; ++c) ASSERT_EQ(ov[c], os[c]) << at << ", plane " << c;
    }
}

// One misfit anywhere (any plane, any pixel: inside a SIMD block, in the block that
// goes through a buffer, in the portable tail) is reported, and its low 15 bits packed.
TEST(row_layout, both_codecs_report_a_single_misfit_wherever_it_sits) {
    for (const codec* k : codecs()) {
        for (uint32_t w : {1u, 15u, 16u, 17u, 32u, 47u, 640u, max_width()}) {
            std::vector<int32_t> planes[3];
            for (auto& p : planes) p.assign(w, -16384);
            for (int c = 0; c < 3; ++c)
                for (uint32_t i : {0u, w / 2, w - 1})
                    for (int32_t bad : {16384, -16385, INT32_MIN, INT32_MAX}) {
                        planes[c][i] = bad;
                        const packed p = pack_sogp_with(*k, planes);
                        EXPECT_FALSE(p.fits) << "width " << w << ", plane " << c << ", pixel " << i << ", " << bad;
                        std::vector<int32_t> out[3];
                        for (auto& o : out) o.resize(w);
                        k->unpack_sogp(p.bytes.data(), w, out[0].data(), out[1].data(), out[2].data());
                        const int32_t low15 = int32_t((uint32_t(bad) & 0x7FFF) ^ 0x4000) - 0x4000;
                        EXPECT_EQ(out[c][i], low15) << "width " << w << ", plane " << c << ", pixel " << i;
                        planes[c][i] = 16383;
                        EXPECT_TRUE(pack_sogp_with(*k, planes).fits) << "width " << w;
                        planes[c][i] = -16384;
                    }
        }
    }
}
