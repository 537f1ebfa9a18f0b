#pragma once
// telar-cli sweep and telar-cli fit (SweepCommand.cpp).
#include <string>
#include <vector>

namespace telar::cli {

/// `telar-cli sweep` and `telar-cli fit` (a QCoreApplication must exist). A bad spec or
/// option, or sbatch refusing the job, prints one line and returns 2; an I/O failure throws
/// IoError (ExitCodes.h).
int runSweep(const std::vector<std::string>& args);
int runFit(const std::vector<std::string>& args);
/// Their full help texts (usage, options, spec, exit codes).
std::string sweepHelpText();
std::string fitHelpText();

/// Exit codes beyond 0 done, 2 bad input, 3 unhealthy, 4 I/O failure.
inline constexpr int kExitRunsFailed = 5; ///< some runs failed; the others' results are written
inline constexpr int kExitNoFit = 6;      ///< fit: not monotone, not bracketed, or not converged

} // namespace telar::cli
