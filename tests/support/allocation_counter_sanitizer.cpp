// The allocation counter of allocation_counter.h for sanitizer builds (STRATAGEM_FUZZ=ON,
// scripts/test.sh --sanitize):
// AddressSanitizer owns malloc, so instead of interposing it this counts through the sanitizer's
// allocation hook, which sees every malloc, calloc, realloc and operator new.
#if __has_include(<sanitizer/allocator_interface.h>)
#include <sanitizer/allocator_interface.h>
#else  // GCC 12 ships no such header; its libasan has the function all the same
#include <cstddef>
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
#endif

#include <atomic>

#include "allocation_counter.h"

namespace {

std::atomic<std::size_t> g_allocations{0};

void countAllocation(const volatile void*, std::size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}

void ignoreFree(const volatile void*) {}

const int g_installed = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);

}  // namespace

namespace stratagem::testing {

std::size_t allocationCount() {
  (void)g_installed;
  return g_allocations.load(std::memory_order_relaxed);
}

}  // namespace stratagem::testing
