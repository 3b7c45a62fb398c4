#include "host_memory.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace hvp::app {

void heap_in_huge_pages() {
    constexpr std::size_t pad = std::size_t(64) << 20, huge = std::size_t(2) << 20;
    mallopt(M_MMAP_THRESHOLD, int(pad));  // large buffers from the heap, reused when freed
    mallopt(M_TOP_PAD, int(pad));         // the heap grows 64 MB at a time
    mallopt(M_TRIM_THRESHOLD, int(2 * pad));
    mallopt(M_ARENA_MAX, 1);  // the PNG writer's thread allocates from the same heap
    const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
    void* volatile grow = std::malloc(std::size_t(1) << 20);  // volatile: kept by the optimiser
    std::free(grow);
    const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const std::uintptr_t start = (before + huge - 1) / huge * huge, end = after / huge * huge;
#ifdef MADV_HUGEPAGE
    if (end > start) madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
#endif
}

}  // namespace hvp::app
