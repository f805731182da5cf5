// Device choice: the selection rules on made-up device lists, and real
// devices on lavapipe with the validation layer on.
#include <cstdlib>

#include "runtime/support.h"
#include "vulkan/device_select.h"

namespace cgvk {
namespace {

using test::validatedOptions;

const std::vector<std::string> kDevices = {"NVIDIA H100 80GB HBM3", "llvmpipe (LLVM 15.0.6, 256 bits)",
                                           "AMD Radeon RX 7900"};

// Restores an environment variable when the test ends.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_) setenv(name_.c_str(), old_.c_str(), 1);
    else unsetenv(name_.c_str());
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

TEST(DeviceSelect, DefaultPrefersLavapipeElseFirst) {
  EXPECT_EQ(vk::selectDevice(kDevices, ""), 1u);
  EXPECT_EQ(vk::selectDevice({"NVIDIA H100", "AMD"}, ""), 0u);
}

TEST(DeviceSelect, IndexOrCaseInsensitiveSubstring) {
  EXPECT_EQ(vk::selectDevice(kDevices, "2"), 2u);
  EXPECT_EQ(vk::selectDevice(kDevices, " 0 "), 0u);
  EXPECT_EQ(vk::selectDevice(kDevices, "h100"), 0u);
  EXPECT_EQ(vk::selectDevice(kDevices, "RADEON"), 2u);
}

TEST(DeviceSelect, NoMatchListsTheDevices) {
  CGVK_EXPECT_ERROR(vk::selectDevice(kDevices, "3"), "no Vulkan device with index 3; devices present: 0: NVIDIA H100");
  CGVK_EXPECT_ERROR(vk::selectDevice(kDevices, "99999999999999"), "no Vulkan device with index 99999999999999");
  CGVK_EXPECT_ERROR(vk::selectDevice(kDevices, "intel"), "no Vulkan device matches 'intel'; devices present: 0: NVIDIA");
  CGVK_EXPECT_ERROR(vk::selectDevice(kDevices, "intel"), "1: llvmpipe (LLVM 15.0.6, 256 bits), 2: AMD Radeon RX 7900");
  CGVK_EXPECT_ERROR(vk::selectDevice({}, ""), "no Vulkan device found");
}

TEST(DeviceSelect, EnvironmentFillsAnEmptyOption) {
  ScopedEnv env("CGVK_DEVICE", "radeon");
  EXPECT_EQ(vk::effectiveSelection(""), "radeon");
  EXPECT_EQ(vk::effectiveSelection("h100"), "h100");
}

TEST(Device, LavapipeByDefaultWithValidation) {
  ScopedEnv env("CGVK_DEVICE", nullptr);
  auto device = Device::create(validatedOptions());
  const DeviceInfo& info = device->info();
  EXPECT_NE(info.name.find("llvmpipe"), std::string::npos) << info.name;
  EXPECT_EQ(info.driverName, "llvmpipe");
  EXPECT_EQ(info.type, "cpu");
  EXPECT_GE(info.apiVersion, (1u << 22) | (3u << 12));  // Vulkan 1.3
  EXPECT_TRUE(device->validationMessages().empty());
}

TEST(Device, SelectsByIndexNameAndEnvironment) {
  DeviceOptions options = validatedOptions();
  options.select = "0";
  EXPECT_EQ(Device::create(options)->info().index, 0u);
  options.select = "LLVMPIPE";
  EXPECT_NE(Device::create(options)->info().name.find("llvmpipe"), std::string::npos);
  options.select = "NoSuchGpu";
  CGVK_EXPECT_ERROR(Device::create(options), "no Vulkan device matches 'NoSuchGpu'; devices present: 0: llvmpipe");
  ScopedEnv env("CGVK_DEVICE", "7");
  options.select = "";
  CGVK_EXPECT_ERROR(Device::create(options), "no Vulkan device with index 7");
}

TEST(Device, NoDriverIsAClearError) {
  // The loader reads the driver list at each vkCreateInstance.
  ScopedEnv env("VK_DRIVER_FILES", "/nonexistent/cgvk_icd.json");
  ScopedEnv old("VK_ICD_FILENAMES", nullptr);
  try {
    Device::create(validatedOptions());
    ADD_FAILURE() << "a device was created without a driver";
  } catch (const Error& e) {
    std::string what = e.what();
    EXPECT_TRUE(what.find("no Vulkan driver") != std::string::npos || what.find("no Vulkan device found") != std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace cgvk
