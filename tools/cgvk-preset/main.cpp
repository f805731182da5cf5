// cgvk-preset: runs a libretro multi-pass Cg preset (.cgp) on a PNG and
// writes the result as a PNG (docs/libretro.md).
//
// Exit status: 0 success; 1 a problem in the preset, a shader, a texture or
// the input image; 2 a bad command line; 3 a device or run failure.
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "options/options.h"
#include "preset/runner.h"

namespace {

using cgvk::tools::isOption;
using cgvk::tools::UsageError;
using cgvk::tools::optionValue;

constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;
constexpr int kExitRuntime = 3;

constexpr const char* kUsage =
    "usage: cgvk-preset PRESET.cgp IN.png OUT.png [--size WxH] [--frames N] [--frame-count N]\n"
    "                   [--param NAME=VALUE]... [--gl-textures] [--list-parameters] [--device SEL] [--validation]\n"
    "  --size WxH           the viewport: the final output size (default: the preset's own size,\n"
    "                       or 3 times the input when a pass scales to the viewport)\n"
    "  --frames N           draw N frames of the image (default 1); PREV..PREV6 hold earlier frames\n"
    "  --frame-count N      IN.frame_count of the first frame (default 0)\n"
    "  --param NAME=VALUE   set a #pragma parameter, over its default and the preset's value\n"
    "  --gl-textures        power-of-two textures, pictures in their top-left corners, as RetroArch's\n"
    "                       GL and Cg drivers made them (IN.texture_size is then not IN.video_size)\n"
    "  --list-parameters    print every parameter (name, value, default, minimum, maximum, step)\n"
    "  --device SEL         Vulkan device: index or name substring (default lavapipe; also CGVK_DEVICE)\n"
    "  --validation         enable the Vulkan validation layer; any message fails the run\n"
    "Exit status: 0 success, 1 bad preset, shader, texture or image, 2 bad command line,\n"
    "3 device or run failure.\n";

struct Options {
  std::string preset, input, output;
  cgvk::preset::RunOptions run;
  std::vector<std::pair<std::string, float>> parameters;
  bool listParameters = false;
  std::string device;
  bool validation = false;
};

uint32_t number(const std::string& text, std::string_view option, uint32_t minimum, uint32_t maximum) {
  char* end = nullptr;
  errno = 0;
  unsigned long n = std::strtoul(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE || n < minimum || n > maximum)
    throw UsageError{std::string(option) + " takes a whole number from " + std::to_string(minimum) + " to " +
                     std::to_string(maximum) + ", not '" + text + "'"};
  return uint32_t(n);
}

Options parseCommandLine(const std::vector<std::string_view>& args) {
  Options o;
  std::vector<std::string> files;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    if (isOption(a, "--size")) {
      std::string s = optionValue(args, i, "--size");
      size_t x = s.find('x');
      if (x == std::string::npos) throw UsageError{"--size takes WIDTHxHEIGHT, not '" + s + "'"};
      o.run.viewport = cgvk::preset::Size{number(s.substr(0, x), "--size", 1, cgvk::preset::kMaxPassSide),
                                          number(s.substr(x + 1), "--size", 1, cgvk::preset::kMaxPassSide)};
    } else if (isOption(a, "--frames")) {
      o.run.frames = number(optionValue(args, i, "--frames"), "--frames", 1, 100000);
    } else if (isOption(a, "--frame-count")) {
      o.run.firstFrame = number(optionValue(args, i, "--frame-count"), "--frame-count", 0, 1u << 30);
    } else if (isOption(a, "--param")) {
      std::string p = optionValue(args, i, "--param");
      size_t eq = p.find('=');
      char* end = nullptr;
      float v = eq == std::string::npos ? 0 : std::strtof(p.c_str() + eq + 1, &end);
      if (eq == std::string::npos || eq == 0 || eq + 1 == p.size() || *end != '\0')
        throw UsageError{"--param takes NAME=VALUE with a number, not '" + p + "'"};
      o.parameters.emplace_back(p.substr(0, eq), v);
    } else if (a == "--gl-textures") {
      o.run.glTextures = true;
    } else if (a == "--list-parameters") {
      o.listParameters = true;
    } else if (isOption(a, "--device")) {
      o.device = optionValue(args, i, "--device");
    } else if (a == "--validation") {
      o.validation = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError{"unknown option '" + std::string(a) + "'"};
    } else {
      files.emplace_back(a);
    }
  }
  if (o.listParameters && files.size() == 1) files.resize(3);
  if (files.size() != 3) throw UsageError{"expected PRESET.cgp IN.png OUT.png"};
  o.preset = files[0];
  o.input = files[1];
  o.output = files[2];
  return o;
}

void printParameters(const std::vector<cgvk::preset::Parameter>& parameters) {
  for (const auto& p : parameters)
    std::cout << p.name << " = " << p.value << "  (\"" << p.label << "\", default " << p.initial << ", " << p.minimum
              << " to " << p.maximum << " by " << p.step << ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (auto status = cgvk::tools::readCommandLine(argc, argv, "cgvk-preset", kUsage, parseCommandLine, &o)) return *status;

  try {
    cgvk::preset::Preset preset = cgvk::preset::loadPreset(o.preset);
    cgvk::Image input;
    if (!o.listParameters) {
      try {
        input = cgvk::Image::load(o.input);
      } catch (const cgvk::Error& e) {
        std::cerr << "cgvk-preset: " << e.what() << "\n";
        return kExitInput;
      }
    }
    cgvk::DeviceOptions deviceOptions;
    deviceOptions.select = o.device;
    deviceOptions.validation = o.validation;
    std::shared_ptr<cgvk::Device> device;
    try {
      device = cgvk::Device::create(deviceOptions);
    } catch (const cgvk::Error& e) {
      std::cerr << "cgvk-preset: " << e.what() << "\n";
      return kExitRuntime;
    }
    cgvk::preset::PresetRunner runner(device, std::move(preset));
    for (const std::string& w : runner.warnings()) std::cerr << w << "\n";
    for (const auto& [name, v] : o.parameters) {
      try {
        cgvk::preset::overrideParameter(runner.parameters(), name, v);
      } catch (const cgvk::Error& e) {
        std::cerr << "cgvk-preset: --param " << name << ": " << e.what() << "\n";
        return kExitUsage;
      }
    }
    if (o.listParameters) {
      printParameters(runner.parameters());
      return 0;
    }
    cgvk::Image out = runner.run(input, o.run);
    out.savePng(o.output);
  } catch (const cgvk::preset::PresetError& e) {
    std::cerr << e.what() << "\n";
    return kExitInput;
  } catch (const cgvk::CompileError& e) {
    std::cerr << "cgvk-preset: " << e.what() << "\n" << cgvk::renderDiagnostics(e.diagnostics, cgvk::DiagnosticFormat::Cgc);
    return kExitInput;
  } catch (const cgvk::Error& e) {
    std::cerr << "cgvk-preset: " << e.what() << "\n";
    return kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "cgvk-preset: internal error: " << e.what() << "\n";
    return kExitRuntime;
  }
  return 0;
}
