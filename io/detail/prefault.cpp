#include "io/detail/prefault.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace kinema::detail {

void prefaultForWriting(void* data, std::size_t bytes)
{
#if defined(__linux__)
    if (data == nullptr || bytes < kPrefaultMinBytes) return;
    // Only whole pages inside the block: the pages at its ends may hold other blocks,
    // which populating would not harm but which are not ours to advise.
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
    if (end <= begin) return;
    void* first = reinterpret_cast<void*>(begin);
#if defined(MADV_HUGEPAGE)
    // Only where a whole 2 MiB page fits: elsewhere the advice would do nothing but split
    // the mapping.
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    const auto hugeBegin = (begin + kHuge - 1) / kHuge * kHuge;
    const auto hugeEnd = end / kHuge * kHuge;
    if (hugeEnd > hugeBegin) (void)::madvise(reinterpret_cast<void*>(hugeBegin), hugeEnd - hugeBegin, MADV_HUGEPAGE);
#endif
#if !defined(MADV_POPULATE_WRITE)
    constexpr int MADV_POPULATE_WRITE = 23;  // Linux 5.14; older kernels refuse it (EINVAL)
#endif
    (void)::madvise(first, end - begin, MADV_POPULATE_WRITE);
#else
    (void)data;
    (void)bytes;
#endif
}

}  // namespace kinema::detail
