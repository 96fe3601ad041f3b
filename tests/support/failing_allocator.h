// A global operator new that fails its Nth allocation, for the out-of-memory tests.
//
// Include it in exactly one file of a test executable: it replaces the
// global operator new and delete of the whole process (liblinea.so and the
// libraries it uses take them from there, as from any host).
#pragma once

#include <cstdlib>
#include <new>

namespace linea::test {

// Set fail_at to N > 0 to make the N-th allocation counted in `allocations`
// throw std::bad_alloc; 0 means every allocation succeeds.
inline long fail_at = 0;
inline long allocations = 0;

inline void* failing_allocate(std::size_t size) {
  if (fail_at > 0 && ++allocations == fail_at) throw std::bad_alloc();
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}

}  // namespace linea::test

void* operator new(std::size_t size) { return linea::test::failing_allocate(size); }
void* operator new[](std::size_t size) { return linea::test::failing_allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return linea::test::failing_allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

// LeakSanitizer's switches, present only in sanitizer builds (make sanitize).
extern "C" void __lsan_disable() __attribute__((weak));
extern "C" void __lsan_enable() __attribute__((weak));

namespace linea::test {

// OpenSubdiv's TopologyRefiner (its factory and refinement) leaks what it had
// allocated when a later allocation fails: that is OpenSubdiv's, not
// Linea's, so calls that refine or evaluate limit surfaces keep
// LeakSanitizer quiet while this lives (`on` false: a no-op).
struct LeaksIgnored {
  explicit LeaksIgnored(bool on = true) : on_(on && __lsan_disable != nullptr) {
    if (on_) __lsan_disable();
  }
  ~LeaksIgnored() {
    if (on_) __lsan_enable();
  }
  LeaksIgnored(const LeaksIgnored&) = delete;
  LeaksIgnored& operator=(const LeaksIgnored&) = delete;
  bool on_;
};

}  // namespace linea::test
