// SPDX-License-Identifier: GPL-3.0-or-later
#include "posture_study.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace accelcal::test {
namespace {

// mt19937_64 is the same on every platform; the normals are our own Box-Muller (the
// standard library's distributions are not).
class Draw {
public:
    explicit Draw(std::uint64_t seed) : engine_(seed) {}
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }
    double normal() {
        const double u = 1.0 - uniform(), v = uniform();
        return std::sqrt(-2.0 * std::log(u)) * std::cos(2 * M_PI * v);
    }

private:
    std::mt19937_64 engine_;
};

Vec3 unit(Vec3 v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / n, v[1] / n, v[2] / n};
}

Vec3 randomDirection(Draw& d) {
    return unit({d.normal(), d.normal(), d.normal()});
}

Vec3 perturbed(Draw& d, const Vec3& v, double sdRad) {
    return unit({v[0] + sdRad * d.normal(), v[1] + sdRad * d.normal(), v[2] + sdRad * d.normal()});
}

std::vector<Vec3> layoutDirections(Draw& d, PostureLayout layout, int n) {
    std::vector<Vec3> out;
    switch (layout) {
        case PostureLayout::Random:
            for (int i = 0; i < n; ++i)
                out.push_back(randomDirection(d));
            break;
        case PostureLayout::FewCoveringTheSphere:
            // A few postures that still pass the sphere gate: every axis seen below
            // -0.35 g and above +0.35 g.
            for (;;) {
                out.clear();
                for (int i = 0; i < n; ++i)
                    out.push_back(randomDirection(d));
                bool covered = true;
                for (int a = 0; a < 3; ++a) {
                    bool below = false, above = false;
                    for (const Vec3& v : out) {
                        below = below || v[a] < -0.35;
                        above = above || v[a] > 0.35;
                    }
                    covered = covered && below && above;
                }
                if (covered) break;
            }
            break;
        case PostureLayout::NearAPlane: {
            // Within about 5° of a random great circle (a forearm turning about one axis).
            const Vec3 normal = randomDirection(d);
            for (int i = 0; i < n; ++i) {
                Vec3 v = randomDirection(d);
                const double along = v[0] * normal[0] + v[1] * normal[1] + v[2] * normal[2];
                for (int a = 0; a < 3; ++a)
                    v[a] -= along * normal[a];
                const double tilt = 0.09 * d.normal();
                v = unit(v);
                for (int a = 0; a < 3; ++a)
                    v[a] += tilt * normal[a];
                out.push_back(unit(v));
            }
            break;
        }
        case PostureLayout::CubeCorners:
            for (int i = 0; i < 8; ++i)
                out.push_back(unit({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0}));
            break;
        case PostureLayout::CubeFaces:
            for (int a = 0; a < 3; ++a)
                for (double s : {-1.0, 1.0}) {
                    Vec3 v{0, 0, 0};
                    v[a] = s;
                    out.push_back(v);
                }
            break;
    }
    return out;
}

// The sensor's reading when the true acceleration is g at temperature T: the
// calibration's inverse, cal = (raw + o) * s + (T - Tref) * k.
Vec3 rawReading(const Coefficients& truth, const Vec3& g, double temperatureC) {
    Vec3 raw;
    const double tc = truth.usesTemperature() ? temperatureC - truth.referenceTemperatureC : 0.0;
    for (int a = 0; a < 3; ++a)
        raw[a] =
            (g[a] - tc * truth.temperatureCoefficientGPerC[a]) / truth.scale[a] - truth.offsetG[a];
    return raw;
}

// Finer than the check's own 500: the truth is judged where the bound did not look.
const std::vector<Vec3>& denseDirections() {
    static const std::vector<Vec3> d = evenlySpreadDirections(2000);
    return d;
}

}  // namespace

const char* layoutName(PostureLayout layout) {
    switch (layout) {
        case PostureLayout::Random:
            return "random";
        case PostureLayout::FewCoveringTheSphere:
            return "few, covering";
        case PostureLayout::NearAPlane:
            return "near a plane";
        case PostureLayout::CubeCorners:
            return "cube corners";
        case PostureLayout::CubeFaces:
            return "cube faces";
    }
    return "?";
}

PostureCase randomPostureCase(std::uint64_t seed) {
    Draw d(seed * 0x9E3779B97F4A7C15ull + 17);
    PostureCase c;
    c.seed = seed;
    const double kind = d.uniform();
    c.layout = kind < 0.6   ? PostureLayout::Random
               : kind < 0.7 ? PostureLayout::FewCoveringTheSphere
               : kind < 0.8 ? PostureLayout::NearAPlane
               : kind < 0.9 ? PostureLayout::CubeCorners
                            : PostureLayout::CubeFaces;
    c.postures = c.layout == PostureLayout::CubeCorners            ? 8
                 : c.layout == PostureLayout::CubeFaces            ? 6
                 : c.layout == PostureLayout::FewCoveringTheSphere ? d.integer(4, 7)
                                                                   : d.integer(2, 40);
    c.maxWindowsPerPosture = d.integer(2, 200);
    c.noiseMg = d.uniform(2, 15);
    c.sharedErrorMg = d.uniform(0, 2);
    const double t = d.uniform();
    c.temperatureChannel = t < 0.75;
    c.temperatureDrift = t < 0.5;
    return c;
}

