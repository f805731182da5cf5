// Which physical device a DeviceOptions.select string names.
//
// Kept apart from the Vulkan code so that the rules (lavapipe by default, an
// index, or a name substring) are testable with made-up device lists.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cgvk::vk {

// The selection in force: `option` when not empty, else $CGVK_DEVICE, else "".
std::string effectiveSelection(std::string_view option);

// Index into `names` (the devices in enumeration order) chosen by `selection`:
//   ""            the first device whose name contains "llvmpipe", else device 0
//   "1"           device 1 (digits only)
//   "h100"        the first device whose name contains it, ignoring case
// Throws cgvk::Error listing the devices present when nothing matches.
uint32_t selectDevice(const std::vector<std::string>& names, std::string_view selection);

// "0: llvmpipe (LLVM 15.0.6, 256 bits), 1: NVIDIA H100" for error messages.
std::string describeDevices(const std::vector<std::string>& names);

}  // namespace cgvk::vk
