// The DDR2 row fields' packing, one 640-pixel row at a time, with each codec the
// machine has (portable, and AVX2 where the processor has it). Nanoseconds per row.
//
//   build/bin/bench_layout [--benchmark_repetitions=5 ...]
#include "bench_args.h"
#include "row_layout.h"

#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

namespace {

using namespace hvp::layout;

constexpr uint32_t width = 640;

struct row {
    std::vector<uint16_t> px = std::vector<uint16_t>(width);
    std::vector<int32_t> xx = std::vector<int32_t>(width), yy = xx, xy = xx;
    std::vector<uint8_t> raw = std::vector<uint8_t>(packed_bytes(width, raw_bits));
    std::vector<uint8_t> sogp = std::vector<uint8_t>(packed_bytes(width, sogp_bits));
    row() {
        std::mt19937 rng(1);
        for (uint32_t i = 0; i < width; ++i) {
            px[i] = uint16_t(rng() & 0x7FFF);
            xx[i] = int32_t(rng() % 16384);
            yy[i] = int32_t(rng() % 16384);
            xy[i] = int32_t(rng() % 32768) - 16384;
        }
        pack_raw(px.data(), width, raw.data());
        pack_sogp(xx.data(), yy.data(), xy.data(), width, sogp.data());
    }
};

void register_codec(const std::string& name, const codec& k) {
    benchmark::RegisterBenchmark(("pack_raw/" + name).c_str(), [&k](benchmark::State& s) {
        row r;
        for (auto _ : s) {
            k.pack_raw(r.px.data(), width, r.raw.data());
            benchmark::ClobberMemory();
        }
    });
    benchmark::RegisterBenchmark(("unpack_raw/" + name).c_str(), [&k](benchmark::State& s) {
        row r;
        for (auto _ : s) {
            k.unpack_raw(r.raw.data(), width, r.px.data());
            benchmark::ClobberMemory();
        }
    });
    benchmark::RegisterBenchmark(("pack_sogp/" + name).c_str(), [&k](benchmark::State& s) {
        row r;
        for (auto _ : s) {
            benchmark::DoNotOptimize(k.pack_sogp(r.xx.data(), r.yy.data(), r.xy.data(), width, r.sogp.data()));
            benchmark::ClobberMemory();
        }
    });
    benchmark::RegisterBenchmark(("unpack_sogp/" + name).c_str(), [&k](benchmark::State& s) {
        row r;
        for (auto _ : s) {
            k.unpack_sogp(r.sogp.data(), width, r.xx.data(), r.yy.data(), r.xy.data());
            benchmark::ClobberMemory();
        }
    });
}

}  // namespace

int main(int argc, char** argv) {
    hvp::bench::colour_only_on_a_terminal(argc, argv);
    register_codec("portable", portable_codec());
    if (avx2_codec()) register_codec("avx2", *avx2_codec());
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
