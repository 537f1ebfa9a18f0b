#pragma once
#include <cstdint>

namespace telar {

/// SplitMix64 (Steele, Lea & Flood 2014): tiny, fast, and — unlike the standard library's
/// distributions — gives the same numbers on every platform, which recordings rely on.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed = 0) : s_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
    std::uint64_t s_;
};

} // namespace telar
