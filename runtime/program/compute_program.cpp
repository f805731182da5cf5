// Batch execution as compute; see compute_program.h.
#include "program/compute_program.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include "program/device_program.h"
#include "program/varyings.h"
#include "vulkan/buffer.h"
#include "vulkan/device.h"

namespace cgvk::program {
namespace {

// One buffer: an input's or an output's values, computeStride bytes a
// vertex, with room for the vertex count rounded up to whole invocations
// (Reflection::computeVertices). Outputs are storage buffers; inputs are
// uniform texel buffers read through one view a dispatch (the compute form
// fetches them as texels of Varying::computeTexelWords words).
struct Stream {
  size_t varying = 0;       // index into reflection.inputs or .outputs
  uint32_t binding = 0;
  uint32_t components = 0;  // 32-bit words a vertex (an output float3 travels as 4, an input one as 3 or 4)
  uint32_t texelWords = 0;  // inputs: words a texel of the view (components, or 4 for packed words)
  ScalarKind kind = ScalarKind::Float;  // Float, Int or UInt as stored
  vk::Buffer buffer;
  std::vector<VkBufferView> views;  // inputs: one a dispatch
  mutable vk::HostView host;         // outputs: what output() reads
  uint32_t vertices = 0;    // inputs: vertices bound
  bool bound = false;
};

ScalarKind storedKind(ScalarKind k) { return k == ScalarKind::Half || k == ScalarKind::Fixed ? ScalarKind::Float : k; }

}  // namespace

VkFormat wordFormat(ScalarKind kind, uint32_t components) {
  static constexpr VkFormat kFormats[3][4] = {
      {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32_SFLOAT, VK_FORMAT_R32G32B32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT},
      {VK_FORMAT_R32_SINT, VK_FORMAT_R32G32_SINT, VK_FORMAT_R32G32B32_SINT, VK_FORMAT_R32G32B32A32_SINT},
      {VK_FORMAT_R32_UINT, VK_FORMAT_R32G32_UINT, VK_FORMAT_R32G32B32_UINT, VK_FORMAT_R32G32B32A32_UINT}};
  return kFormats[kind == ScalarKind::Int ? 1 : kind == ScalarKind::UInt ? 2 : 0][components - 1];
}

namespace {

class ComputeProgram final : public DeviceProgram {
 public:
  ComputeProgram(std::shared_ptr<vk::VulkanDevice> device, CompileResult module);
  ~ComputeProgram() override { destroy(); }
  ComputeProgram(const ComputeProgram&) = delete;
  ComputeProgram& operator=(const ComputeProgram&) = delete;

  void setInput(std::string_view key, std::span<const float> data, uint32_t components) override {
    bind(key, data.data(), nullptr, data.size(), components);
  }
  void setInput(std::string_view key, std::span<const int32_t> data, uint32_t components) override {
    bind(key, nullptr, data.data(), data.size(), components);
  }
  void setInput(std::string_view key, std::span<const uint32_t> data, uint32_t components) override {
    bind(key, nullptr, nullptr, data.size(), components, 0, data.data());
  }
  void setInputStrided(std::string_view key, const float* data, size_t vertices, uint32_t components,
                       size_t stride) override {
    bind(key, data, nullptr, vertices * components, components, stride);
  }
  void run(uint32_t vertexCount) override;
  std::vector<float> output(std::string_view key) const override;
  std::vector<int32_t> outputInts(std::string_view key) const override;
  void outputStrided(std::string_view key, float* data, uint32_t floats, size_t stride) const override;
  uint32_t vertexCount() const override { return lastCount_; }

