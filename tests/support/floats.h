// Comparing floats by their representation.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace cgvk::test {

// Units in the last place between two floats; values of opposite signs are
// as far apart as can be unless both are (within 1e-30 of) zero.
inline int64_t ulps(float a, float b) {
  if (a == b) return 0;
  int32_t ia, ib;
  std::memcpy(&ia, &a, 4);
  std::memcpy(&ib, &b, 4);
  if ((ia < 0) != (ib < 0)) return std::fabs(a - b) < 1e-30f ? 0 : INT32_MAX;
  return std::llabs(int64_t(ia) - int64_t(ib));
}

// Vulkan's conversion of a float to an 8-bit UNORM value gives one of the two
// integers nearest f * 255 ("Conversion from Floating-Point to Normalized
// Fixed-Point": implementations should round to nearest, and lavapipe does;
// NVIDIA's driver stores 0.5 as 127). Whether `stored` is one of them.
inline bool unorm8Of(double f, int stored) {
  double r = f * 255.0;
  return stored == int(std::floor(r)) || stored == int(std::ceil(r));
}

}  // namespace cgvk::test
