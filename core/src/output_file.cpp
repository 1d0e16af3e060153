// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "accelcal/error.h"

namespace accelcal {

struct OutputFile::Deflater {
    z_stream stream{};
    std::vector<unsigned char> out = std::vector<unsigned char>(1 << 18);
};

namespace {
std::string systemReason() {
    return std::strerror(errno);
}

constexpr char kPartialMark[] = ".partial-";

// The temporary files being written, for removePartialFilesNow() in a signal handler:
// fixed slots (no allocation), a slot's path readable once its state is kReady.
constexpr std::size_t kSlots = 256, kPathBytes = 4096;
enum : int { kFree = 0, kFilling = 1, kReady = 2 };
std::array<std::atomic<int>, kSlots> slotState{};
char slotPath[kSlots][kPathBytes];

int registerPartial(const std::string& path) {
    if (path.size() >= kPathBytes) return -1;
    for (std::size_t i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (slotState[i].compare_exchange_strong(expected, kFilling)) {
            std::memcpy(slotPath[i], path.c_str(), path.size() + 1);
            slotState[i].store(kReady);
            return static_cast<int>(i);
        }
    }
    return -1;  // more than kSlots files at once: the next run's cleanup removes it
}

void unregisterPartial(int slot) {
    if (slot >= 0) slotState[static_cast<std::size_t>(slot)].store(kFree);
}

unsigned readUmask() {
    // /proc says it without changing it; umask() must set it to read it.
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("Umask:", 0) == 0)
            return static_cast<unsigned>(std::stoul(line.substr(6), nullptr, 8));
    const mode_t mask = ::umask(022);
    ::umask(mask);
    return mask;
}
}  // namespace

void removePartialFilesNow() noexcept {
    for (std::size_t i = 0; i < kSlots; ++i)
        if (slotState[i].load() == kReady) ::unlink(slotPath[i]);
}

unsigned newFileMode() {
    static const unsigned mode = 0666u & ~readUmask();
    return mode;
}

bool isPartialFileName(const std::string& name) {
    const std::size_t mark = name.rfind(kPartialMark);
    if (mark == std::string::npos || mark == 0) return false;
    const std::string suffix = name.substr(mark + sizeof kPartialMark - 1);
    if (suffix.size() != 6) return false;
    for (const char c : suffix)
        if (!std::isalnum(static_cast<unsigned char>(c))) return false;
    return true;
}

bool OutputFile::wantsGzip(std::string_view path) {
    return path.size() > 3 && path.substr(path.size() - 3) == ".gz";
}

OutputFile::OutputFile(std::string path, bool gzip) : path_(std::move(path)) {
    std::string pattern = path_ + kPartialMark + "XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    fd_ = ::mkstemp(name.data());
    if (fd_ < 0)
        throw Error(path_, "", "cannot create the file: " + systemReason(),
                    "check that the folder exists and is writable");
    tempPath_ = name.data();
    partialSlot_ = registerPartial(tempPath_);
    if (gzip) {
        deflater_ = std::make_unique<Deflater>();
        // Level 1: gzip output at disk speed; windowBits 15 + 16 writes a gzip header.
        if (deflateInit2(&deflater_->stream, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) !=
            Z_OK) {
            ::close(fd_);
            fd_ = -1;
            ::unlink(tempPath_.c_str());
            unregisterPartial(partialSlot_);
            partialSlot_ = -1;
            tempPath_.clear();
            throw Error(path_, "", "cannot start gzip compression");
        }
    }
}

OutputFile::~OutputFile() {
    if (deflater_) deflateEnd(&deflater_->stream);
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !tempPath_.empty()) ::unlink(tempPath_.c_str());
    unregisterPartial(partialSlot_);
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
    if (::fchmod(fd_, newFileMode()) != 0)
        throw Error(path_, "", "cannot set the file's permissions: " + systemReason());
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
