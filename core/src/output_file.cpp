// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/output_file.h"

#include <fcntl.h>
#include <libdeflate.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "accelcal/error.h"
#include "run_in_pieces.h"

namespace accelcal {

// gzip output as members of kMemberBytes of text each, each compressed whole by
// libdeflate (several times zlib's speed). Members one after another are one gzip file
// (RFC 1952, 2.2): gzip, zlib's gzread (our readers), Python, pandas and R read on
// through them. The members are cut at fixed places in the text, so the bytes written do
// not depend on how the caller handed the text over (the number of threads).
struct OutputFile::Deflater {
    static constexpr std::size_t kMemberBytes = 4 << 20;  // costs < 0.1 % of the ratio
    std::vector<libdeflate_compressor*> compressors;      // one per member compressed at once
    std::string pending;                                  // text not compressed yet
    std::size_t used = 0;                                 // of pending, compressed already
    bool started = false;  // a member was written (an empty file gets one too)

    explicit Deflater(int threads) {
        // Level 1, as zlib's level 1 was: gzip output at disk speed.
        for (int k = 0; k < std::clamp(threads, 1, 8); ++k)
            if (libdeflate_compressor* c = libdeflate_alloc_compressor(1)) compressors.push_back(c);
    }
    ~Deflater() {
        for (libdeflate_compressor* c : compressors)
            libdeflate_free_compressor(c);
    }
    std::string member(std::string_view text, std::size_t k = 0) {
        libdeflate_compressor* c = compressors[k];
        std::string out(libdeflate_gzip_compress_bound(c, text.size()), '\0');
        out.resize(libdeflate_gzip_compress(c, text.data(), text.size(), out.data(),
                                            out.size()));  // never 0: the bound is room
        return out;
    }
};

// Writing behind the caller: a thread of its own takes the handed-over texts in order,
// compresses them (gzip) and writes them, while the caller formats the next. The
// written texts come back as spares, so their memory is touched once.
struct OutputFile::Behind {
    static constexpr std::size_t kQueued = 3;  // texts waiting at most (a few MB each)
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<std::string> queue;    // handed over, not written yet
    std::vector<std::string> spares;  // written, cleared, their capacity kept
    std::exception_ptr error;         // the first write that failed; nothing after it
    bool closing = false;             // no more texts: write the queue and stop
    bool abandoned = false;           // the file is removed: drop the queue
    std::thread thread;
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
// Files between being named and being created; none begun once the run stops at once.
std::atomic<int> filesBeingCreated{0};
std::atomic<bool> creationClosed{false};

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

// NAME.partial-XXXXXX with six random letters or digits (isPartialFileName's pattern).
std::string partialName(const std::string& path) {
    static constexpr char kLetters[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    thread_local std::mt19937_64 random{std::random_device{}()};
    std::string name = path + kPartialMark;
    for (int k = 0; k < 6; ++k)
        name += kLetters[random() % (sizeof kLetters - 1)];
    return name;
}

// Counts a file being created for removePartialFilesNow(), or refuses once it ran.
struct FileCreation {
    explicit FileCreation(const std::string& path) {
        filesBeingCreated.fetch_add(1);
        if (creationClosed.load()) {
            filesBeingCreated.fetch_sub(1);
            throw Error(path, "", "not created: the run is stopping");
        }
    }
    ~FileCreation() { filesBeingCreated.fetch_sub(1); }
    FileCreation(const FileCreation&) = delete;
    FileCreation& operator=(const FileCreation&) = delete;
};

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
    // A file another thread is creating now is in the table once it exists: wait for it
    // (briefly: the creator may be the very thread this signal interrupted).
    creationClosed.store(true);
    constexpr timespec kMillisecond{0, 1000000};
    for (int waitedMs = 0; filesBeingCreated.load() > 0 && waitedMs < 50; ++waitedMs)
        ::nanosleep(&kMillisecond, nullptr);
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

OutputFile::OutputFile(std::string path, bool gzip, int gzipThreads) : path_(std::move(path)) {
    // Named in the table before the file exists: a second signal at any moment finds
    // every file there is (one made first and then named there could be left behind).
    const FileCreation creation(path_);
    for (int attempt = 1; fd_ < 0; ++attempt) {
        tempPath_ = partialName(path_);
        partialSlot_ = registerPartial(tempPath_);
        fd_ = ::open(tempPath_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd_ >= 0) break;
        const int reason = errno;
        unregisterPartial(partialSlot_);
        partialSlot_ = -1;
        tempPath_.clear();
        if (reason != EEXIST || attempt == 100)
            throw Error(path_, "", "cannot create the file: " + std::string(std::strerror(reason)),
                        "check that the folder exists and is writable");
    }
    if (gzip) {
        deflater_ = std::make_unique<Deflater>(gzipThreads);
        if (deflater_->compressors.empty()) {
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
    stopBehind(/*abandon=*/!committed_);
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
        written_ += static_cast<std::uint64_t>(n);
    }
    startWriteback();
}

// The kernel starts writing dirty pages to disk only once they are a tenth of memory
// (vm.dirty_background_ratio): a 3.5 GB export would be formatted with the disk idle and
// then wait for all of it in commit()'s fsync. Asking for each finished stretch to be
// written now (without waiting) lets the disk work while the next is formatted: a .cwa
// week exported to CSV in 0.9x the time, before the other changes of that commit. Only a
// hint; commit() still syncs.
void OutputFile::startWriteback() {
    constexpr std::uint64_t kStretchBytes = 32 << 20;
    if (written_ - writebackFrom_ < kStretchBytes) return;
    ::sync_file_range(fd_, static_cast<off_t>(writebackFrom_),
                      static_cast<off_t>(written_ - writebackFrom_), SYNC_FILE_RANGE_WRITE);
    writebackFrom_ = written_;
}

void OutputFile::overwriteStart(std::string_view bytes) {
    if (committed_ || deflater_ || behind_)
        throw Error(path_, "", "a header rewritten after commit, in gzip or behind");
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
    if (!deflater_ && !behind_) return writeRaw(bytes.data(), bytes.size());
    std::string text = takeBuffer();
    text.assign(bytes);
    enqueue(std::move(text));
}

void OutputFile::handOver(std::string&& text) {
    if (committed_) throw Error(path_, "", "write after commit");
    enqueue(std::move(text));
}

std::string OutputFile::takeBuffer() {
    std::string spare;
    if (behind_) {
        std::lock_guard lock(behind_->mutex);
        if (!behind_->spares.empty()) {
            spare = std::move(behind_->spares.back());
            behind_->spares.pop_back();
        }
    }
    return spare;
}

void OutputFile::enqueue(std::string&& text) {
    if (!behind_) {
        behind_ = std::make_unique<Behind>();
        behind_->thread = std::thread(&OutputFile::writeBehind, this);
    }
    Behind& b = *behind_;
    {
        std::unique_lock lock(b.mutex);
        b.changed.wait(lock, [&] { return b.error || b.queue.size() < Behind::kQueued; });
        if (b.error) std::rethrow_exception(b.error);
        b.queue.push_back(std::move(text));
    }
    b.changed.notify_all();
}

// The thread behind the caller: every text in order, until closing.
void OutputFile::writeBehind() {
    Behind& b = *behind_;
    for (;;) {
        std::string text;
        {
            std::unique_lock lock(b.mutex);
            b.changed.wait(lock, [&] { return b.closing || !b.queue.empty(); });
            if (b.queue.empty() || b.abandoned) return;
            text = std::move(b.queue.front());
            b.queue.pop_front();
        }
        b.changed.notify_all();
        try {
            put(text);
        } catch (...) {
            std::lock_guard lock(b.mutex);
            b.error = std::current_exception();
            b.queue.clear();
            b.changed.notify_all();
            return;
        }
        text.clear();
        std::lock_guard lock(b.mutex);
        if (b.spares.size() < Behind::kQueued) b.spares.push_back(std::move(text));
    }
}

// On the thread behind: the text written, or compressed in whole members and written.
void OutputFile::put(std::string_view text) {
    if (!deflater_) return writeRaw(text.data(), text.size());
    Deflater& d = *deflater_;
    d.pending.append(text);
    compressMembers(false);
    if (d.used > d.pending.size() / 2) {  // keep the text not compressed, drop the rest
        d.pending.erase(0, d.used);
        d.used = 0;
    }
}

// The whole members in the text not compressed yet, as many at once as there are
// compressors, written in order; while writing goes on, only a full batch (the text
// comes a chunk at a time), and when finishing, every whole member left.
void OutputFile::compressMembers(bool finishing) {
    Deflater& d = *deflater_;
    const std::size_t batch = d.compressors.size();
    std::vector<std::string> members;
    for (;;) {
        const std::size_t whole = (d.pending.size() - d.used) / Deflater::kMemberBytes;
        if (whole == 0 || (whole < batch && !finishing)) return;
        members.resize(std::min(batch, whole));
        runInPieces(members.size(), [&](std::size_t k) {
            members[k] = d.member(std::string_view(d.pending).substr(
                                      d.used + k * Deflater::kMemberBytes, Deflater::kMemberBytes),
                                  k);
        });
        for (const std::string& member : members)
            writeRaw(member.data(), member.size());
        d.used += members.size() * Deflater::kMemberBytes;
        d.started = true;
    }
}

void OutputFile::stopBehind(bool abandon) {
    if (!behind_) return;
    {
        std::lock_guard lock(behind_->mutex);
        behind_->closing = true;
        behind_->abandoned = abandon;
    }
    behind_->changed.notify_all();
    if (behind_->thread.joinable()) behind_->thread.join();
}

void OutputFile::commit() {
    if (committed_) return;
    stopBehind(false);
    if (behind_ && behind_->error) std::rethrow_exception(behind_->error);
    if (deflater_) {
        compressMembers(true);
        Deflater& d = *deflater_;
        if (d.pending.size() > d.used || !d.started) {
            const std::string member = d.member(std::string_view(d.pending).substr(d.used));
            writeRaw(member.data(), member.size());
        }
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
