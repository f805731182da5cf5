// Reading the command lines of cgvk-run and cgvk-preset: options given as
// "--opt VALUE" or "--opt=VALUE", and the error a bad one raises. (cgc has
// cgc's own single-dash syntax: compiler/cgc_args.)
#pragma once

#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cgvk::tools {

// A malformed command line: the tool prints the message and its usage, and
// exits with status 2.
struct UsageError {
  std::string message;
};

// True for `arg` naming option `name`, alone or as "name=VALUE".
inline bool isOption(std::string_view arg, std::string_view name) {
  return arg == name || (arg.size() > name.size() && arg.substr(0, name.size()) == name && arg[name.size()] == '=');
}

// The value of option `name` at args[i]: after its '=', or the next
// argument (then i moves past it).
inline std::string optionValue(const std::vector<std::string_view>& args, size_t& i, std::string_view name) {
  std::string_view arg = args[i];
  if (arg.size() > name.size() && arg.substr(0, name.size()) == name && arg[name.size()] == '=')
    return std::string(arg.substr(name.size() + 1));
  if (i + 1 >= args.size()) throw UsageError{std::string(name) + " needs a value"};
  return std::string(args[++i]);
}

// The command line read with `parse` (a function of the arguments that
// throws UsageError): -h or --help anywhere prints `usage` and gives exit
// status 0; a UsageError prints "TOOL: message" and the usage and gives 2.
// Otherwise `*options` holds what `parse` returned, and there is no status.
template <typename Options, typename Parse>
std::optional<int> readCommandLine(int argc, char** argv, const char* tool, const char* usage, Parse parse,
                                   Options* options) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  for (std::string_view a : args)
    if (a == "-h" || a == "--help") {
      std::cout << usage;
      return 0;
    }
  try {
    *options = parse(args);
  } catch (const UsageError& e) {
    std::cerr << tool << ": " << e.message << "\n" << usage;
    return 2;
  }
  return std::nullopt;
}

}  // namespace cgvk::tools
