// SPDX-License-Identifier: GPL-3.0-or-later
// The simulated wearer: a schedule of segments (sleep postures, rests, fidgeting,
// walking, light activity, the device off on a table), each still posture in its own
// orientation, joined by movements; a skin/room temperature that follows wear with a
// 15 min lag; and a sensor whose error is the inverse of the chosen calibration.
#include <algorithm>
#include <cmath>

#include "accelcal/error.h"
#include "accelcal/simulate.h"
#include "random.h"

namespace accelcal {
namespace {

using V = std::array<double, 3>;

V normalize(V v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / n, v[1] / n, v[2] / n};
}

V randomDirection(simulate::Random& r) {
    for (;;) {
        V v{r.normal(), r.normal(), r.normal()};
        const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        if (n > 1e-6) return {v[0] / n, v[1] / n, v[2] / n};
    }
}

V perturb(simulate::Random& r, V v, double spread) {
    return normalize(
        {v[0] + spread * r.normal(), v[1] + spread * r.normal(), v[2] + spread * r.normal()});
}

enum class Kind { Still, Moving, NonWear };

struct Segment {
    Kind kind = Kind::Moving;
    double startS = 0, endS = 0;
    V from{0, 0, -1}, to{0, 0, -1};  // direction of gravity in the sensor's frame
    double amplitudeG = 0, frequencyHz = 1, phase = 0, jitterG = 0;
    V axis1{1, 0, 0}, axis2{0, 1, 0};
    double temperatureTargetC = 31;
};

constexpr double kHour = 3600;
constexpr double kTemperatureLagS = 15 * 60;

int decimalsForRate(double rateHz) {
    for (int d = 0; d <= 6; ++d) {
        const double ticks = std::pow(10.0, d) / rateHz;
        if (std::fabs(ticks - std::round(ticks)) < 1e-9) return d;
    }
    return 4;
}

}  // namespace

Coefficients defaultMiscalibration() {
    Coefficients c;
    c.offsetG = {-0.025, 0.018, 0.032};
    c.scale = {1.021, 0.985, 1.012};
    c.temperatureCoefficientGPerC = {0.0008, -0.0005, 0.0012};
    c.referenceTemperatureC = 25;
    return c;
}

struct SimulatedRecording::State {
    SimulationOptions o;
    RecordingInfo info;
    SimulationSummary summary;
    simulate::Random schedule, noise;
    std::uint64_t total = 0, next = 0;
    std::size_t chunkSamples = 65536;
    Segment segment;
    Segment pending;            // the posture or activity the current movement leads to
    bool pendingReady = false;  // the current segment is the movement towards pending
    V direction{0, 0, -1};
    double temperatureC = 30;
    double temperatureAlpha = 0;
    double nonWearStartS = 0, nonWearEndS = 0;
    int nonWearDay = -1;

    State(const SimulationOptions& options)
        : o(options), schedule(options.seed), noise(options.seed ^ 0xD1B54A32D192ED03ull) {}

    double hourOfDay(double t) const { return std::fmod((t - o.startS) / kHour, 24.0); }
    double dayStart(double t) const {
        return o.startS + std::floor((t - o.startS) / (24 * kHour)) * 24 * kHour;
    }

    void planNonWear(double t) {
        const int day = static_cast<int>(std::floor((t - o.startS) / (24 * kHour)));
        if (day == nonWearDay) return;
        nonWearDay = day;
        const double start = dayStart(t) + schedule.uniform(17, 21) * kHour;
        nonWearStartS = start;
        nonWearEndS = start + o.nonWearHoursPerDay * kHour;
    }

    // The next time the kind of day changes (sleep starts or ends, the device comes off).
    double nextBoundary(double t) const {
        const double d = dayStart(t);
        double best = d + 24 * kHour;
        for (double b : {d + 7 * kHour, d + 23 * kHour, nonWearStartS, nonWearEndS})
            if (b > t + 1 && b < best) best = b;
        return best;
    }

    bool asleep(double t) const {
        const double h = hourOfDay(t);
        return h >= 23 || h < 7;
    }

    double wornTemperature(double t) const {
        return asleep(t) ? 33.5 : 31.5 + std::sin(2 * M_PI * (hourOfDay(t) - 8) / 24);
    }