 private:
  void checkInterface();
  void createPipeline();
  // `stride`: bytes from one vertex's floats to the next (0: packed).
  // `uints`: unsigned data instead of floats or ints.
  void bind(std::string_view key, const float* floats, const int32_t* ints, size_t count, uint32_t components,
            size_t stride = 0, const uint32_t* uints = nullptr);
  void writeStream(Stream& s, const Varying& v, const float* floats, const int32_t* ints, size_t vertices,
                   uint32_t components, size_t stride, const uint32_t* uints);
  // Descriptor sets for `chunks` dispatches of chunkVertices_ vertices.
  void updateDescriptors(uint32_t chunks, uint32_t vertexCount);
  void destroyViews() noexcept;
  const Stream& findOutput(std::string_view key) const;
  // The last run's values of output `s`, readable by the host.
  const std::byte* outputBytes(const Stream& s) const;
  // outputStrided() of output `s`.
  void deliver(const Stream& s, float* data, uint32_t floats, size_t stride) const;
  // `vertices` rounded up to whole invocations: what the outputs hold.
  VkDeviceSize padded(VkDeviceSize vertices) const {
    const uint32_t v = module_.reflection.computeVertices;
    return (vertices + v - 1) / v * v;
  }
  // The vertices one workgroup runs.
  uint64_t groupVertices() const {
    return uint64_t(module_.reflection.computeLocalSize) * module_.reflection.computeVertices;
  }
  void destroy() noexcept;

