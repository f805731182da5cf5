// libFuzzer target: the preset reader on raw bytes, as a .cgp file
// (Config::parse, then readPreset's key tables) and as a pass's shader text
// (scanParameters' #pragma parameter lines). A preset or pragma it cannot
// take must end in PresetError with a message naming the file; any other
// exception, a crash or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "preset/config.h"
#include "preset/parameters.h"
#include "preset/preset.h"

namespace {

void checkMessage(const cgvk::preset::PresetError& e, const char* what) {
  std::string message = e.what();
  if (message.empty() || message.find("fuzz.cgp") == std::string::npos) {
    std::fprintf(stderr, "fuzz_preset: %s: a PresetError that does not name the file: '%s'\n", what, message.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    cgvk::preset::Preset p = cgvk::preset::readPreset(cgvk::preset::Config::parse(text, "fuzz.cgp"));
    // What readPreset accepts is whole: every pass has its shader.
    for (const cgvk::preset::Pass& pass : p.passes)
      if (pass.shader.empty()) {
        std::fprintf(stderr, "fuzz_preset: a pass without a shader was accepted\n");
        std::abort();
      }
  } catch (const cgvk::preset::PresetError& e) {
    checkMessage(e, "readPreset");
  }
  try {
    for (const cgvk::preset::Parameter& parameter : cgvk::preset::scanParameters(text, "fuzz.cgp"))
      if (parameter.name.empty()) {
        std::fprintf(stderr, "fuzz_preset: a parameter without a name was accepted\n");
        std::abort();
      }
  } catch (const cgvk::preset::PresetError& e) {
    checkMessage(e, "scanParameters");
  }
  return 0;
}
