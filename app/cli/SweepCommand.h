#pragma once
// telar-cli sweep and telar-cli fit (SweepCommand.cpp).
#include <string>
#include <vector>

namespace telar::cli {

/// Usage lines of sweep and fit.
std::string sweepUsage();
/// Runs `sweep` or `fit`; creates its own application (a GUI one, off-screen, for --plot).
int runSweepFamily(const std::string& cmd, int argc, char** argv,
                   const std::vector<std::string>& args);

/// Exit codes beyond 0 done, 2 bad input, 3 unhealthy, 4 I/O failure.
inline constexpr int kExitRunsFailed = 5; ///< some runs failed; the others' results are written
inline constexpr int kExitNoFit = 6;      ///< fit: not monotone, not bracketed, or not converged

} // namespace telar::cli
