#include "bench/alloc_counter.h"

#include <cstdlib>
#include <new>

// Every block carries its size in a header, so operator delete knows what it frees even
// when the caller does not use sized delete. The header keeps malloc's alignment.

namespace {

thread_local kinema::bench::AllocStats* active = nullptr;
constexpr std::size_t kHeader = alignof(std::max_align_t);

void* allocate(std::size_t size) noexcept
{
    auto* base = static_cast<unsigned char*>(std::malloc(size + kHeader));
    if (!base) return nullptr;
    *reinterpret_cast<std::size_t*>(base) = size;
    if (active) {
        ++active->allocations;
        active->allocated += size;
    }
    return base + kHeader;
}

void release(void* p) noexcept
{
    if (!p) return;
    auto* base = static_cast<unsigned char*>(p) - kHeader;
    if (active) active->freed += *reinterpret_cast<std::size_t*>(base);
    std::free(base);
}

void* allocateOrThrow(std::size_t size)
{
    void* p = allocate(size);
    if (!p) throw std::bad_alloc();
    return p;
}

}  // namespace

namespace kinema::bench {

AllocCounter::AllocCounter(AllocStats& into) : previous_(active) { active = &into; }
AllocCounter::~AllocCounter() { active = previous_; }

}  // namespace kinema::bench

void* operator new(std::size_t size) { return allocateOrThrow(size); }
void* operator new[](std::size_t size) { return allocateOrThrow(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
