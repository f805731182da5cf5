// The device every runtime, render, preset and C API test runs on: lavapipe
// (ctest sets VK_DRIVER_FILES) or the one CGVK_DEVICE picks, with the validation layer on and any message
// fatal, so that a test fails at the call that broke a Vulkan rule.
#pragma once

#include <memory>

#include "cgvk/runtime.h"

namespace cgvk::test {

inline DeviceOptions validatedOptions() {
  DeviceOptions o;
  o.validation = true;
  o.failOnValidation = true;
  return o;
}

// A device of the test's own.
inline std::shared_ptr<Device> validatedDevice() { return Device::create(validatedOptions()); }

// One device for the whole test program, for tests that need no state of their own on it.
inline std::shared_ptr<Device> sharedDevice() {
  static std::shared_ptr<Device> device = validatedDevice();
  return device;
}

// What the tests run on, for the few tests about one kind of device: they say
// so and skip on others (docs/testing.md, "On a GPU").
inline const DeviceInfo& testDeviceInfo() { return sharedDevice()->info(); }
inline bool onLavapipe() { return testDeviceInfo().driverName == "llvmpipe"; }

}  // namespace cgvk::test
