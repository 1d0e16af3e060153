// SPDX-License-Identifier: GPL-3.0-or-later
// The identifiability study (tests/support/posture_study.h) as a table: random posture
// layouts with a known truth, each calibrated by every method, judged over the whole
// sphere. It prints, per method and per range of distinct orientations:
//   accepted         the share of cases accepted
//   worse            cases whose fit makes the whole sphere worse (mean error up): among
//                    all fits, and among the accepted ones (the goal: never)
//   good refused     cases whose fit was worth applying (whole sphere better, every
//                    direction within the uncertainty limit) that were refused
//   covered          how often the reported 95 % bound covers the true worst-direction
//                    error of the fitted correction (the goal: at least 90 %)
// and, with --estimators, how honest three ways of getting the bound are on the same
// cases: windows taken as independent, the jackknife over orientation clusters (what
// accelcal reports), and a bootstrap over orientation clusters with refits.
//
//   accelcal-bench-identifiability [--cases N] [--seed S] [--estimators] [--limits]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "accelcal/calibration.h"
#include "accelcal/identifiability.h"
#include "posture_study.h"

using namespace accelcal;
using namespace accelcal::test;

namespace {

struct Tally {
    int cases = 0, fitted = 0, accepted = 0, worse = 0, acceptedWorse = 0, good = 0,
        goodRefused = 0;
    int bounded = 0, covered = 0;
    double worstAcceptedMg = 0;  // the largest true error of an accepted fit