  std::vector<Stream> inputs_;   // one per reflection.inputs entry, same order
  std::vector<Stream> outputs_;  // one per reflection.outputs entry, same order
  vk::Buffer uniformBuffer_;
  VkDeviceSize uniformSize_ = 0;
  uint32_t chunkVertices_ = 0;  // the most vertices one dispatch covers
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets_;
  bool descriptorsStale_ = true;  // a buffer was (re)created since the sets were written
  uint32_t describedCount_ = 0;   // the vertex count the sets were written for
  uint32_t lastCount_ = 0;
  bool ran_ = false;
};

ComputeProgram::ComputeProgram(std::shared_ptr<vk::VulkanDevice> device, CompileResult module)
    : DeviceProgram(std::move(device), std::move(module)) {
  checkInterface();
  uniforms_ = UniformBlock(module_.reflection);
  try {
    createPipeline();
  } catch (...) {
    destroy();
    throw;
  }
  device_->checkValidation("pipeline creation");
}

// Rejects what the compute pipeline cannot run, before Vulkan sees it.
void ComputeProgram::checkInterface() {
  const Reflection& r = module_.reflection;
  const VkPhysicalDeviceLimits& limits = device_->limits();
  if (r.stage != Stage::Vertex) throw Error("the program is a fragment program; VertexProgram runs vertex programs");
  if (r.computeLocalSize == 0)
    throw Error("the program was not compiled for batch runs: compile it with VertexOutputMode::Compute");
  if (r.computeVertices != 1 && r.computeVertices != 2 && r.computeVertices != 4)
    throw Error("reflection gives " + std::to_string(r.computeVertices) + " vertices an invocation; expected 1, 2 or 4");
  if (r.computeInt64 && !device_->int64())
    throw Error("the program stores 64-bit words (CompileOptions::computeWideStores) and Vulkan device '" +
                device_->info().name + "' lacks shaderInt64; compile it without computeWideStores");
  refuseGraphicsOnly();
  if (r.outputs.empty()) throw Error("the program has no outputs");
  if (r.computeLocalSize > limits.maxComputeWorkGroupSize[0] ||
      r.computeLocalSize > limits.maxComputeWorkGroupInvocations)
    throw Error("the program's workgroup has " + std::to_string(r.computeLocalSize) + " invocations; the device allows " +
                std::to_string(std::min(limits.maxComputeWorkGroupSize[0], limits.maxComputeWorkGroupInvocations)));
  if (r.uniformBlockSize > 0 && (r.uniformSet != 0 || r.uniformBinding != 0))
    throw Error("reflection places the uniform block at set " + std::to_string(r.uniformSet) + ", binding " +
                std::to_string(r.uniformBinding) + "; batch runs expect set 0, binding 0");
  if (r.uniformBlockSize > limits.maxUniformBufferRange)
    throw Error("the uniform block has " + std::to_string(r.uniformBlockSize) + " bytes; the device allows " +
                std::to_string(limits.maxUniformBufferRange));

  std::set<uint32_t> bindings;
  if (r.uniformBlockSize > 0) bindings.insert(0);
  uint32_t widest = 4;
  auto add = [&](const Varying& v, size_t index, std::vector<Stream>& list, const char* what) {
    if (v.type.scalar == ScalarKind::Bool && list.data() == inputs_.data())
      throw Error(std::string(what) + " " + describeVarying(v) + ": bool inputs are not allowed");
    if (v.type.matrix || v.type.components() == 0 || v.type.components() > 4)
      throw Error(std::string(what) + " " + describeVarying(v) + ": only scalar and vector varyings are supported");
    const bool input = &list == &inputs_;
    const uint32_t words = v.type.components() == 3 && !input ? 4 : v.type.components();
    if (v.computeBinding < 0 || v.computeStride != 4 * words)
      throw Error("reflection gives " + std::string(what) + " " + describeVarying(v) + " binding " +
                  std::to_string(v.computeBinding) + " and stride " + std::to_string(v.computeStride) +
                  "; expected a binding and " + std::to_string(4 * words) + " bytes a vertex");
    if (!bindings.insert(uint32_t(v.computeBinding)).second)
      throw Error("reflection gives binding " + std::to_string(v.computeBinding) + " twice");
    // An input's texels: one a vertex, or 4 words of the packed stream
    // where an invocation's vertices fill whole ones.
    const uint32_t texelWords = !input ? 0 : words * r.computeVertices % 4 == 0 ? 4 : words;
    if (v.computeTexelWords != texelWords)
      throw Error("reflection gives " + std::string(what) + " " + describeVarying(v) + " texels of " +
                  std::to_string(v.computeTexelWords) + " words; expected " + std::to_string(texelWords));
    Stream s;
    s.varying = index;
    s.binding = uint32_t(v.computeBinding);
    s.components = words;
    s.texelWords = texelWords;
    // Bools are written as 32-bit integers (0 or 1).
    s.kind = v.type.scalar == ScalarKind::Bool ? ScalarKind::UInt : storedKind(v.type.scalar);
    // A 3-vector input travels as 4 words where the device cannot read
    // 3-word texels (the fetch gives the same vec4 either way).
    if (texelWords == 3 && !(device_->bufferFeatures(wordFormat(s.kind, 3)) & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT))
      s.components = s.texelWords = 4;
    list.push_back(std::move(s));
    widest = std::max(widest, v.computeStride);
  };
  for (size_t i = 0; i < r.inputs.size(); ++i) add(r.inputs[i], i, inputs_, "varying input");
  for (size_t i = 0; i < r.outputs.size(); ++i) add(r.outputs[i], i, outputs_, "output");
  if (outputs_.size() > limits.maxPerStageDescriptorStorageBuffers)
    throw Error("the program has " + std::to_string(outputs_.size()) + " outputs; the device binds at most " +
                std::to_string(limits.maxPerStageDescriptorStorageBuffers) + " storage buffers to a compute shader");
  if (inputs_.size() > limits.maxPerStageDescriptorSampledImages)
    throw Error("the program has " + std::to_string(inputs_.size()) + " varying inputs; the device binds at most " +
                std::to_string(limits.maxPerStageDescriptorSampledImages) + " texel buffers to a compute shader");

  // One dispatch covers at most what its group count and the widest stream's
  // descriptor range allow; a longer run takes several, each with its own
  // descriptor set starting at an offset aligned for the device.
  uint64_t byGroups = uint64_t(limits.maxComputeWorkGroupCount[0]) * groupVertices();
  uint64_t byRange = std::min<uint64_t>(limits.maxStorageBufferRange / widest, limits.maxTexelBufferElements);
  uint64_t align = std::max<uint64_t>(
      {groupVertices(), limits.minStorageBufferOffsetAlignment, limits.minTexelBufferOffsetAlignment, 1});
  uint64_t chunk = std::min<uint64_t>({byGroups, byRange, std::numeric_limits<uint32_t>::max()}) / align * align;
  if (chunk == 0) throw Error("the device's compute limits leave no room for a dispatch");
  chunkVertices_ = static_cast<uint32_t>(chunk);
}

void ComputeProgram::createPipeline() {
  const Reflection& r = module_.reflection;
  const vk::Api& api = device_->api();
  VkDevice dev = device_->handle();

  std::vector<VkDescriptorSetLayoutBinding> bindings;
  if (r.uniformBlockSize > 0)
    bindings.push_back({0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  for (const Stream& s : inputs_)
    bindings.push_back({s.binding, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  for (const Stream& s : outputs_)
    bindings.push_back({s.binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  VkDescriptorSetLayoutCreateInfo setInfo{};
  setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  setInfo.bindingCount = static_cast<uint32_t>(bindings.size());
  setInfo.pBindings = bindings.data();
  vk::check(api.vkCreateDescriptorSetLayout(dev, &setInfo, nullptr, &setLayout_), "vkCreateDescriptorSetLayout");

  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, r.computeCountOffset, 4};
  VkPipelineLayoutCreateInfo layoutInfo{};
  layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &setLayout_;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  vk::check(api.vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &layout_), "vkCreatePipelineLayout");

  VkShaderModuleCreateInfo moduleInfo{};
  moduleInfo.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  moduleInfo.codeSize = module_.spirv.size() * sizeof(uint32_t);
  moduleInfo.pCode = module_.spirv.data();
  VkShaderModule shader = VK_NULL_HANDLE;
  vk::check(api.vkCreateShaderModule(dev, &moduleInfo, nullptr, &shader), "vkCreateShaderModule");
  VkComputePipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = shader;
  info.stage.pName = "main";
  info.layout = layout_;
  VkResult result = api.vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
  api.vkDestroyShaderModule(dev, shader, nullptr);  // the pipeline keeps what it needs
  vk::check(result, "vkCreateComputePipelines");

  if (r.uniformBlockSize > 0) {
    // std140 blocks are a multiple of 16 bytes; round up in case the
    // reflection reports the unpadded end.
    uniformSize_ = (VkDeviceSize(r.uniformBlockSize) + 15) / 16 * 16;
    uniformBuffer_ = vk::Buffer(*device_, uniformSize_, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::Buffer::Access::Upload);
  }
}

void ComputeProgram::destroyViews() noexcept {
  const vk::Api& api = device_->api();
  for (Stream& s : inputs_) {
    for (VkBufferView view : s.views) api.vkDestroyBufferView(device_->handle(), view, nullptr);
    s.views.clear();
  }
}

void ComputeProgram::destroy() noexcept {
  const vk::Api& api = device_->api();
  VkDevice dev = device_->handle();
  destroyViews();
  if (pool_) api.vkDestroyDescriptorPool(dev, pool_, nullptr);  // frees sets_
  if (pipeline_) api.vkDestroyPipeline(dev, pipeline_, nullptr);
  if (layout_) api.vkDestroyPipelineLayout(dev, layout_, nullptr);
  if (setLayout_) api.vkDestroyDescriptorSetLayout(dev, setLayout_, nullptr);
  pool_ = VK_NULL_HANDLE;
  pipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  setLayout_ = VK_NULL_HANDLE;
  sets_.clear();
}

void ComputeProgram::bind(std::string_view key, const float* floats, const int32_t* ints, size_t count,
                          uint32_t components, size_t stride, const uint32_t* uints) {
  device_->checkValidation("a previous call");
  const Reflection& r = module_.reflection;
  const program::InputBinding b = program::checkInputBinding(r.inputs, key, count, components);
  // Inputs whose semantics alias (TANGENT, TEXCOORD6) each have a stream;
  // binding the semantic feeds them all, as one attribute does in graphics.
  for (size_t i : b.found)
    writeStream(inputs_[i], r.inputs[i], floats, ints, b.vertices, components, stride, uints);
}

void ComputeProgram::writeStream(Stream& s, const Varying& v, const float* floats, const int32_t* ints,
                                 size_t vertices, uint32_t components, size_t stride, const uint32_t* uints) {
  const std::string what = "varying input " + describeVarying(v);
  if (components > v.type.components())
    throw Error(what + " takes 1 to " + std::to_string(v.type.components()) + " components per vertex, got " +
                std::to_string(components));
  VkDeviceSize bytes = std::max<VkDeviceSize>(padded(vertices) * s.components * 4, 16);
  if (bytes > s.buffer.size()) {  // grow only when needed; the device is idle between runs
    destroyViews();  // views of the old buffer go with it
    s.buffer = vk::Buffer(*device_, bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, vk::Buffer::Access::Upload);
    descriptorsStale_ = true;
  }
  std::byte* out = s.buffer.data();
  if (stride == 0) stride = size_t(components) * 4;
  const auto* in = reinterpret_cast<const std::byte*>(floats);
  // The common case, packed float data filling every stored component: one copy.
  if (s.kind == ScalarKind::Float && floats && components == s.components && stride == components * 4) {
    std::memcpy(out, floats, vertices * components * 4);
  } else if (s.kind == ScalarKind::Float && floats) {
    // Missing components read as Vulkan and OpenGL fill them: (0, 0, 0, 1).
    static constexpr float kDefaults[4] = {0, 0, 0, 1};
    float row[4];
    for (size_t vert = 0; vert < vertices; ++vert) {
      std::memcpy(row, in + vert * stride, components * 4);
      for (uint32_t k = components; k < s.components; ++k) row[k] = kDefaults[k];
      std::memcpy(out + vert * s.components * 4, row, s.components * 4);
    }
  } else {
    static constexpr double kDefaults[4] = {0, 0, 0, 1};
    for (size_t vert = 0; vert < vertices; ++vert) {
      for (uint32_t k = 0; k < s.components; ++k) {
        float read = 0;
        if (floats && k < components) std::memcpy(&read, in + vert * stride + k * 4, 4);
        double value = k >= components ? kDefaults[k]
                       : floats        ? double(read)
                       : uints         ? double(uints[vert * components + k])
                                       : double(ints[vert * components + k]);
        const uint32_t bits = program::inputWord(value, s.kind, floats, what, vert, v.type);
        std::memcpy(out + (vert * s.components + k) * 4, &bits, 4);
      }
    }
  }
  // The last invocation's padding vertices: zeros, not what a larger bind left.
  std::memset(out + vertices * s.components * 4, 0, (padded(vertices) - vertices) * s.components * 4);
  s.vertices = static_cast<uint32_t>(vertices);
  s.bound = true;
}

void ComputeProgram::updateDescriptors(uint32_t chunks, uint32_t vertexCount) {
  const vk::Api& api = device_->api();
  VkDevice dev = device_->handle();
  if (chunks > sets_.size()) {
    if (pool_) api.vkDestroyDescriptorPool(dev, pool_, nullptr);
    pool_ = VK_NULL_HANDLE;
    sets_.clear();
    std::vector<VkDescriptorPoolSize> sizes;
    if (!inputs_.empty()) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, uint32_t(inputs_.size()) * chunks});
    sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, uint32_t(outputs_.size()) * chunks});
    if (uniformBuffer_) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, chunks});
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = chunks;
    poolInfo.poolSizeCount = static_cast<uint32_t>(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    vk::check(api.vkCreateDescriptorPool(dev, &poolInfo, nullptr, &pool_), "vkCreateDescriptorPool");
    std::vector<VkDescriptorSetLayout> layouts(chunks, setLayout_);
    sets_.resize(chunks);
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = pool_;
    alloc.descriptorSetCount = chunks;
    alloc.pSetLayouts = layouts.data();
    vk::check(api.vkAllocateDescriptorSets(dev, &alloc, sets_.data()), "vkAllocateDescriptorSets");
  }
  // Input views for each dispatch's range (the sets no longer use the old
  // ones: runs wait for the device).
  destroyViews();
  for (Stream& s : inputs_) {
    for (uint32_t c = 0; c < chunks; ++c) {
      const VkDeviceSize first = VkDeviceSize(c) * chunkVertices_;
      const VkDeviceSize count = std::min<VkDeviceSize>(chunkVertices_, vertexCount - first);
      VkBufferViewCreateInfo info{};
      info.sType = VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO;
      info.buffer = s.buffer.handle();
      info.format = wordFormat(s.kind, s.texelWords);
      info.offset = first * s.components * 4;
      info.range = padded(count) * s.components * 4;
      VkBufferView view = VK_NULL_HANDLE;
      vk::check(api.vkCreateBufferView(dev, &info, nullptr, &view), "vkCreateBufferView");
      s.views.push_back(view);
    }
  }
  std::vector<VkDescriptorBufferInfo> infos;
  infos.reserve(size_t(chunks) * (inputs_.size() + outputs_.size() + 1));
  std::vector<VkWriteDescriptorSet> writes;
  for (uint32_t c = 0; c < chunks; ++c) {
    const VkDeviceSize first = VkDeviceSize(c) * chunkVertices_;
    const VkDeviceSize count = std::min<VkDeviceSize>(chunkVertices_, vertexCount - first);
    auto add = [&](uint32_t binding, VkDescriptorType type, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) {
      infos.push_back({buffer, offset, range});
      VkWriteDescriptorSet w{};
      w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
      w.dstSet = sets_[c];
      w.dstBinding = binding;
      w.descriptorCount = 1;
      w.descriptorType = type;
      w.pBufferInfo = &infos.back();
      writes.push_back(w);
    };
    if (uniformBuffer_) add(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniformBuffer_.handle(), 0, uniformSize_);
    for (const Stream& s : inputs_) {
      VkWriteDescriptorSet w{};
      w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
      w.dstSet = sets_[c];
      w.dstBinding = s.binding;
      w.descriptorCount = 1;
      w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
      w.pTexelBufferView = &s.views[c];
      writes.push_back(w);
    }
    for (const Stream& s : outputs_)
      add(s.binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, s.buffer.handle(), first * s.components * 4,
          padded(count) * s.components * 4);
  }
  api.vkUpdateDescriptorSets(dev, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
  descriptorsStale_ = false;
  describedCount_ = vertexCount;
}

void ComputeProgram::run(uint32_t vertexCount) {
  device_->checkValidation("a previous call");
  const Reflection& r = module_.reflection;
  for (const Stream& s : inputs_) {
    const Varying& v = r.inputs[s.varying];
    if (!s.bound) throw Error("varying input " + describeVarying(v) + " is not bound; set it with setInput()");
    if (s.vertices < vertexCount)
      throw Error("varying input " + describeVarying(v) + " has " + std::to_string(s.vertices) +
                  " vertices; the run needs " + std::to_string(vertexCount));
  }
  ran_ = true;
  lastCount_ = 0;
  if (vertexCount == 0) return;

  for (Stream& s : outputs_) {
    VkDeviceSize bytes = padded(vertexCount) * s.components * 4;
    if (bytes > s.buffer.size()) {
      s.buffer = vk::Buffer(*device_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            vk::Buffer::Access::Upload);
      descriptorsStale_ = true;
    }
  }
  uploadUniforms(uniformBuffer_);
  const uint32_t chunks = (vertexCount - 1) / chunkVertices_ + 1;
  if (descriptorsStale_ || vertexCount != describedCount_) updateDescriptors(chunks, vertexCount);

  device_->submitAndWait([&](VkCommandBuffer cmd) {
    const vk::Api& api = device_->api();
    api.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    for (uint32_t c = 0; c < chunks; ++c) {
      const uint32_t count = std::min(chunkVertices_, vertexCount - c * chunkVertices_);
      api.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &sets_[c], 0, nullptr);
      api.vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, r.computeCountOffset, 4, &count);
      api.vkCmdDispatch(cmd, uint32_t((count + groupVertices() - 1) / groupVertices()), 1, 1);
    }
    // The outputs must be visible to the host before readback.
    VkMemoryBarrier barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    api.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                             nullptr, 0, nullptr);
  });
  for (Stream& s : outputs_) s.host.stale();
  lastCount_ = vertexCount;
  device_->checkValidation("the run");
}

