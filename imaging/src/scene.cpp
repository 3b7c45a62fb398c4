#include "imaging/scene.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace imaging {
namespace {

struct object {
    std::vector<cv::Point2f> shape;  // vertices on a 640x480 canvas, in drawing order
    cv::Scalar bgr;
    int disparity;  // on the 640-wide canvas
};

// Five objects that do not overlap in either view, so that every vertex is a
// visible corner in both. Right angles and a rotated square: convex right-angled
// corners, whose Harris peak lies within a pixel of the vertex (a concave corner's
// peak sits two pixels out, so the scene has none). Farther objects have smaller disparities.
const std::vector<object>& objects() {
    static const std::vector<object> list = {
        {{{60, 60}, {180, 60}, {180, 160}, {60, 160}}, {200, 60, 40}, 4},
        {{{260, 80}, {380, 80}, {380, 200}, {260, 200}}, {40, 180, 220}, 12},
        {{{500, 50}, {570, 90}, {530, 160}, {460, 120}}, {60, 200, 60}, 8},  // a square turned by ~30 degrees
        {{{90, 280}, {230, 280}, {230, 420}, {90, 420}}, {220, 220, 240}, 20},
        {{{440, 300}, {580, 300}, {580, 420}, {440, 420}}, {30, 30, 160}, 32},
    };
    return list;
}

cv::Mat background(int w, int h) {
    // Smooth colour ramps: at most a few RGB555 steps across the frame, far below the
    // threshold of the Harris response, but not a flat field.
    cv::Mat m(h, w, CV_8UC3);
    std::vector<uchar> green(w), red(w + h);  // by column, by row + column
    for (int c = 0; c < w; ++c) green[c] = uchar(80 + 30 * c / std::max(1, w));
    for (int k = 0; k < w + h; ++k) red[k] = uchar(100 + 20 * k / std::max(1, w + h));
    for (int r = 0; r < h; ++r) {
        const uchar blue = uchar(70 + 40 * r / std::max(1, h));
        uchar* px = m.ptr<uchar>(r);
        for (int c = 0; c < w; ++c, px += 3) {
            px[0] = blue;
            px[1] = green[c];
            px[2] = red[r + c];
        }
    }
    return m;
}

// The hot loop is compiled twice, for AVX2 and for any x86-64; the loader picks the one
// the processor runs (GCC function multi-versioning), as in core/src/pipeline.cpp.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define HVP_SCENE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define HVP_SCENE_CLONES
#endif

// Grain in {-8, 0, +8} per channel, a pure function of a surface point: the same
// point of a surface gets the same grain in both views. `out[j]` is the grain of
// channel `channel` at (x0 + j, y): one hash a value, n of them at once so that they
// vectorise.
HVP_SCENE_CLONES void grain_run(uint32_t surface, int x0, int y, int channel, int n, int8_t* out) {
    const uint32_t seed = surface * 0x9E3779B1u ^ uint32_t(y) * 0xC2B2AE3Du ^ uint32_t(channel) * 0x27D4EB2Fu;
    for (int j = 0; j < n; ++j) {
        uint32_t v = seed ^ uint32_t(x0 + j) * 0x85EBCA77u;
        v ^= v >> 15;
        v *= 0x2C1B3C6Du;
        v ^= v >> 12;
        out[j] = int8_t(8 * (int(v % 3u) - 1));
    }
}

// bytes[i] + grain[i], saturated, for n bytes.
HVP_SCENE_CLONES void add_saturated(uchar* bytes, const int8_t* grain, int n) {
    for (int i = 0; i < n; ++i) bytes[i] = uchar(std::clamp(int(bytes[i]) + grain[i], 0, 255));
}

// The grain of surface points (x0 .. x0 + n - 1, y), interleaved as the pixels' channels.
struct grain_row {
    std::vector<int8_t> plane, bgr;
    void compute(uint32_t surface, int x0, int y, int n) {
        n = std::max(n, 0);
        plane.resize(std::size_t(n));
        bgr.resize(3 * std::size_t(n));
        for (int c = 0; c < 3; ++c) {
            grain_run(surface, x0, y, c, n, plane.data());
            for (int j = 0; j < n; ++j) bgr[3 * std::size_t(j) + c] = plane[j];
        }
    }
    // Pixels j .. j + count - 1 of the run, at px, get their grain.
    void add(uchar* px, int j, int count = 1) const { add_saturated(px, &bgr[3 * std::size_t(j)], 3 * count); }
};

scene_view render(int w, int h, int view, bool textured = false) {
    scene_view out;
    out.bgr = background(w, h);
    grain_row grain;
    if (textured)
        for (int r = 0; r < h; ++r) {
            uchar* px = out.bgr.ptr<uchar>(r);
            grain.compute(0, 0, r, w);
            grain.add(px, 0, w);
        }
    const double sx = w / 640.0, sy = h / 480.0;
    const auto& objs = objects();
    cv::Mat mask;
    for (std::size_t i = 0; i < objs.size(); ++i) {
        const int shift = view == 0 ? 0 : -static_cast<int>(std::lround(objs[i].disparity * sx));
        std::vector<cv::Point> pts;
        for (const auto& p : objs[i].shape)
            pts.emplace_back(int(std::lround(p.x * sx)) + shift, int(std::lround(p.y * sy)));
        if (!textured) {
            cv::fillPoly(out.bgr, std::vector<std::vector<cv::Point>>{pts}, objs[i].bgr, cv::LINE_8);
        } else {
            // The same pixels the flat fill covers, each with the grain of its surface point;
            // only the polygon's bounding box (within the frame) can hold any.
            mask = cv::Mat::zeros(h, w, CV_8U);
            cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255), cv::LINE_8);
            const cv::Rect box = cv::boundingRect(pts) & cv::Rect(0, 0, w, h);
            const uchar base[3] = {uchar(objs[i].bgr[0]), uchar(objs[i].bgr[1]), uchar(objs[i].bgr[2])};
            for (int r = box.y; r < box.y + box.height; ++r) {
                const uchar* in = mask.ptr<uchar>(r);
                uchar* px = out.bgr.ptr<uchar>(r);
                grain.compute(uint32_t(i + 1), box.x - shift, r, box.width);  // the surface's own points
                for (int c = box.x; c < box.x + box.width; ++c)
                    if (in[c]) {
                        uchar* p = px + 3 * c;
                        p[0] = base[0], p[1] = base[1], p[2] = base[2];
                        grain.add(p, c - box.x);
                    }
            }
        }
        for (const auto& p : pts)
            if (p.x >= 0 && p.x < w && p.y >= 0 && p.y < h) out.corners.push_back({p.y, p.x, int(i)});
    }
    return out;
}

stereo_scene make_stereo(int width, int height, bool textured) {
    stereo_scene s;
    s.left = render(width, height, 0, textured);
    s.right = render(width, height, 1, textured);
    for (const auto& o : objects()) s.disparity.push_back(int(std::lround(o.disparity * width / 640.0)));
    return s;
}

}  // namespace

scene_view make_scene(int width, int height) { return render(width, height, 0); }

stereo_scene make_stereo_scene(int width, int height) { return make_stereo(width, height, false); }

stereo_scene make_textured_stereo_scene(int width, int height) { return make_stereo(width, height, true); }

scene_view make_textured_scene_view(int view, int width, int height) { return render(width, height, view, true); }

scene_view make_checkerboard(int width, int height, int cell, int offset) {
    scene_view out;
    out.bgr = cv::Mat(height, width, CV_8UC3);
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c) {
            const int i = (r - offset + 4 * cell) / cell, j = (c - offset + 4 * cell) / cell;
            const uchar v = ((i + j) % 2) ? 230 : 25;
            out.bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(v, v, v);
        }
    for (int r = offset; r < height; r += cell)
        for (int c = offset; c < width; c += cell)
            if (r > 0 && c > 0) out.corners.push_back({r, c, 0});
    return out;
}

}  // namespace imaging
