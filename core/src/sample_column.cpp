// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/sample_column.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "huge_pages.h"

namespace accelcal {
namespace {

// The steps a page is tried with after the reader's own coding, the commonest first:
// .cwa's 1/256 g, ActiLife's 1/1000 g, 4 decimals, the finer powers of two of 16-bit
// sensors at higher ranges, and coarser ones. Each with its inverse, exact, so that
// finding a code is a product.
struct Step {
    double stepG, perG;
};
constexpr Step kSteps[] = {
    {1.0 / 256, 256},     {1e-3, 1e3},        {1e-4, 1e4},
    {1.0 / 512, 512},     {1.0 / 1024, 1024}, {1.0 / 2048, 2048},
    {1.0 / 4096, 4096},   {1.0 / 8192, 8192}, {1.0 / 16384, 16384},
    {1.0 / 32768, 32768}, {1.0 / 128, 128},   {1.0 / 64, 64},
    {1e-2, 1e2},          {1e-1, 1e1},        {1, 1},
};

// -0, which printf-style writers give small negatives ("-0.0000"), has a code of its own.
constexpr std::int16_t kNegativeZero = -32768;

// A step's coding is (code * step - 0) / 1: the same float as code * step.
float decode(std::int16_t code, const CountCoding& c) {
    return code == kNegativeZero ? -0.0f : c.valueOf(code);
}

// Every value is exactly decode(code) for a 16-bit code, compared bit for bit (a NaN, or
// a value off the coding or out of range, fits none). Branch-light, as it runs on every
// sample loaded; a coding that fails is given up within 64 values.
bool fits(const float* v, std::size_t n, const CountCoding& coding, double perCount,
          std::int16_t* codes) {
    // Adding and taking away 1.5 * 2^52 rounds to the nearest integer, ties to even as
    // nearbyint does (exact below 2^51; larger values fail the range test).
    constexpr double kRound = 6755399441055744.0;
    bool all = true;
    for (std::size_t i = 0; i < n; ++i) {
        const double code = ((v[i] * coding.divisor + coding.offset) * perCount + kRound) - kRound;
        const bool inRange = std::fabs(code) <= 32767;  // false for a NaN
        const auto c = static_cast<std::int16_t>(inRange ? code : 0);
        codes[i] = v[i] == 0 && std::signbit(v[i]) ? kNegativeZero : c;  // -0 itself
        all &= inRange && std::bit_cast<std::uint32_t>(decode(codes[i], coding)) ==
                              std::bit_cast<std::uint32_t>(v[i]);
        if (i % 64 == 63 && !all) return false;
    }
    return all;
}

}  // namespace

SampleColumn::SampleColumn() {
    for (const Step& s : kSteps)
        codings_.push_back({{s.stepG, 0, 1}, s.perG});
}

void SampleColumn::declare(const CountCoding& c) {
    if (!pages_.empty() || !pending_.empty() || !(c.countScale != 0) || !(c.divisor != 0))
        return;  // a coding once values are held would renumber their pages'
    codings_.insert(codings_.begin(), Coding{c, 1 / c.countScale});
    lastCoding_ = 0;
}

void SampleColumn::append(const float* values, std::size_t n) {
    while (n > 0) {
        const std::size_t take = std::min(n, kPageSamples - pending_.size());
        pending_.insert(pending_.end(), values, values + take);
        values += take;
        n -= take;
        if (pending_.size() == kPageSamples) sealPage();
    }
}

void SampleColumn::sealPage() {
    const std::size_t at = codes_.size();
    codes_.resize(at + kPageSamples);
    for (std::size_t k = 0; k < codings_.size(); ++k) {
        const std::size_t i = (lastCoding_ + k) % codings_.size();
        const Coding& c = codings_[i];
        if (fits(pending_.data(), kPageSamples, c.value, c.perCount, codes_.data() + at)) {
            pages_.push_back({at, static_cast<int>(i)});
            lastCoding_ = i;
            pending_.clear();
            return;
        }
    }
    codes_.resize(at);
    pages_.push_back({floats_.size(), -1});
    floats_.insert(floats_.end(), pending_.begin(), pending_.end());
    pending_.clear();
}

void SampleColumn::reserve(std::size_t n) {
    codes_.reserve(n);
    floats_.reserve(n);  // a recording whose values fit no coding
    pages_.reserve(n / kPageSamples + 1);
    pending_.reserve(kPageSamples);
    adviseHugePages(codes_);
    adviseHugePages(floats_);
}

float SampleColumn::operator[](std::size_t i) const {
    const std::size_t page = i / kPageSamples, k = i % kPageSamples;
    if (page == pages_.size()) return pending_[k];
    const Page& p = pages_[page];
    if (p.coding < 0) return floats_[p.at + k];
    return decode(codes_[p.at + k], codings_[static_cast<std::size_t>(p.coding)].value);
}

void SampleColumn::copy(std::size_t from, std::size_t n, float* out) const {
    while (n > 0) {
        const std::size_t page = from / kPageSamples, k = from % kPageSamples;
        const std::size_t take = std::min(n, kPageSamples - k);
        if (page == pages_.size()) {
            std::memcpy(out, pending_.data() + k, take * sizeof(float));
        } else if (const Page& p = pages_[page]; p.coding < 0) {
            std::memcpy(out, floats_.data() + p.at + k, take * sizeof(float));
        } else {
            const CountCoding& c = codings_[static_cast<std::size_t>(p.coding)].value;
            const std::int16_t* codes = codes_.data() + p.at + k;
            if (c.offset == 0 && c.divisor == 1) {  // a step: a product, without the division
                const CountCoding step{c.countScale, 0, 1};
                for (std::size_t i = 0; i < take; ++i)
                    out[i] = decode(codes[i], step);
            } else {
                for (std::size_t i = 0; i < take; ++i)
                    out[i] = decode(codes[i], c);
            }
        }
        out += take;
        from += take;
        n -= take;
    }
}

std::size_t SampleColumn::bytes() const {
    return codes_.size() * sizeof(std::int16_t) + floats_.size() * sizeof(float) +
           pending_.size() * sizeof(float) + pages_.size() * sizeof(Page);
}

double SampleColumn::packedFraction() const {
    return pages_.empty() ? 0.0
                          : static_cast<double>(codes_.size()) /
                                static_cast<double>(pages_.size() * kPageSamples);
}

}  // namespace accelcal
