// SPDX-License-Identifier: GPL-3.0-or-later
// How a plain CSV file is written, found from its first lines: the delimiter, the
// decimal mark, whether a header row names the columns, which column holds what, and
// how times are written.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/datetime.h"
#include "accelcal/readers.h"

namespace accelcal::readers {

struct CsvDialect {
    char delimiter = ',';
    char decimalPoint = '.';
    bool hasHeader = false;
    std::vector<std::string> names;  // header names, or "column 1", ... without a header
    int timeColumn = -1;             // 0-based; -1: the file has no times
    int axisColumn[3] = {-1, -1, -1};
    int temperatureColumn = -1;
    TimeFormat timeFormat = TimeFormat::Generated;
    int timeDecimals = 0;
    char isoSeparator = ' ';
    int valueDecimals = 0;          // most decimals of an x, y or z value in the first lines
    std::string timeZone;           // from the first time: "UTC", "+01:00", or unknown
    std::optional<int> utcOffsetS;  // the first time's offset; nullopt: local time or numbers
    std::string zoneName;           // "Europe/London" when the times name it
    bool zeroOffsetAsZ = true;      // UTC written "Z" (not "+00:00")
    DateOrder dateOrder = DateOrder::YearMonthDay;  // of text times
    std::size_t preambleLines = 0;   // lines of notes before the table (blank ones counted)
    std::vector<std::string> notes;  // for RecordingInfo::notes
};

/// What a format built on CSV knows of its columns before they are read.
struct CsvHints {
    /// The date order the exporter declares ("date format M/d/yyyy"), already checked
    /// against its own start date; text times are read in it unless they cannot be.
    std::optional<DateOrder> declaredDateOrder;
    std::string declaredBy;        // "the ActiLife header", for notes and errors
    bool axisNumberNames = false;  // "Axis1", "Axis2", "Axis3" are x, y, z (ActiLife raw)
};

/// What a header name says about its column.
enum class ColumnMeaning { Unknown, Time, X, Y, Z, Temperature, Other };
ColumnMeaning classifyColumnName(std::string_view name);

/// Splits one line by delimiter, trimming spaces and surrounding quotes.
std::vector<std::string_view> splitFields(std::string_view line, char delimiter);

/// s without the spaces, tabs and CRs around it, nor any of alsoTrailing at its end
/// (Excel leaves ",,," after a header line's text), nor one pair of quotes around it.
std::string_view trimField(std::string_view s, std::string_view alsoTrailing = {});

/// A line of a table: 2 or more of one delimiter (',', ';' or tab), so 3 or more
/// fields. A header's lines have at most a decimal comma ("Battery Voltage: 4,26") once
/// trimmed.
bool isTableLine(std::string_view line);

/// Finds the dialect from the first lines of the file (complete lines, '\n' ended).
/// user: column positions the user gave (they win). Throws Error naming path.
CsvDialect sniffCsvDialect(std::string_view firstLines, const ReadOptions& user,
                           const std::string& path, const CsvHints& hints = {});

}  // namespace accelcal::readers
