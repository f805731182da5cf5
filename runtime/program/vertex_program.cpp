// VertexProgram over Vulkan: inputs in vertex buffers at the Cg attribute
// locations, uniforms in one std140 buffer, outputs captured by transform
// feedback (see cgvk/runtime.h for the contract with the compiler).
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

#include "cgvk/runtime.h"
#include "program/compute_program.h"
#include "program/spirv_scan.h"
#include "program/device_program.h"
#include "program/varyings.h"
#include "vulkan/buffer.h"
#include "vulkan/pipeline.h"

namespace cgvk {
namespace {

using program::describeVarying;
using program::describeVaryings;
using program::isIntegerKind;
using program::deliverOutput;
using program::gatherWords;
using program::wordFormat;

// One vertex attribute location. Inputs whose semantics alias (TANGENT and
// TEXCOORD6) share a location, hence a slot may serve several varyings.
struct InputSlot {
  uint32_t location = 0;
  uint32_t components = 0;  // what the buffer holds per vertex: the input's full width
  ScalarKind kind = ScalarKind::Float;
  std::vector<size_t> varyings;  // indices into reflection.inputs
  vk::Buffer buffer;
  uint32_t vertices = 0;  // vertices bound so far
  bool bound = false;
};

class VulkanVertexProgram final : public program::DeviceProgram {
 public:
  VulkanVertexProgram(std::shared_ptr<vk::VulkanDevice> device, CompileResult module);

  void setInput(std::string_view key, std::span<const float> data, uint32_t components) override {
    bind(key, data.size(), components, false, [&](size_t v, uint32_t k) { return double(data[v * components + k]); });
  }
  void setInput(std::string_view key, std::span<const int32_t> data, uint32_t components) override {
    bind(key, data.size(), components, true, [&](size_t v, uint32_t k) { return double(data[v * components + k]); });
  }
  void setInput(std::string_view key, std::span<const uint32_t> data, uint32_t components) override {
    bind(key, data.size(), components, true, [&](size_t v, uint32_t k) { return double(data[v * components + k]); });
  }
  void setInputStrided(std::string_view key, const float* data, size_t vertices, uint32_t components,
                       size_t stride) override {
    const auto* bytes = reinterpret_cast<const std::byte*>(data);
    if (stride == 0) stride = size_t(components) * sizeof(float);
    bind(key, vertices * components, components, false, [&](size_t v, uint32_t k) {
      float f;
      std::memcpy(&f, bytes + v * stride + k * sizeof(float), sizeof f);
      return double(f);
    });
  }
  void run(uint32_t vertexCount) override;
  std::vector<float> output(std::string_view key) const override;
  std::vector<int32_t> outputInts(std::string_view key) const override;
  void outputStrided(std::string_view key, float* data, uint32_t floats, size_t stride) const override;
  uint32_t vertexCount() const override { return lastCount_; }

 private:
  void checkInterface();
  template <typename Get>
  void bind(std::string_view key, size_t count, uint32_t components, bool intData, Get get);
  // Writes `components` numbers a vertex (get(vertex, k)) into one attribute's buffer.
  template <typename Get>
  void fillSlot(InputSlot& slot, const Varying& v, const std::string& what, size_t vertices, uint32_t components,
                Get get, bool intData);
  const Varying& findOutput(std::string_view key) const;
  // outputStrided() of output `out`.
  void deliver(const Varying& out, float* data, uint32_t floats, size_t stride) const;
  // The last run's capture, readable by the host.
  const std::byte* capturedBytes() const;

