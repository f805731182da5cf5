// Running programs from tests: the built tools (cgc, cgvk-run, cgvk-preset,
// the samples) and the peers (glslangValidator), with what they print.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cgvk::test {

// What a program did: its exit status (-1 when it did not exit normally),
// and what it wrote to standard output and standard error.
struct ToolRun {
  int status = -1;
  std::string out;
  std::string err;
};

// Runs `command` with the shell; returns its exit status and, through
// `output`, standard output and standard error together.
int runCommand(const std::string& command, std::string* output = nullptr);

// Runs `command` with the shell, keeping standard output and standard error apart.
ToolRun runTool(const std::string& command);

// Compiles `source` with glslangValidator: `options` name the stage and the
// rest ("-V -S vert", "-V -D -e main -S frag"), `suffix` the file's ending
// ("vert", "hlsl"). The module's words, or none with what the tool said in `log`.
std::vector<uint32_t> glslang(const std::string& source, const std::string& suffix, const std::string& options,
                              std::string* log = nullptr);

}  // namespace cgvk::test
