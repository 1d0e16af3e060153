// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/memory_budget.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace accelcal {
namespace {

constexpr std::uint64_t kUnknown = std::numeric_limits<std::uint64_t>::max();

// A "Key:   123 kB" line of a /proc file, in bytes.
std::uint64_t procKiloBytes(const char* file, const std::string& key) {
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(key + ":", 0) == 0) {
            std::istringstream value(line.substr(key.size() + 1));
            std::uint64_t kb = 0;
            if (value >> kb) return kb * 1024;
        }
    return kUnknown;
}

std::uint64_t fileNumber(const std::string& path) {
    std::ifstream in(path);
    std::uint64_t n = 0;
    return (in >> n) ? n : kUnknown;  // "max" reads as no number: no limit
}

// A "key value" line of a cgroup's memory.stat.
std::uint64_t statValue(const std::string& file, const std::string& key) {
    std::ifstream in(file);
    std::string name;
    std::uint64_t value = 0;
    while (in >> name >> value)
        if (name == key) return value;
    return 0;
}

// The group's limit minus its usage; the usage counts the page cache, of which the
// inactive part is given back on demand, so that part counts as room.
std::uint64_t room(const std::string& dir, const char* limitFile, const char* usageFile,
                   const char* inactiveKey) {
    const std::uint64_t limit = fileNumber(dir + "/" + limitFile),
                        usage = fileNumber(dir + "/" + usageFile);
    if (limit == kUnknown || usage == kUnknown) return kUnknown;
    const std::uint64_t inactive = std::min(usage, statValue(dir + "/memory.stat", inactiveKey));
    return limit > usage - inactive ? limit - (usage - inactive) : 0;
}

// What the process's cgroup still allows: v2 ("0::/path", memory.max) or v1
// ("N:memory:/path", memory.limit_in_bytes). Inside a container the group's own folder
// is often the mount's root, so that is tried too.
std::uint64_t cgroupRoom() {
    std::ifstream in("/proc/self/cgroup");
    std::uint64_t best = kUnknown;
    for (std::string line; std::getline(in, line);) {
        const std::size_t colon = line.find(':'), second = line.find(':', colon + 1);
        if (colon == std::string::npos || second == std::string::npos) continue;
        const std::string controllers = line.substr(colon + 1, second - colon - 1),
                          group = line.substr(second + 1);
        if (line.rfind("0::", 0) == 0) {
            for (const std::string& dir : {"/sys/fs/cgroup" + group, std::string("/sys/fs/cgroup")})
                best = std::min(best, room(dir, "memory.max", "memory.current", "inactive_file"));
        } else if (controllers == "memory") {
            for (const std::string& dir :
                 {"/sys/fs/cgroup/memory" + group, std::string("/sys/fs/cgroup/memory")})
                best = std::min(best, room(dir, "memory.limit_in_bytes", "memory.usage_in_bytes",
                                           "total_inactive_file"));
        }
    }
    return best;
}

std::uint64_t addressSpaceRoom() {
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return kUnknown;
    const std::uint64_t used = procKiloBytes("/proc/self/status", "VmSize");
    if (used == kUnknown) return kUnknown;
    return limit.rlim_cur > used ? limit.rlim_cur - used : 0;
}

}  // namespace

std::uint64_t availableMemoryBytes() {
    return std::min(
        {procKiloBytes("/proc/meminfo", "MemAvailable"), cgroupRoom(), addressSpaceRoom()});
}

std::string formatBytes(std::uint64_t bytes) {
    char text[32];
    if (bytes >= (1ull << 30))
        std::snprintf(text, sizeof text, "%.1f GB", bytes / double(1ull << 30));
    else
        std::snprintf(text, sizeof text, "%.0f MB", bytes / double(1ull << 20));
    return text;
}

}  // namespace accelcal
