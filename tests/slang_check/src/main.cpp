// cgvk-slang-check FILE.slangp|FILE.slang ...: checks libretro slang presets
// and shaders against the slang spec and RetroArch's rules (README.md).
// Exit status 0: all ok; 1: some pass breaks a rule or does not compile;
// 2: bad usage, or an input that cannot be read.
#include "checker.h"
#include "report.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kUsage =
    "usage: cgvk-slang-check [--quiet] [--json] [--retroarch=1.14|latest] FILE.slangp|FILE.slang ...\n"
    "  --quiet       print only errors\n"
    "  --json        print one JSON object per input, one a line\n"
    "  --retroarch=  the RetroArch to hold files to: 1.14 (Debian 12's, the default) or latest\n";

}  // namespace

int main(int argc, char** argv) {
  bool quiet = false, json = false;
  slang_check::Options options;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--quiet" || arg == "-q") quiet = true;
    else if (arg == "--json") json = true;
    else if (arg == "--retroarch=1.14") options.target = slang_check::Target::RetroArch1_14;
    else if (arg == "--retroarch=latest") options.target = slang_check::Target::Latest;
    else if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--") {
      for (++i; i < argc; ++i) files.push_back(argv[i]);
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "cgvk-slang-check: unknown option '" << arg << "'\n" << kUsage;
      return 2;
    } else files.push_back(arg);
  }
  if (files.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  int status = 0;
  for (const std::string& file : files) {
    slang_check::CheckResult result = slang_check::checkFile(file, options);
    if (json) std::cout << slang_check::jsonReport(result).dump() << '\n';
    else std::cout << slang_check::textReport(result, quiet);
    status = std::max(status, result.exitCode());
  }
  return status;
}
