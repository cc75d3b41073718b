#include "solve/cholmod_huge_pages.hpp"

#include <cholmod.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace myofem::solve {

namespace {

// CHOLMOD's blocks from 2 MB (its factors, its copies of a matrix while it
// orders) are advised to transparent huge pages before their first touch: a
// page fault costs 10-50 us on this VM, and most of the setup's time was
// faults. The 4,515-DOF ccx bar at rtol 0.3: 23,412 -> 18,948 page faults,
// CPU 0.96 -> 0.88 s (medians of 9 alternating runs); a 30,051-DOF box:
// 211k -> 109k faults, solve.setup 2.0 -> 1.7-2.0 s. The blocks stay
// malloc's, so free and mixed use are unchanged; the advice is only a hint.
constexpr std::size_t huge_pages_from_bytes = std::size_t{1} << 21;

void advise_huge_pages(void* block, std::size_t size) {
  if (!block || size < huge_pages_from_bytes) return;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(block) + page - 1) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(block) + size) & ~(page - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

extern "C" void* malloc_advising_huge_pages(std::size_t size) {
  void* block = std::malloc(size);
  advise_huge_pages(block, size);
  return block;
}
extern "C" void* calloc_advising_huge_pages(std::size_t count, std::size_t size) {
  void* block = std::calloc(count, size);
  advise_huge_pages(block, count * size);
  return block;
}
extern "C" void* realloc_advising_huge_pages(void* block, std::size_t size) {
  void* moved = std::realloc(block, size);
  advise_huge_pages(moved, size);
  return moved;
}

}  // namespace

void use_huge_pages_for_large_blocks() {
  static const bool done = [] {
    SuiteSparse_config.malloc_func = malloc_advising_huge_pages;
    SuiteSparse_config.calloc_func = calloc_advising_huge_pages;
    SuiteSparse_config.realloc_func = realloc_advising_huge_pages;
    return true;
  }();
  (void)done;
}

}  // namespace myofem::solve
