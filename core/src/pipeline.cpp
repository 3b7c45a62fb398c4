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

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace harris {
namespace {

// The hot loops are compiled twice, for AVX2 and for any x86-64, and the loader
// picks the version the processor runs (GCC function multi-versioning), so one
// binary is both portable and fast.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define HVP_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define HVP_VECTOR_CLONES
#endif

void check_row_length(const char* stage, std::size_t n, std::size_t width) {
    if (n != width)
        throw harris_error(std::string(stage) + ": row of " + std::to_string(n) + " values, the frame is " +
                           std::to_string(width) + " wide");
}

constexpr int32_t rule_min(width_rule w) { return w.is_signed ? int32_t(-(int64_t{1} << (w.bits - 1))) : 0; }
constexpr int32_t rule_max(width_rule w) {
    return w.is_signed ? int32_t((int64_t{1} << (w.bits - 1)) - 1) : int32_t((int64_t{1} << w.bits) - 1);
}

// The (2,6,8,6,2) and (1,2,3,2,1) weightings of five values, given their outer pair's
// sum o, their inner pair's sum i and their middle m: w2 = o + 2i + 3m and
// w1 = 2o + 6i + 8m = 2 (w2 + i + m). Each stays within 16 bits for 5-bit channels
// (w1 <= 24 * 31), which the truncations tell the vectoriser.
inline void weigh(int o, int i, int m, int16_t& w1, int16_t& w2) {
    const int16_t two = int16_t(o + 2 * i + 3 * m);
    w2 = two;
    w1 = int16_t(2 * (two + i + m));
}

// Unpacks one RGB555 row into its channels and the horizontal weightings
// (2,6,8,6,2) and (1,2,3,2,1) of each, which Hy combines across rows.
HVP_VECTOR_CLONES
void unpack_row(const rgb555* __restrict px, std::size_t w, int16_t* const* ch, int16_t* const* h1,
                int16_t* const* h2) {
    int16_t* __restrict r = ch[0];
    int16_t* __restrict g = ch[1];
    int16_t* __restrict b = ch[2];
    for (std::size_t x = 0; x < w; ++x) {
        const int p = px[x];
        r[x] = int16_t((p >> 10) & 31);
        g[x] = int16_t((p >> 5) & 31);
        b[x] = int16_t(p & 31);
    }
    // Over the whole row (its padding read as 0): the two columns each side, which no
    // gradient reads, cost less than a loop's scalar ends.
    for (int c = 0; c < 3; ++c) {
        const int16_t* __restrict p = ch[c];
        int16_t* __restrict a = h1[c];
        int16_t* __restrict d = h2[c];
        for (std::size_t x = 0; x < w; ++x) weigh(p[x - 2] + p[x + 2], p[x - 1] + p[x + 1], p[x], a[x], d[x]);
    }
}

// The same weightings down the column of five rows: V1 and V2, which Gx combines along the row.
HVP_VECTOR_CLONES
void vertical_weightings(const int16_t* const* rows, std::size_t w, int16_t* __restrict v1, int16_t* __restrict v2) {
    const int16_t* __restrict a = rows[0], * __restrict b = rows[1], * __restrict m = rows[2], * __restrict d = rows[3], * __restrict e = rows[4];
    for (std::size_t x = 0; x < w; ++x) weigh(a[x] + e[x], b[x] + d[x], m[x], v1[x], v2[x]);
}

// The largest magnitude of a gradient before its shift: 5-bit channels times the 33
// positive (or negative) taps of Hx or Hy.
constexpr int64_t raw_gradient_max = 31 * 33;

// Whether, at this gradient shift, every gradient fits its 7 signed bits and every SOGP
// its 15 whatever the frame (true from a shift of 4 on: G in -64..63, |SOGP| <= 3 * 64^2).
// Then nothing needs counting, and the products and their sums fit 16 bits.
constexpr bool sogp_always_fits(int gs) {
    const int64_t lo = -((raw_gradient_max + (int64_t{1} << gs) - 1) >> gs), hi = raw_gradient_max >> gs;
    const int64_t most = 3 * lo * lo;
    return fits(lo, width_of(value_kind::gradient)) && fits(hi, width_of(value_kind::gradient)) &&
           fits(most, width_of(value_kind::sogp)) && fits(-most, width_of(value_kind::sogp));
}
static_assert(sogp_always_fits(4) && sogp_always_fits(5) && !sogp_always_fits(3), "the bound the fast path relies on");

// The rows one channel's gradients at the centre row come from: V1, V2 of the centre
// row, and H1, H2 of the rows one and two above (u) and below (d).
struct gradient_inputs {
    const int16_t *v1, *v2, *h1u, *h1d, *h2u, *h2d;
};

// Gx, Gy of channel `c` at column x, before the shift: each a sum of four 16-bit values
// within +-raw_gradient_max.
#define HVP_GX(c) int16_t(int16_t(g[c].v1[x + 1] - g[c].v1[x - 1]) + int16_t(g[c].v2[x + 2] - g[c].v2[x - 2]))
#define HVP_GY(c) int16_t(int16_t(g[c].h1d[x] - g[c].h1u[x]) + int16_t(g[c].h2d[x] - g[c].h2u[x]))

// The three products summed over the channels when sogp_always_fits: 16 lanes wide,
// nothing to count. Computed over the whole row (the inputs' padding read) and the two
// border columns each side then set to zero, which costs less than a loop's scalar ends.
HVP_VECTOR_CLONES
void gradient_products_narrow(const gradient_inputs* g, std::size_t w, int shift, int32_t* __restrict xx,
                              int32_t* __restrict yy, int32_t* __restrict xy) {
    const int gs = shift & 15;  // a shift the vectoriser sees is below 16 stays in 16-bit lanes
    for (std::size_t x = 0; x < w; ++x) {
        const int16_t x0 = int16_t(HVP_GX(0) >> gs), y0 = int16_t(HVP_GY(0) >> gs);
        const int16_t x1 = int16_t(HVP_GX(1) >> gs), y1 = int16_t(HVP_GY(1) >> gs);
        const int16_t x2 = int16_t(HVP_GX(2) >> gs), y2 = int16_t(HVP_GY(2) >> gs);
        xx[x] = int16_t(int16_t(x0 * x0) + int16_t(x1 * x1) + int16_t(x2 * x2));
        yy[x] = int16_t(int16_t(y0 * y0) + int16_t(y1 * y1) + int16_t(y2 * y2));
        xy[x] = int16_t(int16_t(x0 * y0) + int16_t(x1 * y1) + int16_t(x2 * y2));
    }
    for (std::size_t x : {std::size_t{0}, std::size_t{1}, w - 2, w - 1}) xx[x] = yy[x] = xy[x] = 0;
}

// The same for any other shift, in 32 bits, counting the gradients that do not fit 7
// signed bits (`gradient_bad`) and the SOGPs that do not fit 15 (`sogp_bad`).
void gradient_products_wide(const gradient_inputs* g, std::size_t w, int gs, int32_t* xx, int32_t* yy, int32_t* xy,
                            uint64_t& gradient_bad, uint64_t& sogp_bad) {
    const width_rule gw = width_of(value_kind::gradient), sw = width_of(value_kind::sogp);
    for (std::size_t x = 2; x + 2 < w; ++x) {
        int32_t sxx = 0, syy = 0, sxy = 0;
        for (int c = 0; c < 3; ++c) {
            const int32_t gx = HVP_GX(c) >> gs, gy = HVP_GY(c) >> gs;
            gradient_bad += !fits(gx, gw) + !fits(gy, gw);
            sxx += gx * gx;
            syy += gy * gy;
            sxy += gx * gy;
        }
        sogp_bad += !fits(sxx, sw) + !fits(syy, sw) + !fits(sxy, sw);
        xx[x] = sxx;
        yy[x] = syy;
        xy[x] = sxy;
    }
}
#undef HVP_GX
#undef HVP_GY

// W's column weightings of one SOGP plane over five rows: (1,2,3,2,1) in c2, (2,6,8,6,2)
// in c1 and (3,8,12,8,3) = c1 + c2 + the middle row in c0, which the window sums
// combine along the row.
HVP_VECTOR_CLONES
void window_columns(const int32_t* const* rows, std::size_t w, int32_t* __restrict c0, int32_t* __restrict c1,
                    int32_t* __restrict c2) {
    const int32_t* __restrict a = rows[0], * __restrict b = rows[1], * __restrict m = rows[2], * __restrict d = rows[3], * __restrict e = rows[4];
    for (std::size_t x = 0; x < w; ++x) {
        const int32_t o = a[x] + e[x], i = b[x] + d[x], t = i + m[x];
        const int32_t two = o + 2 * t + m[x];  // o + 2i + 3m
        const int32_t one = 2 * (two + t);     // 2o + 6i + 8m
        c2[x] = two;
        c1[x] = one;
        c0[x] = one + two + m[x];  // 3o + 8i + 12m
    }
}

// The columns of the three planes (xx, yy, xy).
struct window_planes {
    const int32_t *c0[3], *c1[3], *c2[3];
};

// A, B and C of a row (the window sums, shifted) and, in the same pass, its CMs in 32
// bits, 8 lanes wide: right whenever |A|, |B|, |C| < 2^14, which the caller checks
// afterwards on each plane's smallest and largest value (lo, hi), redoing the CMs in 64
// bits otherwise. The products are taken modulo 2^32 so that a row past that bound is
// only wrong, never undefined, until it is redone.
HVP_VECTOR_CLONES
void window_sums_and_cm(const window_planes& p, std::size_t w, int ws, int ks, int32_t threshold, int32_t* __restrict A,
                        int32_t* __restrict B, int32_t* __restrict C, uint32_t* __restrict out, int32_t* lo,
                        int32_t* hi) {
    const int32_t* __restrict a0 = p.c0[0], * __restrict a1 = p.c1[0], * __restrict a2 = p.c2[0];
    const int32_t* __restrict b0 = p.c0[1], * __restrict b1 = p.c1[1], * __restrict b2 = p.c2[1];
    const int32_t* __restrict d0 = p.c0[2], * __restrict d1 = p.c1[2], * __restrict d2 = p.c2[2];
    int32_t lo0 = 0, lo1 = 0, lo2 = 0, hi0 = 0, hi1 = 0, hi2 = 0;
#define HVP_WINDOW(k) ((k##0 [x] + k##1 [x - 1] + k##1 [x + 1] + k##2 [x - 2] + k##2 [x + 2]) >> ws)
    for (std::size_t x = 2; x + 2 < w; ++x) {
        const int32_t a = HVP_WINDOW(a), b = HVP_WINDOW(b), c = HVP_WINDOW(d);
        A[x] = a;
        B[x] = b;
        C[x] = c;
        lo0 = std::min(lo0, a);
        hi0 = std::max(hi0, a);
        lo1 = std::min(lo1, b);
        hi1 = std::max(hi1, b);
        lo2 = std::min(lo2, c);
        hi2 = std::max(hi2, c);
        const uint32_t ab = uint32_t(a) + uint32_t(b);
        const int32_t cm = int32_t(uint32_t(a) * uint32_t(b) - uint32_t(c) * uint32_t(c) - ((ab * ab) >> ks));
        out[x] = (cm > 0 && cm >= threshold) ? uint32_t(cm) : 0u;
    }
#undef HVP_WINDOW
    lo[0] = lo0;
    lo[1] = lo1;
    lo[2] = lo2;
    hi[0] = hi0;
    hi[1] = hi1;
    hi[2] = hi2;
}

// How many of a row's values lie outside [lo, hi]: only run when its minimum or maximum does.
uint32_t count_outside(const int32_t* v, std::size_t w, int32_t lo, int32_t hi) {
    uint32_t n = 0;
    for (std::size_t x = 2; x + 2 < w; ++x) n += (v[x] < lo) + (v[x] > hi);
    return n;
}

// The columns in [from, to) of a CM row whose value is not 0, in order, into `out`;
// returns how many. Most CMs are 0 (below the threshold), so eight are tested at a time.
std::size_t nonzero_columns(const uint32_t* v, int from, int to, int32_t* out) {
    std::size_t n = 0;
    int x = from;
#if defined(__SSE2__)
    const __m128i zero = _mm_setzero_si128();
    for (; x + 8 <= to; x += 8) {
        const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + x));
        const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(v + x + 4));
        if (_mm_movemask_epi8(_mm_cmpeq_epi32(_mm_or_si128(a, b), zero)) == 0xffff) continue;  // the common case
        const unsigned zero_lanes = unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(a, zero)))) |
                                    unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(b, zero)))) << 4;
        for (unsigned live = ~zero_lanes & 0xffu; live; live &= live - 1) out[n++] = x + __builtin_ctz(live);
    }
