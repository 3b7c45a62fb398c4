// The bit width the hardware gives each intermediate value (paper, section IV),
// and a counter of values that do not fit. With 5-bit inputs and the paper's
// masks and shifts nothing can overflow; with other shifts a value may, and the
// library then counts it (never wraps it) so the caller can report it.
#pragma once

#include <cstdint>
#include <string>

namespace harris {

enum class value_kind { gradient, sogp, window_ab, window_c, cm, count_ };

struct width_rule {
    const char* name;
    int bits;
    bool is_signed;
};

// gradient Gx/Gy: 7 signed; SOGPxx/yy/xy: 15 signed; A and B after the shift: 16
// unsigned; C after the shift: 16 signed; CM: 33 signed.
constexpr width_rule width_of(value_kind k) {
    switch (k) {
    case value_kind::gradient: return {"gradient", 7, true};
    case value_kind::sogp: return {"SOGP", 15, true};
    case value_kind::window_ab: return {"A/B", 16, false};
    case value_kind::window_c: return {"C", 16, true};
    case value_kind::cm: return {"CM", 33, true};
    default: return {"?", 64, true};
    }
}

constexpr bool fits(int64_t v, width_rule w) {
    if (w.is_signed) {
        const int64_t hi = (int64_t{1} << (w.bits - 1)) - 1;
        return v >= -hi - 1 && v <= hi;
    }
    return v >= 0 && v < (int64_t{1} << w.bits);
}

struct overflow_counts {
    uint64_t count[static_cast<int>(value_kind::count_)] = {};

    uint64_t& operator[](value_kind k) { return count[static_cast<int>(k)]; }
    uint64_t operator[](value_kind k) const { return count[static_cast<int>(k)]; }
    uint64_t total() const {
        uint64_t t = 0;
        for (auto c : count) t += c;
        return t;
    }
    overflow_counts& operator+=(const overflow_counts& o) {
        for (int i = 0; i < static_cast<int>(value_kind::count_); ++i) count[i] += o.count[i];
        return *this;
    }
    // "" when nothing overflowed, else e.g. "gradient: 12 values exceed 7 signed bits".
    std::string describe() const;
};

}  // namespace harris
