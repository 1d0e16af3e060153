// SPDX-License-Identifier: GPL-3.0-or-later
// Large buffers in 2 MB pages where the system allows it (THP "madvise"): a week at
// 100 Hz is then a few hundred page faults instead of a quarter of a million, which on a
// virtual machine is most of the time spent loading.
#pragma once

#include <sys/mman.h>

#include <cstdint>
#include <vector>

namespace accelcal {

/// Advises the whole 2 MB pages of v's capacity (call after reserving).
template <typename T>
void adviseHugePages(const std::vector<T>& v) {
    constexpr std::uintptr_t kHuge = 2 << 20;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t end = (begin + v.capacity() * sizeof(T)) & ~(kHuge - 1);
    if (end > first) ::madvise(reinterpret_cast<void*>(first), end - first, MADV_HUGEPAGE);
}

}  // namespace accelcal
