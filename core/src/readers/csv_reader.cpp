// SPDX-License-Identifier: GPL-3.0-or-later
#include "csv_reader.h"

#include <fast_float/fast_float.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

#include "../run_in_pieces.h"
#include "../text/byte_source.h"
#include "../text/simple_decimal.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "csv_dialect.h"

namespace accelcal::readers {
namespace {

constexpr std::size_t kBlockBytes = 4 << 20;
constexpr std::size_t kMaxLineBytes = 1 << 20;
constexpr std::size_t kSniffRows = 20000;  // rows used to find the rate and the units
constexpr double kStandardGravity = 9.80665;
// No wearable measures beyond ±400 g; a value above this (in g, or m/s² before they are
// converted) is a wrong column or a broken export, not a movement.
constexpr double kMostPlausibleAcceleration = 10000;
// No wearable samples faster (the fastest write 3.2 kHz): numeric times that step faster
// are in another unit than seconds.
constexpr double kHighestPlausibleRateHz = 10000;

std::string shortNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

enum class Role : unsigned char { Skip, Time, X, Y, Z, Temperature };

// The clock as read so far, carried from block to block.
struct Clock {
    double lastTimeS = -std::numeric_limits<double>::infinity();
    int foldShiftS = 0;  // added to local text times after the clock went back
    int folds = 0;
    double firstFoldS = std::numeric_limits<double>::quiet_NaN();  // the local time it went back to
    std::optional<int> utcOffsetS;                                 // of the last zoned time read
    std::optional<int> firstUtcOffsetS;
};

// Where the field parser stands in a range of complete lines: the range, and the line
// number (for errors; counted from 1 in a piece whose first line is not known yet).
struct Cursor {
    const char* p;
    const char* end;
    std::uint64_t line;
};

// The rows of a piece of text as their fields read, before the clock: what can be
// parsed apart from the rows before it, so the pieces of a block parse on several
// threads. An error stops the piece and waits here, so that an earlier row's problem
// (a time going backwards, found when the rows are placed) is still the one reported.
// Aligned to a cache line: two threads filling neighbours would otherwise share one.
struct alignas(64) FieldRows {
    std::vector<double> timeS;  // as written: before a clock fold; none for generated times
    std::vector<float> x, y, z, temperatureC;  // in g
    std::vector<int> utcOffsetS;               // each row's, for zoned text times
    std::size_t rows = 0;                      // rows parsed, before the error if any
    const char* text = nullptr;                // the piece they were parsed from
    const char* textEnd = nullptr;
    std::optional<Error> error;
    std::uint64_t errorLine = 0;  // the cursor's line at the error

    void clear() {
        timeS.clear();
        x.clear();
        y.clear();
        z.clear();
        temperatureC.clear();
        utcOffsetS.clear();
        rows = 0;
        error.reset();
    }
};

// A local clock going back by an hour, give or take what samples and drift add: an
// autumn clock change, not data out of order.
constexpr double kClockChangeS = 3600, kClockChangeToleranceS = 60;

class CsvReader final : public SampleReader {
public:
    CsvReader(const std::string& path, const ReadOptions& options, const CsvSetup& setup);
    const RecordingInfo& info() const override { return info_; }
    bool read(SampleChunk& chunk) override;
    double fractionRead() const override { return source_.fractionRead(); }
    std::uint64_t estimatedSamples() const override {
        // The file's size over the bytes a row took in the first block.
        if (source_.isGzip() || sniffRows_ == 0) return 0;
        return static_cast<std::uint64_t>(static_cast<double>(source_.fileSize()) /
                                          sniffBytesPerRow_);
    }

private:
    bool fill();
    /// Parses the fields of up to maxRows rows from the cursor (any thread: it only reads
    /// the reader's settings).
    void parseFields(Cursor& c, FieldRows& out, std::size_t maxRows) const;
    /// Puts parsed rows on the clock and into chunk, in order: times made or unfolded and
    /// checked, zero rows dropped. firstLine is the number of their text's first line (for
    /// errors); firstRow counts the rows before them (for generated times).
    void placeRows(const FieldRows& rows, std::uint64_t firstLine, std::uint64_t firstRow,
                   Clock& clock, SampleChunk& chunk, std::uint64_t& zeroRows) const;
    /// Both, for one piece from the cursor: returns the rows parsed (dropped zero rows
    /// included).
    std::size_t parseRows(Cursor& c, Clock& clock, SampleChunk& chunk, std::size_t maxRows,
                          std::uint64_t& zeroRows) const;
    void parseBlock(SampleChunk& chunk);
    bool readUnterminatedLine(SampleChunk& chunk);
    [[noreturn]] void fail(const Cursor& c, const std::string& what,
                           const std::string& hint = {}) const;
    double parseNumberField(Cursor& c, int column) const;
    double parseTimeField(Cursor& c, int column, std::optional<int>& utcOffsetS) const;
    void decideRateAndUnits(const ReadOptions& options);

