// telar-cli: the headless front end. Subcommands dispatch to their own files; every command
// answers -h/--help with its own usage on stdout (exit 0).
#include "ArgParser.h"
#include "BenchCommand.h"
#include "CliCommands.h"
#include "ExitCodes.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <string_view>
#include <vector>

namespace {
const char* const kBenchUsage =
    "  bench   [--scenario hang|drop|swing|fold] [--grid N] [--integrator ID] [--dt S]\n"
    "          [--stiffness K] [--repeat R] [--threads T] [--duration S] [--json]\n"
    "          [--substeps S] [--iterations I] [--long-range on|off] [--multilevel on|off]\n"
    "          [--inner-contacts on|off] [--stretch-limit L] [--limit-rounds R]\n"
    "          [--strain-limit L] [--self-collision on|off]\n"
    "          [--sweep]   (N = 64..256: wall s per simulated s against strain)\n";
const char* const kBenchDetail =
    "Runs a fixed scenario on a 1 m x 1 m, 1 kg cloth of N x N particles and prints one\n"
    "line of figures (wall s per simulated s, strain at the end and peak strain, overshoot\n"
    "into the sphere, penetration, peak particle speed, symmetry).\n"
    "  --scenario        hang (from two top corners), drop (on a sphere above a floor),\n"
    "                    swing (horizontal, pinned at two corners, falls and swings) or\n"
    "                    fold (tilted 30 degrees, dropped onto a floor, folds on itself)\n"
    "  --grid N          particles per side (default 32)\n"
    "  --integrator ID   euler, symplectic, verlet, rk4 (default), implicit, xpbd\n"
    "  --dt S            time step (default: a fraction of the stability limit; 1/60 s\n"
    "                    for implicit and xpbd)\n"
    "  --stiffness K     structural stiffness in N/m (default 2000)\n"
    "  --duration S      simulated seconds (default 2)\n"
    "  --substeps S      xpbd substeps per step (default 3)\n"
    "  --iterations I    solver iterations per substep (default: the solver's)\n"
    "  --long-range, --multilevel, --inner-contacts on|off\n"
    "                    xpbd: long-range attachments, coarse levels, contacts inside\n"
    "                    the substeps (default on)\n"
    "  --stretch-limit L xpbd: hard limit on a spring's stretch, as a fraction (0 = off)\n"
    "  --limit-rounds R  xpbd: up to R more rounds of that limit per substep while springs\n"
    "                    stay over 1.2 x it (default 0)\n"
    "  --self-collision  on|off: the cloth against itself (experimental, default off)\n"
    "  --strain-limit L  Provot strain limit after each step, as a fraction (0 = off)\n"
    "  --repeat R        wall times are medians over R runs\n"
    "  --threads T       worker threads (default: every core)\n"
    "  --sweep           every scenario, N and solver within a time budget\n"
    "  --json            one JSON object instead of a line\n"
    "Every run also counts the pairs of cloth triangles that pass through each other, at\n"
    "the end and the most at any 1/60 s (intersections, peak_intersections).\n";

void usage(std::ostream& os) {
    os << "usage: telar-cli COMMAND [OPTIONS]     (telar-cli COMMAND --help: one command)\n"
          "       telar-cli --help | --version\n"
          "commands:\n"
       << kBenchUsage << telar::cli::extraUsage() << telar::cli::exitCodesUsage();
}

/// The usage of one command, or empty when this build does not know it here (a command
/// that prints its own help, or an unknown one).
std::string commandUsage(const std::string& cmd) {
    const std::string lines = cmd == "bench" ? std::string(kBenchUsage) + kBenchDetail
                                             : telar::cli::extraCommandUsage(cmd);
    if (lines.empty())
        return {};
    if (lines.rfind("usage:", 0) == 0) // a whole help text of its own (sweep, fit)
        return lines;
    return "usage: telar-cli" + lines.substr(1) + telar::cli::exitCodesUsage();
}

bool wantsHelp(const std::vector<std::string>& args) {
    return std::any_of(args.begin(), args.end(),
                       [](const std::string& a) { return a == "-h" || a == "--help"; });
}
} // namespace

namespace {
/// An error line as it may be shown on a terminal: what() can quote a scene file's keys or
/// values, so control characters (C0, DEL, and C1 as UTF-8) become visible \xNN escapes.
std::string printableLine(std::string_view text) {
    std::string out;
    static const char kHex[] = "0123456789abcdef";
    auto escape = [&](unsigned char c) {
        out += "\\x";
        out += kHex[c >> 4];
        out += kHex[c & 15];
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7f) {
            escape(c);
        } else if (c == 0xc2 && i + 1 < text.size() &&
                   static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                   static_cast<unsigned char>(text[i + 1]) <= 0x9f) {
            escape(static_cast<unsigned char>(text[++i]));
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}
} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        usage(std::cerr);
        return 2;
    }
    if (args[0] == "--help" || args[0] == "-h" || (args[0] == "help" && args.size() == 1)) {
        usage(std::cout);
        return 0;
    }
    if (args[0] == "--version") {
        std::cout << "telar-cli " << TELAR_VERSION_STRING << "\n";
        return 0;
    }
    if (args[0] == "help") { // telar-cli help COMMAND
        const std::string text = commandUsage(args[1]);
        if (text.empty() && !telar::cli::hasExtraCommand(args[1])) {
            std::cerr << "telar-cli help: unknown command '" << args[1] << "'\n";
            usage(std::cerr);
            return 2;
        }
        if (!text.empty()) {
            std::cout << text;
            return 0;
        }
        args = {args[1], "--help"}; // a command that prints its own help
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (wantsHelp(args)) {
        const std::string text = commandUsage(cmd);
        if (!text.empty()) {
            std::cout << text;
            return 0;
        }
    }
    try {
        if (cmd == "bench")
            return telar::cli::runBench(args);
        if (auto code = telar::cli::runExtraCommand(cmd, argc, argv, args))
            return *code;
        std::cerr << "telar-cli: unknown command '" << printableLine(cmd) << "'\n";
        usage(std::cerr);
        return 2;
    } catch (const telar::cli::UsageError& e) {
        std::cerr << "telar-cli " << printableLine(cmd) << ": " << printableLine(e.what()) << "\n";
        return telar::cli::kExitBadInput;
    } catch (const telar::cli::IoError& e) {
        std::cerr << "telar-cli " << printableLine(cmd) << ": " << printableLine(e.what()) << "\n";
        return telar::cli::kExitIo;
    } catch (const std::bad_alloc&) {
        // Not "std::bad_alloc": say what ran out.
        std::cerr << "telar-cli " << printableLine(cmd)
                  << ": out of memory: the input asks for more memory than this machine has "
                     "(a smaller grid, a shorter run or fewer frames would fit)\n";
        return telar::cli::kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "telar-cli " << printableLine(cmd) << ": " << printableLine(e.what()) << "\n";
        return telar::cli::kExitBadInput;
    }
}
