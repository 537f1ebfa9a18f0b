#pragma once
// telar-cli's exit codes: the only ones it returns (README "Exit codes", and the usage
// text). telar --export/--grab use the same ones.
#include <stdexcept>

namespace telar::cli {

inline constexpr int kExitOk = 0;
/// Bad input: an option, a file's content, a value; one line names what and where.
inline constexpr int kExitBadInput = 2;
/// The simulation became unhealthy (the line says when and where).
inline constexpr int kExitUnhealthy = 3;
/// I/O failure: a file could not be read or written for an OS reason, which the message
/// gives ("No space left on device").
inline constexpr int kExitIo = 4;
/// Interrupted by Ctrl-C (SIGINT) before finishing; nothing half-written is left.
inline constexpr int kExitInterrupted = 130;

/// Thrown for an I/O failure (exit kExitIo); what() is the whole message line.
struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace telar::cli