const std::byte* ComputeProgram::outputBytes(const Stream& s) const {
  return s.host.read(*device_, s.buffer, VkDeviceSize(lastCount_) * s.components * 4);
}

const Stream& ComputeProgram::findOutput(std::string_view key) const {
  const Reflection& r = module_.reflection;
  if (!ran_) throw Error("no outputs yet: call run() before reading output '" + std::string(key) + "'");
  std::vector<size_t> found = findVaryings(r.outputs, key);
  if (found.empty())
    throw Error("unknown output '" + std::string(key) + "'; the outputs are " + describeVaryings(r.outputs));
  return outputs_[found[0]];
}

void ComputeProgram::deliver(const Stream& s, float* data, uint32_t floats, size_t stride) const {
  deliverOutput(data, stride, lastCount_ ? outputBytes(s) : nullptr, size_t(s.components) * 4, lastCount_, floats,
                module_.reflection.outputs[s.varying]);
}

std::vector<float> ComputeProgram::output(std::string_view key) const {
  const Stream& s = findOutput(key);
  const uint32_t comps = module_.reflection.outputs[s.varying].type.components();
  std::vector<float> values(size_t(lastCount_) * comps);
  deliver(s, values.data(), comps, 0);
  return values;
}

void ComputeProgram::outputStrided(std::string_view key, float* data, uint32_t floats, size_t stride) const {
  deliver(findOutput(key), data, floats, stride);
}

