// The streaming library against the plain reference, bit for bit: every SOGP,
// every CM and every corner, on seeded random frames of many sizes.
#include "test_images.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>

using namespace core_test;

namespace {

void expect_bit_exact(const harris::image555& img, const harris::params& p) {
    const auto lib = harris::detect_corners(img, p, true);
    const ref::frame f = to_ref(img);
    const ref::planes want = ref::compute(f, to_ref(p));
    const auto want_corners = ref::nms(want.cm, f.w, f.h, p.nms_window);

    ASSERT_EQ(lib.sogp_plane.size(), img.pixels.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
        const auto& s = lib.sogp_plane[i];
        if (s.xx != want.xx[i] || s.yy != want.yy[i] || s.xy != want.xy[i] || lib.cm_plane[i] != want.cm[i]) {
            if (++mismatches <= 5)
                ADD_FAILURE() << "pixel (" << i / img.width << "," << i % img.width << "): lib SOGP " << s.xx << "/"
                              << s.yy << "/" << s.xy << " CM " << lib.cm_plane[i] << ", reference " << want.xx[i] << "/"
                              << want.yy[i] << "/" << want.xy[i] << " CM " << want.cm[i];
        }
    }
    EXPECT_EQ(mismatches, 0u) << img.width << "x" << img.height;

    ASSERT_EQ(lib.found, want_corners.size());
    const std::size_t stored = std::min<std::size_t>(want_corners.size(), p.corner_capacity);
    ASSERT_EQ(lib.corners.size(), stored);
    EXPECT_EQ(lib.dropped, want_corners.size() - stored);
    for (std::size_t i = 0; i < stored; ++i) {
        EXPECT_EQ(lib.corners[i].row, want_corners[i].row) << i;
        EXPECT_EQ(lib.corners[i].col, want_corners[i].col) << i;
        EXPECT_EQ(int64_t(lib.corners[i].cm), want_corners[i].cm) << i;
    }
    EXPECT_EQ(lib.overflow.total(), 0u);
}

struct size_case {
    std::size_t w, h;
    friend void PrintTo(const size_case& s, std::ostream* os) { *os << s.w << "x" << s.h; }
};

class equivalence : public ::testing::TestWithParam<size_case> {};

TEST_P(equivalence, random_noise_matches_reference) {
    const auto s = GetParam();
    for (uint32_t seed = 1; seed <= 3; ++seed) expect_bit_exact(random_image(s.w, s.h, seed * 7919 + s.w), {});
}

TEST_P(equivalence, random_blocks_match_reference) {
    const auto s = GetParam();
    for (uint32_t seed = 1; seed <= 3; ++seed) expect_bit_exact(random_blocks(s.w, s.h, seed, 3 + seed * 2), {});
}

// 5x5 is the smallest frame with one full SOGP and CM window, 7x7 the smallest
// with an NMS window; odd and lopsided sizes catch ring-buffer index slips.
INSTANTIATE_TEST_SUITE_P(sizes, equivalence,
                         ::testing::Values(size_case{5, 5}, size_case{7, 7}, size_case{8, 9}, size_case{13, 11},
                                           size_case{31, 17}, size_case{6, 40}, size_case{64, 48}, size_case{101, 77},
                                           size_case{160, 120}),
                         [](const auto& info) {
                             return std::to_string(info.param.w) + "x" + std::to_string(info.param.h);
                         });

TEST(equivalence, full_vga_frame_matches_reference) { expect_bit_exact(random_blocks(640, 480, 42, 11), {}); }

TEST(equivalence, other_thresholds_and_shifts_match_reference) {
    harris::params p;
    p.threshold = 0;
    expect_bit_exact(random_blocks(50, 40, 5, 5), p);
    p.threshold = 100000;
    expect_bit_exact(random_blocks(50, 40, 6, 5), p);
    p = {};
    p.k_shift = 3;
    p.nms_window = 5;
    expect_bit_exact(random_image(45, 33, 9), p);
    p.nms_window = 9;
    p.window_shift = 7;
    expect_bit_exact(random_blocks(45, 33, 10, 4), p);
}

TEST(equivalence, stages_reused_for_a_second_frame_give_the_same_rows) {
    const auto img = random_blocks(40, 30, 77, 6);
    harris::params p;
    harris::sogp_stage s(40, p);
    std::vector<harris::sogp> first, second;
    auto run = [&](std::vector<harris::sogp>& into) {
        int expected_row = 0;
        auto sink = [&](int row, const harris::sogp_row& v) {
            EXPECT_EQ(row, expected_row++);
            for (std::size_t x = 0; x < 40; ++x) into.push_back(v.at(x));
        };
        for (std::size_t r = 0; r < 30; ++r) s.push_row(&img.pixels[r * 40], 40, sink);
        s.end_frame(sink);
        EXPECT_EQ(expected_row, 30);
    };
    run(first);
    run(second);
    EXPECT_EQ(first, second);
}

}  // namespace

