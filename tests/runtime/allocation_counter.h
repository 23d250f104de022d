#pragma once
// Counts calls of the global operator new (Drake LimitMalloc style) for the runtime's
// "never allocates" tests. Include it in exactly ONE translation unit of a test program: it
// defines the replacement global operator new / delete of that program. Count with
//   g_news = 0; g_counting = true; ...code under test...; g_counting = false;
// then g_news is the number of allocations in between.
#include <atomic>
#include <cstdlib>
#include <new>

namespace ftc_test {
inline std::atomic<long> g_news{0};
inline std::atomic<bool> g_counting{false};
}  // namespace ftc_test

// GCC 12 at -O1 (the FTC_SANITIZE build) warns -Wmismatched-new-delete on the frees below:
// it pairs them with the operator new they replace, not with the malloc that this operator
// new returns. A false positive: every pointer these deletes receive came from std::malloc.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  if (ftc_test::g_counting.load()) ftc_test::g_news.fetch_add(1);
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) std::abort();
  return p;
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