    void add(const StudyOutcome& s, double limitMg) {
        ++cases;
        fitted += s.fitted;
        accepted += s.accepted;
        worse += s.worse();
        acceptedWorse += s.accepted && s.worse();
        good += s.good(limitMg);
        goodRefused += s.good(limitMg) && !s.accepted;
        if (s.fitted && std::isfinite(s.boundMg)) {
            ++bounded;
            covered += s.covered();
        }
        if (s.accepted) worstAcceptedMg = std::max(worstAcceptedMg, s.after.maxMg);
    }
};

const char* bucketOf(std::size_t orientations) {
    if (orientations < 6) return "  2-5";
    if (orientations < 10) return "  6-9";
    if (orientations < 20) return "10-19";
    return "20-40";
}

double percent(int part, int whole) {
    return whole ? 100.0 * part / whole : 0.0;
}

void printTally(const char* label, const Tally& t) {
    std::printf("  %-18s %6d %6d %8.1f%% %6d %8d %7d/%-5d %8.1f%% %9.1f\n", label, t.cases,
                t.fitted, percent(t.accepted, t.cases), t.worse, t.acceptedWorse, t.goodRefused,
                t.good, percent(t.covered, t.bounded), t.worstAcceptedMg);
}

// The bound from a bootstrap over orientation clusters: resample the clusters with
// replacement, refit, and take the 95th percentile of the refits' distance from the fit.
double clusterBootstrapMg(const PostureRecording& rec, const CalibrationResult& fit,
                          const CalibrationOptions& options, int replicates) {
    const OrientationClusters clusters =
        clusterOrientations(rec.points.meanG, options.identifiability.orientationRadiusDeg);
    std::vector<std::vector<std::size_t>> members(clusters.count());
    for (std::size_t i = 0; i < rec.points.size(); ++i)
        members[clusters.clusterOf[i]].push_back(i);
    CalibrationOptions loose = options;
    loose.gates.sphereCriterionG = -10;
    loose.gates.minStillWindows = 0;
    std::uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<std::size_t>(state >> 33);
    };
    std::vector<double> distances;
    for (int b = 0; b < replicates; ++b) {
        StillPoints p;
        p.completeHours = rec.points.completeHours;
        p.temperatureSpanC = rec.points.temperatureSpanC;
        for (std::size_t k = 0; k < clusters.count(); ++k)
            for (std::size_t i : members[next() % clusters.count()]) {
                p.meanG.push_back(rec.points.meanG[i]);
                if (rec.points.hasTemperature())
                    p.temperatureC.push_back(rec.points.temperatureC[i]);
            }
        const CalibrationResult r = calibrate(p, loose);
        const std::array<double, 2> span = rec.points.hasTemperature()
                                               ? rec.points.temperatureSpanC
                                               : std::array<double, 2>{25, 25};
        distances.push_back(r.fitted ? correctionDistanceMg(r.coefficients, fit.coefficients, span)
                                     : INFINITY);
    }
    std::sort(distances.begin(), distances.end());
    return distances[static_cast<std::size_t>(0.95 * (distances.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
    int cases = 1000;
    std::uint64_t seed = 1;
    bool estimators = false, limits = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--cases") && i + 1 < argc)
            cases = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = std::strtoull(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--estimators"))
            estimators = true;
        else if (!std::strcmp(argv[i], "--limits"))
            limits = true;
        else if (!std::strcmp(argv[i], "--quick"))
            cases = 30;
        else {
            std::fprintf(stderr,
                         "usage: %s [--cases N] [--seed S] [--estimators] [--limits] [--quick]\n",
                         argv[0]);
            return 2;
        }
    }
    const CalibrationOptions defaults;
    const double limitMg = defaults.identifiability.maxUncertaintyMg;
    const auto start = std::chrono::steady_clock::now();
    std::printf(
        "identifiability study: %d cases from seed %llu, uncertainty limit %.3g mg, at least %zu "
        "orientations\n",
        cases, static_cast<unsigned long long>(seed), limitMg,
        defaults.identifiability.minOrientations);
    std::printf("  %-18s %6s %6s %9s %6s %8s %13s %9s %9s\n", "", "cases", "fitted", "accepted",
                "worse", "acc+worse", "good refused", "covered", "worst mg");
    for (FitMethod m : {FitMethod::Robust, FitMethod::Converged, FitMethod::Ggir}) {
        Tally total;
        std::map<std::string, Tally> byBucket;
        std::map<std::string, Tally> byLayout;
        for (int k = 0; k < cases; ++k) {
            const StudyOutcome s = runPostureCase(randomPostureCase(seed + k), m);
            total.add(s, limitMg);
            byBucket[bucketOf(s.distinctOrientations)].add(s, limitMg);
            byLayout[layoutName(s.c.layout)].add(s, limitMg);
        }
        std::printf("%s\n", methodName(m));
        printTally("all", total);
        for (const auto& [bucket, t] : byBucket)
            printTally((std::string("orientations ") + bucket).c_str(), t);
        for (const auto& [layout, t] : byLayout)
            printTally(layout.c_str(), t);
    }
    {
        // The same cases before this check existed: no orientation rules, no limit.
        CalibrationOptions before;
        before.identifiability.minOrientations = 0;
        before.identifiability.minSpreadEigenvalue = 0;
        before.identifiability.maxUncertaintyMg = INFINITY;
        std::printf(
            "without the identifiability rules (minimum orientations, spread, uncertainty "
            "limit)\n");
        for (FitMethod m : {FitMethod::Robust, FitMethod::Converged, FitMethod::Ggir}) {
            Tally t;
            for (int k = 0; k < cases; ++k)
                t.add(runPostureCase(randomPostureCase(seed + k), m, before), limitMg);
            printTally(methodName(m), t);
        }
    }
    std::printf("(%.1f s)\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

    if (limits) {
        // Where the limit should sit: the robust fits accepted by every other rule, then
        // kept or refused by their bound alone.
        CalibrationOptions open;
        open.identifiability.maxUncertaintyMg = INFINITY;
        std::vector<StudyOutcome> unlimited;
        for (int k = 0; k < cases; ++k)
            unlimited.push_back(
                runPostureCase(randomPostureCase(seed + k), FitMethod::Robust, open));
        std::printf(
            "\nuncertainty limit (robust): accepted; accepted and worse (mean, max); worst true "
            "error "
            "accepted; good fits refused\n");
        for (double limit : {1.0, 2.0, 3.0, 5.0, 8.0, 10.0, 20.0, 50.0}) {
            int accepted = 0, acceptedWorse = 0, acceptedWorseMax = 0, good = 0, goodRefused = 0;
            double worst = 0;
            for (const StudyOutcome& s : unlimited) {
                const bool a = s.accepted && s.boundMg <= limit;
                accepted += a;
                acceptedWorse += a && s.worse();
                acceptedWorseMax += a && s.after.maxMg > s.before.maxMg;
                if (a) worst = std::max(worst, s.after.maxMg);
                good += s.good(limit);
                goodRefused += s.good(limit) && !a;
            }
            std::printf(
                "  %5.1f mg: %5d accepted; %3d, %3d worse; worst %6.1f mg; %5d of %5d good "
                "refused\n",
                limit, accepted, acceptedWorse, acceptedWorseMax, worst, goodRefused, good);
        }
        std::map<std::string, int> reasons;
        for (const StudyOutcome& s : unlimited)
            if (s.good(limitMg) && !s.accepted) ++reasons[s.verdict];
        std::printf("why good fits (true max <= %.3g mg) were refused with no uncertainty limit:",
                    limitMg);
        for (const auto& [code, n] : reasons)
            std::printf(" %s %d;", code.c_str(), n);
        std::printf("\n");
    }

    if (estimators) {
        // The same cases, three estimators of the bound; coverage of the true error.
        const int n = std::min(cases, 300);
        std::printf("\nestimators of the 95 %% bound, robust fit, %d cases with a fit:\n", n);
        std::printf("  %-34s %9s %12s\n", "", "covered", "median mg");
        int fits = 0, coveredNaive = 0, coveredJack = 0, coveredBoot = 0, covered5 = 0,
            covered30 = 0;
        std::vector<double> naive, jack, boot, jack5, jack30;
        for (int k = 0; k < n; ++k) {
            const PostureCase c = randomPostureCase(seed + k);
            const PostureRecording rec = simulatePostures(c);
            CalibrationOptions o;
            const CalibrationResult r = calibrate(rec.points, o);
            if (!r.fitted) continue;
            ++fits;
            const double truth = wholeSphereError(r.coefficients, rec).maxMg;
            const std::vector<double> ones(rec.points.size(), 1.0);
            const OrientationClusters each =
                clusterOrientations(rec.points.meanG, 0);  // every window its own
            const double a = calibrationUncertainty(rec.points, ones, r.coefficients, each).boundMg;
            const double b = r.calibrationUncertaintyMg;
            const double cb = clusterBootstrapMg(rec, r, o, 100);
            // The same jackknife with narrower and wider clusters than the default 15°.
            const double j5 = calibrationUncertainty(rec.points, ones, r.coefficients,
                                                     clusterOrientations(rec.points.meanG, 5))
                                  .boundMg;
            const double j30 = calibrationUncertainty(rec.points, ones, r.coefficients,
                                                      clusterOrientations(rec.points.meanG, 30))
                                   .boundMg;
            jack5.push_back(j5);
            jack30.push_back(j30);
            covered5 += truth <= j5;
            covered30 += truth <= j30;
            naive.push_back(a);
            jack.push_back(b);
            boot.push_back(cb);
            coveredNaive += truth <= a;
            coveredJack += truth <= b;
            coveredBoot += truth <= cb;
        }
        const auto median = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            return v.empty() ? NAN : v[v.size() / 2];
        };
        std::printf("  %-34s %8.1f%% %12.2f\n", "windows independent", percent(coveredNaive, fits),
                    median(naive));
        std::printf("  %-34s %8.1f%% %12.2f\n", "jackknife over orientations",
                    percent(coveredJack, fits), median(jack));
        std::printf("  %-34s %8.1f%% %12.2f\n", "bootstrap over orientations",
                    percent(coveredBoot, fits), median(boot));
        std::printf("  %-34s %8.1f%% %12.2f\n", "jackknife, clusters of 5 degrees",
                    percent(covered5, fits), median(jack5));
        std::printf("  %-34s %8.1f%% %12.2f\n", "jackknife, clusters of 30 degrees",
                    percent(covered30, fits), median(jack30));
    }
    return 0;
}
