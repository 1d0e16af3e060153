// SPDX-License-Identifier: GPL-3.0-or-later
#include "byte_source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "accelcal/error.h"

namespace accelcal::text {

ByteSource::ByteSource(const std::string& path) : path_(path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw Error(path, "", errno == ENOENT ? "no such file" : std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw Error(path, "", "this is a folder, not a recording");
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0)
        throw Error(path, "", std::string("cannot open the file: ") + std::strerror(errno),
                    errno == EACCES ? "check that you may read it" : "");
    fileSize_ = static_cast<std::uint64_t>(st.st_size);
    ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
    unsigned char magic[2] = {0, 0};
    const ssize_t n = ::pread(fd_, magic, 2, 0);
    if (n == 2 && magic[0] == 0x1f && magic[1] == 0x8b) {
        const int dupFd = ::dup(fd_);
        gz_ = gzdopen(dupFd, "rb");
        if (!gz_) {
            ::close(dupFd);
            throw Error(path, "", "cannot start reading the gzip data");
        }
        gzbuffer(static_cast<gzFile>(gz_), 1 << 20);
    }
}

ByteSource::~ByteSource() {
    if (gz_) gzclose(static_cast<gzFile>(gz_));
    if (fd_ >= 0) ::close(fd_);
}

std::size_t ByteSource::read(char* buffer, std::size_t capacity) {
    if (gz_) {
        gzFile gz = static_cast<gzFile>(gz_);
        const int n = gzread(gz, buffer, static_cast<unsigned>(capacity));
        if (n < 0) {
            int code = 0;
            const char* msg = gzerror(gz, &code);
            throw Error(path_, "", std::string("the gzip data is damaged: ") + (msg ? msg : "?"));
        }
        if (n == 0) {  // zlib ends a cut stream as if it were whole, but remembers why
            int code = 0;
            gzerror(gz, &code);
            cutShort_ = code == Z_BUF_ERROR;
        }
        const z_off_t offset = gzoffset(gz);
        if (offset > 0) consumed_ = static_cast<std::uint64_t>(offset);
        if (n == 0) consumed_ = fileSize_;
        return static_cast<std::size_t>(n);
    }
    for (;;) {
        const ssize_t n = ::read(fd_, buffer, capacity);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error(path_, "", std::string("reading failed: ") + std::strerror(errno));
        }
        consumed_ += static_cast<std::uint64_t>(n);
        return static_cast<std::size_t>(n);
    }
}

double ByteSource::fractionRead() const {
    return fileSize_
               ? std::min(1.0, static_cast<double>(consumed_) / static_cast<double>(fileSize_))
               : 1.0;
}

bool isGzip(const std::string& path) {
    return ByteSource(path).isGzip();
}

std::string peekBytes(const std::string& path, std::size_t count) {
    ByteSource source(path);
    std::string bytes(count, '\0');
    std::size_t got = 0;
    while (got < count) {
        const std::size_t n = source.read(bytes.data() + got, count - got);
        if (n == 0) break;
        got += n;
    }
    bytes.resize(got);
    return bytes;
}

}  // namespace accelcal::text
