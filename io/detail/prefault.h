#pragma once
// Asks the kernel to back a freshly allocated block with memory before it is written.
//
// Writing a new block faults it in one 4 KiB page at a time, and on the VM that runs
// Kinema's benchmarks a fault costs about 20 µs: importing the 187 MB bench fixture
// writes 1.2 GB of keys, 300,000 pages (docs/PERFORMANCE.md "Import, third pass").
// Linux's MADV_POPULATE_WRITE (5.14) faults the whole range in one call, and
// MADV_HUGEPAGE lets the kernel use 2 MiB pages where the range holds whole ones. Neither
// changes what the block holds, so a call is only a hint: where the kernel or the system
// lacks them, nothing happens.
#include <cstddef>

namespace kinema::detail {

// For blocks of at least `kPrefaultMinBytes`; smaller ones are left to the first write.
inline constexpr std::size_t kPrefaultMinBytes = std::size_t(256) << 10;

void prefaultForWriting(void* data, std::size_t bytes);

}  // namespace kinema::detail