#endif
    for (; x < to; ++x)
        if (v[x]) out[n++] = x;
    return n;
}

// CM in 64 bits for any other magnitudes; counts CMs past the hardware's 33 bits.
uint32_t cm_wide(const int32_t* A, const int32_t* B, const int32_t* C, uint32_t* out, std::size_t w, int ks,
                 int64_t threshold) {
    const width_rule cw = width_of(value_kind::cm);
    constexpr int64_t u32max = std::numeric_limits<uint32_t>::max();
    uint32_t bad = 0;
    for (std::size_t x = 2; x + 2 < w; ++x) {
        const int64_t a = A[x], b = B[x], c = C[x], ab = a + b;
        const int64_t cm = a * b - c * c - ((ab * ab) >> ks);
        if (!fits(cm, cw)) ++bad;
        if (cm <= 0 || cm < threshold) continue;
        out[x] = static_cast<uint32_t>(std::min(cm, u32max));  // only saturates past 33 bits, counted above
    }
    return bad;
}

}  // namespace

// ---------------------------------------------------------------- SOGP

sogp_stage::sogp_stage(std::size_t width, const params& p) : width_(width), p_(p) {
    p_.validate();
    for (auto& slot : ring_)
        for (int c = 0; c < 3; ++c) {
            slot.ch[c].assign(width + 2 * pad, 0);
            slot.h1[c].assign(width + 2 * pad, 0);
            slot.h2[c].assign(width + 2 * pad, 0);
        }
    for (int c = 0; c < 3; ++c) {
        v1_[c].assign(width + 2 * pad, 0);
        v2_[c].assign(width + 2 * pad, 0);
    }
    for (auto* v : {&xx_, &yy_, &xy_, &zero_}) v->assign(width, 0);
}

