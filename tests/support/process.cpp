#include "support/process.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>

#include "support/files.h"

namespace cgvk::test {

namespace {

int exitStatus(int status) { return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

}  // namespace

int runCommand(const std::string& command, std::string* output) {
  // In a subshell, so that the command's own redirections apply before ours.
  FILE* pipe = popen(("(" + command + ") 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::string text;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) text.append(buffer, n);
  int status = pclose(pipe);
  if (output) *output = text;
  return exitStatus(status);
}

ToolRun runTool(const std::string& command) {
  TempDir dir("run");
  ToolRun r;
  r.status = exitStatus(std::system(("(" + command + ") > " + dir.path("out") + " 2> " + dir.path("err")).c_str()));
  r.out = dir.read("out");
  r.err = dir.read("err");
  return r;
}

std::vector<uint32_t> glslang(const std::string& source, const std::string& suffix, const std::string& options,
                              std::string* log) {
  TempDir dir("glslang");
  std::string input = dir.write("shader." + suffix, source);
  std::string said;
  int status = runCommand("glslangValidator " + options + " -o " + dir.path("shader.spv") + " " + input, &said);
  if (log) *log = said;
  if (status != 0) return {};
  return readWords(dir.path("shader.spv"));
}

}  // namespace cgvk::test
