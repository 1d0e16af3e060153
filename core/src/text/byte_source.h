// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a file's bytes, plain or gzip-compressed (detected by its magic bytes), in
// large blocks, opened read-only: inputs are never modified.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace accelcal::text {

class ByteSource {
public:
    /// Throws Error naming path when it cannot be opened (missing, a folder, no permission).
    explicit ByteSource(const std::string& path);
    ~ByteSource();
    ByteSource(const ByteSource&) = delete;
    ByteSource& operator=(const ByteSource&) = delete;

    /// Reads up to capacity bytes into buffer; 0 at the end. Throws Error on damaged input.
    std::size_t read(char* buffer, std::size_t capacity);
    /// Fraction of the file consumed (compressed bytes for gzip).
    double fractionRead() const;
    bool isGzip() const { return gz_ != nullptr; }
    /// The gzip data ended before their end mark (a cut download): read() then
    /// returned what was there and 0, and the reader should say so.
    bool cutShort() const { return cutShort_; }
    static constexpr const char* kCutShortNote =
        "The gzip data end early: the file was cut short, and the samples before the cut were "
        "read.";
    std::uint64_t fileSize() const { return fileSize_; }
    /// A read buffer's size: most, or less when the whole (plain) file is smaller, so
    /// that small files do not pay for megabytes of buffer.
    std::size_t bufferSize(std::size_t most) const {
        return gz_ || fileSize_ + 1 >= most ? most : static_cast<std::size_t>(fileSize_ + 1);
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    int fd_ = -1;
    void* gz_ = nullptr;  // gzFile
    std::uint64_t fileSize_ = 0;
    std::uint64_t consumed_ = 0;
    bool cutShort_ = false;
};

/// True when the file starts with gzip's magic bytes.
bool isGzip(const std::string& path);

/// The first bytes of a file (decompressed when gzip), for format detection.
std::string peekBytes(const std::string& path, std::size_t count);

}  // namespace accelcal::text