    text::ByteSource source_;
    std::vector<char> buffer_;
    std::size_t begin_ = 0, parseEnd_ = 0, end_ = 0;
    bool eof_ = false;
    bool unterminatedLine_ = false;  // the file's last line has no line end: read it last
    CsvDialect dialect_;
    std::vector<Role> roles_;
    int lastColumn_ = 0;
    fast_float::parse_options numberOptions_;
    float unitScale_ = 1;
    double rateHz_ = 0, startS_ = 0;
    std::uint64_t line_ = 1;     // number of the next line to parse (1-based)
    std::uint64_t samples_ = 0;  // rows parsed so far (times of files without a time column)
    bool dropZeroRows_ = false;
    std::size_t sniffRows_ = 0;
    double sniffBytesPerRow_ = 0;
    std::uint64_t zeroRowsDropped_ = 0;
    Clock clock_;
    std::size_t pieces_ = 1;  // a block is parsed in this many pieces at once (one a thread)
    std::vector<FieldRows> pieceRows_;
    bool localTextTimes_ = false;
    RecordingInfo info_;
    void noteClock();
};

CsvReader::CsvReader(const std::string& path, const ReadOptions& options, const CsvSetup& setup)
    : source_(path),
      buffer_(source_.bufferSize(kBlockBytes)),
      numberOptions_(fast_float::chars_format::general, '.'),
      dropZeroRows_(setup.dropZeroRows),
      info_(setup.base) {
    info_.path = path;
    if (info_.format.empty()) info_.format = "csv";
    if (!fill() || parseEnd_ == begin_) throw Error(path, "", "the file is empty");
    for (std::size_t i = 0; i < setup.skipLines; ++i) {
        const char* nl = static_cast<const char*>(
            std::memchr(buffer_.data() + begin_, '\n', parseEnd_ - begin_));
        if (!nl)
            throw Error(
                path, "",
                "the file ends inside its " + std::to_string(setup.skipLines) + "-line header");
        begin_ = static_cast<std::size_t>(nl - buffer_.data()) + 1;
        ++line_;
    }
    // (A whole small file, its last line too even without a line end.)
    const std::size_t sniffEnd = unterminatedLine_ ? end_ : parseEnd_;
    dialect_ = sniffCsvDialect(std::string_view(buffer_.data() + begin_, sniffEnd - begin_),
                               options, path, setup.hints);
    info_.notes.insert(info_.notes.end(), dialect_.notes.begin(), dialect_.notes.end());
    numberOptions_.decimal_point = dialect_.decimalPoint;
    // Skip a byte-order mark, blank lines and the header row.
    if (end_ - begin_ >= 3 && std::memcmp(buffer_.data() + begin_, "\xEF\xBB\xBF", 3) == 0)
        begin_ += 3;
    for (std::size_t i = 0; i < dialect_.preambleLines; ++i) {
        begin_ = static_cast<std::size_t>(static_cast<const char*>(std::memchr(
                                              buffer_.data() + begin_, '\n', parseEnd_ - begin_)) -
                                          buffer_.data()) +
                 1;  // (the sniff found each line's end)
        ++line_;
    }
    while (begin_ < parseEnd_ && (buffer_[begin_] == '\n' || buffer_[begin_] == '\r')) {
        line_ += buffer_[begin_] == '\n';
        ++begin_;
    }
    if (dialect_.hasHeader) {
        const char* nl = static_cast<const char*>(
            std::memchr(buffer_.data() + begin_, '\n', parseEnd_ - begin_));
        begin_ = nl ? static_cast<std::size_t>(nl - buffer_.data()) + 1 : parseEnd_;
        ++line_;
    }
    lastColumn_ = std::max({dialect_.timeColumn, dialect_.axisColumn[0], dialect_.axisColumn[1],
                            dialect_.axisColumn[2], dialect_.temperatureColumn});
    roles_.assign(static_cast<std::size_t>(lastColumn_) + 1, Role::Skip);
    if (dialect_.timeColumn >= 0) roles_[dialect_.timeColumn] = Role::Time;
    if (dialect_.temperatureColumn >= 0) roles_[dialect_.temperatureColumn] = Role::Temperature;
    roles_[dialect_.axisColumn[0]] = Role::X;
    roles_[dialect_.axisColumn[1]] = Role::Y;
    roles_[dialect_.axisColumn[2]] = Role::Z;

    info_.hasTemperature = dialect_.temperatureColumn >= 0;
    info_.timeFormat = dialect_.timeFormat;
    info_.timeDecimals = dialect_.timeDecimals;
    info_.isoSeparator = dialect_.isoSeparator;
    info_.valueDecimals = dialect_.valueDecimals;
    if (info_.timeZone.empty()) {
        info_.timeZone = dialect_.timeColumn >= 0 ? dialect_.timeZone : "no times in the file";
        if (!dialect_.zoneName.empty()) info_.timeZone += " (" + dialect_.zoneName + ")";
    }
    if (dialect_.timeFormat == TimeFormat::IsoDateTime) {
        info_.firstUtcOffsetS = dialect_.utcOffsetS;
        info_.lastUtcOffsetS = dialect_.utcOffsetS;
        info_.zeroOffsetAsZ = dialect_.zeroOffsetAsZ;
        // Text times without an offset are a local clock: it may go back at a clock change.
        localTextTimes_ = !dialect_.utcOffsetS.has_value();
    }
    info_.metadata["delimiter"] =
        dialect_.delimiter == '\t' ? "tab" : std::string(1, dialect_.delimiter);
    info_.metadata["decimal_mark"] = std::string(1, dialect_.decimalPoint);
    info_.metadata["header"] = dialect_.hasHeader ? "yes" : "no";
    auto columnName = [&](int c) {
        return dialect_.names[c] + " (column " + std::to_string(c + 1) + ")";
    };
    info_.metadata["column_x"] = columnName(dialect_.axisColumn[0]);
    info_.metadata["column_y"] = columnName(dialect_.axisColumn[1]);
    info_.metadata["column_z"] = columnName(dialect_.axisColumn[2]);
    if (dialect_.timeColumn >= 0) info_.metadata["column_time"] = columnName(dialect_.timeColumn);
    if (info_.hasTemperature)
        info_.metadata["column_temperature"] = columnName(dialect_.temperatureColumn);
    rateHz_ = options.rateHz;
    startS_ = options.startS;
    decideRateAndUnits(options);
    if (dialect_.timeColumn >= 0 && std::isfinite(setup.headerStartS) &&
        std::fabs(info_.firstSampleS - setup.headerStartS) > 1 / rateHz_)
        info_.notes.push_back("The header's start (" + formatIsoDateTime(setup.headerStartS) +
                              ") is not the first time in the file (" +
                              formatIsoDateTime(info_.firstSampleS, dialect_.timeDecimals) +
                              "): the times in the file are used.");
    pieces_ = static_cast<std::size_t>(std::min(readThreads(options), 8));
}

void CsvReader::fail(const Cursor& c, const std::string& what, const std::string& hint) const {
    throw Error(info_.path, "line " + std::to_string(c.line), what, hint);
}

bool CsvReader::fill() {
    if (eof_) return false;
    // Keep the unparsed tail, then read until the buffer holds a complete line.
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
    for (;;) {
        if (end_ == buffer_.size()) {
            if (buffer_.size() >= kBlockBytes + kMaxLineBytes)
                throw Error(info_.path, "line " + std::to_string(line_),
                            "a line is longer than 1 MiB: this is not a CSV recording");
            buffer_.resize(buffer_.size() + kMaxLineBytes);
        }
        const std::size_t n = source_.read(buffer_.data() + end_, buffer_.size() - end_);
        end_ += n;
        if (n == 0) {
            eof_ = true;
            parseEnd_ = end_;
            // A last line without a line end may be cut (a download or a copy that
            // stopped): it is read last and on its own, and dropped with a note if broken.
            if (end_ > begin_ && buffer_[end_ - 1] != '\n' && buffer_[end_ - 1] != '\r') {
                const char* start = buffer_.data() + begin_;
                const char* last = static_cast<const char*>(memrchr(start, '\n', end_ - begin_));
                parseEnd_ = last ? static_cast<std::size_t>(last + 1 - buffer_.data()) : begin_;
                unterminatedLine_ = true;
            }
            return end_ > begin_;
        }
        const char* start = buffer_.data();
        const char* last = static_cast<const char*>(memrchr(start, '\n', end_));
        if (last) {
            parseEnd_ = static_cast<std::size_t>(last - start) + 1;
            return true;
        }
    }
}

double CsvReader::parseNumberField(Cursor& c, int column) const {
    const char*& p = c.p;
    const char* end = c.end;
    double v;
    const char* q0 = p;
    if (text::parseSimpleDecimal(q0, end, dialect_.decimalPoint, v) && q0 < end &&
        (*q0 == dialect_.delimiter || *q0 == '\n' || *q0 == '\r')) {
        p = q0;
        return v;
    }
    auto r = fast_float::from_chars_advanced(p, end, v, numberOptions_);
    if (r.ec == std::errc() && r.ptr < end &&
        (*r.ptr == dialect_.delimiter || *r.ptr == '\n' || *r.ptr == '\r') && std::isfinite(v)) {
        p = r.ptr;
        return v;
    }
    // Slow path: spaces, quotes, a '+' sign, or a real problem to name.
    const char* q = p;
    while (q < end && *q != dialect_.delimiter && *q != '\n' && *q != '\r')
        ++q;
    std::string_view field(p, static_cast<std::size_t>(q - p));
    while (!field.empty() && (field.front() == ' ' || field.front() == '"' || field.front() == '+'))
        field.remove_prefix(1);
    while (!field.empty() && (field.back() == ' ' || field.back() == '"'))
        field.remove_suffix(1);
    const std::string number = "column " + std::to_string(column + 1);
    const std::string name =
        dialect_.names[column] == number ? number : dialect_.names[column] + " (" + number + ")";
    if (field.empty()) fail(c, name + " is empty", "every sample needs a value");
    r = fast_float::from_chars_advanced(field.data(), field.data() + field.size(), v,
                                        numberOptions_);
    if (r.ec != std::errc() || r.ptr != field.data() + field.size())
        fail(c, name + ": '" + std::string(field) + "' is not a number");
    if (!std::isfinite(v))
        fail(c, name + " holds '" + std::string(field) + "', which is not a finite number",
             std::isnan(v) ? "remove or fill the missing values"
                           : "check how the file was exported");
    p = q;
    return v;
}

double CsvReader::parseTimeField(Cursor& c, int column, std::optional<int>& utcOffsetS) const {
    if (dialect_.timeFormat != TimeFormat::IsoDateTime) {
        const double v = parseNumberField(c, column);
        return dialect_.timeFormat == TimeFormat::UnixMilliseconds ? v / 1000.0 : v;
    }
    const char* q = c.p;
    while (q < c.end && *q != dialect_.delimiter && *q != '\n' && *q != '\r')
        ++q;
    std::string_view field(c.p, static_cast<std::size_t>(q - c.p));
    while (!field.empty() && (field.front() == ' ' || field.front() == '"'))
        field.remove_prefix(1);
    while (!field.empty() && (field.back() == ' ' || field.back() == '"'))
        field.remove_suffix(1);
    const auto t = parseDateTime(field, dialect_.dateOrder);
    if (!t)
        fail(c, "the time '" + std::string(field) + "' is not a date-time like the first ones (" +
                    dateOrderName(dialect_.dateOrder) + " hh:mm:ss)");
    // Every time with an offset, or none: a mix cannot be put on one clock.
    if (t->zoneOffsetS.has_value() != dialect_.utcOffsetS.has_value())
        fail(c,
             "the time '" + std::string(field) + "' " +
                 (t->zoneOffsetS ? "has a UTC offset and the first times have none"
                                 : "has no UTC offset and the first times have one"),
             "write every time with its offset, or none with one");
    utcOffsetS = t->zoneOffsetS;
    c.p = q;
    return t->seconds;
}

void CsvReader::parseFields(Cursor& c, FieldRows& out, std::size_t maxRows) const {
    out.clear();
    out.text = c.p;
    out.textEnd = c.end;
    const char delimiter = dialect_.delimiter;
    const bool withT = info_.hasTemperature;
    const bool generatedTime = dialect_.timeColumn < 0;
    const bool zoned = dialect_.utcOffsetS.has_value();
    try {
        while (c.p < c.end && out.rows < maxRows) {
            if (*c.p == '\n' || *c.p == '\r') {  // blank line
                c.line += *c.p == '\n';
                ++c.p;
                continue;
            }
            double time = 0, value[3] = {0, 0, 0}, temperature = 0;
            std::optional<int> utcOffsetS;
            for (int col = 0; col <= lastColumn_; ++col) {
                switch (roles_[col]) {
                    case Role::Skip:
                        while (c.p < c.end && *c.p != delimiter && *c.p != '\n' && *c.p != '\r')
                            ++c.p;
                        break;
                    case Role::Time:
                        time = parseTimeField(c, col, utcOffsetS);
                        break;
                    case Role::X:
                        value[0] = parseNumberField(c, col);
                        break;
                    case Role::Y:
                        value[1] = parseNumberField(c, col);
                        break;
                    case Role::Z:
                        value[2] = parseNumberField(c, col);
                        break;
                    case Role::Temperature:
                        temperature = parseNumberField(c, col);
                        break;
                }
                if (col < lastColumn_) {
                    if (c.p >= c.end || *c.p != delimiter)
                        fail(c, "the line has " + std::to_string(col + 1) + " columns; " +
                                    std::to_string(lastColumn_ + 1) + " are needed");
                    ++c.p;
                }
            }
            for (double a : value)
                if (std::fabs(a) > kMostPlausibleAcceleration)
                    fail(c,
                         shortNumber(a) + " is not a plausible acceleration (more than " +
                             shortNumber(kMostPlausibleAcceleration) + " in g or m/s²)",
                         "check the columns and the units");
            // Skip the columns nobody asked for, and the line end.
            const char* nl = static_cast<const char*>(
                std::memchr(c.p, '\n', static_cast<std::size_t>(c.end - c.p)));
            c.p = nl ? nl + 1 : c.end;
            ++c.line;
            ++out.rows;
            if (!generatedTime) out.timeS.push_back(time);
            if (zoned) out.utcOffsetS.push_back(*utcOffsetS);  // every row has one (checked)
            out.x.push_back(static_cast<float>(value[0]) * unitScale_);
            out.y.push_back(static_cast<float>(value[1]) * unitScale_);
            out.z.push_back(static_cast<float>(value[2]) * unitScale_);
            if (withT) out.temperatureC.push_back(static_cast<float>(temperature));
        }
    } catch (const Error& e) {
        out.error = e;
        out.errorLine = c.line;
    }
}

// The number of the line holding row `row` of the text from p, whose first line is
// firstLine: rows are the lines that are not blank, as parseFields counts them. Only for
// an error's message.
std::uint64_t lineOfRow(const char* p, const char* end, std::uint64_t firstLine, std::size_t row) {
    std::uint64_t line = firstLine;
    for (std::size_t rows = 0; p < end;) {
        if (*p == '\n' || *p == '\r') {
            line += *p == '\n';
            ++p;
            continue;
        }
        if (rows++ == row) break;
        const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
        p = nl ? nl + 1 : end;
        ++line;
    }
    return line;
}

void CsvReader::placeRows(const FieldRows& rows, std::uint64_t firstLine, std::uint64_t firstRow,
                          Clock& clock, SampleChunk& chunk, std::uint64_t& zeroRows) const {
    const bool withT = info_.hasTemperature;
    const bool generatedTime = dialect_.timeColumn < 0;
    const bool zoned = dialect_.utcOffsetS.has_value();
    // Times on one clock, as written, and every row kept (the common case): only checked
    // to go forward, and the columns appended whole.
    std::size_t r = 0;
    if (!generatedTime && !localTextTimes_ && !zoned && !dropZeroRows_) {
        const double* times = rows.timeS.data();
        double last = clock.lastTimeS;
        std::size_t forward = 0;
        while (forward < rows.rows && !(times[forward] < last))
            last = times[forward++];
        const auto append = [&](auto& to, const auto& from) {
            to.insert(to.end(), from.begin(), from.begin() + static_cast<std::ptrdiff_t>(forward));
        };
        append(chunk.timeS, rows.timeS);
        append(chunk.x, rows.x);
        append(chunk.y, rows.y);
        append(chunk.z, rows.z);
        if (withT) append(chunk.temperatureC, rows.temperatureC);
        clock.lastTimeS = last;
        r = forward;  // the rest (a time going backwards) through the loop, which names it
    }
    for (; r < rows.rows; ++r) {
        double time;
        if (generatedTime) {
            time = startS_ + static_cast<double>(firstRow + r) / rateHz_;
        } else {
            time = rows.timeS[r];
            if (localTextTimes_) {
                const double back = clock.lastTimeS - (time + clock.foldShiftS);
                if (std::fabs(back - kClockChangeS) <= kClockChangeToleranceS) {
                    clock.foldShiftS += static_cast<int>(kClockChangeS);
                    if (clock.folds++ == 0) clock.firstFoldS = time;
                }
                time += clock.foldShiftS;
            }
            if (time < clock.lastTimeS)
                throw Error(
                    info_.path,
                    "line " + std::to_string(lineOfRow(rows.text, rows.textEnd, firstLine, r)),
                    "time goes backwards: " + std::to_string(time) + " after " +
                        std::to_string(clock.lastTimeS),
                    "sort the file by time");
        }
        clock.lastTimeS = time;
        if (zoned) {
            if (!clock.firstUtcOffsetS) clock.firstUtcOffsetS = rows.utcOffsetS[r];
            clock.utcOffsetS = rows.utcOffsetS[r];
        }
        if (dropZeroRows_ && rows.x[r] == 0 && rows.y[r] == 0 && rows.z[r] == 0) {
            ++zeroRows;
            continue;
        }
        // Where the way to write the time back changes (the UTC offset, or the fold).
        if (zoned || clock.foldShiftS != 0) {
            const int writeOffsetS = zoned ? rows.utcOffsetS[r] : -clock.foldShiftS;
            if (chunk.clockRuns.empty() || chunk.clockRuns.back().writeOffsetS != writeOffsetS)
                chunk.clockRuns.push_back({chunk.timeS.size(), writeOffsetS});
        }
        chunk.timeS.push_back(time);
        chunk.x.push_back(rows.x[r]);
        chunk.y.push_back(rows.y[r]);
        chunk.z.push_back(rows.z[r]);
        if (withT) chunk.temperatureC.push_back(rows.temperatureC[r]);
    }
    if (rows.error) {
        const Error& e = *rows.error;
        throw Error(e.file(), "line " + std::to_string(firstLine + rows.errorLine - 1), e.problem(),
                    e.hint());
    }
}

std::size_t CsvReader::parseRows(Cursor& c, Clock& clock, SampleChunk& chunk, std::size_t maxRows,
                                 std::uint64_t& zeroRows) const {
    const std::uint64_t firstLine = c.line;
    FieldRows rows;
    c.line = 1;
    parseFields(c, rows, maxRows);
    c.line = firstLine + c.line - 1;
    placeRows(rows, firstLine, samples_, clock, chunk, zeroRows);
    return rows.rows;
}

// Parses the complete lines in the buffer: in pieces_ pieces at once, cut at line ends,
// whose fields are parsed on a thread each and then placed in order, so the chunk is
// the same for any number of pieces. Two pieces took 0.72x the time of one for a 3-day
// 30 Hz file calibrated end to end; reading ahead as well (read_ahead.h) made it slower.
void CsvReader::parseBlock(SampleChunk& chunk) {
    const char* begin = buffer_.data() + begin_;
    const char* end = buffer_.data() + parseEnd_;
    constexpr std::size_t kSmallestPiece = 256 << 10;  // a thread for less costs more than it saves
    const std::size_t pieces = std::max<std::size_t>(
        1, std::min(pieces_, static_cast<std::size_t>(end - begin) / kSmallestPiece));
    std::vector<const char*> cut = {begin};
    for (std::size_t k = 1; k < pieces; ++k) {
        const char* at = begin + static_cast<std::size_t>(end - begin) * k / pieces;
        at = std::max(at, cut.back());
        const char* nl = static_cast<const char*>(std::memchr(at, '\n', end - at));
        cut.push_back(nl ? nl + 1 : end);
    }
    cut.push_back(end);
    pieceRows_.resize(pieces);
    std::vector<std::uint64_t> lines(pieces);  // lines each piece spans
    runInPieces(pieces, [&](std::size_t k) {
        Cursor c{cut[k], cut[k + 1], 1};
        parseFields(c, pieceRows_[k], std::numeric_limits<std::size_t>::max());
        lines[k] = c.line - 1;
    });
    for (std::size_t k = 0; k < pieces; ++k) {
        placeRows(pieceRows_[k], line_, samples_, clock_, chunk, zeroRowsDropped_);
        samples_ += pieceRows_[k].rows;
        line_ += lines[k];
    }
    begin_ = parseEnd_;
}

bool CsvReader::read(SampleChunk& chunk) {
    chunk.clear();
    chunk.reserve(
        static_cast<std::size_t>(std::min<std::uint64_t>(1 << 17, estimatedSamples() + 1024)),
        info_.hasTemperature);
    for (;;) {
        if (begin_ < parseEnd_) {
            parseBlock(chunk);
            if (!chunk.empty()) return true;
        }
        if (!fill() && begin_ >= parseEnd_) {
            if (unterminatedLine_) {
                unterminatedLine_ = false;
                if (readUnterminatedLine(chunk)) return true;
            }
            if (source_.cutShort()) info_.notes.push_back(text::ByteSource::kCutShortNote);
            noteClock();
            if (zeroRowsDropped_)
                info_.notes.push_back(
                    std::to_string(zeroRowsDropped_) +
                    " rows of exact zeros (the device's fill for gaps) were dropped.");
            zeroRowsDropped_ = 0;
            return false;
        }
    }
}

bool CsvReader::readUnterminatedLine(SampleChunk& chunk) {
    parseEnd_ = end_;
    Cursor c{buffer_.data() + begin_, buffer_.data() + end_, line_};
    const std::size_t before = chunk.size();
    const std::size_t runsBefore = chunk.clockRuns.size();
    try {
        Clock clock = clock_;
        std::uint64_t zeroRows = zeroRowsDropped_;
        samples_ += parseRows(c, clock, chunk, std::numeric_limits<std::size_t>::max(), zeroRows);
        clock_ = clock;
        zeroRowsDropped_ = zeroRows;
    } catch (const Error&) {
        chunk.timeS.resize(before);
        chunk.x.resize(before);
        chunk.y.resize(before);
        chunk.z.resize(before);
        if (info_.hasTemperature) chunk.temperatureC.resize(before);
        chunk.clockRuns.resize(runsBefore);
        info_.notes.push_back("The last line (line " + std::to_string(line_) +
                              ") is cut short, without a line end: it was ignored.");
    }
    line_ = c.line;
    begin_ = end_;
    return chunk.size() > before;
}

// What the clock did, once the file is read: its offsets, the hours it went back.
void CsvReader::noteClock() {
    info_.lastUtcOffsetS = clock_.utcOffsetS;
    info_.clockFoldShiftS = clock_.foldShiftS;
    const std::string name = dialect_.zoneName.empty() ? "" : " (" + dialect_.zoneName + ")";
    if (info_.firstUtcOffsetS && info_.lastUtcOffsetS &&
        *info_.firstUtcOffsetS != *info_.lastUtcOffsetS) {
        info_.timeZone = formatUtcOffset(*info_.firstUtcOffsetS) + " to " +
                         formatUtcOffset(*info_.lastUtcOffsetS) + name;
        info_.notes.push_back(
            "The UTC offset changes within the file (" + formatUtcOffset(*info_.firstUtcOffsetS) +
            " to " + formatUtcOffset(*info_.lastUtcOffsetS) +
            "): each time was read with its own offset, and is written back with it.");
    }
    if (clock_.folds > 0)
        info_.notes.push_back(
            "The local clock went back an hour " + std::to_string(clock_.folds) +
            (clock_.folds == 1 ? " time" : " times") + " (first to " +
            formatIsoDateTime(clock_.firstFoldS, 0) +
            "; a clock change): the repeated hour was read after the first, so the times go on; "
            "the corrected file writes them as the input did.");
}

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

void CsvReader::decideRateAndUnits(const ReadOptions& options) {
    // Parse the first rows once to learn the rate and the units, then rewind.
    if (dialect_.timeColumn < 0) rateHz_ = options.rateHz;
    if (!(rateHz_ > 0)) rateHz_ = 1;  // only for generated times while sniffing
    SampleChunk sniff;
    Cursor cursor{buffer_.data() + begin_, buffer_.data() + parseEnd_, line_};
    const char* sniffStart = cursor.p;
    Clock clock;
    std::uint64_t zeroRows = 0;  // counted when the rows are read for real
    sniffRows_ = parseRows(cursor, clock, sniff, kSniffRows, zeroRows);
    if (sniffRows_ == 0 && unterminatedLine_) {  // the only data row lacks a line end
        unterminatedLine_ = false;
        parseEnd_ = end_;
        cursor = Cursor{buffer_.data() + begin_, buffer_.data() + parseEnd_, line_};
        sniffRows_ = parseRows(cursor, clock, sniff, kSniffRows, zeroRows);
    }
    if (sniffRows_)
        sniffBytesPerRow_ =
            static_cast<double>(cursor.p - sniffStart) / static_cast<double>(sniffRows_);
    if (sniff.empty()) throw Error(info_.path, "", "the file has no data rows");

    if (dialect_.timeColumn >= 0) {
        std::vector<double> steps;
        for (std::size_t i = 1; i < sniff.size(); ++i)
            if (sniff.timeS[i] > sniff.timeS[i - 1])
                steps.push_back(sniff.timeS[i] - sniff.timeS[i - 1]);
        if (options.rateHz > 0) {
            rateHz_ = options.rateHz;
            if (info_.rateSource.empty())
                info_.rateSource = "--rate (the times are the time column's)";
        } else if (steps.empty()) {
            throw Error(info_.path, "", "the times do not advance, so the sample rate is unknown",
                        "check the time column, or give the rate (--rate HZ)");
        } else {
            // The median step finds the rate; the mean of the steps near it refines it
            // (single steps carry the rounding of the written times).
            const double typical = median(steps);
            double span = 0;
            std::size_t count = 0;
            for (double s : steps)
                if (s > 0.5 * typical && s < 1.5 * typical) {
                    span += s;
                    ++count;
                }
            rateHz_ = static_cast<double>(count) / span;
            // Written times are rounded: 30.0000015 Hz is 30 Hz, 85.69998 is 85.7.
            const double rounded = std::round(rateHz_ * 1000) / 1000;
            if (std::fabs(rounded - rateHz_) < 1e-5 * rateHz_) rateHz_ = rounded;
            info_.rateSource = "the time column (its first rows' steps)";
            if (rateHz_ > kHighestPlausibleRateHz && dialect_.timeFormat != TimeFormat::IsoDateTime)
                throw Error(info_.path, "",
                            "the time column steps by " + shortNumber(typical) +
                                ", which as seconds is " + shortNumber(rateHz_) +
                                " samples a second: these times are not seconds (days, as "
                                "Excel and MATLAB serial dates count?)",
                            "export times as text or Unix seconds (cwa-convert and OmGui: "
                            "-t:timestamp or -t:serial, not -t:excel, -t:matlab or -t:days)");
        }
    } else {
        rateHz_ = options.rateHz;
        if (info_.rateSource.empty()) info_.rateSource = "--rate (the file has no times)";
    }
    info_.nominalRateHz = rateHz_;
    info_.firstSampleS = dialect_.timeColumn >= 0 ? sniff.timeS.front() : startS_;

    std::vector<double> magnitudes(sniff.size());
    for (std::size_t i = 0; i < sniff.size(); ++i)
        magnitudes[i] =
            std::sqrt(double(sniff.x[i]) * sniff.x[i] + double(sniff.y[i]) * sniff.y[i] +
                      double(sniff.z[i]) * sniff.z[i]);
    const double m = median(magnitudes);
    char medianText[32];
    std::snprintf(medianText, sizeof medianText, "%.3g", m);
    Units units = options.units;
    if (units == Units::Auto) {
        if (m > 0.3 && m < 3) {
            units = Units::G;
        } else if (m <= 0.3) {
            // Neither unit reads near zero at rest: a start-up artefact or a dead sensor.
            units = Units::G;
            info_.notes.push_back(
                std::string("The first samples are near zero (median magnitude ") + medianText +
                "): taken to be in g.");
        } else if (m > 4 && m < 25) {
            units = Units::MetersPerSecondSquared;
        } else {
            throw Error(
                info_.path, "",
                std::string("cannot tell the units: the median vector magnitude of the first "
                            "samples is ") +
                    medianText + ", while about 1 (g) or 9.8 (m/s²) is expected; raw counts?",
                m > 700 && m < 1400
                    ? "in mg (GGIR's rmc.unit.acc = \"mg\")? give the units (--units mg); raw "
                      "counts need the device's own format"
                    : "give the units (--units g, m/s2 or mg)");
        }
    }
    if (units == Units::MetersPerSecondSquared) {
        unitScale_ = static_cast<float>(1.0 / kStandardGravity);
        info_.units = "m/s² (converted to g)";
    } else if (units == Units::Milligravity) {
        unitScale_ = 0.001f;
        info_.units = "mg (converted to g)";
    } else {
        info_.units = "g";
    }
    if (options.units != Units::Auto) info_.units += " (as given)";
    info_.metadata["median_magnitude_first_samples"] = medianText;
}

}  // namespace

std::unique_ptr<SampleReader> openCsv(const std::string& path, const ReadOptions& options,
                                      const CsvSetup& setup) {
    return std::make_unique<CsvReader>(path, options, setup);
}

}  // namespace accelcal::readers
