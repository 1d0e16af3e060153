// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "accelcal/error.h"

namespace accelcal {

struct OutputFile::Deflater {
    z_stream stream{};
    std::vector<unsigned char> out = std::vector<unsigned char>(1 << 18);
};

namespace {
std::string systemReason() { return std::strerror(errno); }
}  // namespace

bool OutputFile::wantsGzip(std::string_view path) {
    return path.size() > 3 && path.substr(path.size() - 3) == ".gz";
}

OutputFile::OutputFile(std::string path, bool gzip) : path_(std::move(path)) {
    std::string pattern = path_ + ".partial-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    fd_ = ::mkstemp(name.data());
    if (fd_ < 0)
        throw Error(path_, "", "cannot create the file: " + systemReason(),
                    "check that the folder exists and is writable");
    tempPath_ = name.data();
    ::fchmod(fd_, 0644);
    if (gzip) {
        deflater_ = std::make_unique<Deflater>();
        // Level 1: gzip output at disk speed; windowBits 15 + 16 writes a gzip header.
        if (deflateInit2(&deflater_->stream, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
            Z_OK) {
            ::close(fd_);
            ::unlink(tempPath_.c_str());
            throw Error(path_, "", "cannot start gzip compression");
        }
    }
}

OutputFile::~OutputFile() {
    if (deflater_) deflateEnd(&deflater_->stream);
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !tempPath_.empty()) ::unlink(tempPath_.c_str());
}

void OutputFile::writeRaw(const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd_, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error(path_, "", "writing failed: " + systemReason(),
                        "nothing was written; free some space or choose another folder");
        }
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

void OutputFile::write(std::string_view bytes) {
    if (committed_) throw Error(path_, "", "write after commit");
    if (!deflater_) {
        writeRaw(bytes.data(), bytes.size());
        return;
    }
    z_stream& z = deflater_->stream;
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = static_cast<uInt>(bytes.size());
    while (z.avail_in > 0) {
        z.next_out = deflater_->out.data();
        z.avail_out = static_cast<uInt>(deflater_->out.size());
        deflate(&z, Z_NO_FLUSH);
        writeRaw(reinterpret_cast<const char*>(deflater_->out.data()),
                 deflater_->out.size() - z.avail_out);
    }
}

void OutputFile::commit() {
    if (committed_) return;
    if (deflater_) {
        z_stream& z = deflater_->stream;
        z.avail_in = 0;
        int rc;
        do {
            z.next_out = deflater_->out.data();
            z.avail_out = static_cast<uInt>(deflater_->out.size());
            rc = deflate(&z, Z_FINISH);
            writeRaw(reinterpret_cast<const char*>(deflater_->out.data()),
                     deflater_->out.size() - z.avail_out);
        } while (rc == Z_OK);
        if (rc != Z_STREAM_END) throw Error(path_, "", "gzip compression failed");
    }
    if (::fsync(fd_) != 0 && errno != EINVAL)
        throw Error(path_, "", "writing failed: " + systemReason());
    if (::close(fd_) != 0) {
        fd_ = -1;
        throw Error(path_, "", "writing failed: " + systemReason());
    }
    fd_ = -1;
    if (std::rename(tempPath_.c_str(), path_.c_str()) != 0)
        throw Error(path_, "", "cannot rename the finished file into place: " + systemReason());
    committed_ = true;
}

void writeFileAtomically(const std::string& path, std::string_view text) {
    OutputFile out(path, OutputFile::wantsGzip(path));
    out.write(text);
    out.commit();
}

}  // namespace accelcal
