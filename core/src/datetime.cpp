// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/datetime.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace accelcal {

std::int64_t daysFromCivil(int year, unsigned month, unsigned day) {
    year -= month <= 2;
    const std::int64_t era = (year >= 0 ? year : year - 399) / 400;
    const unsigned yoe = static_cast<unsigned>(year - era * 400);
    const unsigned doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

namespace {

bool digits(std::string_view s, std::size_t pos, std::size_t n, int& out) {
    if (pos + n > s.size()) return false;
    int v = 0;
    for (std::size_t i = pos; i < pos + n; ++i) {
        const char c = s[i];
        if (c < '0' || c > '9') return false;
        v = v * 10 + (c - '0');
    }
    out = v;
    return true;
}

void civilFromDays(std::int64_t z, int& y, unsigned& m, unsigned& d) {
    z += 719468;
    const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
    const unsigned doe = static_cast<unsigned>(z - era * 146097);
    const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const unsigned mp = (5 * doy + 2) / 153;
    d = doy - (153 * mp + 2) / 5 + 1;
    m = mp < 10 ? mp + 3 : mp - 9;
    y = static_cast<int>(yoe + era * 400 + (m <= 2));
}

}  // namespace

std::optional<ParsedDateTime> parseIsoDateTime(std::string_view s) {
    int year, month, day, hour, minute, second = 0;
    if (!digits(s, 0, 4, year) || s.size() < 16 || s[4] != '-' || !digits(s, 5, 2, month) ||
        s[7] != '-' || !digits(s, 8, 2, day) || (s[10] != 'T' && s[10] != ' ') ||
        !digits(s, 11, 2, hour) || s[13] != ':' || !digits(s, 14, 2, minute))
        return std::nullopt;
    if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 24 || minute > 59)
        return std::nullopt;
    std::size_t pos = 16;
    ParsedDateTime out;
    double fraction = 0;
    if (pos < s.size() && s[pos] == ':') {
        if (!digits(s, pos + 1, 2, second) || second > 60) return std::nullopt;
        pos += 3;
        if (pos < s.size() && (s[pos] == '.' || s[pos] == ',')) {
            ++pos;
            double scale = 0.1;
            while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
                fraction += (s[pos] - '0') * scale;
                scale *= 0.1;
                ++out.decimals;
                ++pos;
            }
            if (out.decimals == 0) return std::nullopt;
        }
    }
    // A zone name after the offset: "+01:00[Europe/London]", "+0100 [Europe/London]".
    if (const std::size_t open = s.find('[', pos); open != std::string_view::npos) {
        if (s.back() != ']' || open + 2 >= s.size() ||
            s.find_first_of("[] ", open + 1) != s.size() - 1)
            return std::nullopt;
        out.zoneName = s.substr(open + 1, s.size() - open - 2);
        s = s.substr(0, open);
        if (!s.empty() && s.back() == ' ') s.remove_suffix(1);
        if (pos >= s.size())
            return std::nullopt;  // a name needs an offset: it does not say which one applies
    }
    if (pos < s.size()) {
        if (s[pos] == 'Z' && pos + 1 == s.size()) {
            out.zoneOffsetS = 0;
        } else if (s[pos] == '+' || s[pos] == '-') {
            int zh, zm = 0;
            if (!digits(s, pos + 1, 2, zh)) return std::nullopt;
            std::size_t p = pos + 3;
            if (p < s.size() && s[p] == ':') ++p;
            if (p < s.size() && !digits(s, p, 2, zm)) return std::nullopt;
            if (p < s.size()) p += 2;
            if (p != s.size() || zh > 23 || zm > 59) return std::nullopt;
            out.zoneOffsetS = (s[pos] == '-' ? -1 : 1) * (zh * 3600 + zm * 60);
        } else {
            return std::nullopt;
        }
    }
    const double wholeSeconds = static_cast<double>(daysFromCivil(year, month, day) * 86400 +
                                                    hour * 3600 + minute * 60 + second);
    out.seconds = wholeSeconds + fraction - (out.zoneOffsetS ? *out.zoneOffsetS : 0);
    return out;
}

const char* dateOrderName(DateOrder order) {
    switch (order) {
        case DateOrder::MonthDayYear:
            return "M/d/yyyy";
        case DateOrder::DayMonthYear:
            return "d/M/yyyy";
        case DateOrder::YearMonthDay:
            break;
    }
    return "yyyy-MM-dd";
}

namespace {

// A run of 1 to maxDigits digits at pos; advances pos past it.
bool digitRun(std::string_view s, std::size_t& pos, std::size_t maxDigits, int& out) {
    std::size_t n = 0;
    int v = 0;
    while (pos + n < s.size() && n <= maxDigits && s[pos + n] >= '0' && s[pos + n] <= '9')
        v = v * 10 + (s[pos + n++] - '0');
    if (n == 0 || n > maxDigits) return false;
    pos += n;
    out = v;
    return true;
}

// "M/d/yyyy", "dd.MM.yyyy"... from pos (advanced past it): the fields in this order,
// one separator among '/', '-' and '.', a year of four digits.
bool yearLastDate(std::string_view s, std::size_t& pos, DateOrder order, int& year, int& month,
                  int& day) {
    int first, second;
    if (!digitRun(s, pos, 2, first) || pos >= s.size()) return false;
    const char separator = s[pos++];
    if (separator != '/' && separator != '-' && separator != '.') return false;
    if (!digitRun(s, pos, 2, second) || pos >= s.size() || s[pos++] != separator) return false;
    const std::size_t yearAt = pos;
    if (!digitRun(s, pos, 4, year) || pos - yearAt != 4) return false;
    month = order == DateOrder::MonthDayYear ? first : second;
    day = order == DateOrder::MonthDayYear ? second : first;
    return true;
}

// The usual year-last date-time, "M/d/yyyy h:mm[:ss[.fff]]" without a zone, read in
// place, as fast as ISO-8601 text is; nullopt sends anything else to the copy below.
std::optional<ParsedDateTime> yearLastInPlace(std::string_view s, DateOrder order) {
    std::size_t pos = 0;
    int year, month, day, hour, minute, second = 0;
    if (!yearLastDate(s, pos, order, year, month, day) || pos >= s.size() ||
        (s[pos] != ' ' && s[pos] != 'T'))
        return std::nullopt;
    ++pos;
    if (!digitRun(s, pos, 2, hour) || pos >= s.size() || s[pos++] != ':') return std::nullopt;
    if (!digits(s, pos, 2, minute)) return std::nullopt;
    pos += 2;
    ParsedDateTime out;
    double fraction = 0;
    if (pos < s.size() && s[pos] == ':') {
        if (!digits(s, pos + 1, 2, second)) return std::nullopt;
        pos += 3;
        if (pos < s.size() && (s[pos] == '.' || s[pos] == ',')) {
            ++pos;
            double scale = 0.1;  // as parseIsoDateTime sums them: the same doubles
            while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
                fraction += (s[pos++] - '0') * scale;
                scale *= 0.1;
                ++out.decimals;
            }
            if (out.decimals == 0) return std::nullopt;
        }
    }
    if (pos != s.size() || month < 1 || month > 12 || day < 1 || day > 31 || hour > 24 ||
        minute > 59 || second > 60)
        return std::nullopt;
    out.seconds =
        static_cast<double>(
            daysFromCivil(year, static_cast<unsigned>(month), static_cast<unsigned>(day)) * 86400 +
            hour * 3600 + minute * 60 + second) +
        fraction;
    return out;
}

// Writes s into out as the ISO-8601 text parseIsoDateTime reads: the date's fields put
// year first, a one-digit hour padded, a colon before milliseconds made a point.
bool asIsoText(std::string_view s, DateOrder order, std::string& out) {
    std::size_t pos = 0;
    if (order == DateOrder::YearMonthDay) {
        if (s.size() < 10) return false;
        out.assign(s.substr(0, 10));
        pos = 10;
    } else {
        int year, month, day;
        if (!yearLastDate(s, pos, order, year, month, day)) return false;
        char date[16];
        std::snprintf(date, sizeof date, "%04d-%02d-%02d", year, month, day);
        out.assign(date);
    }
    if (pos >= s.size() || (s[pos] != ' ' && s[pos] != 'T')) return false;
    out += s[pos++];
    const std::size_t hourAt = pos;
    int hour;
    if (!digitRun(s, pos, 2, hour)) return false;
    const std::size_t time = out.size();  // where hh starts in out
    if (pos - hourAt == 1) out += '0';
    out.append(s.substr(hourAt));
    // "hh:mm:ss:SSS": the third colon of the time, followed by exactly three digits.
    if (out.size() >= time + 12 && out[time + 2] == ':' && out[time + 5] == ':' &&
        out[time + 8] == ':' &&
        (out.size() == time + 12 || out.find_first_of("Z+-[ ", time + 12) == time + 12))
        out[time + 8] = '.';
    return true;
}

}  // namespace

std::optional<ParsedDateTime> parseDateTime(std::string_view text, DateOrder order) {
    if (order == DateOrder::YearMonthDay) {
        if (auto iso = parseIsoDateTime(text)) return iso;  // the usual case, without a copy
    } else if (auto t = yearLastInPlace(text, order)) {
        return t;
    }
    thread_local std::string iso;
    if (!asIsoText(text, order, iso)) return std::nullopt;
    std::optional<ParsedDateTime> t = parseIsoDateTime(iso);
    if (t && !t->zoneName.empty()) {
        // Into text, not the copy: the name is the same text at the end of both.
        t->zoneName = text.substr(text.size() - t->zoneName.size() - 1, t->zoneName.size());
    }
    return t;
}

std::string formatUtcOffset(int offsetS, bool zeroAsZ) {
    if (offsetS == 0 && zeroAsZ) return "Z";
    const int off = std::abs(offsetS);
    char buf[16];
    std::snprintf(buf, sizeof buf, "%c%02d:%02d", offsetS < 0 ? '-' : '+', off / 3600,
                  off / 60 % 60);
    return buf;
}

std::string formatIsoDateTime(double seconds, int decimals) {
    decimals = decimals < 0 ? 0 : (decimals > 9 ? 9 : decimals);
    double scaleD = std::pow(10.0, decimals);
    // Round once at the precision shown, so 59.9996 s never prints as 59.1000.
    const double ticks = std::floor(seconds * scaleD + 0.5);
    const std::int64_t scale = static_cast<std::int64_t>(scaleD);
    std::int64_t t = static_cast<std::int64_t>(ticks);
    std::int64_t frac = ((t % scale) + scale) % scale;
    std::int64_t whole = (t - frac) / scale;
    std::int64_t days = whole >= 0 ? whole / 86400 : (whole - 86399) / 86400;
    std::int64_t sod = whole - days * 86400;
    int y;
    unsigned m, d;
    civilFromDays(days, y, m, d);
    char buf[64];
    int n = std::snprintf(buf, sizeof buf, "%04d-%02u-%02u %02d:%02d:%02d", y, m, d,
                          static_cast<int>(sod / 3600), static_cast<int>(sod / 60 % 60),
                          static_cast<int>(sod % 60));
    if (decimals > 0 && decimals <= 9)
        std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ".%0*lld", decimals,
                      static_cast<long long>(frac));
    return buf;
}

}  // namespace accelcal
