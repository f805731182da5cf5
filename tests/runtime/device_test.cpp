// Device choice: the selection rules on made-up device lists, and real
// devices (lavapipe, or the one CGVK_DEVICE picks) with the validation layer on.
#include <cctype>
#include <cstdio>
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
  EXPECT_TRUE(device->validationMessages().empty());
  if (info.driverName != "llvmpipe")
    GTEST_SKIP() << "about lavapipe, the default device where it is installed; here the default is " << info.name;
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
  // By a word of the tests' device's name, in capitals ("LLVMPIPE", "NVIDIA"):
  // names match without regard to case.
  const DeviceInfo& here = test::testDeviceInfo();
  std::string word = here.name.substr(0, here.name.find(' '));
  for (char& c : word) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  options.select = word;
  EXPECT_EQ(Device::create(options)->info().name.substr(0, word.size()), here.name.substr(0, word.size())) << word;
  options.select = "NoSuchGpu";
  CGVK_EXPECT_ERROR(Device::create(options), "no Vulkan device matches 'NoSuchGpu'; devices present: ");
  CGVK_EXPECT_ERROR(Device::create(options), std::to_string(here.index) + ": " + here.name);
  ScopedEnv env("CGVK_DEVICE", "7");
  options.select = "";
  CGVK_EXPECT_ERROR(Device::create(options), "no Vulkan device with index 7");
}

// In a process of its own (a death test's child): on the device machine
// (NVIDIA's driver 580 under Debian's loader 1.3.239) every vkCreateInstance
// of a process after one that found no driver found none either, which
// failed the tests after this one; lavapipe's process recovers.
TEST(DeviceDeathTest, NoDriverIsAClearError) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  auto tryWithoutDriver = [] {
    // The loader reads the driver list at each vkCreateInstance.
    setenv("VK_DRIVER_FILES", "/nonexistent/cgvk_icd.json", 1);
    unsetenv("VK_ICD_FILENAMES");
    try {
      Device::create(validatedOptions());
      std::fprintf(stderr, "a device was created without a driver\n");
      std::exit(1);
    } catch (const Error& e) {
      std::fprintf(stderr, "%s\n", e.what());
      std::exit(0);
    }
  };
  EXPECT_EXIT(tryWithoutDriver(), testing::ExitedWithCode(0), "no Vulkan driver|no Vulkan device found");
}

}  // namespace
}  // namespace cgvk