std::vector<int32_t> ComputeProgram::outputInts(std::string_view key) const {
  const Stream& s = findOutput(key);
  const Varying& v = module_.reflection.outputs[s.varying];
  if (!isIntegerKind(v.type.scalar)) throw Error("output " + describeVarying(v) + " holds floats; read it with output()");
  const uint32_t comps = v.type.components();
  std::vector<int32_t> values(size_t(lastCount_) * comps);
  if (lastCount_ == 0) return values;
  gatherWords(values.data(), size_t(comps) * 4, outputBytes(s), size_t(s.components) * 4, lastCount_, comps);
  return values;
}

// RunMode::Auto: both forms, the one that fits each run.
class AutoProgram final : public VertexProgram {
 public:
  AutoProgram(std::shared_ptr<VertexProgram> graphics, std::shared_ptr<VertexProgram> compute, uint32_t threshold)
      : graphics_(std::move(graphics)), compute_(std::move(compute)), threshold_(threshold) {}

  const Reflection& reflection() const override { return graphics_->reflection(); }
  void setUniform(std::string_view path, std::span<const float> values) override {
    graphics_->setUniform(path, values);
    compute_->setUniform(path, values);
  }
  void setUniform(std::string_view path, std::span<const int32_t> values) override {
    graphics_->setUniform(path, values);
    compute_->setUniform(path, values);
  }
  void setUniform(std::string_view path, std::span<const uint32_t> values) override {
    graphics_->setUniform(path, values);
    compute_->setUniform(path, values);
  }
  void setInput(std::string_view key, std::span<const float> data, uint32_t components) override {
    graphics_->setInput(key, data, components);
    compute_->setInput(key, data, components);
  }
  void setInput(std::string_view key, std::span<const int32_t> data, uint32_t components) override {
    graphics_->setInput(key, data, components);
    compute_->setInput(key, data, components);
  }
  void setInput(std::string_view key, std::span<const uint32_t> data, uint32_t components) override {
    graphics_->setInput(key, data, components);
    compute_->setInput(key, data, components);
  }
  void setInputStrided(std::string_view key, const float* data, size_t vertices, uint32_t components,
                       size_t stride) override {
    graphics_->setInputStrided(key, data, vertices, components, stride);
    compute_->setInputStrided(key, data, vertices, components, stride);
  }
  void run(uint32_t vertexCount) override {
    VertexProgram& chosen = vertexCount >= threshold_ ? *compute_ : *graphics_;
    last_ = nullptr;
    chosen.run(vertexCount);
    last_ = &chosen;
  }
  std::vector<float> output(std::string_view key) const override { return last().output(key); }
  std::vector<int32_t> outputInts(std::string_view key) const override { return last().outputInts(key); }
  void outputStrided(std::string_view key, float* data, uint32_t floats, size_t stride) const override {
    last().outputStrided(key, data, floats, stride);
  }
  uint32_t vertexCount() const override { return last_ ? last_->vertexCount() : 0; }
  std::shared_ptr<Device> device() const override { return graphics_->device(); }

