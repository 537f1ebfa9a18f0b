// telar-cli: the headless front end. Subcommands dispatch to their own files.
#include "ArgParser.h"
#include "BenchCommand.h"
#include "CliCommands.h"
#include "ExitCodes.h"

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

namespace {
void usage(std::ostream& os) {
    os << "usage: telar-cli COMMAND [OPTIONS]\n"
          "commands:\n"
          "  bench   [--scenario hang|drop] [--grid N] [--integrator ID] [--dt S]\n"
          "          [--stiffness K] [--repeat R] [--threads T] [--duration S] [--json]\n"
          "          [--substeps S] [--iterations I] [--long-range on|off] [--multilevel on|off]\n"
          "          [--strain-limit L]   (threads: all cores by default; xpbd: 2 substeps)\n"
          "          [--sweep]   (N = 32..256, every solver: wall s per simulated s vs stretch)\n"
       << telar::cli::extraUsage();
}
} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        usage(args.empty() ? std::cerr : std::cout);
        return args.empty() ? 2 : 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    try {
        if (cmd == "bench")
            return telar::cli::runBench(args);
        if (auto code = telar::cli::runExtraCommand(cmd, argc, argv, args))
            return *code;
        std::cerr << "telar-cli: unknown command '" << cmd << "'\n";
        usage(std::cerr);
        return 2;
    } catch (const telar::cli::UsageError& e) {
        std::cerr << "telar-cli " << cmd << ": " << e.what() << "\n";
        return telar::cli::kExitBadInput;
    } catch (const telar::cli::IoError& e) {
        std::cerr << "telar-cli " << cmd << ": " << e.what() << "\n";
        return telar::cli::kExitIo;
    } catch (const std::bad_alloc&) {
        // Not "std::bad_alloc": say what ran out.
        std::cerr << "telar-cli " << cmd
                  << ": out of memory: the input asks for more memory than this machine has "
                     "(a smaller grid, a shorter run or fewer frames would fit)\n";
        return telar::cli::kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "telar-cli " << cmd << ": " << e.what() << "\n";
        return telar::cli::kExitBadInput;
    }
}
