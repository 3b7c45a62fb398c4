// The OV7720 model's output: exact pixels in both byte orders and formats, the
// test pattern, mirror/flip/window, and row and frame times from the PCLK formula.
#include "ov7720.h"
#include "dvp_recorder.h"
#include "hvp/hw/ov7720_regs.h"
#include "imaging/memory_sources.h"
#include "ov7720_pixels.h"
#include "sc_testing.h"

#include "imaging/rgb555.h"

#include <opencv2/imgproc.hpp>

using namespace sc_core;
namespace ov = hvp::ov7720_regs;
using hvp::test::dvp_recorder;
using hvp::test::expect_frame;
using hvp::test::word555;
using hvp::test::word565;
using hvp::test::word_at;

namespace {

cv::Mat random_picture(int w = 640, int h = 480, int seed = 42) {
    cv::Mat m(h, w, CV_8UC3);
    cv::RNG rng(seed);
    rng.fill(m, cv::RNG::UNIFORM, 0, 256);
    return m;
}

struct bench : sc_module {
    hvp::ov7720 sensor;
    dvp_recorder rec{"rec"};
    bench(sc_module_name n, std::unique_ptr<hvp::frame_source> src, hvp::ov7720_config cfg = {})
        : sc_module(n), sensor("sensor", std::move(src), cfg) {
        sensor.dvp.bind(rec);
    }
};

std::unique_ptr<hvp::frame_source> still(const cv::Mat& m, uint64_t frames = 1) {
    return hvp::make_memory_source(std::vector<cv::Mat>(frames, m), "test picture");
}

// Time of n PCLK periods: n x 1e12 x divider / (XCLK x PLL) ps, rounded down.
sc_time pclk(uint64_t n, uint64_t divider = 2, uint64_t pll = 4, uint64_t xclk = 24000000) {
    const unsigned __int128 ps = static_cast<unsigned __int128>(n) * divider * 1000000000000ull / (xclk * pll);
    return sc_time(double(static_cast<uint64_t>(ps)), SC_PS);
}
constexpr uint64_t line = 1568, frame = 1568 * 510;
// HREF of row r (full VGA window) ends 1280 PCLK into line 22 + r.
uint64_t row_end(unsigned r) { return (22 + r) * line + 1280; }

TEST(ov7720, no_output_until_configured_for_rgb) {
    const cv::Mat pic = random_picture();
    bench b("b", still(pic, 5));
    hvp::testing::run([&] {
        wait(pclk(3 * frame) - sc_time(1, SC_US));  // three frame periods after reset: YUV, dark
        EXPECT_TRUE(b.rec.starts.empty());
        EXPECT_TRUE(b.rec.rows.empty());
        b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
        wait(pclk(frame));  // the fourth frame period starts with the RGB setting
        ASSERT_EQ(b.rec.starts.size(), 1u);
        EXPECT_EQ(b.rec.starts[0].time, pclk(3 * frame));
        EXPECT_EQ(b.rec.starts[0].frame, 0u);
    });
}

TEST(ov7720, rgb555_exact_msb_first_by_default) {
    const cv::Mat pic = random_picture();
    bench b("b", still(pic));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::run([&] { wait(pclk(frame)); });
    expect_frame(b.rec, 0, false, [&](unsigned r, unsigned c) { return word555(pic.at<cv::Vec3b>(r, c)); });
    // The same as the project's conversion (c8 >> 3), pixel for pixel.
    const auto img = imaging::to_rgb555(pic);
    EXPECT_EQ(word_at(b.rec.rows[123].bytes, 456, false), img.at(123, 456));
}

TEST(ov7720, rgb555_exact_lsb_first_with_com3_swap) {
    const cv::Mat pic = random_picture(640, 480, 7);
    bench b("b", still(pic));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    b.sensor.write_register(ov::COM3, ov::COM3_SWAP_BYTES);
    hvp::testing::run([&] { wait(pclk(frame)); });
    expect_frame(b.rec, 0, true, [&](unsigned r, unsigned c) { return word555(pic.at<cv::Vec3b>(r, c)); });
    // Byte by byte: low byte first, bit 15 always 0.
    const auto& row = b.rec.rows[0].bytes;
    const uint16_t w = word555(pic.at<cv::Vec3b>(0, 0));
    EXPECT_EQ(row[0], w & 0xFF);
    EXPECT_EQ(row[1], w >> 8);
    EXPECT_EQ(row[1] & 0x80, 0);
}

TEST(ov7720, rgb565_exact_keeps_six_green_bits) {
    const cv::Mat pic = random_picture(640, 480, 9);
    bench b("b", still(pic));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB565);
    hvp::testing::run([&] { wait(pclk(frame)); });
    expect_frame(b.rec, 0, false, [&](unsigned r, unsigned c) { return word565(pic.at<cv::Vec3b>(r, c)); });
}