void sogp_stage::push_row(const rgb555* pixels, std::size_t n, const sogp_row_sink& emit) {
    check_row_length("SOGP stage", n, width_);
    row_slot& slot = ring_[rows_in_ % 5];
    int16_t* ch[3] = {slot.ch[0].data() + pad, slot.ch[1].data() + pad, slot.ch[2].data() + pad};
    int16_t* h1[3] = {slot.h1[0].data() + pad, slot.h1[1].data() + pad, slot.h1[2].data() + pad};
    int16_t* h2[3] = {slot.h2[0].data() + pad, slot.h2[1].data() + pad, slot.h2[2].data() + pad};
    unpack_row(pixels, width_, ch, h1, h2);
    ++rows_in_;
    const sogp_row zeros{zero_.data(), zero_.data(), zero_.data()};
    while (rows_out_ < 2 && rows_out_ < rows_in_) emit(rows_out_++, zeros);
    if (rows_in_ >= 5) compute_row(emit);
}

void sogp_stage::compute_row(const sogp_row_sink& emit) {
    const int r = rows_in_ - 3;  // centre of the five rows held
    const std::size_t w = width_;
    if (w >= 5) {
        const row_slot* s[5];
        for (int k = 0; k < 5; ++k) s[k] = &ring_[(r - 2 + k) % 5];
        gradient_inputs g[3];
        for (int c = 0; c < 3; ++c) {
            const int16_t* rows[5];
            for (int k = 0; k < 5; ++k) rows[k] = s[k]->ch[c].data() + pad;
            vertical_weightings(rows, w, v1_[c].data() + pad, v2_[c].data() + pad);
            g[c] = {v1_[c].data() + pad,      v2_[c].data() + pad,      s[1]->h1[c].data() + pad,
                    s[3]->h1[c].data() + pad, s[0]->h2[c].data() + pad, s[4]->h2[c].data() + pad};
        }
        if (sogp_always_fits(p_.gradient_shift)) {
            gradient_products_narrow(g, w, p_.gradient_shift, xx_.data(), yy_.data(), xy_.data());
        } else {
            gradient_products_wide(g, w, p_.gradient_shift, xx_.data(), yy_.data(), xy_.data(),
                                   overflow_[value_kind::gradient], overflow_[value_kind::sogp]);
        }
    }
    emit(rows_out_++, sogp_row{xx_.data(), yy_.data(), xy_.data()});
}

