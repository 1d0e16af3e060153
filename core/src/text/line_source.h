// SPDX-License-Identifier: GPL-3.0-or-later
// Lines of a text file (plain or gzip), one at a time, without copying: each line is a
// view into a large buffer, valid until the next call. Both LF and CRLF endings.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "byte_source.h"

namespace accelcal::text {

class LineSource {
public:
    explicit LineSource(const std::string& path);
    /// The next line without its ending; false at the end of the file.
    bool next(std::string_view& line);
    /// 1-based number of the line last returned.
    std::uint64_t lineNumber() const { return line_; }
    double fractionRead() const { return source_.fractionRead(); }
    bool cutShort() const { return source_.cutShort(); }
    /// Lines the whole file holds, judged from its size and the lines read so far.
    std::uint64_t estimatedLines() const;
    const std::string& path() const { return source_.path(); }

private:
    ByteSource source_;
    std::vector<char> buffer_;
    std::size_t begin_ = 0, end_ = 0;
    bool eof_ = false;
    std::uint64_t line_ = 0;
};

}  // namespace accelcal::text