TEST(ov7720, colour_bar_test_pattern) {
    bench b("b", still(random_picture()));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    b.sensor.write_register(ov::COM3, ov::COM3_COLOUR_BAR | ov::COM3_MIRROR);  // mirror does not move the bars
    hvp::testing::run([&] { wait(pclk(frame)); });
    // White, yellow, cyan, green, magenta, red, blue, black; 80 columns each.
    const uint16_t bars[8] = {0x7FFF, 0x7FE0, 0x03FF, 0x03E0, 0x7C1F, 0x7C00, 0x001F, 0x0000};
    expect_frame(b.rec, 0, false, [&](unsigned, unsigned c) { return bars[c / 80]; });
}

TEST(ov7720, mirror_and_flip) {
    const cv::Mat pic = random_picture(640, 480, 3);
    bench b("b", still(pic));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    b.sensor.write_register(ov::COM3, ov::COM3_MIRROR | ov::COM3_VFLIP);
    hvp::testing::run([&] { wait(pclk(frame)); });
    expect_frame(b.rec, 0, false, [&](unsigned r, unsigned c) { return word555(pic.at<cv::Vec3b>(479 - r, 639 - c)); });
}

// Every output setting (RGB555/565, COM3's red-blue and byte swaps, mirror) on a
// window whose width is no multiple of 16 (the conversion works 16 pixels at a
// time, and the rest one by one): each pixel against the formula.
TEST(ov7720, every_format_swap_and_mirror_on_an_odd_window_is_exact) {
    const cv::Mat pic = random_picture(640, 480, 11);
    bench b("b", still(pic, 16));
    const auto setting = [&](unsigned i) {
        const bool rgb565 = i & 1, swap_rb = i & 2, swap_bytes = i & 4, mirror = i & 8;
        b.sensor.write_register(ov::COM7, rgb565 ? ov::COM7_VGA_RGB565 : ov::COM7_VGA_RGB555);
        b.sensor.write_register(ov::COM3,
                                uint8_t((swap_rb ? ov::COM3_SWAP_RB : 0) | (swap_bytes ? ov::COM3_SWAP_BYTES : 0) |
                                        (mirror ? ov::COM3_MIRROR : 0)));
        b.sensor.write_register(ov::HSTART, ov::HSTART_RESET + 10);  // 40 columns in
        b.sensor.write_register(ov::HSIZE, 0x53);                    // 332 columns ...
        b.sensor.write_register(ov::HREF, 0x01);                     // ... and one: 333
    };
    setting(0);
    hvp::testing::run([&] {
        wait(pclk(frame) - sc_time(1, SC_US));
        for (unsigned i = 1; i < 16; ++i) {
            setting(i);  // taken at the next frame start
            wait(pclk(frame));
        }
    });
    std::vector<unsigned> rows(16);
    for (const auto& r : b.rec.rows) {
        const unsigned i = unsigned(r.frame);
        ASSERT_LT(i, 16u);
        const bool rgb565 = i & 1, swap_rb = i & 2, swap_bytes = i & 4, mirror = i & 8;
        ASSERT_EQ(r.bytes.size(), 2u * 333);
        for (unsigned c = 0; c < 333; ++c) {
            cv::Vec3b p = pic.at<cv::Vec3b>(int(r.index), int(mirror ? 639 - (40 + c) : 40 + c));
            if (swap_rb) std::swap(p[0], p[2]);
            ASSERT_EQ(word_at(r.bytes, c, swap_bytes), rgb565 ? word565(p) : word555(p))
                << "setting " << i << " row " << r.index << " col " << c;
        }
        ++rows[i];
    }
    for (unsigned i = 0; i < 16; ++i) EXPECT_EQ(rows[i], 480u) << "setting " << i;
}

