// Shared set-up for rendering tests: one lavapipe device with validation on
// (any message fails the draw that caused it), and the test programs.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cgvk/render.h"

namespace cgvk::test {

inline std::shared_ptr<Device> renderDevice() {
  static std::shared_ptr<Device> device = [] {
    DeviceOptions o;
    o.validation = true;
    o.failOnValidation = true;
    return Device::create(o);
  }();
  return device;
}

inline std::string programPath(const char* name) {
  return std::string(CGVK_SOURCE_DIR) + "/tests/render/programs/" + name;
}

inline std::shared_ptr<RenderProgram> flatPair(const char* fragmentEntry, RenderOptions options = {}) {
  return RenderProgram::fromFiles(renderDevice(), programPath("flat.cg"), "flatV", programPath("flat.cg"),
                                  fragmentEntry, std::move(options));
}

// Two triangles covering the clip-space rectangle x0..x1, y0..y1 at depth z.
inline std::vector<float> rect(float x0, float y0, float x1, float y1, float z = 0.0f) {
  return {x0, y0, z, 1, x1, y0, z, 1, x1, y1, z, 1, x0, y0, z, 1, x1, y1, z, 1, x0, y1, z, 1};
}

inline std::vector<float> repeat(std::vector<float> one, size_t times) {
  std::vector<float> out;
  for (size_t i = 0; i < times; ++i) out.insert(out.end(), one.begin(), one.end());
  return out;
}

}  // namespace cgvk::test
