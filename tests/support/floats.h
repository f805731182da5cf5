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

}  // namespace cgvk::test
