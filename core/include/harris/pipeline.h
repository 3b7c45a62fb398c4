// The accelerator's three phases as streaming stages that see the frame one row
// at a time, the way the hardware's feeding block RAMs present it:
//
//   sogp_stage: RGB555 rows  -> SOGP rows  (holds the 5 rows its 5x5 window needs)
//   cm_stage:   SOGP rows    -> CM rows    (holds 5 SOGP rows)
//   nms_stage:  CM rows      -> corners    (holds 7 CM rows for the 7x7 window)
//
// Each stage emits every output row exactly once, in order, including the zero
// rows of the border, so a frame of H input rows yields H output rows. A stage is
// reused for the next frame after end_frame(). The arithmetic is the contract in
// docs/harris-fixed-point.md, bit for bit.
#pragma once

#include "harris/params.h"
#include "harris/widths.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace harris {

struct sogp {
    int32_t xx = 0, yy = 0, xy = 0;
    friend bool operator==(const sogp& a, const sogp& b) { return a.xx == b.xx && a.yy == b.yy && a.xy == b.xy; }
};

struct corner {
    int32_t row = 0, col = 0;
    uint32_t cm = 0;
    friend bool operator==(const corner& a, const corner& b) {
        return a.row == b.row && a.col == b.col && a.cm == b.cm;
    }
};

// One row of SOGPs as three planes of `width` values (the layout the CM stage and
// the hardware's wide feeding BRs consume without reshuffling).
struct sogp_row {
    const int32_t* xx;
    const int32_t* yy;
    const int32_t* xy;
    sogp at(std::size_t x) const { return sogp{xx[x], yy[x], xy[x]}; }
};

// Called once per output row: (row index, the row's `width` values).
using sogp_row_sink = std::function<void(int row, const sogp_row& values)>;
using cm_row_sink = std::function<void(int row, const uint32_t* values)>;
using corner_sink = std::function<void(const corner&)>;

class sogp_stage {
public:
    sogp_stage(std::size_t width, const params& p);
    // Throws harris_error if n != width.
    void push_row(const rgb555* pixels, std::size_t n, const sogp_row_sink& emit);
    void end_frame(const sogp_row_sink& emit);
    std::size_t width() const { return width_; }
    int rows_in() const { return rows_in_; }
    const overflow_counts& overflow() const { return overflow_; }

private:
    void compute_row(const sogp_row_sink& emit);

    std::size_t width_;
    params p_;
    int rows_in_ = 0, rows_out_ = 0;
    // Per ring slot and channel: the raw channel, and the two horizontal weightings
    // (2,6,8,6,2) and (1,2,3,2,1) that the vertical gradient Hy combines. Each fits
    // 16 bits (at most 24 * 31), so the loops run 16 lanes wide. Each row has `pad`
    // zeros before and after it, so that loops over whole rows (no scalar ends) may
    // read two columns past either end.
    static constexpr std::size_t pad = 8;
    struct row_slot {
        std::vector<int16_t> ch[3], h1[3], h2[3];
    };
    row_slot ring_[5];
    std::vector<int16_t> v1_[3], v2_[3];  // the vertical weightings of the centre row, per channel
    std::vector<int32_t> xx_, yy_, xy_;
    std::vector<int32_t> zero_;
    overflow_counts overflow_;
};

class cm_stage {
public:
    cm_stage(std::size_t width, const params& p);
    void push_row(const sogp_row& values, std::size_t n, const cm_row_sink& emit);
    // The same without copying: the stage reads `values` where they are, as the CM
    // module reads its feeding BRs. The caller keeps them unchanged until five more
    // rows have been pushed or the frame has ended.
    void push_row_in_place(const sogp_row& values, std::size_t n, const cm_row_sink& emit);
    void end_frame(const cm_row_sink& emit);
    std::size_t width() const { return width_; }
    const overflow_counts& overflow() const { return overflow_; }

private:
    void compute_row(const cm_row_sink& emit);
    void take_row(const cm_row_sink& emit);

    std::size_t width_;
    params p_;
    int rows_in_ = 0, rows_out_ = 0;
    std::vector<int32_t> ring_[5][3];             // [slot][xx, yy, xy]: rows pushed by copy
    const int32_t* rows_[5][3] = {};              // where each held row is read from
    std::vector<int32_t> c0_[3], c1_[3], c2_[3];  // W's column weightings per plane
    std::vector<int32_t> sum_[3];                 // A, B, C of the row
    std::vector<uint32_t> out_;
    overflow_counts overflow_;
};

class nms_stage {
public:
    nms_stage(std::size_t width, const params& p);
    void push_row(const uint32_t* values, std::size_t n, const corner_sink& emit);
    // Without copying: the caller keeps `values` unchanged until `window` more rows
    // have been pushed or the frame has ended.
    void push_row_in_place(const uint32_t* values, std::size_t n, const corner_sink& emit);
    void end_frame();
    std::size_t width() const { return width_; }

private:
    std::size_t width_;
    int window_, half_;
    int rows_in_ = 0;
    void take_row(const uint32_t* values, const corner_sink& emit);
    bool is_window_max(const uint32_t* const* rows, int x, uint32_t v) const;
    std::vector<std::vector<uint32_t>> ring_;  // window_ rows pushed by copy
    std::vector<const uint32_t*> rows_;        // where each held row is read from
    std::vector<int32_t> columns_;             // the centre row's non-zero columns
};

// The coordinate block RAM of one image: the first `capacity` corners are kept,
// the rest only counted (the paper: "the system will not collapse").
class corner_list {
public:
    explicit corner_list(std::size_t capacity = 1024) : capacity_(capacity) {}
    void add(const corner& c) {
        ++found_;
        if (stored_.size() < capacity_) stored_.push_back(c);
    }
    const std::vector<corner>& stored() const { return stored_; }
    uint64_t found() const { return found_; }
    uint64_t dropped() const { return found_ - stored_.size(); }
    std::size_t capacity() const { return capacity_; }
    void clear() {
        stored_.clear();
        found_ = 0;
    }

private:
    std::size_t capacity_;
    std::vector<corner> stored_;
    uint64_t found_ = 0;
};

// A whole RGB555 frame, row-major.
struct image555 {
    std::size_t width = 0, height = 0;
    std::vector<rgb555> pixels;
    image555() = default;
    image555(std::size_t w, std::size_t h) : width(w), height(h), pixels(w * h, 0) {}
    rgb555& at(std::size_t r, std::size_t c) { return pixels[r * width + c]; }
    rgb555 at(std::size_t r, std::size_t c) const { return pixels[r * width + c]; }
};

struct frame_result {
    std::vector<corner> corners;  // the stored ones, raster order
    uint64_t found = 0, dropped = 0;
    overflow_counts overflow;
    // Filled only when asked for (tests, debugging): H*W each, row-major.
    std::vector<sogp> sogp_plane;
    std::vector<uint32_t> cm_plane;
};

// Convenience: runs the three stages over a whole frame.
frame_result detect_corners(const image555& img, const params& p, bool keep_planes = false);

}  // namespace harris