namespace {

// Reading rows in place (as the accelerator's modules read their BRs) gives exactly
// what pushing copies gives.
TEST(equivalence, in_place_rows_give_the_same_cm_rows_and_corners) {
    const std::size_t w = 37, h = 29;
    const auto img = random_blocks(w, h, 12, 4);
    const auto want = harris::detect_corners(img, {}, true);
    harris::cm_stage cm(w, {});
    harris::nms_stage nms(w, {});
    // Rows owned by the caller in a ring of 8 slots, overwritten as the hardware's BRs are.
    std::vector<std::vector<int32_t>> xx(8, std::vector<int32_t>(w)), yy = xx, xy = xx;
    std::vector<std::vector<uint32_t>> cms(8, std::vector<uint32_t>(w));
    std::vector<harris::corner> got;
    std::vector<uint32_t> cm_plane;
    for (std::size_t r = 0; r < h; ++r) {
        auto& a = xx[r % 8];
        auto& b = yy[r % 8];
        auto& c = xy[r % 8];
        for (std::size_t x = 0; x < w; ++x) {
            a[x] = want.sogp_plane[r * w + x].xx;
            b[x] = want.sogp_plane[r * w + x].yy;
            c[x] = want.sogp_plane[r * w + x].xy;
        }
        cm.push_row_in_place(harris::sogp_row{a.data(), b.data(), c.data()}, w, [&](int row, const uint32_t* v) {
            auto& slot = cms[std::size_t(row) % 8];
            std::copy(v, v + w, slot.begin());
            cm_plane.insert(cm_plane.end(), v, v + w);
            nms.push_row_in_place(slot.data(), w, [&](const harris::corner& k) { got.push_back(k); });
        });
    }
    cm.end_frame([&](int row, const uint32_t* v) {
        auto& slot = cms[std::size_t(row) % 8];
        std::copy(v, v + w, slot.begin());
        cm_plane.insert(cm_plane.end(), v, v + w);
        nms.push_row_in_place(slot.data(), w, [&](const harris::corner& k) { got.push_back(k); });
    });
    EXPECT_EQ(cm_plane, want.cm_plane);
    EXPECT_EQ(got, want.corners);
    EXPECT_FALSE(got.empty());
}

}  // namespace

namespace {

// Below a gradient shift of 4 the gradients and SOGPs outgrow their widths, so the SOGP
// stage takes its 32-bit, counting path, and the window sums grow past 2^14, so the CM
// stage redoes rows in 64 bits: the values stay the reference's all the same (a CM past
// 32 bits saturates, counted), and the SOGPs past 15 bits are counted one by one.
TEST(equivalence, small_gradient_shifts_keep_the_true_values_and_count_the_overflows) {
    const auto img = random_blocks(61, 47, 31, 3);
    const ref::frame f = to_ref(img);
    const int64_t u32max = std::numeric_limits<uint32_t>::max();
    for (int shift = 0; shift <= 4; ++shift) {
        SCOPED_TRACE("gradient shift " + std::to_string(shift));
        harris::params p;
        p.gradient_shift = shift;
        const auto lib = harris::detect_corners(img, p, true);
        ref::planes want = ref::compute(f, to_ref(p));
        for (auto& v : want.cm) v = std::min(v, u32max);
        uint64_t sogp_outside = 0;
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < img.pixels.size(); ++i) {
            const auto& s = lib.sogp_plane[i];
            for (int64_t v : {want.xx[i], want.yy[i], want.xy[i]})
                sogp_outside += !harris::fits(v, harris::width_of(harris::value_kind::sogp));
            if (s.xx != want.xx[i] || s.yy != want.yy[i] || s.xy != want.xy[i] || lib.cm_plane[i] != want.cm[i])
                ++mismatches;
        }
        EXPECT_EQ(mismatches, 0u);
        EXPECT_EQ(lib.overflow[harris::value_kind::sogp], sogp_outside);
        const auto want_corners = ref::nms(want.cm, f.w, f.h, p.nms_window);
        ASSERT_EQ(lib.found, want_corners.size());
        for (std::size_t i = 0; i < lib.corners.size(); ++i) {
            EXPECT_EQ(lib.corners[i].row, want_corners[i].row) << i;
            EXPECT_EQ(lib.corners[i].col, want_corners[i].col) << i;
            EXPECT_EQ(int64_t(lib.corners[i].cm), want_corners[i].cm) << i;
        }
        if (shift < 4) {
            EXPECT_GT(lib.overflow[harris::value_kind::gradient], 0u);
            // A or B past 16 bits, so past 2^14: those rows' CMs were redone in 64 bits.
            if (shift < 3) {
                EXPECT_GT(lib.overflow[harris::value_kind::window_ab], 0u);
            }
        } else {
            EXPECT_EQ(lib.overflow.total(), 0u);
        }
    }
}

}  // namespace
