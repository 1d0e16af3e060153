// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/sample_npy_writer.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "correction_terms.h"

namespace accelcal {
namespace {

// The header's dictionary holds the shape as a decimal number; it is padded to the
// room of the largest count, so the header written first and the one written at the
// end have one length.
constexpr int kCountDigits = 20;
// numpy pads its headers so the data starts on a multiple of 64 bytes; so does this.
constexpr std::size_t kDataAlignment = 64;
constexpr std::size_t kPreambleBytes = 10;  // magic (6), version (2), header length (2)

}  // namespace

SampleNpyWriter::SampleNpyWriter(const std::string& path, const RecordingInfo& info)
    : out_(path), temperature_(info.hasTemperature) {
    const std::string first = header();
    out_.write(first);
    bytes_ = first.size();
}

std::string SampleNpyWriter::header() const {
    const char* order = std::endian::native == std::endian::little ? "<" : ">";
    std::string dict = std::string("{'descr': [('time', '") + order + "f8'), ('x', '" + order +
                       "f4'), ('y', '" + order + "f4'), ('z', '" + order + "f4')" +
                       (temperature_ ? std::string(", ('temperature', '") + order + "f4')" : "") +
                       "], 'fortran_order': False, 'shape': (" + std::to_string(samples_) + ",), }";
    dict.append(kCountDigits - std::to_string(samples_).size(), ' ');
    const std::size_t unpadded = kPreambleBytes + dict.size() + 1;  // + the closing newline
    dict.append((kDataAlignment - unpadded % kDataAlignment) % kDataAlignment, ' ');
    dict += '\n';
    std::string h = "\x93NUMPY";
    h += '\x01';
    h += '\x00';
    h += static_cast<char>(dict.size() & 0xFF);  // little-endian, whatever the machine
    h += static_cast<char>(dict.size() >> 8);
    return h + dict;
}

void SampleNpyWriter::write(const SampleChunk& chunk, const Coefficients& coefficients) {
    const CorrectionTerms terms(chunk, coefficients);
    const std::size_t recordBytes = temperature_ ? 24 : 20;
    records_.resize(chunk.size() * recordBytes);
    char* at = records_.data();
    double g[3];
    for (std::size_t i = 0; i < chunk.size(); ++i) {
        terms.correct(chunk, i, g);
        const float values[4] = {
            static_cast<float>(g[0]), static_cast<float>(g[1]), static_cast<float>(g[2]),
            chunk.temperatureC.empty() ? std::nanf("") : chunk.temperatureC[i]};
        std::memcpy(at, &chunk.timeS[i], 8);
        std::memcpy(at + 8, values, recordBytes - 8);
        at += recordBytes;
    }
    out_.write(records_);
    samples_ += chunk.size();
    bytes_ += records_.size();
}

void SampleNpyWriter::commit() {
    out_.overwriteStart(header());
    out_.commit();
}

}  // namespace accelcal
