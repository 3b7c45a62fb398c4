// How harris-vp asks the host for memory.
//
// A frame moves some 20 MB through buffers the process has not touched before (pictures,
// rows, PNG output), and on a virtualised host each first touch of a 4 KB page is a page
// fault costing several microseconds: measured here, faults were about half of a 1-frame
// run's time. So the heap is grown in one large step and given to the kernel's transparent
// huge pages, which map 2 MB a fault. (The DDR2 model's store does the same for its
// mapping, models/memory/ddr2.h.) Only advice: where the host has no transparent huge
// pages, or under a sanitizer's allocator, nothing changes.
#pragma once

namespace hvp::app {

// Runs by itself before any library's initialiser (host_memory.cpp), before threads exist. Makes the C library's
// allocator keep allocations below 64 MB on one heap (no fresh mmap per large buffer, no return of freed memory to the
// kernel below 128 MB) and advises huge pages for the first 64 MB of it.
void heap_in_huge_pages();

}  // namespace hvp::app
