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

namespace {
// Before the shared libraries' own initialisers: SystemC's allocates and clears 3 MB at load
// time (its temporary heap), 768 fresh pages otherwise. The executable's .preinit_array is the
// one hook the dynamic loader runs before them (after relocation, so the C library works).
void preinit(int, char**, char**) { heap_in_huge_pages(); }
__attribute__((section(".preinit_array"), used)) void (*const run_preinit)(int, char**, char**) = preinit;
}  // namespace

}  // namespace hvp::app
