#include "ArgParser.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace telar::cli {

namespace {
bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}
std::string fmt(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}
} // namespace

std::optional<double> parseDouble(const std::string& s) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s.front())))
        return std::nullopt;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
        return std::nullopt;
    return v;
}

std::optional<long long> parseInteger(const std::string& s) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s.front())))
        return std::nullopt;
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (end != s.c_str() + s.size() || errno == ERANGE)
        return std::nullopt;
    return v;
}

ArgParser::ArgParser(std::vector<std::string> args, std::vector<std::string> valueOptions,
                     std::vector<std::string> flags, std::vector<std::string> repeatable) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() < 2 || a.rfind("--", 0) != 0 || a == "--") {
            if (a.size() > 1 && a[0] == '-' && !parseDouble(a))
                throw UsageError("unknown option '" + a + "'");
            positional_.push_back(a);
            continue;
        }
        std::string name = a.substr(2);
        std::optional<std::string> inlineValue;
        if (auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (contains(flags, name)) {
            if (inlineValue)
                throw UsageError("option --" + name + " takes no value");
            ++flags_[name];
            continue;
        }
        if (!contains(valueOptions, name))
            throw UsageError("unknown option '--" + name + "'");
        std::string value;
        if (inlineValue) {
            value = *inlineValue;
        } else {
            if (i + 1 >= args.size())
                throw UsageError("option --" + name + " needs a value");
            value = args[++i];
        }
        if (values_.count(name) && !contains(repeatable, name))
            throw UsageError("option --" + name + " given more than once");
        values_[name].push_back(value);
    }
}

std::optional<std::string> ArgParser::value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end())
        return std::nullopt;
    return it->second.back();
}

std::vector<std::string> ArgParser::values(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::string ArgParser::string(const std::string& name, const std::string& fallback) const {
    return value(name).value_or(fallback);
}

double ArgParser::number(const std::string& name, double fallback, double lo, double hi,
                         bool loExclusive) const {
    auto v = value(name);
    if (!v)
        return fallback;
    auto d = parseDouble(*v);
    if (!d)
        throw UsageError("--" + name + ": '" + *v + "' is not a number");
    if ((loExclusive ? *d <= lo : *d < lo) || *d > hi)
        throw UsageError("--" + name + ": " + *v + " is out of range (" +
                         (loExclusive ? "> " : ">= ") + fmt(lo) + ", <= " + fmt(hi) + ")");
    return *d;
}

int ArgParser::integer(const std::string& name, int fallback, int lo, int hi) const {
    auto v = value(name);
    if (!v)
        return fallback;
    auto d = parseInteger(*v);
    if (!d)
        throw UsageError("--" + name + ": '" + *v + "' is not an integer");
    if (*d < lo || *d > hi)
        throw UsageError("--" + name + ": " + *v + " is out of range (" + std::to_string(lo) +
                         " to " + std::to_string(hi) + ")");
    return static_cast<int>(*d);
}

} // namespace telar::cli
