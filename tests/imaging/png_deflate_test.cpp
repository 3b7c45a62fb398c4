// imaging::png_deflate_encoder and imaging::frame_writer: compressed PNGs that any
// decoder reads back as exactly the widened RGB555 picture, written on a thread of
// their own, failures kept for the caller.
#include "imaging/png_deflate.h"
#include "imaging/frame_writer.h"
#include "imaging/rgb555.h"
#include "test_files.h"

#include <gtest/gtest.h>
#include <libdeflate.h>
#include <opencv2/imgcodecs.hpp>
#include <zlib.h>

#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace {

harris::image555 noise(unsigned w, unsigned h, int seed) {
    harris::image555 f(w, h);
    cv::RNG rng(seed);
    for (auto& p : f.pixels) p = uint16_t(rng.uniform(0, 0x8000));
    return f;
}

// Flat areas, as most of a camera picture is, with a little noise.
harris::image555 smooth(unsigned w, unsigned h) {
    harris::image555 f(w, h);
    for (unsigned y = 0; y < h; ++y)
        for (unsigned x = 0; x < w; ++x) f.pixels[y * w + x] = harris::pack_rgb555(x / 40, y / 30, (x * y) % 3);
    return f;
}

cv::Mat decode(const std::vector<uint8_t>& png) { return cv::imdecode(png, cv::IMREAD_UNCHANGED); }

// A frame of exactly n distinct colours (n <= 32768), each at least once, in a
// scattered order; grey ones (r = g = b) when grey, else spread over all channels.
harris::image555 colours(unsigned n, bool grey, unsigned w = 64, unsigned h = 48) {
    harris::image555 f(w, h);
    auto colour = [&](unsigned i) {
        return grey ? harris::pack_rgb555(i, i, i) : harris::rgb555((i * 7919u + 3) & 0x7FFF);  // 7919 odd: distinct
    };
    for (std::size_t i = 0; i < f.pixels.size(); ++i) f.pixels[i] = colour(unsigned((i * 31 + i / w) % n));
    for (unsigned i = 0; i < n; ++i) f.pixels[i * 3 % f.pixels.size()] = colour(i);  // every one present
    return f;
}

unsigned distinct(const harris::image555& f) {
    std::map<harris::rgb555, int> seen;
    for (auto p : f.pixels) seen[p] = 1;
    return unsigned(seen.size());
}

// The PNG that the format (and this encoder's documented choices) make of a frame,
// built here independently: 8-bit RGB rows, or with `palette` the colours in order of
// first appearance and one index a pixel, filter None on every row, the rows
// compressed by libdeflate at level 1 into one IDAT.
std::vector<uint8_t> expected_png(const harris::image555& f, bool palette) {
    const cv::Mat bgr = imaging::to_bgr(f);
    std::vector<uint8_t> rows, plte;
    std::map<harris::rgb555, uint8_t> index;
    for (std::size_t r = 0; r < f.height; ++r) {
        rows.push_back(0);
        for (std::size_t c = 0; c < f.width; ++c) {
            const cv::Vec3b px = bgr.at<cv::Vec3b>(int(r), int(c));
            const uint8_t rgb[3] = {px[2], px[1], px[0]};
            if (!palette) {
                rows.insert(rows.end(), rgb, rgb + 3);
                continue;
            }
            const auto it = index.emplace(f.at(r, c), uint8_t(index.size())).first;
            if (plte.size() / 3 == it->second) plte.insert(plte.end(), rgb, rgb + 3);
            rows.push_back(it->second);
        }
    }
    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    auto chunk = [&](const char* type, const std::vector<uint8_t>& data) {
        for (int i = 3; i >= 0; --i) png.push_back(uint8_t(data.size() >> (8 * i)));
        std::vector<uint8_t> body(type, type + 4);
        body.insert(body.end(), data.begin(), data.end());
        png.insert(png.end(), body.begin(), body.end());
        const uLong crc = crc32(0, body.data(), uInt(body.size()));
        for (int i = 3; i >= 0; --i) png.push_back(uint8_t(crc >> (8 * i)));
    };
    std::vector<uint8_t> ihdr;
    for (uint32_t v : {uint32_t(f.width), uint32_t(f.height)})
        for (int i = 3; i >= 0; --i) ihdr.push_back(uint8_t(v >> (8 * i)));
    ihdr.insert(ihdr.end(), {8, uint8_t(palette ? 3 : 2), 0, 0, 0});
    chunk("IHDR", ihdr);
    if (palette) chunk("PLTE", plte);
    libdeflate_compressor* z = libdeflate_alloc_compressor(1);
    std::vector<uint8_t> idat(libdeflate_zlib_compress_bound(z, rows.size()));
    idat.resize(libdeflate_zlib_compress(z, rows.data(), rows.size(), idat.data(), idat.size()));
    libdeflate_free_compressor(z);
    chunk("IDAT", idat);
    chunk("IEND", {});
    return png;
}

}  // namespace

