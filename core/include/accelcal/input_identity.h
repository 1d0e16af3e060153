// SPDX-License-Identifier: GPL-3.0-or-later
// Which recording a result belongs to: its path, size, modification time and a hash of
// its first and last blocks. A batch trusts an earlier result only when all four still
// match (a modification time alone is kept by cp -p over another recording), and names
// its outputs after a hash of the path, so two recordings with one file name never
// share a result (docs/coefficients.md, "Output names").
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace accelcal {

struct InputIdentity {
    std::string path;  // absolute, symlinks resolved
    std::uint64_t sizeBytes = 0;
    std::int64_t modifiedNs = 0;  // since the file system's epoch, as stat gives it
    std::string headTailHash;     // 16 hex digits: FNV-1a 64 of the first and last 64 KiB

    bool operator==(const InputIdentity& other) const = default;
};

/// Throws Error naming the file when it cannot be read.
InputIdentity identifyInput(const std::string& path);

/// The absolute path with symlinks resolved (as far as they exist).
std::string canonicalInputPath(const std::string& path);

/// 8 hex digits of the canonical path: the part of an output name that tells two
/// recordings with one file name apart; the same on every run over that path.
std::string pathTag(const std::string& path);

nlohmann::ordered_json identityToJson(const InputIdentity& identity);
/// False when j is not an identity (an older result, another program's JSON).
bool identityFromJson(const nlohmann::ordered_json& j, InputIdentity& identity);

}  // namespace accelcal