 private:
  // Before any run the graphics program answers, with its "no outputs yet".
  const VertexProgram& last() const { return last_ ? *last_ : *graphics_; }

  std::shared_ptr<VertexProgram> graphics_, compute_;
  uint32_t threshold_;
  VertexProgram* last_ = nullptr;
};

// Graphics and Compute programs from a compile function of the options;
// Auto compiles both.
template <typename Compile>
std::shared_ptr<VertexProgram> create(std::shared_ptr<Device> device, const CompileOptions& options,
                                      const RunOptions& run, Compile compile, auto graphics) {
  if (run.mode == RunMode::Graphics) return graphics();
  auto computed = VertexProgram::fromCompiledCompute(device, compile(computeOptions(options, vulkanDevice(device))));
  if (run.mode == RunMode::Compute) return computed;
  return makeAutoProgram(graphics(), std::move(computed), run.computeThreshold);
}

}  // namespace

CompileOptions computeOptions(const CompileOptions& options, const std::shared_ptr<vk::VulkanDevice>& device) {
  CompileOptions o = options;
  o.vertexMode = VertexOutputMode::Compute;
  o.stage = Stage::Vertex;
  const bool cpu = device->info().type == "cpu";
  if (o.computeVertices == 0 && cpu) {
    // llvmpipe stores each lane's words one at a time and reads the
    // uniforms again for each group of lanes: four vertices a lane and
    // 64-bit words take C6E3v from 216 to 122 instructions a vertex, though
    // the 64-bit words are not faster on every processor (cpuWideStores).
    o.computeVertices = 4;
    o.computeWideStores = cpuWideStores(device);
  }
  if (o.computeLocalSize == 0 && cpu) o.computeLocalSize = cpuLocalSize(*device);
  return o;
}