void sogp_stage::end_frame(const sogp_row_sink& emit) {
    const sogp_row zeros{zero_.data(), zero_.data(), zero_.data()};
    while (rows_out_ < rows_in_) emit(rows_out_++, zeros);
    rows_in_ = rows_out_ = 0;
}

// ---------------------------------------------------------------- CM

cm_stage::cm_stage(std::size_t width, const params& p) : width_(width), p_(p) {
    p_.validate();
    for (auto& slot : ring_)
        for (auto& plane : slot) plane.assign(width, 0);
    for (int plane = 0; plane < 3; ++plane) {
        c0_[plane].assign(width, 0);
        c1_[plane].assign(width, 0);
        c2_[plane].assign(width, 0);
    }
    for (auto& s : sum_) s.assign(width, 0);
    out_.assign(width, 0);
}

void cm_stage::push_row(const sogp_row& values, std::size_t n, const cm_row_sink& emit) {
    check_row_length("CM stage", n, width_);
    auto& slot = ring_[rows_in_ % 5];
    std::copy(values.xx, values.xx + n, slot[0].begin());
    std::copy(values.yy, values.yy + n, slot[1].begin());
    std::copy(values.xy, values.xy + n, slot[2].begin());
    for (int p = 0; p < 3; ++p) rows_[rows_in_ % 5][p] = slot[p].data();
    take_row(emit);
}