TEST(ov7720, window_registers_crop_the_output_and_move_href) {
    const cv::Mat pic = random_picture(640, 480, 5);
    bench b("b", still(pic));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    b.sensor.write_register(ov::HSTART, ov::HSTART_RESET + 10);  // 40 columns in (HSTART counts 4)
    b.sensor.write_register(ov::HSIZE, 0x50);                    // 320 columns
    b.sensor.write_register(ov::VSTART, ov::VSTART_RESET + 5);   // 10 rows down (VSTART counts 2)
    b.sensor.write_register(ov::VSIZE, 0x78);                    // 240 rows
    hvp::testing::run([&] { wait(pclk(frame)); });
    ASSERT_EQ(b.rec.rows.size(), 240u);
    for (const auto& r : b.rec.rows) {
        ASSERT_EQ(r.bytes.size(), 640u);
        EXPECT_EQ(r.time, pclk((22 + 10 + r.index) * line + 2 * (40 + 320)));
        for (unsigned c = 0; c < 320; c += 37)
            EXPECT_EQ(word_at(r.bytes, c, false), word555(pic.at<cv::Vec3b>(10 + r.index, 40 + c)));
    }
}

TEST(ov7720, row_and_frame_times_at_the_default_clock) {
    bench b("b", still(random_picture(), 3));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::run([&] { wait(pclk(3 * frame) + sc_time(1, SC_US)); });
    // 24 MHz x PLL 4 / 2 = 48 MHz PCLK: 32.667 us a line, 16.66 ms (60.02 fps) a frame.
    EXPECT_EQ(b.sensor.pclk_hz(), 48e6);
    EXPECT_EQ(pclk(frame), sc_time(16.66, SC_MS));
    ASSERT_EQ(b.rec.starts.size(), 3u);
    ASSERT_EQ(b.rec.ends.size(), 3u);
    ASSERT_EQ(b.rec.rows.size(), 3u * 480);
    for (unsigned f = 0; f < 3; ++f) {
        EXPECT_EQ(b.rec.starts[f].time, pclk(f * frame));
        EXPECT_EQ(b.rec.ends[f].time, pclk((f + 1) * frame));
    }
    for (unsigned i = 0; i < 480; ++i) {
        EXPECT_EQ(b.rec.rows[i].index, i);
        EXPECT_EQ(b.rec.rows[i].time, pclk(row_end(i))) << i;
        EXPECT_EQ(b.rec.rows[480 + i].time, pclk(frame) + pclk(row_end(i))) << i;
    }
}

TEST(ov7720, clkrc_and_pll_change_the_frame_rate_from_the_next_frame) {
    bench b("b", still(random_picture(), 4));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::run([&] {
        wait(pclk(frame / 2));
        b.sensor.write_register(ov::CLKRC, 0x81);  // divide by 2 x (1 + 1): 24 MHz PCLK
        wait(pclk(frame / 2));                     // frame 1 starts with it
        EXPECT_EQ(b.sensor.pclk_hz(), 24e6);
        wait(pclk(frame, 4) - sc_time(1, SC_US));                // just before frame 2
        b.sensor.write_register(ov::COM4, ov::COM4_PLL_BYPASS);  // 24 MHz x 1 / 2 = 12 MHz
        b.sensor.write_register(ov::CLKRC, 0x80);
        wait(pclk(frame, 2, 1) + sc_time(2, SC_US));
    });
    ASSERT_GE(b.rec.starts.size(), 3u);
    const sc_time t1 = pclk(frame), t2 = t1 + pclk(frame, 4), t3 = t2 + pclk(frame, 2, 1);
    EXPECT_EQ(b.rec.starts[1].time, t1);
    EXPECT_EQ(b.rec.starts[2].time, t2);
    EXPECT_EQ(b.rec.ends[2].time, t3);
    EXPECT_EQ(pclk(frame, 4), sc_time(33.32, SC_MS));
    for (const auto& r : b.rec.rows) {
        const sc_time expect = r.frame == 1   ? t1 + pclk(row_end(r.index), 4)
                               : r.frame == 2 ? t2 + pclk(row_end(r.index), 2, 1)
                                              : pclk(row_end(r.index));
        EXPECT_EQ(r.time, expect) << "frame " << r.frame << " row " << r.index;
    }
}

