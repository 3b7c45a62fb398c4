// A plain, separately written reference of the accelerator's arithmetic: whole-
// frame 2-D loops straight from the spec (docs/harris-fixed-point.md), with the
// masks written out as tables. It shares no code with the streaming library
// beyond the pixel packing, so that the two can check each other.
#pragma once

#include <cstdint>
#include <vector>

namespace ref {

struct frame {
    int w = 0, h = 0;
    std::vector<uint8_t> r, g, b;  // 5-bit channels, row-major
};

struct planes {
    std::vector<int64_t> xx, yy, xy;  // SOGP
    std::vector<int64_t> cm;          // stored CM (0 or the positive value)
};

struct pt {
    int row, col;
    int64_t cm;
};

struct options {
    int64_t threshold = 1024;
    int gradient_shift = 5, window_shift = 6, k_shift = 4, nms = 7;
};

planes compute(const frame& f, const options& o);
std::vector<pt> nms(const std::vector<int64_t>& cm, int w, int h, int window);

}  // namespace ref
