// tuneAllocator: glibc malloc settings and transparent huge pages for the main heap.
//
// Why: on a virtual machine every fresh 4 KB page costs a fault and a zeroing, 10-13 µs here.
// A 1080p render touches ~80 MB at start-up (GL context, frame buffers, the CPU grid canvas),
// about 20 000 such faults. Backed by 2 MB pages the same memory takes a few dozen, and a
// 1080p PNG still goes from ~0.44 s to ~0.28 s, process start to exit (README, Benchmarks).
#include "app/allocator.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace ambient::app {
namespace {

constexpr size_t kMiB = size_t{1} << 20;
constexpr size_t kHugePage = 2 * kMiB;
constexpr size_t kHeapReserve = 512 * kMiB;  // address space only: pages exist once touched

// the first line of a small kernel file, empty if it cannot be read
std::string firstLine(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

// huge pages help only where the kernel gives them to advised memory ("[always]" or
// "[madvise]"), and the reserve is address space only where overcommit is not strict (mode 2
// would charge all 512 MB against the commit limit)
bool hugePagesWorthReserving() {
  const std::string thp = firstLine("/sys/kernel/mm/transparent_hugepage/enabled");
  const bool advisable = thp.find("[always]") != std::string::npos ||
                         thp.find("[madvise]") != std::string::npos;
  return advisable && firstLine("/proc/sys/vm/overcommit_memory") != "2";
}

}  // namespace

void tuneAllocator() {
  // 8 MB frame buffers are allocated and freed every frame on several threads; keep them in the
  // heap instead of fresh mmaps, whose page faults and zeroing cost ~15 % of a 1080p render
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);

  if (!hugePagesWorthReserving()) return;

  // grow the main heap once by the reserve (and keep it: the trim threshold is as large),
  // then ask for huge pages over that range. Later growth would be a separate mapping
  // without the advice; a render of the main thread stays well inside the reserve.
  mallopt(M_TOP_PAD, static_cast<int>(kHeapReserve));
  const auto before = reinterpret_cast<uintptr_t>(sbrk(0));
  void* volatile probe = malloc(64 * kMiB);  // volatile: the pair must not be optimized away
  free(probe);
  const auto after = reinterpret_cast<uintptr_t>(sbrk(0));
  mallopt(M_TOP_PAD, 128 << 10);  // back to glibc's default padding for later growth
  const uintptr_t first = (before + kHugePage - 1) & ~(kHugePage - 1);
  if (after > first + kHugePage)  // the heap grew (sbrk can fail, then malloc used mmap)
    madvise(reinterpret_cast<void*>(first), after - first, MADV_HUGEPAGE);
}

}  // namespace ambient::app