void cm_stage::push_row_in_place(const sogp_row& values, std::size_t n, const cm_row_sink& emit) {
    check_row_length("CM stage", n, width_);
    const int32_t* planes[3] = {values.xx, values.yy, values.xy};
    for (int p = 0; p < 3; ++p) rows_[rows_in_ % 5][p] = planes[p];
    take_row(emit);
}

void cm_stage::take_row(const cm_row_sink& emit) {
    ++rows_in_;
    if (rows_out_ < 2) {
        std::fill(out_.begin(), out_.end(), 0u);
        while (rows_out_ < 2 && rows_out_ < rows_in_) emit(rows_out_++, out_.data());
    }
    if (rows_in_ >= 5) compute_row(emit);
}

void cm_stage::compute_row(const cm_row_sink& emit) {
    const int r = rows_in_ - 3;
    const std::size_t w = width_;
    // out_'s two border columns each side are never written (zero); the narrow CMs
    // write every other column, cm_wide only the corners' candidates.
    if (w >= 5) {
        window_planes planes;
        for (int plane = 0; plane < 3; ++plane) {
            const int32_t* rows[5];
            for (int k = 0; k < 5; ++k) rows[k] = rows_[(r - 2 + k) % 5][plane];
            window_columns(rows, w, c0_[plane].data(), c1_[plane].data(), c2_[plane].data());
            planes.c0[plane] = c0_[plane].data();
            planes.c1[plane] = c1_[plane].data();
            planes.c2[plane] = c2_[plane].data();
        }
        const int32_t thr = int32_t(std::min<int64_t>(p_.threshold, std::numeric_limits<int32_t>::max()));
        int32_t small[3], big[3];
        window_sums_and_cm(planes, w, p_.window_shift, p_.k_shift, thr, sum_[0].data(), sum_[1].data(), sum_[2].data(),
                           out_.data(), small, big);
        int32_t maxabs = 0;
        for (int plane = 0; plane < 3; ++plane) {
            const value_kind kind = plane < 2 ? value_kind::window_ab : value_kind::window_c;
            const int32_t lo = rule_min(width_of(kind)), hi = rule_max(width_of(kind));
            if (small[plane] < lo || big[plane] > hi) overflow_[kind] += count_outside(sum_[plane].data(), w, lo, hi);
            const int32_t neg = small[plane] == std::numeric_limits<int32_t>::min()
                                    ? std::numeric_limits<int32_t>::max()
                                    : -small[plane];
            maxabs = std::max({maxabs, big[plane], neg});
        }
        // CM when |A|, |B|, |C| < 2^14, as always with the paper's settings: every term
        // then fits 32 bits (A*B < 2^28, (A+B)^2 < 2^30), which the pass above assumed.
        if (maxabs >= (1 << 14)) {
            std::fill(out_.begin(), out_.end(), 0u);
            overflow_[value_kind::cm] +=
                cm_wide(sum_[0].data(), sum_[1].data(), sum_[2].data(), out_.data(), w, p_.k_shift, p_.threshold);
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
    rows_.assign(window_, nullptr);
    columns_.assign(width, 0);
}

void nms_stage::push_row(const uint32_t* values, std::size_t n, const corner_sink& emit) {
    check_row_length("NMS stage", n, width_);
    std::copy(values, values + n, ring_[rows_in_ % window_].begin());
    take_row(ring_[rows_in_ % window_].data(), emit);
}

void nms_stage::push_row_in_place(const uint32_t* values, std::size_t n, const corner_sink& emit) {
    check_row_length("NMS stage", n, width_);
    take_row(values, emit);
}

void nms_stage::take_row(const uint32_t* values, const corner_sink& emit) {
    rows_[rows_in_ % window_] = values;
    ++rows_in_;
    if (rows_in_ < window_) return;
    const int r = rows_in_ - 1 - half_;
    const int w = static_cast<int>(width_);
    if (w < window_) return;
    const uint32_t* rows[64];
    for (int k = 0; k < window_; ++k) rows[k] = rows_[(r - half_ + k) % window_];
    const uint32_t* centre = rows[half_];
    const std::size_t n = nonzero_columns(centre, half_, w - half_, columns_.data());
    for (std::size_t i = 0; i < n; ++i) {
        const int x = columns_[i];
        const uint32_t v = centre[x];
        // Raster order: rows above and the left part of the centre row come before
        // the centre and must be strictly smaller; the rest may be equal. The eight
        // neighbours first: they reject most candidates, which lie on a CM's slopes.
        const uint32_t *up = rows[half_ - 1] + x, *down = rows[half_ + 1] + x;
        if (!(v > up[-1] && v > up[0] && v > up[1] && v > centre[x - 1] && v >= centre[x + 1] && v >= down[-1] &&
              v >= down[0] && v >= down[1]))
            continue;
        if (is_window_max(rows, x, v)) emit(corner{r, x, v});
    }
}

bool nms_stage::is_window_max(const uint32_t* const* rows, int x, uint32_t v) const {
    for (int k = 0; k < window_; ++k) {
        const uint32_t* row = rows[k] + x - half_;
        if (k < half_) {
            for (int j = 0; j < window_; ++j)
                if (row[j] >= v) return false;
        } else if (k == half_) {
            for (int j = 0; j < half_; ++j)
                if (row[j] >= v) return false;
            for (int j = half_ + 1; j < window_; ++j)
                if (row[j] > v) return false;
        } else {
            for (int j = 0; j < window_; ++j)
                if (row[j] > v) return false;
        }
    }
    return true;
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
    const sogp_row_sink on_sogp = [&](int row, const sogp_row& v) {
        if (keep_planes)
            for (std::size_t x = 0; x < w; ++x) out.sogp_plane[std::size_t(row) * w + x] = v.at(x);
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