// Frames of at most 256 colours are palette PNGs: the bytes the format gives, and any
// decoder's pixels exactly the RGB path's (the widened RGB555 picture).
TEST(png_deflate, a_frame_of_at_most_256_colours_is_a_palette_png_of_the_same_pixels) {
    imaging::png_deflate_encoder enc;
    std::vector<uint8_t> png;
    for (unsigned n : {1u, 2u, 32u, 255u, 256u})
        for (bool grey : {true, false}) {
            if (grey && n > 32) continue;  // RGB555 has 32 greys
            const auto f = colours(n, grey);
            ASSERT_EQ(distinct(f), n);
            enc.encode(f, png);
            EXPECT_EQ(png, expected_png(f, true)) << n << (grey ? " greys" : " colours");
            EXPECT_EQ(png[25], 3) << n;  // IHDR's colour type
            const cv::Mat back = decode(png);
            ASSERT_EQ(back.type(), CV_8UC3);
            EXPECT_EQ(cv::norm(back, imaging::to_bgr(f), cv::NORM_INF), 0) << n << (grey ? " greys" : " colours");
        }
}

// 257 colours (the 257th at the very end, after the palette pass has filled 256) take
// the RGB path with its bytes unchanged; the next frame's palette starts afresh.
TEST(png_deflate, a_257th_colour_gives_the_rgb_png_and_the_next_frame_its_own_palette) {
    imaging::png_deflate_encoder enc;
    std::vector<uint8_t> png;
    auto f = colours(256, false);
    f.pixels.back() = harris::pack_rgb555(31, 31, 31);
    ASSERT_EQ(distinct(colours(256, false)), 256u);
    ASSERT_EQ(distinct(f), 257u);
    enc.encode(f, png);
    EXPECT_EQ(png, expected_png(f, false));
    EXPECT_EQ(png[25], 2);
    EXPECT_EQ(cv::norm(decode(png), imaging::to_bgr(f), cv::NORM_INF), 0);
    auto two = colours(2, false);  // colours the failed pass had seen, in a new order
    std::swap(two.pixels[0], two.pixels[1]);
    enc.encode(two, png);
    EXPECT_EQ(png, expected_png(two, true));
    EXPECT_EQ(cv::norm(decode(png), imaging::to_bgr(two), cv::NORM_INF), 0);
    enc.encode(noise(640, 480, 9), png);  // thousands of colours, a full-size frame
    EXPECT_EQ(png, expected_png(noise(640, 480, 9), false));
}

// The 16th bit of a pixel is not part of the colour: ignored by both paths.
TEST(png_deflate, the_unused_top_bit_does_not_make_a_colour) {
    imaging::png_deflate_encoder enc;
    std::vector<uint8_t> png;
    auto f = colours(256, false), clean = f;
    for (std::size_t i = 0; i < f.pixels.size(); i += 2) f.pixels[i] |= 0x8000;
    enc.encode(f, png);
    EXPECT_EQ(png, expected_png(clean, true));
}

// harris-vp's PNGs as inputs (a recorded run replayed): load_picture decodes both kinds
// itself, without OpenCV's codecs, to what cv::imread gives.
TEST(png_deflate, both_kinds_of_png_read_back_without_opencv_codecs) {
    const fs::path dir = hvp::testing::scratch("png_back");
    fs::create_directories(dir);
    imaging::png_deflate_encoder enc;
    for (const auto& f : {colours(33, false, 640, 480), noise(640, 480, 8)}) {
        const std::string path = (dir / (std::to_string(distinct(f)) + ".png")).string();
        enc.write(path, f);
        const cv::Mat own = imaging::decode_jpeg_png(path);
        ASSERT_FALSE(own.empty()) << path;
        EXPECT_EQ(cv::norm(own, imaging::to_bgr(f), cv::NORM_INF), 0) << path;
        EXPECT_EQ(cv::norm(own, cv::imread(path, cv::IMREAD_COLOR), cv::NORM_INF), 0) << path;
    }
}

// Two different frames through one encoder, in both orders and again: each PNG is the
// one a fresh encoder makes of that frame (the reuse of the last two never mixes them).
TEST(png_deflate, two_frames_in_either_order_each_get_their_own_png) {
    const auto palette = colours(33, false, 640, 480), rgb = noise(640, 480, 7);
    const auto grey = colours(32, true, 640, 480);
    for (const auto& [a, b] : {std::pair{&palette, &rgb}, std::pair{&rgb, &palette}, std::pair{&palette, &grey},
                               std::pair{&grey, &palette}}) {
        imaging::png_deflate_encoder enc;
        std::vector<uint8_t> png;
        for (const harris::image555* f : {a, b, a, b, b, a}) {
            enc.encode(*f, png);
            EXPECT_EQ(png, expected_png(*f, distinct(*f) <= 256));
        }
    }
}