TEST(ov7720, two_sensors_run_free_with_a_phase_offset) {
    struct two : sc_module {
        hvp::ov7720 left, right;
        dvp_recorder rl{"rl"}, rr{"rr"};
        two(sc_module_name n)
            : sc_module(n),
              left("left", hvp::make_scene_source(hvp::stereo_view::left)),
              right("right", hvp::make_scene_source(hvp::stereo_view::right),
                    hvp::ov7720_config{24000000, sc_time(3.3, SC_MS)}) {
            left.dvp.bind(rl);
            right.dvp.bind(rr);
            rl.keep_bytes = rr.keep_bytes = false;
            left.write_register(ov::COM7, ov::COM7_VGA_RGB555);
            right.write_register(ov::COM7, ov::COM7_VGA_RGB555);
        }
    } b("b");
    hvp::testing::run([&] { wait(pclk(3 * frame) + sc_time(3.2, SC_MS)); });
    ASSERT_EQ(b.rl.starts.size(), 4u);
    ASSERT_EQ(b.rr.starts.size(), 3u);
    for (unsigned f = 0; f < 3; ++f) {
        EXPECT_EQ(b.rl.starts[f].time, pclk(f * frame));
        EXPECT_EQ(b.rr.starts[f].time, sc_time(3.3, SC_MS) + pclk(f * frame));
    }
    EXPECT_EQ(b.rr.rows[0].time - b.rl.rows[0].time, sc_time(3.3, SC_MS));
}

TEST(ov7720, other_xclk_scales_the_timing) {
    bench b("b", still(random_picture()), hvp::ov7720_config{10000000, SC_ZERO_TIME});
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::run([&] { wait(pclk(frame, 2, 4, 10000000)); });
    ASSERT_EQ(b.rec.rows.size(), 480u);
    EXPECT_EQ(b.rec.rows[479].time, pclk(row_end(479), 2, 4, 10000000));
}

TEST(ov7720, xclk_outside_the_datasheet_range_is_refused) {
    EXPECT_THROW(hvp::ov7720("bad", still(random_picture()), hvp::ov7720_config{50000000, SC_ZERO_TIME}),
                 hvp::frame_source_error);
    EXPECT_THROW(hvp::ov7720("null", nullptr), hvp::frame_source_error);
}

TEST(ov7720, other_sizes_are_resized_with_a_warning) {
    const cv::Mat small = random_picture(320, 240, 11);
    bench b("b", still(small, 2));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] { wait(pclk(2 * frame)); });
    EXPECT_EQ(hvp::testing::reports().size(), 1u);  // once, not every frame
    EXPECT_TRUE(hvp::testing::reported("is 320x240, resized to 640x480 (INTER_AREA)"));
    const cv::Mat fitted = imaging::fit_to(small, 640, 480);
    expect_frame(b.rec, 1, false, [&](unsigned r, unsigned c) { return word555(fitted.at<cv::Vec3b>(r, c)); });
}

TEST(ov7720, a_finite_source_ends_and_the_sensor_goes_dark) {
    std::vector<cv::Mat> frames = {random_picture(640, 480, 1), random_picture(640, 480, 2)};
    bench b("b", hvp::make_memory_source(frames, "two frames"));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    sc_time done_at;
    hvp::testing::run([&] {
        wait(b.sensor.source_done());
        done_at = sc_time_stamp();
        wait(pclk(2 * frame));
    });
    EXPECT_EQ(done_at, pclk(2 * frame));
    EXPECT_EQ(b.sensor.frames_sent(), 2u);
    EXPECT_EQ(b.rec.starts.size(), 2u);
    expect_frame(b.rec, 1, false, [&](unsigned r, unsigned c) { return word555(frames[1].at<cv::Vec3b>(r, c)); });
}

