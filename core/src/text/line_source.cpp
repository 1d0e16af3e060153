// SPDX-License-Identifier: GPL-3.0-or-later
#include "line_source.h"

#include <algorithm>
#include <cstring>

#include "accelcal/error.h"

namespace accelcal::text {

namespace {
constexpr std::size_t kBlock = 1 << 20;
constexpr std::size_t kMaxLine = 16 << 20;
}  // namespace

LineSource::LineSource(const std::string& path)
    : source_(path), buffer_(std::max<std::size_t>(64, source_.bufferSize(kBlock))) {}

std::uint64_t LineSource::estimatedLines() const {
    const double read = source_.fractionRead();
    return read > 0 && !source_.isGzip()
               ? static_cast<std::uint64_t>(static_cast<double>(line_) / read)
               : 0;
}

bool LineSource::next(std::string_view& line) {
    for (;;) {
        const char* start = buffer_.data() + begin_;
        const char* nl = static_cast<const char*>(std::memchr(start, '\n', end_ - begin_));
        if (nl || (eof_ && begin_ < end_)) {
            const char* stop = nl ? nl : buffer_.data() + end_;
            std::size_t length = static_cast<std::size_t>(stop - start);
            if (length && start[length - 1] == '\r') --length;
            line = std::string_view(start, length);
            begin_ = nl ? static_cast<std::size_t>(nl - buffer_.data()) + 1 : end_;
            ++line_;
            return true;
        }
        if (eof_) return false;
        // Keep the partial line; grow for a very long one.
        std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
        end_ -= begin_;
        begin_ = 0;
        if (end_ == buffer_.size()) {
            if (buffer_.size() >= kMaxLine)
                throw Error(source_.path(), "line " + std::to_string(line_ + 1),
                            "a line is longer than 16 MiB");
            buffer_.resize(buffer_.size() * 2);
        }
        const std::size_t n = source_.read(buffer_.data() + end_, buffer_.size() - end_);
        end_ += n;
        if (n == 0) eof_ = true;
    }
}

}  // namespace accelcal::text
