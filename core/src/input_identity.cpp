// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/input_identity.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "accelcal/error.h"

namespace accelcal {
namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
constexpr std::size_t kBlockBytes = 64 * 1024;

std::uint64_t fnv1a(const char* data, std::size_t size, std::uint64_t h = kFnvOffset) {
    for (std::size_t i = 0; i < size; ++i) {
        h ^= static_cast<unsigned char>(data[i]);
        h *= kFnvPrime;
    }
    return h;
}

std::string hex(std::uint64_t v, int digits) {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%0*llx", digits, static_cast<unsigned long long>(v));
    return buf;
}

}  // namespace

std::string canonicalInputPath(const std::string& path) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    if (ec) return path;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, ec);
    return (ec ? absolute.lexically_normal() : canonical).string();
}

std::string pathTag(const std::string& path) {
    const std::string canonical = canonicalInputPath(path);
    return hex(fnv1a(canonical.data(), canonical.size()) >> 32, 8);
}

InputIdentity identifyInput(const std::string& path) {
    InputIdentity id;
    id.path = canonicalInputPath(path);
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw Error(path, "", errno == ENOENT ? "no such file" : std::strerror(errno));
    if (!S_ISREG(st.st_mode)) throw Error(path, "", "cannot be read: it is not a file");
    id.sizeBytes = static_cast<std::uint64_t>(st.st_size);
    id.modifiedNs = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "", "cannot be read");
    std::vector<char> block(kBlockBytes);
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    std::uint64_t h = fnv1a(block.data(), static_cast<std::size_t>(in.gcount()));
    if (id.sizeBytes > kBlockBytes) {
        const std::uint64_t tail = std::min<std::uint64_t>(kBlockBytes, id.sizeBytes - kBlockBytes);
        in.clear();
        in.seekg(static_cast<std::streamoff>(id.sizeBytes - tail));
        in.read(block.data(), static_cast<std::streamsize>(tail));
        h = fnv1a(block.data(), static_cast<std::size_t>(in.gcount()), h);
    }
    if (in.bad()) throw Error(path, "", "cannot be read");
    id.headTailHash = hex(h, 16);
    return id;
}

nlohmann::ordered_json identityToJson(const InputIdentity& id) {
    return {{"path", id.path},
            {"size_bytes", id.sizeBytes},
            {"modified_ns", id.modifiedNs},
            {"head_tail_hash", id.headTailHash}};
}

bool identityFromJson(const nlohmann::ordered_json& j, InputIdentity& id) {
    try {
        if (!j.is_object()) return false;
        id.path = j.at("path").get<std::string>();
        id.sizeBytes = j.at("size_bytes").get<std::uint64_t>();
        id.modifiedNs = j.at("modified_ns").get<std::int64_t>();
        id.headTailHash = j.at("head_tail_hash").get<std::string>();
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace accelcal