TEST(ov7720, a_source_failing_mid_run_is_an_error_naming_it_and_the_sensor_stops) {
    struct failing : hvp::frame_source {
        cv::Mat pic = random_picture();
        uint64_t frame_count() const override { return 5; }
        cv::Mat frame(uint64_t n) override {
            if (n == 1) throw hvp::frame_source_error("shot_0001.png: not a picture OpenCV can read");
            return pic;
        }
        std::string describe() const override { return "folder shots"; }
    };
    bench b("b", std::make_unique<failing>());
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::expect_reports expect;
    hvp::testing::run([&] { wait(pclk(3 * frame)); });
    EXPECT_TRUE(hvp::testing::reported("b.sensor: folder shots: shot_0001.png: not a picture OpenCV can read"));
    EXPECT_EQ(b.sensor.frames_sent(), 1u);
    EXPECT_EQ(b.rec.starts.size(), 1u);
}

TEST(ov7720, unmodelled_formats_warn_and_give_no_output) {
    bench b("b", still(random_picture()));
    hvp::testing::expect_reports expect;
    b.sensor.write_register(ov::COM7, ov::COM7_FMT_RGB444 | ov::COM7_OUT_RGB);
    hvp::testing::run([&] { wait(pclk(frame)); });
    EXPECT_TRUE(hvp::testing::reported("only RGB555 and RGB565 are modelled"));
    EXPECT_TRUE(b.rec.rows.empty());
}

}  // namespace

namespace {

// A recorder that looks only at the frames `wanted` picks (by VSYNC count, from 0).
struct picky_recorder : dvp_recorder {
    std::function<bool(std::size_t)> wanted;
    picky_recorder(sc_module_name n, std::function<bool(std::size_t)> w) : dvp_recorder(n), wanted(std::move(w)) {}
    bool dvp_samples_frame() const override { return wanted(starts.size()); }
    void dvp_row_done(const hvp::dvp_row& r) override {
        ASSERT_TRUE(wanted(starts.size() - 1)) << "row " << r.row << " of a frame not sampled";
        dvp_recorder::dvp_row_done(r);
    }
};

struct picky_bench : sc_module {
    hvp::ov7720 sensor;
    picky_recorder rec;
    picky_bench(sc_module_name n, std::unique_ptr<hvp::frame_source> src, std::function<bool(std::size_t)> wanted)
        : sc_module(n), sensor("sensor", std::move(src)), rec("rec", std::move(wanted)) {
        sensor.dvp.bind(rec);
    }
};

// Counts the frames asked of a source of distinct pictures; picture_id as given.
struct counting_source : hvp::frame_source {
    std::vector<cv::Mat> pictures;
    std::function<uint64_t(uint64_t)> id;
    std::vector<uint64_t> asked;
    uint64_t frame_count() const override { return pictures.size(); }
    cv::Mat frame(uint64_t n) override {
        asked.push_back(n);
        return pictures[n];
    }
    std::string describe() const override { return "counting source"; }
    uint64_t picture_id(uint64_t n) const override { return id(n); }
};

}  // namespace

TEST(ov7720, frames_nobody_samples_have_no_rows_and_the_others_are_unchanged) {
    std::vector<cv::Mat> pics;
    for (int i = 0; i < 4; ++i) pics.push_back(random_picture(640, 480, 20 + i));
    // The same source in two sensors side by side: one listener takes every frame,
    // the other only frames 1 and 3.
    bench all("all", hvp::make_memory_source(pics, "four"));
    picky_bench odd("odd", hvp::make_memory_source(pics, "four"), [](std::size_t f) { return f % 2 == 1; });
    all.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    odd.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::run([&] { wait(pclk(4 * frame) + sc_time(1, SC_US)); });
    // VSYNC edges: the same frames at the same times.
    ASSERT_EQ(odd.rec.starts.size(), 4u);
    ASSERT_EQ(odd.rec.ends.size(), 4u);
    for (unsigned f = 0; f < 4; ++f) {
        EXPECT_EQ(odd.rec.starts[f].frame, f);
        EXPECT_EQ(odd.rec.starts[f].time, all.rec.starts[f].time);
        EXPECT_EQ(odd.rec.starts[f].time, pclk(f * frame));
        EXPECT_EQ(odd.rec.ends[f].time, all.rec.ends[f].time);
    }
    EXPECT_EQ(odd.sensor.frames_sent(), 4u);
    // Rows of frames 1 and 3 only, each as the other sensor sent it: time, index, bytes.
    ASSERT_EQ(all.rec.rows.size(), 4u * 480);
    ASSERT_EQ(odd.rec.rows.size(), 2u * 480);
    for (unsigned i = 0; i < odd.rec.rows.size(); ++i) {
        const auto& got = odd.rec.rows[i];
        const auto& want = all.rec.rows[(i < 480 ? 480 : 3 * 480) + i % 480];
        ASSERT_EQ(got.frame, want.frame) << i;
        ASSERT_EQ(got.index, want.index) << i;
        ASSERT_EQ(got.time, want.time) << i;
        ASSERT_EQ(got.bytes, want.bytes) << i;
    }
    // The source moved on through the frames nobody sampled: frame 3 shows picture 3.
    expect_frame(odd.rec, 3, false, [&](unsigned r, unsigned c) { return word555(pics[3].at<cv::Vec3b>(r, c)); });
    EXPECT_EQ(odd.sensor.conversions(), 2u);
    EXPECT_EQ(all.sensor.conversions(), 4u);
}

