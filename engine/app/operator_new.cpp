// The command's operator new: the standard one (malloc, the new handler, std::bad_alloc), which
// also records the size of a request that fails, for the one out-of-memory line that app/main.cpp
// prints (core/activity.hpp). Its own translation unit, so that no caller sees the pair inlined.
// Not in sanitizer builds, which bring their own.
#include <cstdlib>
#include <new>

#include "core/activity.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RSPH_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define RSPH_SANITIZED 1
#endif
#endif

#ifndef RSPH_SANITIZED
void* operator new(std::size_t n) {
    for (;;) {
        if (void* p = std::malloc(n ? n : 1)) return p;
        const std::new_handler handler = std::get_new_handler();
        if (!handler) {
            rsph::activity::note_failed_request(n);
            throw std::bad_alloc();
        }
        handler();
    }
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif
