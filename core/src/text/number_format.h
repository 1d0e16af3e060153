// SPDX-License-Identifier: GPL-3.0-or-later
// Fast fixed-point number formatting for the large CSV files accelcal writes
// (std::to_chars with a precision is several times slower on GCC 12), and the short
// numbers of coefficient files: written to read back exactly, read as whole fields.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

namespace accelcal::text {

/// The most bytes writeFixed writes: a sign, 19 digits, the point and 9 decimals.
constexpr std::size_t kMaxFixedBytes = 32;

/// Writes value at p with exactly `decimals` digits after the point (0..9), rounded half
/// away from zero, and returns the end; "-0.0000" is written as "0.0000". Non-finite
/// values (and those beyond 9e18 in units of the last digit) are written "NaN".
inline char* writeFixed(char* p, double value, int decimals) {
    static constexpr double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    if (!std::isfinite(value) || std::fabs(value) * kPow10[decimals] > 9e18) {
        p[0] = 'N', p[1] = 'a', p[2] = 'N';
        return p + 3;
    }
    // Rounded half away from zero as std::round would, without its library call (not
    // inlined below SSE 4.1); the fraction magnitude - v is exact for every double.
    const double magnitude = std::fabs(value) * kPow10[decimals];
    std::uint64_t v = static_cast<std::uint64_t>(magnitude);
    if (magnitude - static_cast<double>(v) >= 0.5) ++v;
    const bool negative = value < 0 && v != 0;
    char digits[kMaxFixedBytes];  // written backwards from the end
    char* const end = digits + sizeof digits;
    char* d = end;
    for (int k = 0; k < decimals; ++k) {
        *--d = static_cast<char>('0' + v % 10);
        v /= 10;
    }
    if (decimals > 0) *--d = '.';
    do {
        *--d = static_cast<char>('0' + v % 10);
        v /= 10;
    } while (v);
    if (negative) *--d = '-';
    while (d < end)
        *p++ = *d++;
    return p;
}

/// Appends value as writeFixed writes it.
inline void appendFixed(std::string& out, double value, int decimals) {
    char buf[kMaxFixedBytes];
    out.append(buf, static_cast<std::size_t>(writeFixed(buf, value, decimals) - buf));
}

/// 15 significant digits: reads back to the last bit that matters ("inf", "nan" as printf has
/// them).
inline std::string formatRoundTrip(double value) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15g", value);
    return buf;
}

/// The whole text as a number (infinities included); nullopt when it is empty or
/// anything follows the number.
inline std::optional<double> parseWholeNumber(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (!end || *end != '\0') return std::nullopt;
    return v;
}

}  // namespace accelcal::text
