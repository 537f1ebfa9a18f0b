#pragma once
// A small, strict command-line parser shared by telar-cli's subcommands. Every error is
// one line naming the option, thrown as UsageError (exit code 2).
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace telar::cli {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class ArgParser {
public:
    /// `valueOptions` take a value (--grid 32 or --grid=32); `flags` do not; a name listed
    /// in `repeatable` may be given several times.
    ArgParser(std::vector<std::string> args, std::vector<std::string> valueOptions,
              std::vector<std::string> flags, std::vector<std::string> repeatable = {});

    bool has(const std::string& name) const { return values_.count(name) || flags_.count(name); }
    bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    std::optional<std::string> value(const std::string& name) const;
    std::vector<std::string> values(const std::string& name) const;
    const std::vector<std::string>& positional() const { return positional_; }

    std::string string(const std::string& name, const std::string& fallback) const;
    /// Numbers are checked to be numbers, finite, and inside [lo, hi].
    double number(const std::string& name, double fallback, double lo, double hi,
                  bool loExclusive = false) const;
    int integer(const std::string& name, int fallback, int lo, int hi) const;

private:
    std::map<std::string, std::vector<std::string>> values_;
    std::map<std::string, int> flags_;
    std::vector<std::string> positional_;
};

/// Parses a whole string as a finite double; nullopt otherwise.
std::optional<double> parseDouble(const std::string& s);
std::optional<long long> parseInteger(const std::string& s);

} // namespace telar::cli
