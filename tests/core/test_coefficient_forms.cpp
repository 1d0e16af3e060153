// SPDX-License-Identifier: GPL-3.0-or-later
// The coefficients in omconvert's, biobank's and actipy's forms, both ways, against the
// worked example of docs/coefficients.md computed by hand, each form evaluated with its
// own tool's model (omconvert: (v + offset) · scale + (T_om − refT) · tempOffset with its
// AX3 temperature scale; biobank and actipy: intercept + slope · v + slopeT · T).
#include <QtTest>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "accelcal/coefficient_files.h"
#include "accelcal/coefficient_forms.h"
#include "accelcal/error.h"
#include "accelcal/result_json.h"
#include "test_support.h"

using namespace accelcal;

namespace {

Coefficients example() {
    Coefficients c;
    c.offsetG = {0.012, -0.025, 0.031};
    c.scale = {1.015, 0.992, 1.004};
    c.temperatureCoefficientGPerC = {0.0004, -0.0002, 0.0011};
    c.referenceTemperatureC = 24.5;
    return c;
}

constexpr double kRaw[3] = {0.1, -0.2, 0.97};
constexpr double kTemperatureC = 30;
constexpr double kCalibrated[3] = {0.11588, -0.2243, 1.011054};  // by hand, docs/coefficients.md

std::vector<double> numbersIn(const std::string& text, const std::string& separators) {
    std::vector<double> out;
    std::string token;
    for (char ch : text + separators.substr(0, 1)) {
        if (separators.find(ch) != std::string::npos) {
            if (!token.empty()) out.push_back(std::stod(token));
            token.clear();
        } else {
            token += ch;
        }
    }
    return out;
}

}  // namespace

class CoefficientFormsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }

private slots:
    void omconvertBothWays() {
        const std::string text = toOmconvertCalibration(example());
        const std::vector<double> v = numbersIn(text, ",");
        QCOMPARE(v.size(), std::size_t(10));
        const double byHand[10] = {1.015, 0.992,      1.004,        0.012,        -0.025,
                                   0.031, 0.00078125, -0.000390625, 0.0021484375, 17.644};
        for (int k = 0; k < 10; ++k)
            QVERIFY2(std::fabs(v[k] - byHand[k]) < 1e-12, qPrintable(QString::number(k)));
        // omconvert's model on its own temperature scale gives the example's values.
        const double omT = 0.512 * kTemperatureC + 5.1;
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::fabs((kRaw[a] + v[3 + a]) * v[a] + (omT - v[9]) * v[6 + a] -
                              kCalibrated[a]) < 1e-9);
        const std::optional<Coefficients> back =
            fromOmconvertCalibration("-calibration \"" + text + "\"");
        QVERIFY(back);
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::fabs(back->apply(a, kRaw[a], kTemperatureC) - kCalibrated[a]) < 1e-9);
        QVERIFY(std::fabs(back->referenceTemperatureC - 24.5) < 1e-12);
        // Without temperature terms: zeros, and none read back.
        Coefficients flat = example();
        flat.temperatureCoefficientGPerC = {0, 0, 0};
        flat.referenceTemperatureC = std::nan("");
        const std::optional<Coefficients> flatBack =
            fromOmconvertCalibration(toOmconvertCalibration(flat));
        QVERIFY(flatBack && !flatBack->usesTemperature());
        QVERIFY(!fromOmconvertCalibration("1,2,3"));  // not ten numbers
        QVERIFY(!fromOmconvertCalibration("1,2,3,4,5,6,7,8,9,x"));
    }

    void biobankAndActipyBothWays() {
        const double intercept[3] = {0.00238, -0.0199,
                                     0.004174};  // by hand: offset · scale − 24.5 · tempcoef
        const std::string options = toBiobankArguments(example());
        std::istringstream in(options);
        std::vector<std::string> words;
        for (std::string w; in >> w;)
            words.push_back(w);
        QCOMPARE(words.size(), std::size_t(12));
        QCOMPARE(words[0], std::string("--calOffset"));
        QCOMPARE(words[4], std::string("--calSlope"));
        QCOMPARE(words[8], std::string("--calTemp"));
        for (int a = 0; a < 3; ++a) {
            QVERIFY(std::fabs(std::stod(words[1 + a]) - intercept[a]) < 1e-12);
            // biobank's and actipy's model, uncentred temperature: the example's values.
            const double cal = std::stod(words[1 + a]) + std::stod(words[5 + a]) * kRaw[a] +
                               std::stod(words[9 + a]) * kTemperatureC;
            QVERIFY(std::fabs(cal - kCalibrated[a]) < 1e-9);
        }
        const std::optional<Coefficients> back =
            fromBiobankArguments("--calSlope 1.015 0.992 1.004 " + options);
        QVERIFY(back);
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::fabs(back->apply(a, kRaw[a], kTemperatureC) - kCalibrated[a]) < 1e-9);
        QVERIFY(!fromBiobankArguments("--calOffset 1 2"));
        QVERIFY(!fromBiobankArguments("--calOffset 1 2 x"));
        const nlohmann::ordered_json info = toActipyInfo(example());
        QVERIFY(std::fabs(info["CalibyIntercept"].get<double>() - intercept[1]) < 1e-12);
        QCOMPARE(info["CalibzSlope"].get<double>(), 1.004);
        QCOMPARE(info["CalibxSlopeT"].get<double>(), 0.0004);
        const std::optional<Coefficients> fromInfo =
            fromActipyInfo(nlohmann::json::parse(info.dump()));
        QVERIFY(fromInfo);
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::fabs(fromInfo->apply(a, kRaw[a], kTemperatureC) - kCalibrated[a]) < 1e-9);
    }

    // --coefficients and Load coefficients take each form as a file.
    void filesOfEachFormAreRead() {
        test::writeText(path("omconvert.txt"),
                        "-calibration \"" + toOmconvertCalibration(example()) + "\"\n");
        test::writeText(path("biobank.txt"), toBiobankArguments(example()) + "\n");
        nlohmann::ordered_json info = toActipyInfo(example());
        info["CalibOK"] = 1;
        info["CalibErrorBefore(mg)"] = 21.2;
        info["CalibErrorAfter(mg)"] = 1.3;
        test::writeText(path("actipy.json"), info.dump());
        for (const char* name : {"omconvert.txt", "biobank.txt", "actipy.json"}) {
            const CoefficientRecord r = readCoefficients(path(name));
            for (int a = 0; a < 3; ++a)
                QVERIFY2(std::fabs(r.coefficients.apply(a, kRaw[a], kTemperatureC) -
                                   kCalibrated[a]) < 1e-9,
                         name);
        }
        QCOMPARE(readCoefficients(path("actipy.json")).errorAfterMg, 1.3);
        info["CalibOK"] = 0;  // actipy did not apply them: neither do we
        test::writeText(path("actipy-failed.json"), info.dump());
        QVERIFY_THROWS_EXCEPTION(Error, readCoefficients(path("actipy-failed.json")));
    }

    // biobank's files.csv, as its accWriteCmds reads it (three space-separated numbers a
    // cell), both ways; an older meanTemp column centres the temperature on it.
    void biobankFilesCsvBothWays() {
        test::writeText(path("files.csv"),
                        biobankFilesCsvHeader() +
                            biobankFilesCsvRow("/data/other.cwa", Coefficients{}) +
                            biobankFilesCsvRow("/data/wrist, left.cwa", example()));
        const CoefficientRecord r = readCoefficients(path("files.csv"), "wrist, left.cwa");
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::fabs(r.coefficients.apply(a, kRaw[a], kTemperatureC) - kCalibrated[a]) <
                    1e-9);
        QCOMPARE(r.recording, std::string("wrist, left.cwa"));
        QVERIFY(readCoefficients(path("files.csv"), "other.cwa").coefficients.isIdentity());
        // Old biobank: intercept + slope · v + slopeT · (T − meanTemp), here with the
        // example's centred intercept offset · scale and meanTemp 24.5.
        test::writeText(
            path("files-old.csv"),
            "fileName,calOffset,calSlope,calTemp,meanTemp\n"
            "wrist.cwa,0.01218 -0.0248 0.031124,1.015 0.992 1.004,0.0004 -0.0002 0.0011,24.5\n");
        const CoefficientRecord old = readCoefficients(path("files-old.csv"), "wrist.cwa");
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::fabs(old.coefficients.apply(a, kRaw[a], kTemperatureC) - kCalibrated[a]) <
                    1e-9);
        QCOMPARE(old.coefficients.referenceTemperatureC, 24.5);
    }

    // The JSON result gives what is applied in each form; omconvert's for .cwa only.
    void theResultGivesEachForm() {
        FileCalibration f;
        f.info.format = "cwa";
        f.result.fitted = f.result.accepted = true;
        f.result.coefficients = example();
        const auto j = nlohmann::json::parse(resultToJson(f));
        const auto& forms = j["applied_in_other_forms"];
        QCOMPARE(forms["omconvert_calibration"].get<std::string>(),
                 toOmconvertCalibration(example()));
        QCOMPARE(forms["biobank_options"].get<std::string>(), toBiobankArguments(example()));
        QVERIFY(std::fabs(forms["actipy_info"]["CalibzIntercept"].get<double>() - 0.004174) <
                1e-12);
        f.info.format = "bin";
        f.result.accepted = false;  // identity is applied
        const auto refused = nlohmann::json::parse(resultToJson(f));
        QVERIFY(refused["applied_in_other_forms"]["omconvert_calibration"].is_null());
        QCOMPARE(refused["applied_in_other_forms"]["actipy_info"]["CalibxSlope"].get<double>(),
                 1.0);
    }
};

QTEST_GUILESS_MAIN(CoefficientFormsTest)
#include "test_coefficient_forms.moc"