PostureRecording simulatePostures(const PostureCase& c) {
    Draw d(c.seed);
    PostureRecording r;
    Coefficients& truth = r.truth;
    for (int a = 0; a < 3; ++a) {
        truth.offsetG[a] = d.uniform(-0.1, 0.1);
        truth.scale[a] = d.uniform(0.95, 1.05);
        truth.temperatureCoefficientGPerC[a] = c.temperatureDrift ? d.uniform(-0.002, 0.002) : 0.0;
    }
    truth.referenceTemperatureC = c.temperatureDrift ? 25 : std::nan("");
    const std::vector<Vec3> postures = layoutDirections(d, c.layout, c.postures);
    const double samplesPerWindow = 10 * d.uniform(25, 100);
    const double windowNoiseG = c.noiseMg / 1000 / std::sqrt(samplesPerWindow);
    double lowC = 1e9, highC = -1e9;
    for (const Vec3& posture : postures) {
        const double shared = c.sharedErrorMg / 1000 * d.normal();
        const double postureC = d.uniform(20, 34);
        const int windows = d.integer(2, std::max(2, c.maxWindowsPerPosture));
        for (int w = 0; w < windows; ++w) {
            const Vec3 u = perturbed(d, posture, c.wanderDeg * M_PI / 180);
            const double temperatureC = postureC + 0.5 * d.normal();
            Vec3 g;
            for (int a = 0; a < 3; ++a)
                g[a] = u[a] * (1 + shared) + windowNoiseG * d.normal();
            r.points.meanG.push_back(rawReading(truth, g, temperatureC));
            if (c.temperatureChannel) r.points.temperatureC.push_back(temperatureC);
            lowC = std::min(lowC, temperatureC);
            highC = std::max(highC, temperatureC);
        }
    }
    if (c.temperatureChannel) r.points.temperatureSpanC = {lowC, highC};
    // Enough complete data for the gates: the study is about orientations, not length.
    r.points.completeHours = 24;
    return r;
}

double correctionDistanceMg(const Coefficients& a, const Coefficients& b,
                            std::array<double, 2> temperaturesC) {
    double worst = 0;
    for (double t : temperaturesC)
        for (const Vec3& u : denseDirections()) {
            const Vec3 raw = rawReading(b, u, t);
            double n2 = 0;
            for (int k = 0; k < 3; ++k)
                n2 += a.apply(k, raw[k], t) * a.apply(k, raw[k], t);
            worst = std::max(worst, std::fabs(std::sqrt(n2) - 1));
        }
    return worst * 1000;
}

double leaveOneOrientationOutMg(const StillPoints& p, const CalibrationResult& fit,
                                const CalibrationOptions& options) {
    const OrientationClusters clusters =
        clusterOrientations(p.meanG, options.identifiability.orientationRadiusDeg);
    CalibrationOptions open = options;
    open.gates.sphereCriterionG = -10;
    open.gates.minStillWindows = 0;
    const std::array<double, 2> span =
        p.hasTemperature() ? p.temperatureSpanC : std::array<double, 2>{25, 25};
    double farthest = 0;
    for (std::size_t k = 0; k < clusters.count(); ++k) {
        StillPoints rest;
        rest.completeHours = p.completeHours;
        rest.temperatureSpanC = p.temperatureSpanC;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (clusters.clusterOf[i] == k) continue;
            rest.meanG.push_back(p.meanG[i]);
            if (p.hasTemperature()) rest.temperatureC.push_back(p.temperatureC[i]);
        }
        const CalibrationResult r = calibrate(rest, open);
        farthest = std::max(farthest,
                            r.fitted ? correctionDistanceMg(r.coefficients, fit.coefficients, span)
                                     : std::numeric_limits<double>::infinity());
    }
    return farthest;
}

WholeSphereError wholeSphereError(const Coefficients& applied, const PostureRecording& r) {
    std::vector<double> temperatures{25};
    if (r.points.hasTemperature()) {
        const auto [lo, hi] = r.points.temperatureSpanC;
        temperatures = {lo, (lo + hi) / 2, hi};
    }
    WholeSphereError e;
    std::size_t n = 0;
    for (double t : temperatures)
        for (const Vec3& u : denseDirections()) {
            const Vec3 raw = rawReading(r.truth, u, t);
            double n2 = 0;
            for (int a = 0; a < 3; ++a) {
                const double v = applied.apply(a, raw[a], t);
                n2 += v * v;
            }
            const double err = std::fabs(std::sqrt(n2) - 1) * 1000;
            e.meanMg += err;
            e.maxMg = std::max(e.maxMg, err);
            ++n;
        }
    e.meanMg /= static_cast<double>(n);
    return e;
}

StudyOutcome runPostureCase(const PostureCase& c, FitMethod method,
                            const CalibrationOptions& options) {
    const PostureRecording rec = simulatePostures(c);
    CalibrationOptions o = options;
    o.method = method;
    const CalibrationResult r = calibrate(rec.points, o);
    StudyOutcome s;
    s.c = c;
    s.method = method;
    s.distinctOrientations = r.distinctOrientations;
    s.fitted = r.fitted;
    s.accepted = r.accepted;
    s.boundMg = r.calibrationUncertaintyMg;
    s.before = wholeSphereError(Coefficients{}, rec);
    s.after = r.fitted ? wholeSphereError(r.coefficients, rec) : s.before;
    s.verdict = r.findings.size() > 1 && !r.accepted ? r.findings[1].code : r.findings.front().code;
    return s;
}

}  // namespace accelcal::test
