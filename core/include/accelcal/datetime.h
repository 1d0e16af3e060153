// SPDX-License-Identifier: GPL-3.0-or-later
// Calendar time without a time-zone database: files give times as Unix seconds or as
// ISO-8601 text, with or without a zone. Times are kept as seconds on the file's clock.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace accelcal {

/// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's algorithm).
std::int64_t daysFromCivil(int year, unsigned month, unsigned day);

struct ParsedDateTime {
    double seconds = 0;              // seconds since 1970-01-01 00:00:00 of the written clock
    std::optional<int> zoneOffsetS;  // set when the text carries Z or ±hh:mm
    int decimals = 0;                // digits after the seconds' decimal point
    std::string_view zoneName;  // "Europe/London" of a "[Europe/London]" suffix (into the text)
};

/// Parses "YYYY-MM-DD[T ]hh:mm[:ss[.fff…]][Z|±hh[:]mm][ ][[Zone/Name]]" (the bracketed
/// zone name after an offset, as RFC 9557 and biobank's CSV write it). Returns nullopt
/// when text is not such a date-time. With a zone, seconds are UTC (the offset removed).
std::optional<ParsedDateTime> parseIsoDateTime(std::string_view text);

/// The order of a date's fields, as an exporter declares it ("date format M/d/yyyy").
enum class DateOrder { YearMonthDay, MonthDayYear, DayMonthYear };

/// "yyyy-MM-dd", "M/d/yyyy" or "d/M/yyyy": how the order is written in messages.
const char* dateOrderName(DateOrder order);

/// Parses a date-time whose date is in this order: year first is ISO-8601 as above;
/// month or day first is "M/d/yyyy h:mm[:ss[.fff]]" (ActiLife) with '/', '-' or '.'
/// between the fields, one or two digits for the month, the day and the hour. Any order
/// also takes a colon before exactly three digits of milliseconds ("13:29:50:430", as
/// GENEActiv's export writes them). nullopt when text is not such a date-time.
std::optional<ParsedDateTime> parseDateTime(std::string_view text, DateOrder order);

/// "2026-01-05 07:30:00.250" (decimals digits after the seconds; 0 for none).
std::string formatIsoDateTime(double seconds, int decimals = 0);

/// "+01:00", "-05:30"; "Z" for 0 when zeroAsZ.
std::string formatUtcOffset(int offsetS, bool zeroAsZ = false);

}  // namespace accelcal
