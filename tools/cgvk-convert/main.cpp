// cgvk-convert: a libretro Cg preset (.cgp) or shader (.cg) as a libretro
// slang preset (.slangp + .slang) or a RetroArch GLSL preset (.glslp +
// .glsl), for the hosts that no longer run Cg (docs/libretro-convert.md).
//
// Exit status, as cgc's: 0 success; 1 a problem in the preset or a shader,
// or a construct the format cannot hold; 2 a bad command line or an input
// that cannot be read.
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/runtime.h"
#include "convert/convert.h"
#include "options/options.h"
#include "preset/config.h"

namespace {

using cgvk::tools::isOption;
using cgvk::tools::optionValue;
using cgvk::tools::UsageError;

constexpr int kExitProgram = 1;
constexpr int kExitUsage = 2;

constexpr const char* kUsage =
    "usage: cgvk-convert PRESET.cgp (--slang | --glsl) -o DIR [--copy-textures] [--quiet]\n"
    "       cgvk-convert SHADER.cg (--slang | --glsl) -o FILE\n"
    "  --slang            libretro slang: DIR/NAME.slangp and DIR/NAME/*.slang (RetroArch's Vulkan,\n"
    "                     glcore, D3D and Metal drivers, librashader)\n"
    "  --glsl             RetroArch's GLSL format: DIR/NAME.glslp and DIR/NAME/*.glsl (its GL driver)\n"
    "  -o DIR|FILE        where to write (a preset: a folder; a shader: the file)\n"
    "  --copy-textures    copy lookup textures into DIR/NAME/ (default: name them by relative path)\n"
    "  --quiet            no summary lines (warnings and errors still go to standard error)\n"
    "Exit status: 0 success, 1 a problem in the preset or a shader or a construct the format\n"
    "cannot hold, 2 a bad command line or an unreadable input.\n";

struct Options {
  std::string input;
  cgvk::convert::Options convert;
  bool formatGiven = false, quiet = false;
};

Options parseCommandLine(const std::vector<std::string_view>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    if (a == "--slang" || a == "--glsl") {
      if (o.formatGiven) throw UsageError{"give one of --slang and --glsl"};
      o.formatGiven = true;
      o.convert.format = a == "--slang" ? cgvk::convert::Format::Slang : cgvk::convert::Format::Glsl;
    } else if (isOption(a, "-o")) {
      o.convert.output = optionValue(args, i, "-o");
    } else if (a == "--copy-textures") {
      o.convert.copyTextures = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError{"unknown option '" + std::string(a) + "'"};
    } else {
      if (!o.input.empty()) throw UsageError{"one input file, not '" + o.input + "' and '" + std::string(a) + "'"};
      o.input = std::string(a);
    }
  }
  if (o.input.empty()) throw UsageError{"no input file"};
  if (!o.formatGiven) throw UsageError{"give --slang or --glsl"};
  if (o.convert.output.empty()) throw UsageError{"give -o"};
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (auto status = cgvk::tools::readCommandLine(argc, argv, "cgvk-convert", kUsage, parseCommandLine, &o)) return *status;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.input, ec)) {
    std::cerr << "cgvk-convert: cannot open '" << o.input << "'\n";
    return kExitUsage;
  }
  const bool shader = std::filesystem::path(o.input).extension() == ".cg";
  try {
    cgvk::convert::Summary s =
        shader ? cgvk::convert::convertShader(o.input, o.convert) : cgvk::convert::convertPreset(o.input, o.convert);
    for (const std::string& w : s.warnings) std::cerr << "warning: " << w << "\n";
    if (!o.quiet) {
      for (const std::string& p : s.passes) std::cout << p << "\n";
      std::cout << "wrote " << s.preset << "\n";
    }
  } catch (const cgvk::preset::PresetError& e) {
    std::cerr << e.what() << "\n";
    return kExitProgram;
  } catch (const cgvk::CompileError& e) {
    std::cerr << o.input << " : error: " << e.what() << "\n"
              << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
    return kExitProgram;
  } catch (const cgvk::convert::ConvertError& e) {
    std::cerr << o.input << " : error: " << e.what() << "\n";
    return kExitProgram;
  } catch (const std::exception& e) {
    std::cerr << "cgvk-convert: internal error: " << e.what() << "\n";
    return kExitProgram;
  }
  return 0;
}