TEST(png_deflate, frames_decode_to_exactly_the_widened_picture) {
    imaging::png_deflate_encoder enc;
    std::vector<uint8_t> png;
    for (const auto& f : {noise(640, 480, 1), noise(1, 1, 2), noise(3, 7, 3), smooth(640, 480)}) {
        enc.encode(f, png);  // the encoder's buffers reused from frame to frame
        const cv::Mat back = decode(png);
        ASSERT_EQ(back.type(), CV_8UC3);
        EXPECT_EQ(cv::norm(back, imaging::to_bgr(f), cv::NORM_INF), 0) << f.width << "x" << f.height;
    }
}

// The last two pictures' PNGs are reused: the same bytes as a fresh encoding, and a
// picture that differs in one pixel is encoded anew.
TEST(png_deflate, a_picture_seen_again_gives_the_same_png_and_a_changed_one_its_own) {
    imaging::png_deflate_encoder enc, fresh;
    const auto left = noise(64, 48, 5), right = noise(64, 48, 6);
    auto changed = left;
    changed.pixels[100] ^= 1;
    std::vector<uint8_t> first, again, other, expected;
    enc.encode(left, first);
    enc.encode(right, other);
    enc.encode(left, again);
    EXPECT_EQ(again, first);
    enc.encode(changed, again);
    fresh.encode(changed, expected);
    EXPECT_EQ(again, expected);
    EXPECT_EQ(cv::norm(decode(again), imaging::to_bgr(changed), cv::NORM_INF), 0);
    enc.encode(right, again);  // still one of the last two
    EXPECT_EQ(again, other);
}

TEST(png_deflate, a_smooth_frame_is_far_smaller_than_stored) {
    imaging::png_deflate_encoder enc;
    std::vector<uint8_t> png;
    enc.encode(smooth(640, 480), png);
    EXPECT_LT(png.size(), 922218u / 10);  // a stored PNG of 640x480 RGB is 922,218 bytes
}

TEST(png_deflate, every_level_gives_the_same_picture) {
    const auto f = noise(64, 48, 4);
    for (int level : {0, 1, 6, 12}) {
        imaging::png_deflate_encoder enc(level);
        std::vector<uint8_t> png;
        enc.encode(f, png);
        EXPECT_EQ(cv::norm(decode(png), imaging::to_bgr(f), cv::NORM_INF), 0) << level;
    }
    EXPECT_THROW(imaging::png_deflate_encoder(13), imaging::image_error);
}

TEST(png_deflate, an_inconsistent_frame_is_refused) {
    imaging::png_deflate_encoder enc;
    std::vector<uint8_t> png;
    harris::image555 bad(4, 4);
    bad.pixels.resize(3);
    EXPECT_THROW(enc.encode(bad, png), imaging::image_error);
    EXPECT_THROW(enc.encode(harris::image555(0, 0), png), imaging::image_error);
}

TEST(frame_writer, writes_every_queued_frame_in_full) {
    const fs::path dir = hvp::testing::scratch("writer");
    fs::create_directories(dir);
    std::vector<harris::image555> frames;
    for (int i = 0; i < 12; ++i) frames.push_back(noise(160, 120, 10 + i));
    {
        imaging::frame_writer w(2);  // a short queue: write() waits for room
        for (int i = 0; i < 12; ++i) w.write((dir / (std::to_string(i) + ".png")).string(), frames[std::size_t(i)]);
        w.drain();
        EXPECT_EQ(w.written(), 12u);
        EXPECT_EQ(w.error(), "");
    }
    for (int i = 0; i < 12; ++i) {
        const cv::Mat back = cv::imread((dir / (std::to_string(i) + ".png")).string(), cv::IMREAD_UNCHANGED);
        EXPECT_EQ(cv::norm(back, imaging::to_bgr(frames[std::size_t(i)]), cv::NORM_INF), 0) << i;
    }
}

TEST(frame_writer, keeps_the_first_failure_naming_the_file_and_goes_on) {
    const fs::path dir = hvp::testing::scratch("writer_fail");
    fs::create_directories(dir);
    imaging::frame_writer w;
    w.write((dir / "no" / "such" / "a.png").string(), noise(8, 8, 1));
    w.write((dir / "b.png").string(), noise(8, 8, 2));
    w.drain();
    EXPECT_NE(w.error().find("no/such/a.png"), std::string::npos) << w.error();
    EXPECT_EQ(w.written(), 1u);
    EXPECT_TRUE(fs::exists(dir / "b.png"));
}

TEST(frame_writer, destruction_writes_what_is_still_queued) {
    const fs::path dir = hvp::testing::scratch("writer_end");
    fs::create_directories(dir);
    {
        imaging::frame_writer w(8);
        for (int i = 0; i < 6; ++i) w.write((dir / (std::to_string(i) + ".png")).string(), noise(320, 240, i));
    }
    for (int i = 0; i < 6; ++i) {
        const cv::Mat back = cv::imread((dir / (std::to_string(i) + ".png")).string(), cv::IMREAD_UNCHANGED);
        EXPECT_EQ(cv::norm(back, imaging::to_bgr(noise(320, 240, i)), cv::NORM_INF), 0) << i;
    }
}
