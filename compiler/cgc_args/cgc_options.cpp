// cgc's options as a table: each entry names the option, how it takes its
// argument, its -help line and the function that applies it.
#include "cgc_args/cgc_options.h"

#include <algorithm>
#include <cctype>

namespace cgvk::cgc {

namespace {

// How an option takes its value (the terms are clang's).
enum class Arg : uint8_t {
  None,              // -quiet
  Separate,          // -entry NAME
  Joined,            // -O2, -nowarn=C7011
  JoinedOrSeparate,  // -DNAME or -D NAME
};

using Apply = bool (*)(Options&, std::string_view value, std::string* error);

struct OptionSpec {
  const char* name;
  Arg arg;
  const char* metavar;  // for -help; empty for flags
  const char* help;
  Apply apply;
};

bool fail(std::string* error, std::string text) {
  *error = std::move(text);
  return false;
}

bool isIdentifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// -DNAME, -DNAME=VALUE (gcc: an empty VALUE defines NAME as nothing).
bool applyDefine(Options& o, std::string_view v, std::string* error) {
  size_t eq = v.find('=');
  std::string_view name = v.substr(0, eq);
  if (!isIdentifier(name)) return fail(error, "'-D" + std::string(v) + "': '" + std::string(name) + "' is not a macro name");
  Define d;
  d.name = std::string(name);
  d.value = eq == std::string_view::npos ? "1" : std::string(v.substr(eq + 1));
  o.defines.push_back(std::move(d));
  return true;
}

bool applyUndefine(Options& o, std::string_view v, std::string* error) {
  if (!isIdentifier(v)) return fail(error, "'-U" + std::string(v) + "': not a macro name");
  Define d;
  d.name = std::string(v);
  d.undefine = true;
  o.defines.push_back(std::move(d));
  return true;
}

bool applyOptLevel(Options& o, std::string_view v, std::string* error) {
  if (v.size() != 1 || v[0] < '0' || v[0] > '0' + spirv_tools::kMaxOptimizationLevel)
    return fail(error, "'-O" + std::string(v) + "': the optimization level is one of -O0, -O1, -O2, -O3");
  o.optimizationLevel = v[0] - '0';
  return true;
}

// Splits "a,b,,c" into {"a", "b", "c"}.
std::vector<std::string> splitCommas(std::string_view v) {
  std::vector<std::string> items;
  size_t start = 0;
  while (start <= v.size()) {
    size_t comma = std::min(v.find(',', start), v.size());
    if (comma > start) items.emplace_back(v.substr(start, comma - start));
    start = comma + 1;
  }
  return items;
}

// -nowarn=7011,C7012: codes with or without cgc's leading C.
bool applyNoWarnList(Options& o, std::string_view v, std::string* error) {
  auto items = splitCommas(v);
  if (items.empty()) return fail(error, "'-nowarn=' needs warning numbers, e.g. -nowarn=7011,7012");
  for (auto& item : items) {
    std::string code = item[0] == 'C' || item[0] == 'c' ? item.substr(1) : item;
    if (code.empty() || !std::all_of(code.begin(), code.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      return fail(error, "'-nowarn=" + std::string(v) + "': '" + item + "' is not a warning number");
    o.noWarnCodes.push_back("C" + code);
  }
  return true;
}

bool applyDiagFormat(Options& o, std::string_view v, std::string* error) {
  if (v == "cgc") o.diagnosticFormat = DiagnosticFormat::Cgc;
  else if (v == "clang") o.diagnosticFormat = DiagnosticFormat::Clang;
  else if (v == "json") o.diagnosticFormat = DiagnosticFormat::Json;
  else return fail(error, "'-fdiagnostics-format=" + std::string(v) + "': the format is cgc, clang or json");
  return true;
}

bool applyProfileOptions(Options& o, std::string_view v, std::string* error) {
  auto items = splitCommas(v);
  if (items.empty()) return fail(error, "'-po' needs options, e.g. -po version=330");
  o.profileOptions.insert(o.profileOptions.end(), items.begin(), items.end());
  return true;
}

// A flag or value setter as a captureless lambda, so the table stays data.
#define SET(field, value) [](Options& o, std::string_view, std::string*) { o.field = value; return true; }
#define SET_STRING(field) [](Options& o, std::string_view v, std::string*) { o.field = std::string(v); return true; }

const OptionSpec kOptions[] = {
    {"-profile", Arg::Separate, "NAME", "profile to compile for (see the list below; default spirvv)", SET_STRING(profileName)},
    {"-entry", Arg::Separate, "NAME", "entry function (default main)", SET_STRING(entry)},
    {"-o", Arg::Separate, "FILE", "write the program to FILE instead of standard output ('-': to standard output, as FILE would hold it)", SET_STRING(output)},
    {"-l", Arg::Separate, "FILE", "write a listing (the header and every message) to FILE", SET_STRING(listing)},
    {"-reflect", Arg::Separate, "FILE", "write the program's interface as JSON to FILE", SET_STRING(reflect)},
    {"-D", Arg::JoinedOrSeparate, "NAME[=VALUE]", "define a macro (VALUE defaults to 1)", applyDefine},
    {"-U", Arg::JoinedOrSeparate, "NAME", "undefine a macro", applyUndefine},
    {"-I", Arg::JoinedOrSeparate, "DIR", "search DIR for #include files", [](Options& o, std::string_view v, std::string*) {
       o.includeDirs.emplace_back(v);
       return true;
     }},
    {"-E", Arg::None, "", "preprocess only; write the result to standard output or -o", SET(preprocessOnly, true)},
    {"-P", Arg::None, "", "with -E, leave out #line markers", SET(noLineMarkers, true)},
    {"-O", Arg::Joined, "N", "optimization level 0..3 (default 1; see docs/cgc.md)", applyOptLevel},
    {"-po", Arg::Separate, "OPT,...", "profile options: version=, target-env=, sm= (see below)", applyProfileOptions},
    {"-profileopts", Arg::Separate, "OPT,...", "same as -po", applyProfileOptions},
    {"-quiet", Arg::None, "", "no banner or summary (cgvk prints neither; accepted for scripts)", SET(quiet, true)},
    {"-q", Arg::None, "", "same as -quiet", SET(quiet, true)},
    {"-nocode", Arg::None, "", "compile and check, but write no program", SET(noCode, true)},
    {"-noentry", Arg::None, "", "check the whole file without an entry point; write no program", SET(noEntry, true)},
    {"-strict", Arg::None, "", "make implicit-conversion warnings (C7011, C7012) errors", SET(strict, true)},
    {"-nowarn", Arg::None, "", "suppress all warnings", SET(noWarnings, true)},
    {"-nowarn=", Arg::Joined, "N,...", "suppress the listed warnings (7011 or C7011)", applyNoWarnList},
    {"-Werror", Arg::None, "", "make warnings errors", SET(warningsAsErrors, true)},
    {"-fastmath", Arg::None, "", "accepted; SPIR-V output is unchanged (see docs/cgc.md)", SET(fastMath, true)},
    {"-nofastmath", Arg::None, "", "accepted; the default", SET(fastMath, false)},
    {"-fdiagnostics-format=", Arg::Joined, "cgc|clang|json", "diagnostic format on standard error (default cgc)", applyDiagFormat},
    {"-M", Arg::None, "", "write make dependencies instead of compiling", [](Options& o, std::string_view, std::string*) {
       o.deps.only = true;
       o.deps.skipSystem = false;
       return true;
     }},
    {"-MM", Arg::None, "", "like -M, leaving out files under system folders", [](Options& o, std::string_view, std::string*) {
       o.deps.only = true;
       o.deps.skipSystem = true;
       return true;
     }},
    {"-MD", Arg::None, "", "compile and write dependencies to -MF or OUTPUT.d", SET(deps.alongside, true)},
    {"-MMD", Arg::None, "", "like -MD, leaving out files under system folders", [](Options& o, std::string_view, std::string*) {
       o.deps.alongside = true;
       o.deps.skipSystem = true;
       return true;
     }},
    {"-MP", Arg::None, "", "add a phony target for each included file", SET(deps.phonyTargets, true)},
    {"-MF", Arg::JoinedOrSeparate, "FILE", "write dependencies to FILE", SET_STRING(deps.file)},
    {"-MT", Arg::JoinedOrSeparate, "TARGET", "name the dependency rule's target", [](Options& o, std::string_view v, std::string*) {
       o.deps.targets.emplace_back(v);
       return true;
     }},
    {"-MQ", Arg::JoinedOrSeparate, "TARGET", "like -MT, quoting make's special characters", [](Options& o, std::string_view v, std::string*) {
       o.deps.targets.push_back(quoteForMake(v));
       return true;
     }},
    {"-v", Arg::None, "", "print the version", SET(version, true)},
    {"--version", Arg::None, "", "same as -v", SET(version, true)},
    {"-h", Arg::None, "", "print this help", SET(help, true)},
    {"-help", Arg::None, "", "same as -h", SET(help, true)},
    {"--help", Arg::None, "", "same as -h", SET(help, true)},
};

#undef SET
#undef SET_STRING

// The option an argument names: an exact match first (so -MD is not -M with
// "D"; a bare -O is -O missing its value), else the longest option that takes
// a joined value and prefixes it.
const OptionSpec* lookup(std::string_view arg, std::string_view* joined) {
  for (const auto& spec : kOptions)
    if (arg == spec.name) {
      *joined = {};
      return &spec;
    }
  const OptionSpec* best = nullptr;
  for (const auto& spec : kOptions) {
    if (spec.arg != Arg::Joined && spec.arg != Arg::JoinedOrSeparate) continue;
    std::string_view name = spec.name;
    if (arg.size() > name.size() && arg.substr(0, name.size()) == name &&
        (!best || name.size() > std::string_view(best->name).size()))
      best = &spec;
  }
  if (best) *joined = arg.substr(std::string_view(best->name).size());
  return best;
}

}  // namespace

std::optional<Options> parseCommandLine(const std::vector<std::string>& args, std::string* error) {
  Options o;
  o.args = args;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view arg = args[i];
    if (arg.empty()) {
      *error = "empty argument";
      return std::nullopt;
    }
    if (arg == "-" || arg[0] != '-') {
      if (!o.input.empty()) {
        *error = "more than one input file: '" + o.input + "' and '" + std::string(arg) + "'";
        return std::nullopt;
      }
      o.input = std::string(arg);
      continue;
    }
    std::string_view value;
    const OptionSpec* spec = lookup(arg, &value);
    if (!spec) {
      *error = "unknown option '" + std::string(arg) + "' (cgc -help lists the options)";
      return std::nullopt;
    }
    if (value.empty() && (spec->arg == Arg::Separate || spec->arg == Arg::JoinedOrSeparate)) {
      if (i + 1 >= args.size()) {
        *error = "option '" + std::string(arg) + "' needs an argument (" + spec->metavar + ")";
        return std::nullopt;
      }
      value = args[++i];
    }
    if (spec->arg == Arg::Joined && value.empty()) {
      *error = "option '" + std::string(arg) + "' needs a value (" + spec->name + spec->metavar + ")";
      return std::nullopt;
    }
    if (!spec->apply(o, value, error)) return std::nullopt;
  }
  if (o.input.empty() && !o.help && !o.version) {
    *error = "no input file (use '-' for standard input)";
    return std::nullopt;
  }
  if (o.noLineMarkers && !o.preprocessOnly) {
    *error = "-P applies only with -E";
    return std::nullopt;
  }
  if (o.deps.only && o.deps.alongside) {
    *error = "-M/-MM print dependencies instead of compiling; -MD/-MMD write them while compiling: pick one";
    return std::nullopt;
  }
  if (!o.deps.any() && (o.deps.phonyTargets || !o.deps.file.empty() || !o.deps.targets.empty())) {
    *error = "-MP, -MF, -MT and -MQ need -M, -MM, -MD or -MMD";
    return std::nullopt;
  }
  return o;
}

std::string helpText() {
  std::string s =
      "usage: cgc [options] FILE      (FILE '-' reads standard input)\n"
      "Compiles a Cg program to SPIR-V for Vulkan, or through SPIR-V to GLSL, HLSL or MSL.\n\noptions:\n";
  for (const auto& spec : kOptions) {
    std::string left = std::string("  ") + spec.name;
    if (*spec.metavar) left += std::string(spec.arg == Arg::Separate || spec.arg == Arg::JoinedOrSeparate ? " " : "") + spec.metavar;
    if (left.size() < 30) left.resize(30, ' ');
    else left += "  ";
    s += left + spec.help + "\n";
  }
  s += "\nprofiles:\n";
  for (const auto& p : profiles()) {
    std::string left = std::string("  ") + p.name;
    left.resize(12, ' ');
    s += left + p.summary + "\n";
  }
  s += "\nprofile options (-po):\n"
       "  target-env=vulkan1.0|vulkan1.1|vulkan1.2|vulkan1.3   SPIR-V target (default vulkan1.0), every profile\n"
       "  version=N      glsl: 110..460, or 100, 300es, 310es, 320es (default 450)\n"
       "                 hlsl: shader model 30, 40, 41, 50, 51, 60..66 or 5.0 (default 50)\n"
       "                 msl: Metal version 1.0..2.3 (default 2.0)\n"
       "  sm=N           hlsl: same as version=\n"
       "  Vertices=N     geometry: the most vertices an invocation emits, 1..1024 (default: the count of\n"
       "                 emitVertex calls where it is constant, else 256)\n"
       "  Invocations=N  geometry: instances of each primitive, 1..32 (gp5gp; default 1)\n"
       "  POINT, LINE, LINE_ADJ, TRIANGLE, TRIANGLE_ADJ, POINT_OUT, LINE_OUT, TRIANGLE_OUT\n"
       "                 geometry: the primitives, where the entry function names none\n"
       "  Vertices=N     tessellation control: the control points it writes, 1..32 (default: PATCH_n)\n"
       "  PATCH_n        tessellation: the control points of each patch read, 1..32\n"
       "  QUADS, TRIANGLES, ISOLINES, SPACE_EQUAL, SPACE_FRACTIONAL_ODD, SPACE_FRACTIONAL_EVEN,\n"
       "  ORDER_CW, ORDER_CCW, POINT_MODE\n"
       "                 tessellation evaluation: the domain, spacing, winding and point mode, where\n"
       "                 the entry function names none\n"
       "\nNVIDIA's hardware profiles (arbvp1, vp40, fp40, gp4vp, gp4gp, gp5tcp, vs_3_0, ps_3_0, ...) name GPU instruction\n"
       "sets that Vulkan does not expose; cgc rejects them with the profile to use instead.\n"
       "\nexit status: 0 success, 1 errors in the program, 2 a malformed command line or unreadable input.\n";
  return s;
}

std::string quoteForMake(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == ' ' || c == '\t') {
      // Backslashes before a blank are doubled, then the blank is escaped (gcc's rule).
      for (size_t j = i; j > 0 && text[j - 1] == '\\'; --j) out += '\\';
      out += '\\';
    } else if (c == '$') {
      out += '$';
    } else if (c == '#') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

}  // namespace cgvk::cgc
