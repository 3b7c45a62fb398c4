// The PNG of one displayed 640x480 frame as harris-vp's writer thread encodes it
// (imaging::png_deflate_encoder, libdeflate level 1), into a reused buffer: no file
// I/O. Two kinds of frame, each a camera picture in RGB555 with its corners marked
// (a red square each, as the display shows them):
//   opencv_doc  left01/right01.jpg of opencv-doc, grey: 33 colours, a palette PNG
//   scene       the built-in textured scene: ~330 colours, an RGB PNG
// Each case cycles through three distinct frames, so the encoder's reuse of its last
// two pictures never applies: every iteration is an encoding.
//
//   build/bin/bench_png [--benchmark_repetitions=5 ...]
//   build/bin/bench_png --pictures=N CASE   encodes N pictures of CASE and exits: for
//       instruction counts, `valgrind --tool=callgrind` of N=11 minus N=1, over 10
#include "bench_args.h"
#include "harris/pipeline.h"
#include "imaging/corners_io.h"
#include "imaging/png_deflate.h"
#include "imaging/rgb555.h"
#include "imaging/scene.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

const char* const opencv_doc = "/usr/share/doc/opencv-doc/examples/data/";

// A camera picture as the display shows it: RGB555, its corners marked.
harris::image555 displayed(const cv::Mat& bgr) {
    const harris::image555 camera = imaging::to_rgb555(bgr);
    cv::Mat shown = imaging::to_bgr(camera);
    imaging::mark_corners(shown, harris::detect_corners(camera, harris::params{}).corners);
    return imaging::to_rgb555(shown);
}

// Left, right, and left again with its first pixel changed to a colour it has (not a
// new colour; the reuse check's comparison stops at once, as it does for distinct
// pictures).
std::array<harris::image555, 3> three_frames(const cv::Mat& left, const cv::Mat& right) {
    std::array<harris::image555, 3> f = {displayed(left), displayed(right), {}};
    f[2] = f[0];
    for (auto p : f[2].pixels)
        if (p != f[2].pixels[0]) {
            f[2].pixels[0] = p;
            break;
        }
    return f;
}

const std::array<harris::image555, 3>& frames(const std::string& which) {
    static const auto doc = three_frames(imaging::load_picture(std::string(opencv_doc) + "left01.jpg"),
                                         imaging::load_picture(std::string(opencv_doc) + "right01.jpg"));
    static const auto scene = [] {
        const auto s = imaging::make_textured_stereo_scene(640, 480);
        return three_frames(s.left.bgr, s.right.bgr);
    }();
    return which == "opencv_doc" ? doc : scene;
}

void png_of_displayed_frame(benchmark::State& state, const std::string& which) {
    const auto& f = frames(which);
    imaging::png_deflate_encoder enc;
    std::vector<uint8_t> png;
    std::size_t i = 0, bytes = 0;
    for (auto _ : state) {
        enc.encode(f[i], png);
        bytes += png.size();
        i = (i + 1) % f.size();
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["png_bytes"] = double(bytes) / double(state.iterations());
}
BENCHMARK_CAPTURE(png_of_displayed_frame, opencv_doc, std::string("opencv_doc"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(png_of_displayed_frame, scene, std::string("scene"))->Unit(benchmark::kMillisecond);

// --pictures=N CASE: N encodings and nothing else, for callgrind.
int encode_pictures(long n, const std::string& which) {
    if (n < 1 || (which != "opencv_doc" && which != "scene")) {
        std::fprintf(stderr, "bench_png: --pictures=N needs N >= 1 and a case, opencv_doc or scene\n");
        return 2;
    }
    const auto& f = frames(which);
    imaging::png_deflate_encoder enc;
    std::vector<uint8_t> png;
    std::size_t bytes = 0;
    for (long i = 0; i < n; ++i) {
        enc.encode(f[std::size_t(i) % f.size()], png);
        bytes += png.size();
    }
    std::printf("%s: %ld pictures, %zu PNG bytes a picture\n", which.c_str(), n, bytes / std::size_t(n));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 2 && std::strncmp(argv[1], "--pictures=", 11) == 0)
        return encode_pictures(std::strtol(argv[1] + 11, nullptr, 10), argc >= 3 ? argv[2] : "");
    hvp::bench::colour_only_on_a_terminal(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