// Each workgroup is one task of lavapipe's thread pool, which its threads
// take in turn: with 256 invocations (1,024 vertices) instead of 64,
// C6E4v over 1M vertices on 2 cores runs 3% to 5% faster in quiet rounds
// and C6E3v the same within the noise, for 2% fewer instructions a vertex
// (docs/performance.md). Never more than the device allows.
uint32_t cpuLocalSize(const vk::VulkanDevice& device) {
  return std::min({256u, device.limits().maxComputeWorkGroupSize[0], device.limits().maxComputeWorkGroupInvocations});
}

std::shared_ptr<vk::VulkanDevice> vulkanDevice(const std::shared_ptr<Device>& device) {
  if (!device) throw Error("no device: create one with cgvk::Device::create()");
  auto vulkan = std::dynamic_pointer_cast<vk::VulkanDevice>(device);
  if (!vulkan) throw Error("the device was not made by cgvk::Device::create()");
  return vulkan;
}

[[noreturn]] void throwCompileError(CompileResult& result) {
  std::string text = renderDiagnostics(result.diagnostics, DiagnosticFormat::Cgc);
  if (text.empty()) text = "the compiler returned no code and no diagnostics\n";
  throw CompileError("compile failed:\n" + text, std::move(result.diagnostics));
}


std::shared_ptr<VertexProgram> makeComputeProgram(std::shared_ptr<vk::VulkanDevice> device, CompileResult module) {
  return std::make_shared<ComputeProgram>(std::move(device), std::move(module));
}

