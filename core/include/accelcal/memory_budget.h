// SPDX-License-Identifier: GPL-3.0-or-later
// How much memory this process may still take before the system refuses it or kills
// it, so that the desktop application can refuse a recording too large to hold, with
// a message, instead of being ended by the kernel halfway through reading it.
#pragma once

#include <cstdint>
#include <string>

namespace accelcal {

/// The smallest of: the memory the kernel calls available (/proc/meminfo), what the
/// process's cgroup still allows (memory.max), and what its address-space limit
/// (RLIMIT_AS) leaves. UINT64_MAX when none of them can be read.
std::uint64_t availableMemoryBytes();

/// "3.6 GB", "850 MB": for messages.
std::string formatBytes(std::uint64_t bytes);

}  // namespace accelcal
