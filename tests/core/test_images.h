// Inputs shared by the core tests.
#pragma once

#include "harris/pipeline.h"
#include "reference.h"

#include <random>

namespace core_test {

inline ref::frame to_ref(const harris::image555& img) {
    ref::frame f;
    f.w = int(img.width);
    f.h = int(img.height);
    for (auto p : img.pixels) {
        f.r.push_back(uint8_t(harris::red5(p)));
        f.g.push_back(uint8_t(harris::green5(p)));
        f.b.push_back(uint8_t(harris::blue5(p)));
    }
    return f;
}

// Seeded noise: every pixel independent, full 5-bit range.
inline harris::image555 random_image(std::size_t w, std::size_t h, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<unsigned> d(0, 31);
    harris::image555 img(w, h);
    for (auto& p : img.pixels) p = harris::pack_rgb555(d(rng), d(rng), d(rng));
    return img;
}

// Seeded blocks of flat colour: edges and corners the way real scenes have them.
inline harris::image555 random_blocks(std::size_t w, std::size_t h, uint32_t seed, int block = 9) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<unsigned> d(0, 31);
    harris::image555 img(w, h);
    const std::size_t bw = (w + block - 1) / block, bh = (h + block - 1) / block;
    std::vector<harris::rgb555> colour(bw * bh);
    for (auto& c : colour) c = harris::pack_rgb555(d(rng), d(rng), d(rng));
    for (std::size_t r = 0; r < h; ++r)
        for (std::size_t c = 0; c < w; ++c) img.at(r, c) = colour[(r / block) * bw + c / block];
    return img;
}

inline ref::options to_ref(const harris::params& p) {
    ref::options o;
    o.threshold = p.threshold;
    o.gradient_shift = p.gradient_shift;
    o.window_shift = p.window_shift;
    o.k_shift = p.k_shift;
    o.nms = p.nms_window;
    return o;
}

}  // namespace core_test