std::shared_ptr<VertexProgram> makeAutoProgram(std::shared_ptr<VertexProgram> graphics,
                                               std::shared_ptr<VertexProgram> compute, uint32_t threshold) {
  return std::make_shared<AutoProgram>(std::move(graphics), std::move(compute), threshold);
}

}  // namespace cgvk::program

namespace cgvk {

std::shared_ptr<VertexProgram> VertexProgram::fromCompiledCompute(std::shared_ptr<Device> device,
                                                                  CompileResult computeModule) {
  auto vulkan = program::vulkanDevice(device);
  if (!computeModule.ok()) program::throwCompileError(computeModule);
  return program::makeComputeProgram(std::move(vulkan), std::move(computeModule));
}

std::shared_ptr<VertexProgram> VertexProgram::fromSource(std::shared_ptr<Device> device, std::string_view source,
                                                         std::string_view fileName, const CompileOptions& options,
                                                         const RunOptions& run) {
  return program::create(
      device, options, run, [&](const CompileOptions& o) { return compile(source, fileName, o); },
      [&] { return fromSource(device, source, fileName, options); });
}

std::shared_ptr<VertexProgram> VertexProgram::fromFile(std::shared_ptr<Device> device, const std::string& path,
                                                       const CompileOptions& options, const RunOptions& run) {
  return program::create(
      device, options, run, [&](const CompileOptions& o) { return compileFile(path, o); },
      [&] { return fromFile(device, path, options); });
}

}  // namespace cgvk