  program::ModuleFacts facts_;
  std::vector<InputSlot> slots_;
  std::vector<size_t> slotOf_;  // reflection.inputs index -> slots_ index
  vk::Buffer uniformBuffer_;
  vk::Buffer capture_;
  mutable vk::HostView captureHost_;
  std::unique_ptr<vk::CapturePipeline> pipeline_;
  uint32_t lastCount_ = 0;
  bool ran_ = false;
};

VulkanVertexProgram::VulkanVertexProgram(std::shared_ptr<vk::VulkanDevice> device, CompileResult module)
    : DeviceProgram(std::move(device), std::move(module)) {
  facts_ = program::scanModule(module_.spirv);
  checkInterface();
  const Reflection& r = module_.reflection;
  uniforms_ = program::UniformBlock(r);

  vk::CapturePipelineDesc desc;
  desc.spirv = &module_.spirv;
  desc.entry = facts_.vertexEntry;
  // A slot is consumed when the module declares one of its varyings (a
  // matrix's variable at its first row's location).
  auto consumed = [&](const InputSlot& s) {
    for (size_t i : s.varyings)
      if (facts_.inputLocations.count(r.inputs[i].location)) return true;
    return false;
  };
  for (const InputSlot& s : slots_)
    desc.attributes.push_back({s.location, wordFormat(s.kind, s.components), s.components * 4, consumed(s)});
  desc.hasUniforms = r.uniformBlockSize > 0;
  desc.uniformSet = r.uniformSet;
  desc.uniformBinding = r.uniformBinding;
  pipeline_ = std::make_unique<vk::CapturePipeline>(*device_, desc);
  if (desc.hasUniforms) {
    // std140 blocks are a multiple of 16 bytes; round up in case the
    // reflection reports the unpadded end.
    VkDeviceSize size = (VkDeviceSize(r.uniformBlockSize) + 15) / 16 * 16;
    uniformBuffer_ = vk::Buffer(*device_, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::Buffer::Access::Upload);
    pipeline_->bindUniformBuffer(uniformBuffer_.handle(), size);
  }
  device_->checkValidation("pipeline creation");
}

// Rejects what the capture pipeline cannot run, before Vulkan sees it.
void VulkanVertexProgram::checkInterface() {
  const Reflection& r = module_.reflection;
  const VkPhysicalDeviceLimits& limits = device_->limits();
  if (r.stage != Stage::Vertex) throw Error("the program is a fragment program; VertexProgram runs vertex programs");
  if (!facts_.transformFeedback)
    throw Error("the program was not compiled for capture: compile it with VertexOutputMode::TransformFeedback");
  refuseGraphicsOnly();

  std::map<uint32_t, size_t> byLocation;
  slotOf_.resize(r.inputs.size());
  for (size_t i = 0; i < r.inputs.size(); ++i) {
    const Varying& v = r.inputs[i];
    if (v.type.scalar == ScalarKind::Bool) throw Error("varying input " + describeVarying(v) + ": bool inputs are not allowed");
    // A matrix takes one attribute per row, at consecutive locations.
    const uint32_t rows = v.type.matrix ? v.type.rows : 1;
    const uint32_t width = v.type.matrix ? v.type.columns : v.type.components();
    if (width == 0 || width > 4 || (v.type.matrix && v.type.scalar != ScalarKind::Float))
      throw Error("varying input " + describeVarying(v) + ": only scalar, vector and float matrix inputs are supported");
    if (v.location < 0 || uint32_t(v.location) + rows > limits.maxVertexInputAttributes)
      throw Error("varying input " + describeVarying(v) + " has location " + std::to_string(v.location) +
                  "; the device has " + std::to_string(limits.maxVertexInputAttributes) + " attribute locations");
    ScalarKind kind = v.type.scalar == ScalarKind::Half || v.type.scalar == ScalarKind::Fixed ? ScalarKind::Float
                                                                                               : v.type.scalar;
    if (v.type.matrix) {
      slotOf_[i] = slots_.size();
      for (uint32_t row = 0; row < rows; ++row) {
        if (!byLocation.emplace(uint32_t(v.location) + row, slots_.size()).second)
          throw Error("varying input " + describeVarying(v) + ": row " + std::to_string(row) +
                      " shares its location with another input");
        slots_.emplace_back();
        slots_.back().location = uint32_t(v.location) + row;
        slots_.back().kind = kind;
        slots_.back().components = width;
        slots_.back().varyings.push_back(i);
      }
      continue;
    }
    auto [it, fresh] = byLocation.emplace(uint32_t(v.location), slots_.size());
    if (fresh) {
      slots_.emplace_back();
      slots_.back().location = uint32_t(v.location);
      slots_.back().kind = kind;
    }
    InputSlot& slot = slots_[it->second];
    if (slot.kind != kind)
      throw Error("varying inputs at location " + std::to_string(v.location) + " disagree on their scalar type");
    slot.components = std::max(slot.components, v.type.components());
    slot.varyings.push_back(i);
    slotOf_[i] = it->second;
  }

  if (r.outputs.empty()) throw Error("the program has no outputs to capture");
  const auto& xfb = device_->captureLimits();
  if (r.captureStride == 0 || r.captureStride % 4 != 0 || r.captureStride > xfb.maxTransformFeedbackBufferDataStride)
    throw Error("reflection reports a capture stride of " + std::to_string(r.captureStride) +
                " bytes; the device takes multiples of 4 up to " +
                std::to_string(xfb.maxTransformFeedbackBufferDataStride));
  for (const Varying& o : r.outputs) {
    if (o.captureOffset % 4 != 0 || o.captureOffset + 4ull * o.type.components() > r.captureStride)
      throw Error("reflection places output " + describeVarying(o) + " at byte " + std::to_string(o.captureOffset) +
                  ", outside the " + std::to_string(r.captureStride) + "-byte capture record");
  }
  if (r.uniformBlockSize > limits.maxUniformBufferRange)
    throw Error("the uniform block has " + std::to_string(r.uniformBlockSize) + " bytes; the device allows " +
                std::to_string(limits.maxUniformBufferRange));
}

template <typename Get>
void VulkanVertexProgram::bind(std::string_view key, size_t count, uint32_t components, bool intData, Get get) {
  device_->checkValidation("a previous call");
  const Reflection& r = module_.reflection;
  const program::InputBinding b = program::checkInputBinding(r.inputs, key, count, components);
  const std::vector<size_t>& found = b.found;
  const Varying& v = r.inputs[found[0]];
  const std::string& what = b.what;
  const size_t vertices = b.vertices;

  // A matrix gives each row's slot its columns; it takes whole matrices.
  const uint32_t rows = v.type.matrix ? v.type.rows : 1;
  if (v.type.matrix && components != v.type.components())
    throw Error(what + " takes " + std::to_string(v.type.components()) + " numbers per vertex (" +
                std::to_string(v.type.rows) + " rows of " + std::to_string(v.type.columns) + "), got " +
                std::to_string(components));
  const uint32_t width = v.type.matrix ? v.type.columns : components;
  for (uint32_t row = 0; row < rows; ++row)
    fillSlot(slots_[slotOf_[found[0]] + row], v, what, vertices, width,
             [&](size_t vert, uint32_t k) { return get(vert, row * width + k); }, intData);
}

template <typename Get>
void VulkanVertexProgram::fillSlot(InputSlot& slot, const Varying& v, const std::string& what, size_t vertices,
                                   uint32_t components, Get get, bool intData) {
  // Room for the padding vertex an odd run draws (vk::captureVertexCount).
  VkDeviceSize bytes = VkDeviceSize(vk::captureVertexCount(uint32_t(vertices))) * slot.components * 4;
  if (bytes > slot.buffer.size())  // grow only when needed; the GPU is idle between runs
    slot.buffer = vk::Buffer(*device_, bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vk::Buffer::Access::Upload);
  // Missing components read as Vulkan and OpenGL fill them: (0, 0, 0, 1).
  static constexpr double kDefaults[4] = {0, 0, 0, 1};
  std::byte* out = slot.buffer.data();
  for (size_t vert = 0; vert < vertices; ++vert) {
    for (uint32_t k = 0; k < slot.components; ++k) {
      double value = k < components ? get(vert, k) : kDefaults[k];
      const uint32_t bits = program::inputWord(value, slot.kind, !intData, what, vert, v.type);
      std::memcpy(out + (vert * slot.components + k) * 4, &bits, 4);
    }
  }
  slot.vertices = static_cast<uint32_t>(vertices);
  slot.bound = true;
}

void VulkanVertexProgram::run(uint32_t vertexCount) {
  device_->checkValidation("a previous call");
  const Reflection& r = module_.reflection;
  for (const InputSlot& slot : slots_) {
    const Varying& v = r.inputs[slot.varyings[0]];
    if (!slot.bound) throw Error("varying input " + describeVarying(v) + " is not bound; set it with setInput()");
    if (slot.vertices < vertexCount)
      throw Error("varying input " + describeVarying(v) + " has " + std::to_string(slot.vertices) +
                  " vertices; the run needs " + std::to_string(vertexCount));
  }
  ran_ = true;
  lastCount_ = 0;
  if (vertexCount == 0) return;  // nothing to draw; an empty capture

  if (vertexCount > (1u << 30)) throw Error(std::to_string(vertexCount) + " vertices are more than one run takes");
  const uint32_t drawn = vk::captureVertexCount(vertexCount);
  VkDeviceSize captureBytes = VkDeviceSize(drawn) * r.captureStride;
  if (captureBytes > device_->captureLimits().maxTransformFeedbackBufferSize)
    throw Error(std::to_string(vertexCount) + " vertices need " + std::to_string(captureBytes) +
                " bytes of capture; the device allows " +
                std::to_string(device_->captureLimits().maxTransformFeedbackBufferSize) + " per run");
  if (captureBytes > capture_.size())
    capture_ = vk::Buffer(*device_, captureBytes,
                          VK_BUFFER_USAGE_TRANSFORM_FEEDBACK_BUFFER_BIT_EXT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                          vk::Buffer::Access::Upload);
  uploadUniforms(uniformBuffer_);
  std::vector<VkBuffer> vertexBuffers;
  for (const InputSlot& slot : slots_) vertexBuffers.push_back(slot.buffer.handle());
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    pipeline_->record(cmd, vertexBuffers, capture_.handle(), captureBytes, drawn);
  });
  captureHost_.stale();
  lastCount_ = vertexCount;
  device_->checkValidation("the run");
}

