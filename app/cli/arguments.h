// SPDX-License-Identifier: GPL-3.0-or-later
// A small command-line parser: "--name value", "--name=value", "-o value" for the short
// names given, flags, positional arguments, and "--" after which everything is
// positional (a file named "-x"). An option given twice is an error unless it may be
// repeated (--list a --list b): the last one silently winning hid mistakes.
#pragma once

#include <array>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace accelcal::cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ArgumentSpec {
    std::set<std::string> valued;        // options that take a value
    std::set<std::string> flags;         // options that do not
    std::set<std::string> repeatable;    // valued options whose values accumulate
    std::map<char, std::string> shorts;  // -o for --out, ...
};

class Arguments {
public:
    Arguments(const std::vector<std::string>& args, const ArgumentSpec& spec);

    bool has(const std::string& name) const;
    std::string text(const std::string& name, const std::string& fallback) const;
    /// Every value of a repeatable option, in the order given.
    std::vector<std::string> all(const std::string& name) const;
    double number(const std::string& name, double fallback) const;
    double positiveNumber(const std::string& name, double fallback) const;
    long long integer(const std::string& name, long long fallback) const;
    /// "a,b,c" as three numbers.
    std::array<double, 3> triple(const std::string& name,
                                 const std::array<double, 3>& fallback) const;
    const std::vector<std::string>& positional() const { return positional_; }

private:
    std::map<std::string, std::vector<std::string>> values_;
    std::set<std::string> flags_;
    std::vector<std::string> positional_;
};

/// A number as the command line takes it ("13", "0.3", "1e3"); throws UsageError naming
/// the option otherwise.
double parseNumber(const std::string& name, const std::string& text);

}  // namespace accelcal::cli