    // Chooses what the wearer does from time t on.
    Segment choosePosture(double t) {
        planNonWear(t);
        Segment s;
        s.startS = t;
        const double boundary = nextBoundary(t);
        if (o.nonWearHoursPerDay > 0 && t >= nonWearStartS && t < nonWearEndS) {
            // Off the wrist, on a table: one of the device's six faces down, slightly tilted.
            static const V faces[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0},
                                       {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
            s.kind = Kind::NonWear;
            s.from = s.to = perturb(schedule, faces[schedule.next() % 6], 0.02);
            s.endS = nonWearEndS;
            s.temperatureTargetC = 21 + std::sin(2 * M_PI * (hourOfDay(t) - 9) / 24);
            return s;
        }
        if (asleep(t)) {
            s.kind = Kind::Still;
            s.from = s.to = randomDirection(schedule);
            s.endS = std::min(t + schedule.uniform(10, 75) * 60, boundary);
            s.temperatureTargetC = 33.5;
            return s;
        }
        s.temperatureTargetC = wornTemperature(t);
        const double r = schedule.uniform();
        if (r < 0.35) {  // resting the arm: on a desk, a lap, an armrest
            s.kind = Kind::Still;
            s.from = s.to = randomDirection(schedule);
            s.endS = std::min(t + schedule.uniform(2, 20) * 60, boundary);
            return s;
        }
        s.kind = Kind::Moving;
        s.phase = schedule.uniform(0, 2 * M_PI);
        s.axis1 = randomDirection(schedule);
        s.axis2 = randomDirection(schedule);
        if (r < 0.6) {  // fidgeting, typing, gesturing
            s.from = direction;
            s.to = randomDirection(schedule);
            s.amplitudeG = schedule.uniform(0.03, 0.15);
            s.frequencyHz = schedule.uniform(0.3, 2.0);
            s.jitterG = 0.02;
            s.endS = t + schedule.uniform(0.5, 4) * 60;
        } else if (r < 0.8) {  // walking, the arm swinging down by the side
            s.from = direction;
            s.to = perturb(schedule, {0.85, -0.3, 0.3}, 0.15);
            s.amplitudeG = schedule.uniform(0.25, 0.6);
            s.frequencyHz = schedule.uniform(1.6, 2.1);
            s.jitterG = 0.05;
            s.endS = t + schedule.uniform(2, 25) * 60;
        } else {  // light activity: chores, cooking
            s.from = direction;
            s.to = randomDirection(schedule);
            s.amplitudeG = schedule.uniform(0.08, 0.3);
            s.frequencyHz = schedule.uniform(0.5, 1.5);
            s.jitterG = 0.04;
            s.endS = t + schedule.uniform(3, 15) * 60;
        }
        s.endS = std::min(s.endS, boundary);
        return s;
    }

    void startSegment(double t) {
        if (pendingReady) {
            segment = pending;
            segment.startS = t;
            if (segment.kind == Kind::Moving) {
                segment.from = direction;
                ++summary.movingSegments;
            } else {
                ++(segment.kind == Kind::NonWear ? summary.nonWearSegments : summary.stillSegments);
            }
            pendingReady = false;
            if (segment.endS <= t) segment.endS = t + 60;
            return;
        }
        // After a still posture: a movement that ends in the next posture's orientation.
        pending = choosePosture(t);
        Segment m;
        m.kind = Kind::Moving;
        m.startS = t;
        m.endS = t + schedule.uniform(5, 40);
        m.from = direction;
        m.to = pending.kind == Kind::Moving ? pending.to : pending.from;
        m.amplitudeG = 0.1;
        m.frequencyHz = 1;
        m.jitterG = 0.05;
        m.axis1 = randomDirection(schedule);
        m.axis2 = randomDirection(schedule);
        m.temperatureTargetC =
            pending.kind == Kind::NonWear ? wornTemperature(t) : pending.temperatureTargetC;
        pending.startS = m.endS;
        segment = m;
        pendingReady = true;
        ++summary.movingSegments;
    }

    void generate(SampleChunk& chunk, std::size_t n) {
        const Coefficients& truth = o.truth;
        const double period = 1.0 / o.rateHz;
        const bool withT = o.temperature;
        for (std::size_t k = 0; k < n; ++k, ++next) {
            const double t = o.startS + static_cast<double>(next) * period;
            while (t >= segment.endS)
                startSegment(segment.endS);
            temperatureC += (segment.temperatureTargetC - temperatureC) * temperatureAlpha;
            V g;
            V dynamic{0, 0, 0};
            if (segment.kind == Kind::Moving) {
                const double u =
                    std::clamp((t - segment.startS) / (segment.endS - segment.startS), 0.0, 1.0);
                const double s = u * u * (3 - 2 * u);
                g = normalize({segment.from[0] * (1 - s) + segment.to[0] * s,
                               segment.from[1] * (1 - s) + segment.to[1] * s,
                               segment.from[2] * (1 - s) + segment.to[2] * s});
                const double w =
                    2 * M_PI * segment.frequencyHz * (t - segment.startS) + segment.phase;
                const double s1 = segment.amplitudeG * std::sin(w);
                const double s2 = 0.35 * segment.amplitudeG * std::sin(2 * w + segment.phase);
                for (int a = 0; a < 3; ++a)
                    dynamic[a] = s1 * segment.axis1[a] + s2 * segment.axis2[a] +
                                 segment.jitterG * noise.normal();
                direction = g;
            } else {
                g = segment.from;
                direction = g;
            }
            chunk.timeS.push_back(t);
            float raw[3];
            for (int a = 0; a < 3; ++a) {
                const double trueG = g[a] + dynamic[a];
                // The sensor: the inverse of the calibration model, plus its own noise.
                double r = (trueG - (temperatureC - truth.referenceTemperatureC) *
                                        truth.temperatureCoefficientGPerC[a]) /
                               truth.scale[a] -
                           truth.offsetG[a] + o.noiseSdG * noise.normal();
                raw[a] = static_cast<float>(std::clamp(r, -8.0, 8.0));
            }
            chunk.x.push_back(raw[0]);
            chunk.y.push_back(raw[1]);
            chunk.z.push_back(raw[2]);
            if (withT) chunk.temperatureC.push_back(static_cast<float>(temperatureC));
            summary.minTemperatureC = std::min(summary.minTemperatureC, temperatureC);
            summary.maxTemperatureC = std::max(summary.maxTemperatureC, temperatureC);
        }
        summary.samples = next;
    }
};

SimulatedRecording::SimulatedRecording(const SimulationOptions& options, std::size_t chunkSamples)
    : state_(std::make_unique<State>(options)) {
    if (!(options.days > 0) || !(options.rateHz > 0) || options.rateHz > 10000)
        throw Error("", "", "the simulation needs days > 0 and a rate between 0 and 10000 Hz");
    if (!(options.noiseSdG >= 0)) throw Error("", "", "the noise SD must not be negative");
    State& s = *state_;
    s.chunkSamples = chunkSamples;
    s.total = static_cast<std::uint64_t>(std::llround(options.days * 86400 * options.rateHz));
    s.temperatureAlpha = 1 - std::exp(-1.0 / (options.rateHz * kTemperatureLagS));
    s.summary.minTemperatureC = s.summary.maxTemperatureC = s.temperatureC;
    // The wearer starts asleep at midnight, in a first posture.
    s.segment.kind = Kind::Still;
    s.segment.startS = options.startS;
    s.segment.endS = options.startS;
    s.direction = {0, 0, -1};
    RecordingInfo& i = s.info;
    i.path = "";
    i.format = "simulated";
    i.device = "accelcal simulator";
    i.serial = "seed " + std::to_string(options.seed);
    i.nominalRateHz = options.rateHz;
    i.rateSource = "the simulation";
    i.firstSampleS = options.startS;
    i.timeZone = "UTC";
    i.timeFormat = TimeFormat::UnixSeconds;
    i.timeDecimals = decimalsForRate(options.rateHz);
    i.hasTemperature = options.temperature;
    i.units = "g";
}

SimulatedRecording::~SimulatedRecording() = default;

const RecordingInfo& SimulatedRecording::info() const {
    return state_->info;
}
const SimulationSummary& SimulatedRecording::summary() const {
    return state_->summary;
}

bool SimulatedRecording::read(SampleChunk& chunk) {
    State& s = *state_;
    chunk.clear();
    if (s.next >= s.total) return false;
    const std::size_t n =
        static_cast<std::size_t>(std::min<std::uint64_t>(s.chunkSamples, s.total - s.next));
    chunk.reserve(n, s.o.temperature);
    s.generate(chunk, n);
    return true;
}

std::uint64_t SimulatedRecording::estimatedSamples() const {
    return state_->total;
}

double SimulatedRecording::fractionRead() const {
    return state_->total ? static_cast<double>(state_->next) / static_cast<double>(state_->total)
                         : 1.0;
}

}  // namespace accelcal