const std::byte* VulkanVertexProgram::capturedBytes() const {
  return captureHost_.read(*device_, capture_, VkDeviceSize(lastCount_) * module_.reflection.captureStride);
}

const Varying& VulkanVertexProgram::findOutput(std::string_view key) const {
  const Reflection& r = module_.reflection;
  if (!ran_) throw Error("no outputs yet: call run() before reading output '" + std::string(key) + "'");
  std::vector<size_t> found = program::findVaryings(r.outputs, key);
  if (found.empty())
    throw Error("unknown output '" + std::string(key) + "'; the outputs are " + describeVaryings(r.outputs));
  return r.outputs[found[0]];
}

void VulkanVertexProgram::deliver(const Varying& out, float* data, uint32_t floats, size_t stride) const {
  deliverOutput(data, stride, lastCount_ ? capturedBytes() + out.captureOffset : nullptr,
                module_.reflection.captureStride, lastCount_, floats, out);
}

void VulkanVertexProgram::outputStrided(std::string_view key, float* data, uint32_t floats, size_t stride) const {
  deliver(findOutput(key), data, floats, stride);
}

std::vector<float> VulkanVertexProgram::output(std::string_view key) const {
  const Varying& out = findOutput(key);
  const uint32_t comps = out.type.components();
  std::vector<float> values(size_t(lastCount_) * comps);
  deliver(out, values.data(), comps, 0);
  return values;
}

