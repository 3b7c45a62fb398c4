// Streaming implementation of the three phases. The masks are applied through
// their structure rather than as 25-tap loops, because that is what makes the
// bit-exact colour core as fast as OpenCV's float pipeline:
//
//  Hx[dy][dx] = sign(dx) * g(|dx|, |dy|), with g(1, .) = (2,6,8,6,2) down the
//  column and g(2, .) = (1,2,3,2,1); so Gx = V1(x+1) - V1(x-1) + V2(x+2) - V2(x-2)
//  where V1, V2 are the two vertical weightings of the 5-row column. Hy is the
//  transpose: Gy = H1(r+1) - H1(r-1) + H2(r+2) - H2(r-2) with the same weightings
//  taken along each row. W's columns are (3,8,12,8,3), (2,6,8,6,2), (1,2,3,2,1) for
//  |dx| = 0, 1, 2, so the window sum is C0(x) + C1(x±1) + C2(x±2).
// The integer results are identical to the direct 5x5 sums (integer addition is
// exact); the tests compare against the direct form.
#include "harris/pipeline.h"

#include <algorithm>
#include <limits>
#include <string>

namespace harris {
namespace {

void check_row_length(const char* stage, std::size_t n, std::size_t width) {
    if (n != width)
        throw harris_error(std::string(stage) + ": row of " + std::to_string(n) + " values, the frame is " +
                           std::to_string(width) + " wide");
}

// Counts the values of v[lo, hi) that do not fit rule w.
template <class T>
uint64_t count_misfits(const T* v, std::size_t lo, std::size_t hi, width_rule w) {
    const int64_t max = w.is_signed ? (int64_t{1} << (w.bits - 1)) - 1 : (int64_t{1} << w.bits) - 1;
    const int64_t min = w.is_signed ? -max - 1 : 0;
    uint64_t n = 0;
    for (std::size_t x = lo; x < hi; ++x) n += (int64_t(v[x]) < min) | (int64_t(v[x]) > max);
    return n;
}

}  // namespace

// ---------------------------------------------------------------- SOGP

sogp_stage::sogp_stage(std::size_t width, const params& p) : width_(width), p_(p) {
    p_.validate();
    for (auto& slot : ring_)
        for (int c = 0; c < 3; ++c) {
            slot.ch[c].assign(width, 0);
            slot.h1[c].assign(width, 0);
            slot.h2[c].assign(width, 0);
        }
    for (auto* v : {&v1_, &v2_, &gx_, &gy_, &xx_, &yy_, &xy_}) v->assign(width, 0);
    out_.assign(width, sogp{});
}

void sogp_stage::push_row(const rgb555* pixels, std::size_t n, const sogp_row_sink& emit) {
    check_row_length("SOGP stage", n, width_);
    row_slot& slot = ring_[rows_in_ % 5];
    const std::size_t w = width_;
    for (std::size_t x = 0; x < w; ++x) {
        slot.ch[0][x] = red5(pixels[x]);
        slot.ch[1][x] = green5(pixels[x]);
        slot.ch[2][x] = blue5(pixels[x]);
    }
    if (w >= 5) {
        for (int c = 0; c < 3; ++c) {
            const int32_t* p = slot.ch[c].data();
            int32_t* h1 = slot.h1[c].data();
            int32_t* h2 = slot.h2[c].data();
            for (std::size_t x = 2; x + 2 < w; ++x) {
                h1[x] = 2 * p[x - 2] + 6 * p[x - 1] + 8 * p[x] + 6 * p[x + 1] + 2 * p[x + 2];
                h2[x] = p[x - 2] + 2 * p[x - 1] + 3 * p[x] + 2 * p[x + 1] + p[x + 2];
            }
        }
    }
    ++rows_in_;
    std::fill(out_.begin(), out_.end(), sogp{});
    while (rows_out_ < 2 && rows_out_ < rows_in_) emit(rows_out_++, out_.data());
    if (rows_in_ >= 5) compute_row(emit);
}

void sogp_stage::compute_row(const sogp_row_sink& emit) {
    const int r = rows_in_ - 3;  // centre of the five rows held
    const std::size_t w = width_;
    std::fill(out_.begin(), out_.end(), sogp{});
    if (w >= 5) {
        const row_slot* s[5];
        for (int k = 0; k < 5; ++k) s[k] = &ring_[(r - 2 + k) % 5];
        const int gs = p_.gradient_shift;
        const width_rule gw = width_of(value_kind::gradient);
        std::vector<int32_t>& v1 = v1_;
        std::vector<int32_t>& v2 = v2_;
        // Accumulate the three products channel by channel.
        std::vector<int32_t>&gx = gx_, &gy = gy_, &xx = xx_, &yy = yy_, &xy = xy_;
        std::fill(xx.begin(), xx.end(), 0);
        std::fill(yy.begin(), yy.end(), 0);
        std::fill(xy.begin(), xy.end(), 0);
        for (int c = 0; c < 3; ++c) {
            const int32_t *a = s[0]->ch[c].data(), *b = s[1]->ch[c].data(), *m = s[2]->ch[c].data(),
                          *d = s[3]->ch[c].data(), *e = s[4]->ch[c].data();
            for (std::size_t x = 0; x < w; ++x) {
                v1[x] = 2 * a[x] + 6 * b[x] + 8 * m[x] + 6 * d[x] + 2 * e[x];
                v2[x] = a[x] + 2 * b[x] + 3 * m[x] + 2 * d[x] + e[x];
            }
            const int32_t *h1u = s[1]->h1[c].data(), *h1d = s[3]->h1[c].data();
            const int32_t *h2u = s[0]->h2[c].data(), *h2d = s[4]->h2[c].data();
            for (std::size_t x = 2; x + 2 < w; ++x) {
                gx[x] = (v1[x + 1] - v1[x - 1] + v2[x + 2] - v2[x - 2]) >> gs;
                gy[x] = (h1d[x] - h1u[x] + h2d[x] - h2u[x]) >> gs;
            }
            overflow_[value_kind::gradient] += count_misfits(gx.data(), 2, w - 2, gw);
            overflow_[value_kind::gradient] += count_misfits(gy.data(), 2, w - 2, gw);
            for (std::size_t x = 2; x + 2 < w; ++x) {
                xx[x] += gx[x] * gx[x];
                yy[x] += gy[x] * gy[x];
                xy[x] += gx[x] * gy[x];
            }
        }
        const width_rule sw = width_of(value_kind::sogp);
        overflow_[value_kind::sogp] +=
            count_misfits(xx.data(), 2, w - 2, sw) + count_misfits(yy.data(), 2, w - 2, sw) +
            count_misfits(xy.data(), 2, w - 2, sw);
        for (std::size_t x = 2; x + 2 < w; ++x) out_[x] = sogp{xx[x], yy[x], xy[x]};
    }
    emit(rows_out_++, out_.data());
}

void sogp_stage::end_frame(const sogp_row_sink& emit) {
    std::fill(out_.begin(), out_.end(), sogp{});
    while (rows_out_ < rows_in_) emit(rows_out_++, out_.data());
    rows_in_ = rows_out_ = 0;
}

// ---------------------------------------------------------------- CM

cm_stage::cm_stage(std::size_t width, const params& p) : width_(width), p_(p) {
    p_.validate();
    for (auto& slot : ring_)
        for (auto& plane : slot) plane.assign(width, 0);
    c0_.assign(width, 0);
    c1_.assign(width, 0);
    c2_.assign(width, 0);
    for (auto& s : sum_) s.assign(width, 0);
    out_.assign(width, 0);
}

void cm_stage::push_row(const sogp* values, std::size_t n, const cm_row_sink& emit) {
    check_row_length("CM stage", n, width_);
    auto& slot = ring_[rows_in_ % 5];
    for (std::size_t x = 0; x < width_; ++x) {
        slot[0][x] = values[x].xx;
        slot[1][x] = values[x].yy;
        slot[2][x] = values[x].xy;
    }
    ++rows_in_;
    std::fill(out_.begin(), out_.end(), 0u);
    while (rows_out_ < 2 && rows_out_ < rows_in_) emit(rows_out_++, out_.data());
    if (rows_in_ >= 5) compute_row(emit);
}

void cm_stage::compute_row(const cm_row_sink& emit) {
    const int r = rows_in_ - 3;
    const std::size_t w = width_;
    std::fill(out_.begin(), out_.end(), 0u);
    if (w >= 5) {
        const int ws = p_.window_shift;
        for (int plane = 0; plane < 3; ++plane) {
            const int32_t* row[5];
            for (int k = 0; k < 5; ++k) row[k] = ring_[(r - 2 + k) % 5][plane].data();
            const int32_t *a = row[0], *b = row[1], *m = row[2], *d = row[3], *e = row[4];
            for (std::size_t x = 0; x < w; ++x) {
                c0_[x] = 3 * (a[x] + e[x]) + 8 * (b[x] + d[x]) + 12 * m[x];
                c1_[x] = 2 * (a[x] + e[x]) + 6 * (b[x] + d[x]) + 8 * m[x];
                c2_[x] = (a[x] + e[x]) + 2 * (b[x] + d[x]) + 3 * m[x];
            }
            int64_t* s = sum_[plane].data();
            for (std::size_t x = 2; x + 2 < w; ++x)
                s[x] = int64_t(c0_[x] + c1_[x - 1] + c1_[x + 1] + c2_[x - 2] + c2_[x + 2]) >> ws;
        }
        const int64_t *A = sum_[0].data(), *B = sum_[1].data(), *C = sum_[2].data();
        overflow_[value_kind::window_ab] += count_misfits(A, 2, w - 2, width_of(value_kind::window_ab)) +
                                             count_misfits(B, 2, w - 2, width_of(value_kind::window_ab));
        overflow_[value_kind::window_c] += count_misfits(C, 2, w - 2, width_of(value_kind::window_c));
        const width_rule cw = width_of(value_kind::cm);
        const int ks = p_.k_shift;
        const int64_t threshold = p_.threshold;
        constexpr int64_t u32max = std::numeric_limits<uint32_t>::max();
        for (std::size_t x = 2; x + 2 < w; ++x) {
            const int64_t ab = A[x] + B[x];
            const int64_t cm = A[x] * B[x] - C[x] * C[x] - ((ab * ab) >> ks);
            if (!fits(cm, cw)) ++overflow_[value_kind::cm];
            if (cm <= 0 || cm < threshold) continue;
            out_[x] = static_cast<uint32_t>(std::min(cm, u32max));  // only reachable past 33 bits, counted above
        }
    }
    emit(rows_out_++, out_.data());
}

void cm_stage::end_frame(const cm_row_sink& emit) {
    std::fill(out_.begin(), out_.end(), 0u);
    while (rows_out_ < rows_in_) emit(rows_out_++, out_.data());
    rows_in_ = rows_out_ = 0;
}

// ---------------------------------------------------------------- NMS

nms_stage::nms_stage(std::size_t width, const params& p) : width_(width) {
    p.validate();
    window_ = p.nms_window;
    half_ = window_ / 2;
    ring_.assign(window_, std::vector<uint32_t>(width, 0));
}

void nms_stage::push_row(const uint32_t* values, std::size_t n, const corner_sink& emit) {
    check_row_length("NMS stage", n, width_);
    std::copy(values, values + n, ring_[rows_in_ % window_].begin());
    ++rows_in_;
    if (rows_in_ < window_) return;
    const int r = rows_in_ - 1 - half_;
    const int w = static_cast<int>(width_);
    if (w < window_) return;
    const uint32_t* rows[64];
    for (int k = 0; k < window_; ++k) rows[k] = ring_[(r - half_ + k) % window_].data();
    const uint32_t* centre = rows[half_];
    for (int x = half_; x + half_ < w; ++x) {
        const uint32_t v = centre[x];
        if (v == 0) continue;
        bool is_max = true;
        // Raster order: rows above and the left part of the centre row come before
        // the centre and must be strictly smaller; the rest may be equal.
        for (int k = 0; k < window_ && is_max; ++k) {
            const uint32_t* row = rows[k] + x - half_;
            for (int j = 0; j < window_; ++j) {
                const bool before = k < half_ || (k == half_ && j < half_);
                if (before ? !(v > row[j]) : !(v >= row[j])) {
                    is_max = false;
                    break;
                }
            }
        }
        if (is_max) emit(corner{r, x, v});
    }
}

void nms_stage::end_frame() { rows_in_ = 0; }

// ---------------------------------------------------------------- whole frame

frame_result detect_corners(const image555& img, const params& p, bool keep_planes) {
    p.validate();
    if (img.pixels.size() != img.width * img.height)
        throw harris_error("image of " + std::to_string(img.width) + "x" + std::to_string(img.height) + " holds " +
                           std::to_string(img.pixels.size()) + " pixels");
    frame_result out;
    const std::size_t w = img.width;
    if (keep_planes) {
        out.sogp_plane.assign(w * img.height, sogp{});
        out.cm_plane.assign(w * img.height, 0);
    }
    sogp_stage s1(w, p);
    cm_stage s2(w, p);
    nms_stage s3(w, p);
    corner_list list(p.corner_capacity);
    const corner_sink on_corner = [&](const corner& c) { list.add(c); };
    const cm_row_sink on_cm = [&](int row, const uint32_t* v) {
        if (keep_planes) std::copy(v, v + w, out.cm_plane.begin() + std::size_t(row) * w);
        s3.push_row(v, w, on_corner);
    };
    const sogp_row_sink on_sogp = [&](int row, const sogp* v) {
        if (keep_planes) std::copy(v, v + w, out.sogp_plane.begin() + std::size_t(row) * w);
        s2.push_row(v, w, on_cm);
    };
    for (std::size_t r = 0; r < img.height; ++r) s1.push_row(&img.pixels[r * w], w, on_sogp);
    s1.end_frame(on_sogp);
    s2.end_frame(on_cm);
    s3.end_frame();
    out.corners = list.stored();
    out.found = list.found();
    out.dropped = list.dropped();
    out.overflow = s1.overflow();
    out.overflow += s2.overflow();
    return out;
}

}  // namespace harris