TEST(ov7720, a_frame_nobody_samples_reads_nothing_from_the_source) {
    auto src = std::make_unique<counting_source>();
    for (int i = 0; i < 3; ++i) src->pictures.push_back(random_picture(640, 480, 30 + i));
    src->id = [](uint64_t n) { return n; };
    counting_source& s = *src;
    picky_bench b("b", std::move(src), [](std::size_t f) { return f == 2; });
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::run([&] { wait(pclk(3 * frame) + sc_time(1, SC_US)); });
    EXPECT_EQ(s.asked, std::vector<uint64_t>{2});
    expect_frame(b.rec, 2, false, [&](unsigned r, unsigned c) { return word555(s.pictures[2].at<cv::Vec3b>(r, c)); });
}

TEST(ov7720, the_same_picture_with_the_same_settings_is_converted_once) {
    // Frames 0..2 are one picture, frame 3 another; mirror comes on at frame 2.
    auto src = std::make_unique<counting_source>();
    const cv::Mat a = random_picture(640, 480, 40), c = random_picture(640, 480, 41);
    src->pictures = {a, a, a, c};
    src->id = [](uint64_t n) { return n < 3 ? 7u : 8u; };
    counting_source& s = *src;
    bench b("b", std::move(src));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    hvp::testing::run([&] {
        wait(pclk(2 * frame) - sc_time(1, SC_US));
        b.sensor.write_register(ov::COM3, ov::COM3_MIRROR);
        wait(pclk(2 * frame) + sc_time(2, SC_US));
    });
    EXPECT_EQ(s.asked, (std::vector<uint64_t>{0, 2, 3}));
    EXPECT_EQ(b.sensor.conversions(), 3u);
    ASSERT_EQ(b.rec.rows.size(), 4u * 480);
    expect_frame(b.rec, 0, false, [&](unsigned r, unsigned col) { return word555(a.at<cv::Vec3b>(r, col)); });
    expect_frame(b.rec, 1, false, [&](unsigned r, unsigned col) { return word555(a.at<cv::Vec3b>(r, col)); });
    expect_frame(b.rec, 2, false, [&](unsigned r, unsigned col) { return word555(a.at<cv::Vec3b>(r, 639 - col)); });
    expect_frame(b.rec, 3, false, [&](unsigned r, unsigned col) { return word555(c.at<cv::Vec3b>(r, 639 - col)); });
}

TEST(ov7720, a_still_picture_is_converted_once_and_sent_every_frame) {
    bench b("b", hvp::make_scene_source(hvp::stereo_view::left));
    b.sensor.write_register(ov::COM7, ov::COM7_VGA_RGB555);
    b.sensor.write_register(ov::COM3, ov::COM3_SWAP_BYTES);
    const cv::Mat scene = hvp::make_scene_source(hvp::stereo_view::left)->frame(0);
    hvp::testing::run([&] { wait(pclk(3 * frame) + sc_time(1, SC_US)); });
    EXPECT_EQ(b.sensor.conversions(), 1u);
    for (uint64_t f = 0; f < 3; ++f)
        expect_frame(b.rec, f, true, [&](unsigned r, unsigned c) { return word555(scene.at<cv::Vec3b>(r, c)); });
}
