// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/output_file.h"

#include <fcntl.h>
#include <libdeflate.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <future>
#include <vector>

#include "accelcal/error.h"

namespace accelcal {

// gzip output as members of kMemberBytes of text each, each compressed whole by
// libdeflate (several times zlib's speed) on a thread of its own while the caller goes on
// writing. Members one after another are one gzip file (RFC 1952, 2.2): gzip, zlib's
// gzread (our readers), Python, pandas and R read on through them.
struct OutputFile::Deflater {
    static constexpr std::size_t kMemberBytes = 4 << 20;  // costs < 0.1 % of the ratio
    libdeflate_compressor* compressor = nullptr;
    std::string pending;              // text not compressed yet
    std::future<std::string> member;  // the member being compressed
    bool started = false;             // a member was compressed (an empty file gets one too)

    Deflater() {
        // Level 1, as zlib's level 1 was: gzip output at disk speed.
        compressor = libdeflate_alloc_compressor(1);
    }
    ~Deflater() {
        if (member.valid()) member.wait();  // it uses the compressor
        libdeflate_free_compressor(compressor);
    }
    // Starts compressing text as the next member (after handing back the last one).
    void start(std::string text) {
        started = true;
        member = std::async(std::launch::async, [this, text = std::move(text)] {
            std::string out(libdeflate_gzip_compress_bound(compressor, text.size()), '\0');
            out.resize(libdeflate_gzip_compress(compressor, text.data(), text.size(), out.data(),
                                                out.size()));  // never 0: the bound is room
            return out;
        });
    }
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
        if (!deflater_->compressor) {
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
    deflater_.reset();  // waits for a member being compressed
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

void OutputFile::overwriteStart(std::string_view bytes) {
    if (committed_ || deflater_)
        throw Error(path_, "", "a header rewritten after commit or in gzip");
    for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t n =
            ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(done));
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error(path_, "", "writing failed: " + systemReason(),
                        "nothing was written; free some space or choose another folder");
        }
        done += static_cast<std::size_t>(n);
    }
}

void OutputFile::write(std::string_view bytes) {
    if (committed_) throw Error(path_, "", "write after commit");
    if (!deflater_) {
        writeRaw(bytes.data(), bytes.size());
        return;
    }
    Deflater& d = *deflater_;
    d.pending.append(bytes);
    while (d.pending.size() >= Deflater::kMemberBytes) {
        std::string text = d.pending.substr(0, Deflater::kMemberBytes);
        d.pending.erase(0, Deflater::kMemberBytes);
        writeMember();
        d.start(std::move(text));
    }
}

void OutputFile::writeMember() {
    if (!deflater_->member.valid()) return;
    const std::string member = deflater_->member.get();
    writeRaw(member.data(), member.size());
}

void OutputFile::commit() {
    if (committed_) return;
    if (deflater_) {
        Deflater& d = *deflater_;
        writeMember();
        if (!d.pending.empty() || !d.started) d.start(std::move(d.pending));
        writeMember();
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
