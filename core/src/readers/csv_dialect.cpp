// SPDX-License-Identifier: GPL-3.0-or-later
#include "csv_dialect.h"

#include <fast_float/fast_float.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "accelcal/datetime.h"
#include "accelcal/error.h"

namespace accelcal::readers {
namespace {

std::vector<std::string_view> dataLines(std::string_view text, std::size_t maxLines) {
    std::vector<std::string_view> lines;
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    while (!text.empty() && lines.size() < maxLines) {
        const std::size_t eol = text.find('\n');
        std::string_view line = text.substr(0, eol);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (!trimField(line).empty()) lines.push_back(line);
        if (eol == std::string_view::npos) break;
        text.remove_prefix(eol + 1);
    }
    return lines;
}

bool isNumber(std::string_view s, char decimalPoint) {
    if (s.empty()) return false;
    if (s.front() == '+') s.remove_prefix(1);
    double v;
    fast_float::parse_options options(fast_float::chars_format::general, decimalPoint);
    auto r = fast_float::from_chars_advanced(s.data(), s.data() + s.size(), v, options);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Notes before the table (a logger's or a script's lines, what GGIR's rmc.firstrow.acc
// skips): lines with a letter and fewer than 3 fields by ',', ';' and tab, within this
// many. A table line after them is required, so a file of text alone is not a recording.
constexpr std::size_t kMostPreambleLines = 100;

// The raw lines (blank ones included) of text before its table; 0 when none.
std::size_t countPreambleLines(std::string_view text) {
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::size_t lines = 0;
    while (!text.empty() && lines < kMostPreambleLines) {
        const std::size_t eol = text.find('\n');
        const std::string_view line = trimField(text.substr(0, eol));
        const bool tableLine = isTableLine(line);
        const bool hasLetter = std::any_of(line.begin(), line.end(), [](char c) {
            return std::isalpha(static_cast<unsigned char>(c));
        });
        if (tableLine) return lines;
        if (!line.empty() && !hasLetter) return 0;  // a number alone: not notes
        if (eol == std::string_view::npos) break;
        text.remove_prefix(eol + 1);
        ++lines;
    }
    return 0;
}

constexpr DateOrder kDateOrders[] = {DateOrder::YearMonthDay, DateOrder::MonthDayYear,
                                     DateOrder::DayMonthYear};

bool isDateTime(std::string_view s) {
    return std::any_of(std::begin(kDateOrders), std::end(kDateOrders),
                       [&](DateOrder o) { return parseDateTime(s, o).has_value(); });
}

bool isValue(std::string_view s, char decimalPoint) {
    return isNumber(s, decimalPoint) || isDateTime(s);
}

// The order text times are read in: year first when they are ISO-8601; with the year
// last, the declared order when every time of the first lines reads in it, else the one
// order they all read in (a day above 12 settles it). nullopt: not dates, or dates that
// read both ways with nothing declared (refused: a guess would shift days by months).
std::optional<DateOrder> textDateOrder(const std::vector<std::string_view>& times,
                                       const CsvHints& hints, const std::string& path,
                                       std::vector<std::string>& notes) {
    auto readsAll = [&](DateOrder o) {
        return std::all_of(times.begin(), times.end(),
                           [&](std::string_view t) { return parseDateTime(t, o).has_value(); });
    };
    if (readsAll(DateOrder::YearMonthDay)) return DateOrder::YearMonthDay;
    const bool monthFirst = readsAll(DateOrder::MonthDayYear),
               dayFirst = readsAll(DateOrder::DayMonthYear);
    if (!monthFirst && !dayFirst) return std::nullopt;
    if (hints.declaredDateOrder &&
        (*hints.declaredDateOrder == DateOrder::MonthDayYear
             ? monthFirst
             : *hints.declaredDateOrder == DateOrder::DayMonthYear && dayFirst))
        return hints.declaredDateOrder;
    if (monthFirst && dayFirst)
        throw Error(path, "",
                    "the times (such as '" + std::string(times.front()) +
                        "') read as month/day and as day/month, and the file does not say which",
                    "write the times as yyyy-MM-dd hh:mm:ss, or export with a header that "
                    "declares the date format");
    const DateOrder found = monthFirst ? DateOrder::MonthDayYear : DateOrder::DayMonthYear;
    std::string note = std::string("The times' dates read only as ") + dateOrderName(found) +
                       " (such as '" + std::string(times.front()) + "')";
    if (hints.declaredDateOrder)
        note +=
            ", though " + hints.declaredBy + " declares " + dateOrderName(*hints.declaredDateOrder);
    notes.push_back(note + ": read as " + dateOrderName(found) + ".");
    return found;
}

// The delimiter that splits every line into the same number (>= 3) of fields.
char findDelimiter(const std::vector<std::string_view>& lines) {
    for (char d : {'\t', ';', ','}) {
        std::size_t fields = 0;
        bool consistent = true;
        // The first line may be a header with a different count; judge the rest.
        for (std::size_t i = lines.size() > 1 ? 1 : 0; i < lines.size(); ++i) {
            const std::size_t n =
                static_cast<std::size_t>(std::count(lines[i].begin(), lines[i].end(), d)) + 1;
            if (fields == 0) fields = n;
            // Trailing delimiters may vary; require the same count.
            if (n != fields) consistent = false;
        }
        if (consistent && fields >= 3) return d;
    }
    return 0;
}

std::string lowercase(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

}  // namespace

std::string_view trimField(std::string_view s, std::string_view alsoTrailing) {
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!s.empty() && (blank(s.back()) || alsoTrailing.find(s.back()) != s.npos))
        s.remove_suffix(1);
    while (!s.empty() && blank(s.front()))
        s.remove_prefix(1);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return s;
}

bool isTableLine(std::string_view line) {
    for (const char delimiter : {',', ';', '\t'})
        if (std::count(line.begin(), line.end(), delimiter) >= 2) return true;
    return false;
}

std::vector<std::string_view> splitFields(std::string_view line, char delimiter) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = line.find(delimiter, start);
        fields.push_back(
            trimField(line.substr(start, end == std::string_view::npos ? end : end - start)));
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
    return fields;
}

ColumnMeaning classifyColumnName(std::string_view rawName) {
    // Drop units in brackets ("x (g)", "Temperature [°C]"), split into lowercase words.
    std::string name;
    int depth = 0;
    for (char c : lowercase(trimField(rawName))) {
        if (c == '(' || c == '[')
            ++depth;
        else if (c == ')' || c == ']')
            depth = std::max(0, depth - 1);
        else if (depth == 0)
            name += std::isalnum(static_cast<unsigned char>(c)) ? c : ' ';
    }
    std::vector<std::string> words;
    for (std::size_t i = 0; i < name.size();) {
        while (i < name.size() && name[i] == ' ')
            ++i;
        std::size_t j = i;
        while (j < name.size() && name[j] != ' ')
            ++j;
        if (j > i) words.push_back(name.substr(i, j - i));
        i = j;
    }
    if (words.empty()) return ColumnMeaning::Unknown;
    for (const std::string& w : words) {
        if (w.rfind("gyro", 0) == 0 || w.rfind("mag", 0) == 0 || w == "lux" || w == "light" ||
            w == "battery" || w == "vm" || w == "enmo")
            return ColumnMeaning::Other;
    }
    for (const std::string& w : words) {
        if (w.rfind("temp", 0) == 0) return ColumnMeaning::Temperature;
        if (w == "time" || w == "timestamp" || w == "datetime" || w == "date" || w == "t" ||
            w == "unixtime" || w == "epoch" || w == "utc" || w == "seconds" || w == "ts")
            return ColumnMeaning::Time;
    }
    for (std::string w : words) {
        for (const char* prefix : {"accelerometer", "acceleration", "accel", "acc", "a"}) {
            const std::size_t n = std::char_traits<char>::length(prefix);
            if (w.size() == n + 1 && w.compare(0, n, prefix) == 0) {
                w = w.substr(n);
                break;
            }
        }
        if (w == "x") return ColumnMeaning::X;
        if (w == "y") return ColumnMeaning::Y;
        if (w == "z") return ColumnMeaning::Z;
    }
    return ColumnMeaning::Other;
}

CsvDialect sniffCsvDialect(std::string_view text, const ReadOptions& user, const std::string& path,
                           const CsvHints& hints) {
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    CsvDialect d;
    d.preambleLines = countPreambleLines(text);
    if (d.preambleLines > 0) {
        const std::size_t firstLineEnd = text.find('\n');
        std::string firstLine(trimField(text.substr(0, firstLineEnd)));
        for (std::size_t i = 0; i < d.preambleLines; ++i)
            text.remove_prefix(text.find('\n') + 1);
        d.notes.push_back("The first " + std::to_string(d.preambleLines) +
                          " lines are notes before the table (the first: '" + firstLine +
                          "'): skipped.");
    }
    const std::vector<std::string_view> lines = dataLines(text, 200);
    if (lines.empty()) throw Error(path, "", "the file is empty");
    d.delimiter = user.delimiter ? user.delimiter : findDelimiter(lines);
    if (!d.delimiter)
        throw Error(path, "",
                    "not a recording: no line splits into at least 3 columns by ',', ';' or tab",
                    "accelcal reads CSV with columns time, x, y, z");

    // A header row is one whose fields are not all numbers or times.
    const auto first = splitFields(lines[0], d.delimiter);
    d.hasHeader = std::any_of(first.begin(), first.end(), [](std::string_view f) {
        return !f.empty() && !isValue(f, '.') && !isValue(f, ',');
    });
    if (d.hasHeader && lines.size() < 2) throw Error(path, "", "the file has a header but no data");
    const std::string_view dataLine = lines[d.hasHeader ? 1 : 0];
    const auto row = splitFields(dataLine, d.delimiter);
    // Decimal commas only make sense when the comma is not the delimiter.
    if (d.delimiter != ',')
        for (std::string_view f : row)
            if (f.find(',') != std::string_view::npos && isNumber(f, ',')) d.decimalPoint = ',';

    const int columns = static_cast<int>(row.size());
    for (int c = 0; c < columns; ++c)
        d.names.push_back(d.hasHeader && c < static_cast<int>(first.size())
                              ? std::string(first[c])
                              : "column " + std::to_string(c + 1));
    if (d.hasHeader) {
        for (int c = 0; c < static_cast<int>(first.size()) && c < columns; ++c) {
            ColumnMeaning meaning = classifyColumnName(first[c]);
            if (hints.axisNumberNames)
                for (int a = 0; a < 3; ++a)
                    if (lowercase(first[c]) == "axis" + std::to_string(a + 1))
                        meaning = a == 0 ? ColumnMeaning::X
                                         : (a == 1 ? ColumnMeaning::Y : ColumnMeaning::Z);
            switch (meaning) {
                case ColumnMeaning::Time:
                    if (d.timeColumn < 0) d.timeColumn = c;
                    break;
                case ColumnMeaning::X:
                    if (d.axisColumn[0] < 0) d.axisColumn[0] = c;
                    break;
                case ColumnMeaning::Y:
                    if (d.axisColumn[1] < 0) d.axisColumn[1] = c;
                    break;
                case ColumnMeaning::Z:
                    if (d.axisColumn[2] < 0) d.axisColumn[2] = c;
                    break;
                case ColumnMeaning::Temperature:
                    if (d.temperatureColumn < 0) d.temperatureColumn = c;
                    break;
                default:
                    break;
            }
        }
        const bool namedAxes = d.axisColumn[0] >= 0 && d.axisColumn[1] >= 0 && d.axisColumn[2] >= 0;
        const bool userAxes = user.columns.x >= 0 && user.columns.y >= 0 && user.columns.z >= 0;
        if (!namedAxes && !userAxes) {
            std::string list;
            for (std::string_view f : first)
                list += (list.empty() ? "" : ", ") + std::string(f);
            throw Error(path, "line 1",
                        "no x, y and z columns among the header's names (" + list + ")",
                        "name the columns x, y, z, or give their positions");
        }
    } else {
        // The usual order without a header: time, x, y, z (further columns ignored), or
        // x, y, z alone.
        const bool firstIsTime = columns >= 4 || isDateTime(row[0]);
        if (firstIsTime) {
            d.timeColumn = 0;
            for (int a = 0; a < 3; ++a)
                d.axisColumn[a] = 1 + a;
        } else {
            for (int a = 0; a < 3; ++a)
                d.axisColumn[a] = a;
        }
    }
    // Positions the user gave win.
    if (user.columns.time >= 0) d.timeColumn = user.columns.time;
    if (user.columns.x >= 0) d.axisColumn[0] = user.columns.x;
    if (user.columns.y >= 0) d.axisColumn[1] = user.columns.y;
    if (user.columns.z >= 0) d.axisColumn[2] = user.columns.z;
    if (user.columns.temperature >= 0) d.temperatureColumn = user.columns.temperature;
    if (user.columns.noTime) d.timeColumn = -1;
    if (user.columns.noTemperature) d.temperatureColumn = -1;
    for (int c :
         {d.timeColumn, d.axisColumn[0], d.axisColumn[1], d.axisColumn[2], d.temperatureColumn})
        if (c >= columns)
            throw Error(path, "line " + std::to_string(d.hasHeader ? 2 : 1),
                        "column " + std::to_string(c + 1) +
                            " was asked for, but the line has only " + std::to_string(columns) +
                            " columns");

    for (std::size_t l = d.hasHeader ? 1 : 0; l < lines.size(); ++l) {
        const auto fields = splitFields(lines[l], d.delimiter);
        for (int c : d.axisColumn) {
            if (c >= static_cast<int>(fields.size())) continue;
            const std::string_view v = fields[c];
            const std::size_t dot = v.find(d.decimalPoint);
            if (dot == std::string_view::npos) continue;
            std::size_t digits = 0;
            while (dot + 1 + digits < v.size() && v[dot + 1 + digits] >= '0' &&
                   v[dot + 1 + digits] <= '9')
                ++digits;
            d.valueDecimals = std::max(d.valueDecimals, static_cast<int>(digits));
        }
    }
    if (d.timeColumn < 0) {
        if (!(user.rateHz > 0))
            throw Error(path, "", "the file has no time column, so its sample rate is unknown",
                        "give the rate (--rate HZ)");
        d.timeFormat = TimeFormat::Generated;
        return d;
    }
    const std::string_view t = row[d.timeColumn];
    std::vector<std::string_view> times;
    for (std::size_t l = d.hasHeader ? 1 : 0; l < lines.size(); ++l)
        if (const auto fields = splitFields(lines[l], d.delimiter);
            d.timeColumn < static_cast<int>(fields.size()))
            times.push_back(fields[d.timeColumn]);
    const std::optional<DateOrder> order = textDateOrder(times, hints, path, d.notes);
    if (auto iso = order ? parseDateTime(t, *order) : std::nullopt) {
        d.dateOrder = *order;
        d.timeFormat = TimeFormat::IsoDateTime;
        d.timeDecimals = iso->decimals;
        d.isoSeparator = t.substr(0, t.find(':')).find('T') != std::string_view::npos ? 'T' : ' ';
        d.utcOffsetS = iso->zoneOffsetS;
        if (!iso->zoneOffsetS)
            d.timeZone = "local time, zone unknown";
        else
            d.timeZone = *iso->zoneOffsetS == 0 ? "UTC" : formatUtcOffset(*iso->zoneOffsetS);
        d.zoneName = iso->zoneName;
        d.zeroOffsetAsZ = iso->zoneOffsetS == 0 && t.find('Z', 10) != std::string_view::npos;
    } else if (isNumber(t, d.decimalPoint)) {
        double v = 0;
        fast_float::parse_options options(fast_float::chars_format::general, d.decimalPoint);
        fast_float::from_chars_advanced(t.data(), t.data() + t.size(), v, options);
        const std::size_t dot = t.find(d.decimalPoint);
        d.timeDecimals = dot == std::string_view::npos ? 0 : static_cast<int>(t.size() - dot - 1);
        if (v > 1e11) {
            d.timeFormat = TimeFormat::UnixMilliseconds;
            d.timeZone = "UTC";
        } else if (v > 1e8) {
            d.timeFormat = TimeFormat::UnixSeconds;
            d.timeZone = "UTC";
        } else {
            d.timeFormat = TimeFormat::ElapsedSeconds;
            d.timeZone = "elapsed time, no calendar";
        }
    } else {
        throw Error(path, "line " + std::to_string(d.hasHeader ? 2 : 1),
                    "the time '" + std::string(t) + "' is neither a number nor a date-time",
                    "times must look like 1551178506.01, 2019-12-23 21:04:06.690 or (month or day "
                    "first) 12/23/2019 21:04:06.690");
    }
    return d;
}

}  // namespace accelcal::readers
