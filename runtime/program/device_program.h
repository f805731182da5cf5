// What both forms of a VertexProgram over Vulkan hold (the device, the
// compiled module and its uniform values) and the calls that touch only those.
#pragma once

#include <cstring>
#include <memory>

#include "cgvk/runtime.h"
#include "program/uniform_block.h"
#include "vulkan/buffer.h"
#include "vulkan/device.h"

namespace cgvk::program {

class DeviceProgram : public VertexProgram {
 public:
  const Reflection& reflection() const override { return module_.reflection; }
  void setUniform(std::string_view path, std::span<const float> values) override { set(path, values); }
  void setUniform(std::string_view path, std::span<const int32_t> values) override { set(path, values); }
  void setUniform(std::string_view path, std::span<const uint32_t> values) override { set(path, values); }
  std::shared_ptr<Device> device() const override { return device_; }

 protected:
  DeviceProgram(std::shared_ptr<vk::VulkanDevice> device, CompileResult module)
      : device_(std::move(device)), module_(std::move(module)) {
    device_->checkValidation("a previous call");
  }

  // What the graphics path draws and vertex runs do not take yet: samplers
  // and Cg buffers. Throws naming the first.
  void refuseGraphicsOnly() const {
    const Reflection& r = module_.reflection;
    if (!r.samplers.empty())
      throw Error("the program uses sampler '" + r.samplers[0].path + "'; textures are not supported by vertex runs yet");
    if (!r.buffers.empty())
      throw Error("the program reads buffer '" + r.buffers[0].name + "' (BUFFER[" + std::to_string(r.buffers[0].index) +
                  "]); Cg buffers are drawn by the graphics path (RenderProgram), not by vertex runs yet");
  }

  // Copies the uniform values into `buffer` (if the program has one) when
  // they changed since the last copy; runs wait for the device, so it is idle.
  void uploadUniforms(vk::Buffer& buffer) {
    if (!buffer || !uniforms_.dirty()) return;
    std::memcpy(buffer.data(), uniforms_.bytes().data(), uniforms_.bytes().size());
    uniforms_.clearDirty();
  }

  // Members of the base, so destroyed after every member of the derived
  // programs: their Vulkan objects belong to the device.
  std::shared_ptr<vk::VulkanDevice> device_;
  CompileResult module_;
  UniformBlock uniforms_;

 private:
  template <typename T>
  void set(std::string_view path, std::span<const T> values) {
    device_->checkValidation("a previous call");
    uniforms_.set(path, values);
  }
};

}  // namespace cgvk::program
