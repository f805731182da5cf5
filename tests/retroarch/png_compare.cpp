// cgvk-png-compare A.png B.png [--tolerance N] [--max-fraction F] [--diff OUT.png]
//
// Compares two pictures channel by channel (RGB; alpha is ignored) and
// prints one line: both sizes, the largest channel difference, the mean
// absolute difference and the share of pixels whose largest channel
// difference exceeds N (default 8 of 255). Exit status: 0 when the sizes
// agree and that share is at most F (default 0.01), 1 when not, 2 on a bad
// command line or a file that cannot be read or written.
#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "png_diff.h"
#include "png_rgb.h"

namespace {

using namespace cgvk::retroarch;

struct Options {
  std::string a, b, diff;
  unsigned tolerance = 8;
  double maxFraction = 0.01;
};

int usage(const std::string& problem) {
  std::fprintf(stderr, "cgvk-png-compare: %s\n", problem.c_str());
  std::fprintf(stderr, "usage: cgvk-png-compare A.png B.png [--tolerance N] [--max-fraction F] [--diff OUT.png]\n");
  return 2;
}

template <typename T>
std::optional<T> parseNumber(std::string_view text) {
  T value{};
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// Fills `options`; an empty string, or what is wrong with the command line.
std::string parse(int argc, char** argv, Options& options) {
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool hasValue = false;
    if (arg.rfind("--", 0) == 0) {
      if (auto eq = arg.find('='); eq != std::string::npos) {
        value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        hasValue = true;
      } else if (i + 1 < argc) {
        value = argv[++i];
        hasValue = true;
      }
      if (arg != "--tolerance" && arg != "--max-fraction" && arg != "--diff") return "unknown option " + arg;
      if (!hasValue) return arg + " needs a value";
    } else {
      files.push_back(arg);
      continue;
    }
    if (arg == "--tolerance") {
      auto n = parseNumber<unsigned>(value);
      if (!n || *n > 255) return "--tolerance: '" + value + "' is not a whole number from 0 to 255";
      options.tolerance = *n;
    } else if (arg == "--max-fraction") {
      auto f = parseNumber<double>(value);
      if (!f || *f < 0.0 || *f > 1.0) return "--max-fraction: '" + value + "' is not a number from 0 to 1";
      options.maxFraction = *f;
    } else {
      options.diff = value;
    }
  }
  if (files.size() != 2) return "give two PNG files";
  options.a = files[0];
  options.b = files[1];
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (std::string problem = parse(argc, argv, options); !problem.empty()) return usage(problem);

  RgbImage a, b;
  std::string error;
  if (!readPng(options.a, a, error)) return usage(options.a + ": " + error);
  if (!readPng(options.b, b, error)) return usage(options.b + ": " + error);

  std::string sizes = "sizes " + sizeText(a) + " " + sizeText(b);
  if (a.width != b.width || a.height != b.height) {
    std::printf("%s: sizes differ\n", sizes.c_str());
    return 1;
  }

  DiffStats stats = comparePictures(a, b, options.tolerance);
  bool match = stats.fractionOver() <= options.maxFraction;
  std::printf("%s, max %u, mean %.4f, %.4f%% over %u (%zu of %zu pixels): %s\n", sizes.c_str(), stats.maxDifference,
              stats.meanDifference, 100.0 * stats.fractionOver(), options.tolerance, stats.pixelsOver, stats.pixels,
              match ? "match" : "differs");

  if (!options.diff.empty() && !writePng(options.diff, differencePicture(a, b, options.tolerance), error))
    return usage(options.diff + ": " + error);
  return match ? 0 : 1;
}
