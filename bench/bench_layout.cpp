// The DDR2 row fields' packing, one 640-pixel row at a time, with each codec the
// machine has (portable, and AVX2 where the processor has it). Nanoseconds per row.
//
// frame_fields/sets:N: a stereo frame's field traffic in the host's memory, as the board's
// models make it, with N image sets in turn (1: the sequential firmware, 2: the pipelined
// one, which captures into one set while it processes the other). Per image and row, 8 KB
// apart as in DDR2: the capture packs the raw field; SOGP unpacks it and packs its field;
// CM unpacks that and packs its own; NMS unpacks the CM field. The same work either way,
// so sets:2 minus sets:1 is what this host's caches charge a frame for the second set
// (docs/benchmarks.md, "What is left of the pipelined mode's extra cost").
//
//   build/bin/bench_layout [--benchmark_repetitions=5 ...]
#include "bench_args.h"
#include "row_layout.h"

#include <benchmark/benchmark.h>

#include <sys/mman.h>

#include <cstdlib>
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

// Image sets of the board's layout in memory like the DDR2 store's (one mapping, huge pages
// where the host has them), each row's fields where the board puts them.
class image_sets {
public:
    static constexpr uint32_t rows = 480, images = 2, row_stride = ddr2_row_bytes;
    static constexpr std::size_t set_bytes = std::size_t(images) * rows * row_stride;
    explicit image_sets(unsigned n) : n_(n) {
        void* p = mmap(nullptr, n * set_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) std::abort();
#ifdef MADV_HUGEPAGE
        madvise(p, n * set_bytes, MADV_HUGEPAGE);
#endif
        base_ = static_cast<uint8_t*>(p);
    }
    ~image_sets() { munmap(base_, n_ * set_bytes); }
    image_sets(const image_sets&) = delete;
    image_sets& operator=(const image_sets&) = delete;
    uint8_t* row(unsigned set, uint32_t image, uint32_t r) const {
        return base_ + set * set_bytes + (std::size_t(image) * rows + r) * row_stride;
    }
    unsigned count() const { return n_; }

private:
    unsigned n_;
    uint8_t* base_;
};

void frame_fields(benchmark::State& s, const codec& k, unsigned sets) {
    const row_layout l = layout_for(width);
    image_sets mem(sets);
    row r;
    std::vector<uint32_t> cm(width);
    for (uint32_t x = 0; x < width; ++x) cm[x] = uint32_t(r.xx[x]) * 7919u;
    uint64_t frame = 0;
    auto one_frame = [&] {
        const unsigned set = unsigned(frame++ % mem.count());
        for (uint32_t image = 0; image < image_sets::images; ++image) {
            for (uint32_t y = 0; y < image_sets::rows; ++y)  // the capture
                k.pack_raw(r.px.data(), width, mem.row(set, image, y) + l.raw_offset);
            for (uint32_t y = 0; y < image_sets::rows; ++y) {  // SOGP
                uint8_t* row = mem.row(set, image, y);
                k.unpack_raw(row + l.raw_offset, width, r.px.data());
                k.pack_sogp(r.xx.data(), r.yy.data(), r.xy.data(), width, row + l.sogp_offset);
            }
            for (uint32_t y = 0; y < image_sets::rows; ++y) {  // CM
                uint8_t* row = mem.row(set, image, y);
                k.unpack_sogp(row + l.sogp_offset, width, r.xx.data(), r.yy.data(), r.xy.data());
                pack_cm(cm.data(), width, row + l.cm_offset);
            }
            for (uint32_t y = 0; y < image_sets::rows; ++y)  // NMS
                unpack_cm(mem.row(set, image, y) + l.cm_offset, width, cm.data());
        }
        benchmark::ClobberMemory();
    };
    for (unsigned k2 = 0; k2 < 2 * sets; ++k2) one_frame();  // every set touched (page faults) before timing
    for (auto _ : s) one_frame();
}

}  // namespace

int main(int argc, char** argv) {
    hvp::bench::colour_only_on_a_terminal(argc, argv);
    register_codec("portable", portable_codec());
    if (avx2_codec()) register_codec("avx2", *avx2_codec());
    // The codec the board uses on this machine (AVX2 where the processor has it).
    const codec& board = avx2_codec() ? *avx2_codec() : portable_codec();
    for (unsigned sets : {1u, 2u})
        benchmark::RegisterBenchmark(("frame_fields/sets:" + std::to_string(sets)).c_str(), [&board, sets](
                                                                                                benchmark::State& s) {
            frame_fields(s, board, sets);
        })->Unit(benchmark::kMicrosecond);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
