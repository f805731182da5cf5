// cgc as a function: the whole command, from argument list to exit status,
// with its streams passed in so tests can run it in process.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace cgvk::cgc {

// Exit statuses (docs/cgc.md).
constexpr int kExitSuccess = 0;
constexpr int kExitProgramError = 1;  // errors in the program, an unknown profile, a missing entry or include
constexpr int kExitUsage = 2;         // a malformed command line, an input file that cannot be read

// Runs cgc with `args` (argv without the program name). The program text goes
// to `out` unless -o names a file; diagnostics go to `err`.
int runCgc(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace cgvk::cgc
