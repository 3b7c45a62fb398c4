// Compressed PNGs of the displayed frames, with libdeflate.
//
// The stored PNGs of png_writer.h cost 922 KB a 640x480 frame. Measured on the
// frames harris-vp shows (docs/platform.md, "harris-vp's outputs"), libdeflate at
// level 1 with no row filter gives the smallest files for the time; zlib at level 1
// took 1.4 to 2 times as long for larger files, and the Sub and Up filters made the
// RGB files larger at level 1. Encoding runs off the simulation's thread
// (frame_writer.h), on the second core.
//
// A frame of at most 256 distinct colours (the grey opencv-doc pictures have 32
// greys and the red of the corner marks) is written as an 8-bit palette PNG: one
// byte a pixel instead of three, so a third of the deflate input. Its colours are
// found and its rows of indices built in one pass (a table from pixel value to
// index, ~5.5 instructions a pixel), which gives up at the 257th colour; such a
// frame (the built-in scene has ~330) is written as 8-bit RGB, byte for byte as
// before palettes existed. The palette is in order of first appearance (raster
// order), widened as the RGB path widens. Per picture (callgrind, bench_png): the
// opencv-doc frame 26.8 -> 12.5 M instructions and 142 -> 87 KB; the scene's RGB
// PNG 43.1 -> 43.9 M, the pass giving up at row 300, and 312 KB as before.
// Either way any viewer shows exactly the widened RGB555 pixels.
//
// A picture the encoder has just encoded (the same size and pixels as one of the last
// two, e.g. a static scene's left and right at every frame) is not encoded again: its
// PNG bytes are reused, which costs a comparison of the pixels (~50 us for 640x480)
// instead of the compression (~2 to 5 ms).
#pragma once

#include "harris/pipeline.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct libdeflate_compressor;

namespace imaging {

// One encoder per thread (libdeflate's compressor holds state); reuses its buffers.
class png_deflate_encoder {
public:
    explicit png_deflate_encoder(int level = 1);  // libdeflate's levels 0..12
    ~png_deflate_encoder();
    png_deflate_encoder(const png_deflate_encoder&) = delete;
    png_deflate_encoder& operator=(const png_deflate_encoder&) = delete;

    // The PNG (8-bit palette for at most 256 colours, else 8-bit RGB) of an RGB555
    // frame widened as to_bgr widens it (c5 << 3 | c5 >> 2; the unused top bit of a
    // pixel ignored), into out. Throws image_error for an empty or inconsistent frame.
    void encode(const harris::image555& frame, std::vector<uint8_t>& out);
    // Encodes and writes to path; throws image_error naming the path when it cannot
    // be written.
    void write(const std::string& path, const harris::image555& frame);

private:
    // A byte buffer whose growth leaves the new bytes as they are: no zero-filling,
    // so pages nobody writes (the end of the compression bound) are never touched
    // (a fresh page costs a fault, several microseconds on a virtualised host).
    struct bytes {
        std::unique_ptr<uint8_t[]> data;
        std::size_t size = 0, capacity = 0;
        void resize(std::size_t n);  // what it held is lost when it grows
    };
    // The PNG of frame, kept with the last two pictures': encoded anew, or reused.
    const bytes& png_of(const harris::image555& frame);
    void compress(const harris::image555& frame, bytes& out);
    // The rows of palette indices into raw_ and the palette into palette_ and colours_,
    // in one pass; false (raw_ then unusable) as soon as a 257th colour appears.
    bool palette_rows(const harris::image555& frame);
    void rgb_rows(const harris::image555& frame);  // the rows of 8-bit RGB into raw_

    libdeflate_compressor* compressor_;
    bytes raw_;  // the rows as PNG filters them (filter byte, then pixels)
    // Per 16-bit pixel value 0x100 | its colour's palette index once seen in this frame,
    // else 0; all 0 between frames' passes.
    std::unique_ptr<uint16_t[]> slot_;
    uint16_t palette_[256];  // the frame's colours in order of first appearance
    unsigned colours_ = 0;
    struct encoded {
        harris::image555 frame;
        bytes png;
    } recent_[2];          // the last two pictures and their PNGs
    unsigned oldest_ = 0;  // the entry the next new picture replaces
};

}  // namespace imaging