std::vector<int32_t> VulkanVertexProgram::outputInts(std::string_view key) const {
  const Varying& out = findOutput(key);
  if (!isIntegerKind(out.type.scalar))
    throw Error("output " + describeVarying(out) + " holds floats; read it with output()");
  const uint32_t comps = out.type.components();
  std::vector<int32_t> values(size_t(lastCount_) * comps);
  if (lastCount_ == 0) return values;
  gatherWords(values.data(), size_t(comps) * 4, capturedBytes() + out.captureOffset, module_.reflection.captureStride,
              lastCount_, comps);
  return values;
}

}  // namespace

std::shared_ptr<VertexProgram> VertexProgram::fromCompiled(std::shared_ptr<Device> device, CompileResult captureModule) {
  auto vulkan = program::vulkanDevice(device);
  if (!captureModule.ok()) program::throwCompileError(captureModule);
  return std::make_shared<VulkanVertexProgram>(std::move(vulkan), std::move(captureModule));
}

std::shared_ptr<VertexProgram> VertexProgram::fromSource(std::shared_ptr<Device> device, std::string_view source,
                                                         std::string_view fileName, const CompileOptions& options) {
  CompileOptions capture = options;
  capture.vertexMode = VertexOutputMode::TransformFeedback;
  capture.stage = Stage::Vertex;
  return fromCompiled(std::move(device), compile(source, fileName, capture));
}

std::shared_ptr<VertexProgram> VertexProgram::fromFile(std::shared_ptr<Device> device, const std::string& path,
                                                       const CompileOptions& options) {
  CompileOptions capture = options;
  capture.vertexMode = VertexOutputMode::TransformFeedback;
  capture.stage = Stage::Vertex;
  return fromCompiled(std::move(device), compileFile(path, capture));
}

}  // namespace cgvk
