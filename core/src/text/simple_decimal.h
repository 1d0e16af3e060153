// SPDX-License-Identifier: GPL-3.0-or-later
// The common case of numbers in recordings, "[-]digits[.digits]" with at most 19
// digits, parsed without the generality of fast_float: the digits make an integer
// mantissa m < 2^53, and m / 10^k is one correctly rounded division (Clinger's fast
// path), so the result equals what a full parser gives. Anything else returns false.
// Digits are taken eight at a time (SWAR, as in fast_float's parse_eight_digits), which
// needs 8 readable bytes after p: callers keep slack after their data.
#pragma once

#include <cstdint>
#include <cstring>

namespace accelcal::text {

/// Counts the digits at s (up to 8) and returns their value; reads 8 bytes.
inline int digitRun8(const char* s, std::uint64_t& value) {
    std::uint64_t v;
    std::memcpy(&v, s, 8);
    // A byte is a digit when its high nibble is 3 and adding 6 keeps it 3.
    const std::uint64_t notDigit = ((v & 0xF0F0F0F0F0F0F0F0ull) |
                                    (((v + 0x0606060606060606ull) & 0xF0F0F0F0F0F0F0F0ull) >> 4)) ^
                                   0x3333333333333333ull;
    const int n = notDigit ? __builtin_ctzll(notDigit) >> 3 : 8;
    if (n == 0) {
        value = 0;
        return 0;
    }
    // The run's digits moved to the top bytes; the bytes below read as leading zeros.
    std::uint64_t d = (v - 0x3030303030303030ull) << ((8 - n) * 8);
    d = d * 10 + (d >> 8);
    d = (((d & 0x000000FF000000FFull) * (100 + (1000000ull << 32))) +
         (((d >> 16) & 0x000000FF000000FFull) * (1 + (10000ull << 32)))) >>
        32;
    value = static_cast<std::uint32_t>(d);
    return n;
}

inline bool parseSimpleDecimal(const char*& p, const char* end, char decimalPoint, double& out) {
    static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,
                                        1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19};
    static constexpr std::uint64_t kPow10Int[] = {1,      10,      100,      1000,     10000,
                                                  100000, 1000000, 10000000, 100000000};
    const char* s = p;
    if (end - s < 48) {  // near the end of the data: digit by digit
        const bool negative = s < end && *s == '-';
        s += negative;
        std::uint64_t mantissa = 0;
        int digits = 0, fraction = 0;
        while (s < end && static_cast<unsigned>(*s - '0') < 10 && digits < 20)
            mantissa = mantissa * 10 + static_cast<unsigned>(*s++ - '0'), ++digits;
        if (s < end && *s == decimalPoint) {
            ++s;
            while (s < end && static_cast<unsigned>(*s - '0') < 10 && digits < 20)
                mantissa = mantissa * 10 + static_cast<unsigned>(*s++ - '0'), ++digits, ++fraction;
        }
        if (digits == 0 || digits > 19 || mantissa > (std::uint64_t(1) << 53)) return false;
        if (s < end && (*s == 'e' || *s == 'E' || static_cast<unsigned>(*s - '0') < 10))
            return false;
        const double v = static_cast<double>(mantissa) / kPow10[fraction];
        out = negative ? -v : v;
        p = s;
        return true;
    }
    const bool negative = *s == '-';
    s += negative;
    std::uint64_t mantissa = 0, run = 0;
    int digits = 0, fraction = 0, n;
    do {
        n = digitRun8(s, run);
        mantissa = mantissa * kPow10Int[n] + run;
        s += n;
        digits += n;
    } while (n == 8 && digits < 20);
    if (*s == decimalPoint) {
        ++s;
        do {
            n = digitRun8(s, run);
            mantissa = mantissa * kPow10Int[n] + run;
            s += n;
            digits += n;
            fraction += n;
        } while (n == 8 && digits < 20);
    }
    if (digits == 0 || digits > 19 || mantissa > (std::uint64_t(1) << 53)) return false;
    if (*s == 'e' || *s == 'E') return false;
    const double v = static_cast<double>(mantissa) / kPow10[fraction];
    out = negative ? -v : v;
    p = s;
    return true;
}

}  // namespace accelcal::text
