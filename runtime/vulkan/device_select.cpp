// Device selection rules; see device_select.h.
#include "vulkan/device_select.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "cgvk/runtime.h"

namespace cgvk::vk {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

}  // namespace

std::string effectiveSelection(std::string_view option) {
  std::string sel = trim(option);
  if (!sel.empty()) return sel;
  if (const char* env = std::getenv("CGVK_DEVICE")) return trim(env);
  return {};
}

std::string describeDevices(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i) out += ", ";
    out += std::to_string(i) + ": " + names[i];
  }
  return out;
}

uint32_t selectDevice(const std::vector<std::string>& names, std::string_view selection) {
  if (names.empty())
    throw Error("no Vulkan device found: the Vulkan drivers report none (Debian: apt-get install "
                "mesa-vulkan-drivers for lavapipe; check VK_DRIVER_FILES/VK_ICD_FILENAMES)");
  std::string sel = trim(selection);
  if (sel.empty()) {
    for (size_t i = 0; i < names.size(); ++i)
      if (lower(names[i]).find("llvmpipe") != std::string::npos) return static_cast<uint32_t>(i);
    return 0;
  }
  if (std::all_of(sel.begin(), sel.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    // Digits only: an index. Long digit strings cannot be an index anyway.
    if (sel.size() <= 9) {
      unsigned long index = std::strtoul(sel.c_str(), nullptr, 10);
      if (index < names.size()) return static_cast<uint32_t>(index);
    }
    throw Error("no Vulkan device with index " + sel + "; devices present: " + describeDevices(names));
  }
  std::string needle = lower(sel);
  for (size_t i = 0; i < names.size(); ++i)
    if (lower(names[i]).find(needle) != std::string::npos) return static_cast<uint32_t>(i);
  throw Error("no Vulkan device matches '" + sel + "'; devices present: " + describeDevices(names));
}

}  // namespace cgvk::vk
