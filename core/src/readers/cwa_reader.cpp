// SPDX-License-Identifier: GPL-3.0-or-later
#include "cwa_reader.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "../text/byte_source.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "block_sequencer.h"
#include "read_ahead.h"

namespace accelcal::readers {
namespace {

constexpr std::size_t kBlock = 512;
constexpr std::size_t kBlocksPerRead = 2048;  // 1 MiB

std::uint16_t u16(const unsigned char* p) {
    return static_cast<std::uint16_t>(p[0] | p[1] << 8);
}
std::int16_t s16(const unsigned char* p) {
    return static_cast<std::int16_t>(u16(p));
}
std::uint32_t u32(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

// A packed sample's 10-bit count of an axis and its 2-bit exponent, as (exponent << 10 |
// count), in g: each count sign-extended and shifted by the exponent, 1/256 g
// (docs/formats.md 1.3). Looked up, as the bit work for every value was a quarter of
// reading a .cwa.
const std::array<float, 4096>& packedCountsInG() {
    static const std::array<float, 4096> table = [] {
        std::array<float, 4096> t{};
        for (int exponent = 0; exponent < 4; ++exponent)
            for (int bits = 0; bits < 1024; ++bits) {
                const int count = bits & 0x200 ? bits - 0x400 : bits;
                t[static_cast<std::size_t>(exponent << 10 | bits)] =
                    static_cast<float>(count * (1 << exponent)) * (1.0f / 256.0f);
            }
        return t;
    }();
    return table;
}

// Rate code (header byte 36, block byte 24): fs = 3200 / 2^(15 - low nibble).
double rateFromCode(unsigned code) {
    return 3200.0 / static_cast<double>(1u << (15 - (code & 0x0F)));
}

// Packed RTC time YYYYYYMM MMDDDDDh hhhhmmmm mmssssss, local wall time of the
// configuring computer. Returns false for an impossible date.
bool packedTime(std::uint32_t v, double& seconds) {
    const int year = static_cast<int>((v >> 26) & 0x3F) + 2000;
    const unsigned month = (v >> 22) & 0x0F, day = (v >> 17) & 0x1F;
    const unsigned hour = (v >> 12) & 0x1F, minute = (v >> 6) & 0x3F, second = v & 0x3F;
    if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 59)
        return false;
    seconds = static_cast<double>(daysFromCivil(year, month, day) * 86400 + hour * 3600 +
                                  minute * 60 + second);
    return true;
}

std::string packedTimeText(std::uint32_t v) {
    if (v == 0) return "always";
    if (v == 0xFFFFFFFF) return "never";
    double s;
    return packedTime(v, s) ? formatIsoDateTime(s) : "invalid";
}

std::string urlDecode(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '+') {
            out += ' ';
        } else if (s[i] == '%' && i + 2 < s.size() &&
                   std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
                   std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += static_cast<char>(std::stoi(std::string(s.substr(i + 1, 2)), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

class CwaReader final : public SampleReader {
public:
    CwaReader(const std::string& path, const ReadOptions& options);
    const RecordingInfo& info() const override { return info_; }
    bool read(SampleChunk& chunk) override;
    double fractionRead() const override { return source_.fractionRead(); }
    std::uint64_t estimatedSamples() const override {
        // Blocks after the header, each as full as the first good one (gzip: unknown).
        return source_.isGzip() ? 0 : (source_.fileSize() / kBlock) * samplesPerBlock_;
    }

private:
    void readHeader();
    bool nextBlock(const unsigned char*& block);
    bool decodeBlock(const unsigned char* b, DeviceBlock& block);
    void finishNotes();

    text::ByteSource source_;
    RecordingInfo info_;
    std::vector<unsigned char> buffer_;
    std::size_t position_ = 0, filled_ = 0;
    std::uint64_t blockIndex_ = 0;  // data block number, from 0
    BlockSequencer sequencer_{100, true};
    bool finished_ = false;
    // What was skipped, for the notes.
    std::size_t checksumFailures_ = 0, badTimestamps_ = 0, otherBlocks_ = 0, badCounts_ = 0;
    std::size_t blankRun_ = 0,
                blankInside_ = 0;  // blank blocks: since the last data block, and before one
    std::vector<std::uint64_t> failedBlocks_;
    double batteryFirstV_ = -1, batteryLastV_ = -1;
    std::uint64_t samples_ = 0;
    int gyroRangeDps_ = 0;
    std::uint64_t samplesPerBlock_ = 120;
};

CwaReader::CwaReader(const std::string& path, const ReadOptions&) : source_(path) {
    info_.path = path;
    info_.format = "cwa";
    info_.timeZone = "local time, zone unknown";
    info_.timeFormat = TimeFormat::IsoDateTime;
    info_.timeDecimals = 5;  // block times in 1/32768 s
    info_.hasTemperature = true;
    info_.units = "g";
    readHeader();
    sequencer_ = BlockSequencer(info_.nominalRateHz, true);
}

void CwaReader::readHeader() {
    buffer_.resize(std::max<std::size_t>(4096, source_.bufferSize(kBlock * kBlocksPerRead)));
    auto fillTo = [&](std::size_t bytes) {
        while (filled_ < bytes) {
            const std::size_t n = source_.read(reinterpret_cast<char*>(buffer_.data()) + filled_,
                                               buffer_.size() - filled_);
            if (n == 0) break;
            filled_ += n;
        }
    };
    fillTo(1024);
    const unsigned char* h = buffer_.data();
    if (filled_ < 1024)
        throw Error(info_.path, "header",
                    "the file is cut short: its 1024-byte header is incomplete");
    if (h[0] != 'M' || h[1] != 'D')
        throw Error(info_.path, "header", "not an Axivity .cwa file (no 'MD' header)");
    const std::size_t packetLength = u16(h + 2);
    const std::size_t dataOffset = (packetLength + 4 + kBlock - 1) / kBlock * kBlock;
    if (packetLength < 64 || dataOffset > 4096)
        throw Error(info_.path, "header",
                    "the header length " + std::to_string(packetLength) + " is not plausible");
    // The header may claim more than was read so far: the blocks start after it.
    fillTo(dataOffset);
    if (filled_ < dataOffset)
        throw Error(info_.path, "header",
                    "the file is cut short: it ends inside its " + std::to_string(dataOffset) +
                        "-byte header");
    const unsigned hardware = h[4];
    const bool ax6 = hardware == 0x64;
    info_.device = ax6 ? "Axivity AX6" : "Axivity AX3";
    std::uint32_t upper = u16(h + 11);
    if (upper == 0xFFFF) upper = 0;
    info_.serial = std::to_string(upper << 16 | u16(h + 5));
    const unsigned rateCode = h[36];
    info_.nominalRateHz = info_.headerRateHz = rateFromCode(rateCode);
    info_.rateSource = "the blocks' timestamps (the header's rate is nominal)";
    info_.metadata["range_g"] = std::to_string(16 >> (rateCode >> 6));
    info_.metadata["session_id"] = std::to_string(u32(h + 7));
    info_.metadata["firmware"] = std::to_string(h[41]);
    info_.metadata["hardware_type"] = std::to_string(hardware);
    info_.metadata["logging_start"] = packedTimeText(u32(h + 13));
    info_.metadata["logging_end"] = packedTimeText(u32(h + 17));
    info_.metadata["last_change"] = packedTimeText(u32(h + 37));
    // Samples a full block holds: 120 packed, 80 unpacked, 40 with a gyroscope (6 axes).
    samplesPerBlock_ = ax6 && h[35] != 0x00 && h[35] != 0xFF ? 40 : 120;
    if (ax6 && h[35] != 0x00 && h[35] != 0xFF) {
        gyroRangeDps_ = 8000 >> (h[35] & 0x0F);
        info_.metadata["gyroscope"] =
            std::to_string(gyroRangeDps_) + " dps, not used for calibration";
    }
    // The annotation: URL-encoded name=value pairs, padded with spaces, NULs or 0xFF.
    std::string annotation(reinterpret_cast<const char*>(h + 64), 448);
    while (!annotation.empty() && (annotation.back() == ' ' || annotation.back() == '\0' ||
                                   static_cast<unsigned char>(annotation.back()) == 0xFF))
        annotation.pop_back();
    if (!annotation.empty()) {
        info_.metadata["annotation"] = urlDecode(annotation);
        std::size_t start = 0;
        while (start < annotation.size()) {
            const std::size_t amp = std::min(annotation.find('&', start), annotation.size());
            const std::string pair = annotation.substr(start, amp - start);
            const std::size_t eq = pair.find('=');
            if (eq != std::string::npos && eq > 0)
                info_.metadata["annotation " + urlDecode(pair.substr(0, eq))] =
                    urlDecode(pair.substr(eq + 1));
            start = amp + 1;
        }
    }
    position_ = dataOffset;
}

// The next 512-byte block from the file, or false at the end (a cut last block is ignored).
bool CwaReader::nextBlock(const unsigned char*& block) {
    if (filled_ - position_ < kBlock) {
        std::memmove(buffer_.data(), buffer_.data() + position_, filled_ - position_);
        filled_ -= position_;
        position_ = 0;
        while (filled_ < buffer_.size()) {
            const std::size_t n = source_.read(reinterpret_cast<char*>(buffer_.data()) + filled_,
                                               buffer_.size() - filled_);
            if (n == 0) break;
            filled_ += n;
        }
        if (filled_ < kBlock) {
            if (filled_ > 0)
                info_.notes.push_back("The file ends in a partial block of " +
                                      std::to_string(filled_) + " bytes, ignored.");
            filled_ = 0;
            return false;
        }
    }
    block = buffer_.data() + position_;
    position_ += kBlock;
    return true;
}

// Decodes one block; false (and counted for the notes) when it is not a good data block.
bool CwaReader::decodeBlock(const unsigned char* b, DeviceBlock& block) {
    const std::uint64_t index = blockIndex_++;
    if (b[0] != 'A' || b[1] != 'X' || u16(b + 2) != 508) {
        // Unused sectors after the data read as 0xFF or 0x00; anything else is noted.
        bool blank = true;
        for (std::size_t i = 0; i < kBlock && blank; ++i)
            blank = b[i] == 0xFF || b[i] == 0x00;
        blank ? ++blankRun_ : ++otherBlocks_;
        return false;
    }
    const unsigned rateCode = b[24];
    const bool veryOld = rateCode == 0;  // frequency at offset 26, no checksum
    if (!veryOld) {
        std::uint16_t sum = 0;
        for (std::size_t i = 0; i < kBlock; i += 2)
            sum = static_cast<std::uint16_t>(sum + u16(b + i));
        if (sum != 0) {
            ++checksumFailures_;
            if (failedBlocks_.size() < 20) failedBlocks_.push_back(index);
            return false;
        }
    }
    const double fs = veryOld ? static_cast<double>(u16(b + 26)) : rateFromCode(rateCode);
    double t;
    if (!(fs > 0) || !packedTime(u32(b + 14), t)) {
        ++badTimestamps_;
        return false;
    }
    // The first sample's time: the whole-second timestamp, its fraction, and the
    // offset of that moment in samples (docs/formats.md 1.4).
    double offset = veryOld ? 0 : s16(b + 26);
    const std::uint16_t fractional = u16(b + 4);
    double fraction = 0;
    if (fractional & 0x8000) {
        const int frac = (fractional & 0x7FFF) << 1;  // 1/65536 s
        fraction = frac / 65536.0;
        // 64 bits: a very old block's rate is any 16-bit number, and 65534 * 65535 overflows int.
        offset += static_cast<double>(
            (static_cast<std::int64_t>(frac) * static_cast<std::int64_t>(fs)) >> 16);
    }
    const double start = t + fraction - offset / fs;

    const unsigned channels = b[25] >> 4, packing = b[25] & 0x0F;
    const std::size_t count = u16(b + 28);
    const bool packed = packing == 0;
    const std::size_t bytesPerSample = packed ? 4 : 2 * channels;
    if ((packed && channels != 3) || (!packed && packing != 2) ||
        (channels != 3 && channels != 6 && channels != 9) || count * bytesPerSample > 480) {
        ++badCounts_;
        return false;
    }
    block.startS = start;
    block.sequence = u32(b + 10);
    block.temperatureC = static_cast<float>((u16(b + 20) & 0x3FF) * 75.0 / 256.0 - 50.0);
    block.x.resize(count);
    block.y.resize(count);
    block.z.resize(count);
    const unsigned char* data = b + 30;
    if (packed) {
        const std::array<float, 4096>& inG = packedCountsInG();
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t v = u32(data + 4 * i);
            const std::uint32_t exponent = (v >> 30) << 10;
            block.x[i] = inG[exponent | (v & 0x3FF)];
            block.y[i] = inG[exponent | ((v >> 10) & 0x3FF)];
            block.z[i] = inG[exponent | ((v >> 20) & 0x3FF)];
        }
    } else {
        const float scale = 1.0f / static_cast<float>(1 << (8 + (u16(b + 18) >> 13)));
        // AX6 order: gx, gy, gz, ax, ay, az (, mx, my, mz); AX3 unpacked: x, y, z.
        const std::size_t accel = channels >= 6 ? 3 : 0;
        for (std::size_t i = 0; i < count; ++i) {
            const unsigned char* s = data + i * bytesPerSample + 2 * accel;
            block.x[i] = static_cast<float>(s16(s)) * scale;
            block.y[i] = static_cast<float>(s16(s + 2)) * scale;
            block.z[i] = static_cast<float>(s16(s + 4)) * scale;
        }
    }
    const double battery = (b[23] + 512.0) * 6.0 / 1024.0;
    if (batteryFirstV_ < 0) batteryFirstV_ = battery;
    batteryLastV_ = battery;
    samples_ += count;
    if (std::isnan(info_.firstSampleS)) info_.firstSampleS = start;
    return true;
}

void CwaReader::finishNotes() {
    if (source_.cutShort()) info_.notes.push_back(text::ByteSource::kCutShortNote);
    if (checksumFailures_) {
        std::string list;
        for (std::uint64_t i : failedBlocks_)
            list += (list.empty() ? "" : ", ") + std::to_string(i);
        if (checksumFailures_ > failedBlocks_.size()) list += ", ...";
        info_.notes.push_back(std::to_string(checksumFailures_) +
                              " blocks failed their checksum and were skipped (data blocks " +
                              list + ").");
    }
    if (badTimestamps_)
        info_.notes.push_back(std::to_string(badTimestamps_) +
                              " blocks with an impossible timestamp were skipped.");
    if (badCounts_)
        info_.notes.push_back(std::to_string(badCounts_) +
                              " blocks with an impossible sample layout were skipped.");
    if (blankInside_)
        info_.notes.push_back(
            std::to_string(blankInside_) +
            " blank blocks (all zeros or erased) between data blocks were skipped.");
    if (otherBlocks_)
        info_.notes.push_back(std::to_string(otherBlocks_) +
                              " blocks that are not data blocks were skipped.");
    if (sequencer_.overlappingBlocksSkipped())
        info_.notes.push_back(std::to_string(sequencer_.overlappingBlocksSkipped()) +
                              " blocks starting before the previous block ended were skipped.");
    if (sequencer_.outOfLineBlocksDropped())
        info_.notes.push_back(
            std::to_string(sequencer_.outOfLineBlocksDropped()) +
            " blocks whose time was out of line with the blocks around them (a minute or more "
            "off) were dropped, leaving gaps.");
    if (batteryFirstV_ >= 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f V at the start, %.2f V at the end", batteryFirstV_,
                      batteryLastV_);
        info_.metadata["battery"] = buf;
    }
    info_.metadata["data_blocks"] = std::to_string(blockIndex_);
}

bool CwaReader::read(SampleChunk& chunk) {
    chunk.clear();
    if (finished_) return false;
    chunk.reserve(
        static_cast<std::size_t>(std::min<std::uint64_t>(1 << 16, estimatedSamples() + 1024)),
        true);
    const unsigned char* b;
    DeviceBlock block;
    while (chunk.size() < 60000) {
        if (!nextBlock(b)) {
            sequencer_.finish(chunk);
            finishNotes();
            finished_ = true;
            if (samples_ == 0) {
                std::string why;
                for (const std::string& n : info_.notes)
                    why += " " + n;
                throw Error(info_.path, "", "no readable data blocks." + why);
            }
            break;
        }
        if (decodeBlock(b, block)) {
            // Blank blocks before a data block are lost data, not the unused end.
            blankInside_ += blankRun_;
            blankRun_ = 0;
            sequencer_.push(std::move(block), chunk);  // may hand back buffers to reuse
        }
    }
    return !chunk.empty();
}

}  // namespace

bool looksLikeCwa(std::string_view h) {
    return h.size() >= 4 && h[0] == 'M' && h[1] == 'D' &&
           static_cast<unsigned char>(h[2]) == 0xFC && static_cast<unsigned char>(h[3]) == 0x03;
}

std::unique_ptr<SampleReader> openCwa(const std::string& path, const ReadOptions& options) {
    auto reader = std::make_unique<CwaReader>(path, options);
    if (readThreads(options) < 2) return reader;
    return std::make_unique<ReadAheadReader>(std::move(reader));  // read_ahead.h: why here only
}

}  // namespace accelcal::readers
