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

/// Appends value with exactly `decimals` digits after the point (0..9), rounded half
/// away from zero; "-0.0000" is written as "0.0000". Non-finite values are written "NaN".
inline void appendFixed(std::string& out, double value, int decimals) {
    static constexpr double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    if (!std::isfinite(value) || std::fabs(value) * kPow10[decimals] > 9e18) {
        out += "NaN";
        return;
    }
    // Rounded half away from zero as std::round would, without its library call (not
    // inlined below SSE 4.1); the fraction magnitude - v is exact for every double.
    const double magnitude = std::fabs(value) * kPow10[decimals];
    std::uint64_t v = static_cast<std::uint64_t>(magnitude);
    if (magnitude - static_cast<double>(v) >= 0.5) ++v;
    const double scaled = static_cast<double>(v);
    char buf[32];
    char* end = buf + sizeof buf;
    char* p = end;
    for (int d = 0; d < decimals; ++d) {
        *--p = static_cast<char>('0' + v % 10);
        v /= 10;
    }
    if (decimals > 0) *--p = '.';
    do {
        *--p = static_cast<char>('0' + v % 10);
        v /= 10;
    } while (v);
    if (value < 0 && scaled != 0) *--p = '-';
    out.append(p, static_cast<std::size_t>(end - p));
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
