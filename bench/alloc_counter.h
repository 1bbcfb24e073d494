#pragma once
// Heap accounting for the benchmarks. alloc_counter.cpp replaces the global operator
// new/delete for the whole binary; they count only on a thread where an AllocCounter is
// alive, so the benchmark library and the set-up outside the measured region are not
// counted. Aligned new/delete (over-aligned types) are not replaced and not counted:
// nothing in model/ uses them.
#include <cstddef>

namespace kinema::bench {

struct AllocStats {
    std::size_t allocations = 0;
    std::size_t allocated = 0;  // bytes requested from operator new
    std::size_t freed = 0;      // bytes given back to operator delete

    // What is still alive of what was allocated meanwhile (negative if more was freed).
    double retained() const { return static_cast<double>(allocated) - static_cast<double>(freed); }
};

// Adds to `into` what is allocated and freed during its lifetime, on this thread. An inner
// counter hides the outer one until it ends.
class AllocCounter {
public:
    explicit AllocCounter(AllocStats& into);
    ~AllocCounter();
    AllocCounter(const AllocCounter&) = delete;
    AllocCounter& operator=(const AllocCounter&) = delete;

private:
    AllocStats* previous_;
};

}  // namespace kinema::bench
