// The bit-exact colour Harris core against OpenCV's float grey pipeline on one
// 640x480 frame, one core. Prints the ratio core / OpenCV at the end (target <= 1).
//
//   build/bin/bench_core [--benchmark_repetitions=5 ...]
#include "bench_args.h"
#include "harris/pipeline.h"
#include "imaging/memory_sources.h"
#include "imaging/png_writer.h"
#include "imaging/rgb555.h"
#include "imaging/scene.h"

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <map>
#include <string>

namespace {

const cv::Mat& frame_bgr() {
    static const cv::Mat m = imaging::make_scene(640, 480).bgr;
    return m;
}

void harris_core_colour(benchmark::State& state) {
    const harris::image555 img = imaging::to_rgb555(frame_bgr());
    const harris::params p;
    for (auto _ : state) {
        auto r = harris::detect_corners(img, p);
        benchmark::DoNotOptimize(r.found);
    }
    state.SetItemsProcessed(state.iterations() * 640 * 480);
}
BENCHMARK(harris_core_colour)->Unit(benchmark::kMillisecond);

// cornerHarris(blockSize 5, ksize 5, BORDER_REFLECT_101) plus a 7x7 dilate-based NMS.
void opencv_harris_grey(benchmark::State& state) {
    cv::setNumThreads(1);
    cv::Mat grey, f;
    cv::cvtColor(frame_bgr(), grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(f, CV_32F);
    cv::Mat response, dilated, peaks;
    const cv::Mat kernel = cv::Mat::ones(7, 7, CV_8U);
    for (auto _ : state) {
        cv::cornerHarris(f, response, 5, 5, 1.0 / 16, cv::BORDER_REFLECT_101);
        cv::dilate(response, dilated, kernel);
        cv::compare(response, dilated, peaks, cv::CMP_GE);
        benchmark::DoNotOptimize(peaks.data);
    }
    state.SetItemsProcessed(state.iterations() * 640 * 480);
}
BENCHMARK(opencv_harris_grey)->Unit(benchmark::kMillisecond);

// The PNG of one 640x480 RGB555 frame as the DVI encoder saves it (stored blocks,
// the checksums over its 922 KB), into a reused buffer: no file I/O.
void png_encode_rgb555_frame(benchmark::State& state) {
    const harris::image555 img = imaging::to_rgb555(frame_bgr());
    std::vector<uint8_t> png;
    for (auto _ : state) {
        imaging::encode_png_stored(img, png);
        benchmark::DoNotOptimize(png.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(png.size()));
}
BENCHMARK(png_encode_rgb555_frame)->Unit(benchmark::kMicrosecond);

// The built-in input's two sources as harris-vp makes them at start-up (--left/--right
// scene:left, scene:right, the default): each renders its view of the textured scene.
void scene_sources(benchmark::State& state) {
    for (auto _ : state) {
        auto left = hvp::make_scene_source(hvp::stereo_view::left);
        auto right = hvp::make_scene_source(hvp::stereo_view::right);
        benchmark::DoNotOptimize(left.get());
        benchmark::DoNotOptimize(right.get());
    }
}
BENCHMARK(scene_sources)->Unit(benchmark::kMillisecond);

// Console output as usual, plus the ratio of the two means once both have run.
class ratio_reporter : public benchmark::ConsoleReporter {
public:
    ratio_reporter() : ConsoleReporter(hvp::bench::console_options()) {}
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const auto& r : runs)
            if (r.run_type == Run::RT_Iteration || r.aggregate_name == "mean")
                time_[r.run_name.function_name] = r.GetAdjustedRealTime();
    }
    void Finalize() override {
        ConsoleReporter::Finalize();
        const auto a = time_.find("harris_core_colour"), b = time_.find("opencv_harris_grey");
        if (a != time_.end() && b != time_.end())
            std::printf("ratio harris_core_colour / opencv_harris_grey = %.3f (target <= 1.0)\n",
                        a->second / b->second);
    }

private:
    std::map<std::string, double> time_;
};

}  // namespace

int main(int argc, char** argv) {
    hvp::bench::colour_only_on_a_terminal(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    ratio_reporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
