// RGB555 pixels from 16-bit words as a device reads them from a buffer (a camera's BR, a
// DDR2 frame-buffer row): bit 15 is not a colour bit and is cleared.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace hvp {

// `swapped`: each word's bytes come most significant first (else little-endian, the host's
// order). The source and the pixels never overlap (restrict): the loops run in vector registers.
inline void rgb555_from_words(const uint8_t* __restrict src, uint16_t* __restrict px, std::size_t n, bool swapped) {
    if (!swapped) {
        for (std::size_t x = 0; x < n; ++x) {
            uint16_t v;
            std::memcpy(&v, src + 2 * x, 2);
            px[x] = v & 0x7FFF;
        }
    } else {
        for (std::size_t x = 0; x < n; ++x) {
            uint16_t v;
            std::memcpy(&v, src + 2 * x, 2);
            px[x] = uint16_t(__builtin_bswap16(v)) & 0x7FFF;
        }
    }
}

}  // namespace hvp
