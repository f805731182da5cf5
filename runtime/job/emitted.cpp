// What a geometry program emits, captured; see emitted.h.
//
// One graphics pipeline of the vertex and geometry stages with rasterizer
// discard on, drawn inside a render pass instance without attachments: the
// vertex program's uniforms at descriptor set 0, the geometry program's
// moved to set 1, the geometry module's outputs decorated for capture
// (program::addCapture), the vertex outputs it does not read private (as
// rendering links them), and the count of captured bytes written by
// vkCmdEndTransformFeedbackEXT into a counter buffer.
#include "job/emitted.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>

#include "program/compute_program.h"
#include "program/spirv_scan.h"
#include "program/uniform_block.h"
#include "program/varyings.h"
#include "render/spirv_patch.h"
#include "vulkan/buffer.h"
#include "vulkan/device.h"
#include "vulkan/pipeline.h"

namespace cgvk::run {
namespace {

using program::describeVarying;

// The geometry program's descriptor set: its uniform block's.
constexpr uint32_t kGeometrySet = 1;

struct TopologyEntry {
  InputPrimitive reads;
  Primitive drawn;
  VkPrimitiveTopology topology;
  const char* name;  // Primitive's, for messages
};
constexpr TopologyEntry kTopologies[] = {
    {InputPrimitive::Point, Primitive::Points, VK_PRIMITIVE_TOPOLOGY_POINT_LIST, "points"},
    {InputPrimitive::Line, Primitive::Lines, VK_PRIMITIVE_TOPOLOGY_LINE_LIST, "lines"},
    {InputPrimitive::LineAdj, Primitive::LinesAdjacency, VK_PRIMITIVE_TOPOLOGY_LINE_LIST_WITH_ADJACENCY,
     "lines_adjacency"},
    {InputPrimitive::Triangle, Primitive::Triangles, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, "triangles"},
    {InputPrimitive::TriangleAdj, Primitive::TrianglesAdjacency, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY,
     "triangles_adjacency"}};

// Each emitted primitive's vertices in the capture, and its name in the document.
uint32_t verticesOf(OutputPrimitive p) { return p == OutputPrimitive::Triangle ? 3 : p == OutputPrimitive::Line ? 2 : 1; }
const char* nameOf(OutputPrimitive p) {
  return p == OutputPrimitive::Triangle ? "triangles" : p == OutputPrimitive::Line ? "lines" : "points";
}

// What the capture refuses in either program.
void refuse(const Reflection& r, const char* which) {
  const std::string what = std::string("the ") + which + " program";
  if (!r.samplers.empty())
    throw Error(what + " uses sampler '" + r.samplers[0].path +
                "'; printing what a geometry program emits takes no textures: draw it to a picture "
                "(--fragment, --png)");
  if (!r.buffers.empty())
    throw Error(what + " reads buffer '" + r.buffers[0].name +
                "'; printing what a geometry program emits takes no Cg buffers: draw it to a picture");
}

// A Vulkan object destroyed with its device's function.
template <typename T>
struct Owned {
  T handle = VK_NULL_HANDLE;
  std::function<void(T)> destroy;
  ~Owned() {
    if (handle) destroy(handle);
  }
};

class Capture {
 public:
  Capture(const std::shared_ptr<Device>& device, CompileResult vertex, CompileResult geometry)
      : device_(program::vulkanDevice(device)), vertex_(std::move(vertex)), geometry_(std::move(geometry)) {
    const Reflection& v = vertex_.reflection;
    const Reflection& g = geometry_.reflection;
    if (v.stage != Stage::Vertex) throw Error("the first program must be a vertex program");
    if (g.stage != Stage::Geometry) throw Error("the --geometry program must be a geometry program");
    if (!device_->geometryShader())
      throw Error("the device lacks the geometryShader feature, which running a geometry program needs");
    refuse(v, "vertex");
    refuse(g, "geometry");
    // Every geometry input reads a vertex output at its location.
    for (const Varying& in : g.inputs) {
      if (!in.builtin.empty() || in.location < 0) continue;
      bool fed = false;
      for (const Varying& out : v.outputs) fed = fed || (out.builtin.empty() && out.location == in.location);
      if (!fed)
        throw Error("geometry input " + describeVarying(in) + " has no vertex output with semantic " + in.semantic +
                    " to read");
    }
    if (g.outputPrimitive == OutputPrimitive::Point &&
        std::none_of(g.outputs.begin(), g.outputs.end(), [](const Varying& o) { return o.builtin == "PointSize"; }))
      throw Error("a geometry program that emits points must emit PSIZE (Vulkan has no default point size)");
    geometry_.spirv =
        program::addCapture(render::moveDescriptorSet(geometry_.spirv, g.uniformSet, kGeometrySet), geometry_.reflection);
    // The vertex outputs the geometry module does not read become private
    // variables, as rendering links them (else the validation layer warns).
    std::set<uint32_t> read;
    for (const auto& entry : render::interfaceComponents(geometry_.spirv, spv::StorageClassInput)) read.insert(entry.first);
    vertex_.spirv = render::privatizeOutputs(vertex_.spirv, read);
    vertexUniforms_ = program::UniformBlock(v);
    geometryUniforms_ = program::UniformBlock(g);
  }

  // Sets a job's uniform in whichever programs declare it.
  void setUniform(const UniformValue& u) {
    const std::string leaf = u.path.substr(0, u.path.find('['));
    const std::pair<const Reflection*, program::UniformBlock*> programs[] = {
        {&vertex_.reflection, &vertexUniforms_}, {&geometry_.reflection, &geometryUniforms_}};
    bool found = false;
    for (const auto& entry : programs) {
      const std::vector<UniformMember>& members = entry.first->uniforms;
      if (std::none_of(members.begin(), members.end(), [&](const UniformMember& m) { return m.path == leaf; }))
        continue;
      found = true;
      if (u.unsignedInts) entry.second->set(u.path, asUnsigned(u.ints));
      else if (u.integers) entry.second->set(u.path, std::span<const int32_t>(u.ints));
      else entry.second->set(u.path, std::span<const float>(u.floats));
    }
    if (!found) throw Error("neither program has uniform '" + u.path + "'");
  }

  // Runs the draw; returns the document.
  std::string run(const Job& job, Primitive primitive, const std::vector<uint32_t>& indices);

 private:
  struct Attribute {
    uint32_t location, components;
    ScalarKind kind;
    vk::Buffer buffer;
  };
  std::vector<Attribute> attributes(const Job& job, const std::vector<uint32_t>& order, uint32_t count) const;
  VkShaderModule module(const std::vector<uint32_t>& words) const;

  std::shared_ptr<vk::VulkanDevice> device_;
  CompileResult vertex_, geometry_;
  program::UniformBlock vertexUniforms_, geometryUniforms_;
};

// One vertex buffer per vertex input, its vertices in draw order
// (`order`, or 0..count-1 when empty): an indexed job's vertices are
// gathered on the host, which gives the programs the same vertices.
std::vector<Capture::Attribute> Capture::attributes(const Job& job, const std::vector<uint32_t>& order,
                                                    uint32_t count) const {
  static constexpr double kDefaults[4] = {0, 0, 0, 1};
  std::vector<Attribute> out;
  const Reflection& r = vertex_.reflection;
  for (size_t i = 0; i < r.inputs.size(); ++i) {
    const Varying& v = r.inputs[i];
    if (!v.builtin.empty() || v.location < 0) continue;
    if (v.type.matrix)
      throw Error("varying input " + describeVarying(v) + ": printing what a geometry program emits takes no matrix "
                  "inputs");
    const InputValue* given = nullptr;
    for (const InputValue& in : job.inputs) given = in.varying == i ? &in : given;
    if (!given) throw Error("varying input " + describeVarying(v) + " is not in the job's inputs");
    const ScalarKind kind = program::isIntegerKind(v.type.scalar) ? v.type.scalar : ScalarKind::Float;
    const uint32_t width = v.type.components();
    Attribute a{uint32_t(v.location), width, kind,
                vk::Buffer(*device_, VkDeviceSize(count) * width * 4, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                           vk::Buffer::Access::Upload)};
    const std::string what = "varying input " + describeVarying(v);
    const size_t given_vertices = (given->integers ? given->ints.size() : given->floats.size()) / given->components;
    for (uint32_t k = 0; k < count; ++k) {
      const size_t vert = order.empty() ? k : order[k];
      if (vert >= given_vertices)
        throw Error("index " + std::to_string(vert) + " is past the " + std::to_string(given_vertices) +
                    " vertices of " + what);
      for (uint32_t c = 0; c < width; ++c) {
        double value = kDefaults[c];
        if (c < given->components) {
          const size_t at = vert * given->components + c;
          value = !given->integers ? double(given->floats[at])
                  : given->unsignedInts ? double(uint32_t(given->ints[at]))
                                        : double(given->ints[at]);
        }
        const uint32_t bits = program::inputWord(value, kind, !given->integers, what, vert, v.type);
        std::memcpy(a.buffer.data() + (size_t(k) * width + c) * 4, &bits, 4);
      }
    }
    out.push_back(std::move(a));
  }
  return out;
}

VkShaderModule Capture::module(const std::vector<uint32_t>& words) const {
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = words.size() * sizeof(uint32_t);
  info.pCode = words.data();
  VkShaderModule m = VK_NULL_HANDLE;
  vk::check(device_->api().vkCreateShaderModule(device_->handle(), &info, nullptr, &m), "vkCreateShaderModule");
  return m;
}

std::string Capture::run(const Job& job, Primitive primitive, const std::vector<uint32_t>& indices) {
  const vk::Api& api = device_->api();
  VkDevice dev = device_->handle();
  const Reflection& v = vertex_.reflection;
  const Reflection& g = geometry_.reflection;
  const TopologyEntry* topology = nullptr;
  for (const TopologyEntry& t : kTopologies) topology = t.reads == g.inputPrimitive ? &t : topology;
  if (topology->drawn != primitive) {
    const char* named = "?";
    for (const TopologyEntry& t : kTopologies) named = t.drawn == primitive ? t.name : named;
    throw Error(std::string("the geometry program reads ") + primitiveName(g.inputPrimitive) +
                " primitives, so the job's primitive is \"" + topology->name + "\", not \"" + named + "\"");
  }
  for (const UniformValue& u : job.uniforms) setUniform(u);
  const uint32_t count = indices.empty() ? job.vertexCount : uint32_t(indices.size());
  const uint32_t per = primitiveVertices(g.inputPrimitive);
  const uint64_t primitivesIn = count / per;

  // Room for every vertex each invocation may emit, as the primitives of
  // its strips: at most one primitive a vertex.
  const VkDeviceSize stride = g.captureStride;
  const VkDeviceSize captureBytes =
      std::max<VkDeviceSize>(stride, primitivesIn * g.invocations * g.maxVertices * verticesOf(g.outputPrimitive) * stride);
  if (captureBytes > device_->captureLimits().maxTransformFeedbackBufferSize)
    throw Error(std::to_string(primitivesIn) + " primitives may emit " + std::to_string(captureBytes) +
                " bytes; the device captures " +
                std::to_string(device_->captureLimits().maxTransformFeedbackBufferSize) + " a draw");
  vk::Buffer capture(*device_, captureBytes,
                     VK_BUFFER_USAGE_TRANSFORM_FEEDBACK_BUFFER_BIT_EXT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     vk::Buffer::Access::Readback);
  vk::Buffer counter(*device_, 16, VK_BUFFER_USAGE_TRANSFORM_FEEDBACK_COUNTER_BUFFER_BIT_EXT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     vk::Buffer::Access::Readback);
  std::memset(counter.data(), 0, 16);
  std::vector<Attribute> attrs = attributes(job, indices, count);

  // Uniform blocks: the vertex program's at its set, the geometry program's at kGeometrySet.
  struct Block {
    const Reflection* r;
    uint32_t set;
    VkShaderStageFlags stage;
    const program::UniformBlock* values;
    vk::Buffer buffer;
  };
  std::vector<Block> blocks;
  if (v.uniformBlockSize) blocks.push_back({&v, v.uniformSet, VK_SHADER_STAGE_VERTEX_BIT, &vertexUniforms_, {}});
  if (g.uniformBlockSize) blocks.push_back({&g, kGeometrySet, VK_SHADER_STAGE_GEOMETRY_BIT, &geometryUniforms_, {}});
  uint32_t sets = kGeometrySet + 1;
  for (const Block& b : blocks) sets = std::max(sets, b.set + 1);

  auto destroyLayout = [&](VkDescriptorSetLayout l) { api.vkDestroyDescriptorSetLayout(dev, l, nullptr); };
  std::vector<Owned<VkDescriptorSetLayout>> layouts(sets);
  std::vector<VkDescriptorSetLayout> layoutHandles;
  for (uint32_t s = 0; s < sets; ++s) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (const Block& b : blocks)
      if (b.set == s) bindings.push_back({b.r->uniformBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, b.stage, nullptr});
    VkDescriptorSetLayoutCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    info.bindingCount = uint32_t(bindings.size());
    info.pBindings = bindings.data();
    layouts[s].destroy = destroyLayout;
    vk::check(api.vkCreateDescriptorSetLayout(dev, &info, nullptr, &layouts[s].handle), "vkCreateDescriptorSetLayout");
    layoutHandles.push_back(layouts[s].handle);
  }
  Owned<VkPipelineLayout> layout{VK_NULL_HANDLE, [&](VkPipelineLayout l) { api.vkDestroyPipelineLayout(dev, l, nullptr); }};
  VkPipelineLayoutCreateInfo layoutInfo{};
  layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  layoutInfo.setLayoutCount = sets;
  layoutInfo.pSetLayouts = layoutHandles.data();
  vk::check(api.vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &layout.handle), "vkCreatePipelineLayout");

  Owned<VkDescriptorPool> pool{VK_NULL_HANDLE, [&](VkDescriptorPool p) { api.vkDestroyDescriptorPool(dev, p, nullptr); }};
  std::vector<VkDescriptorSet> descriptorSets(blocks.size());
  if (!blocks.empty()) {
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uint32_t(blocks.size())};
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = uint32_t(blocks.size());
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    vk::check(api.vkCreateDescriptorPool(dev, &poolInfo, nullptr, &pool.handle), "vkCreateDescriptorPool");
    for (size_t i = 0; i < blocks.size(); ++i) {
      Block& b = blocks[i];
      const VkDeviceSize bytes = (VkDeviceSize(b.r->uniformBlockSize) + 15) / 16 * 16;
      b.buffer = vk::Buffer(*device_, bytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::Buffer::Access::Upload);
      std::memset(b.buffer.data(), 0, bytes);
      std::memcpy(b.buffer.data(), b.values->bytes().data(), std::min<size_t>(bytes, b.values->bytes().size()));
      VkDescriptorSetAllocateInfo alloc{};
      alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
      alloc.descriptorPool = pool.handle;
      alloc.descriptorSetCount = 1;
      alloc.pSetLayouts = &layoutHandles[b.set];
      vk::check(api.vkAllocateDescriptorSets(dev, &alloc, &descriptorSets[i]), "vkAllocateDescriptorSets");
      VkDescriptorBufferInfo bufferInfo{b.buffer.handle(), 0, bytes};
      VkWriteDescriptorSet write{};
      write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
      write.dstSet = descriptorSets[i];
      write.dstBinding = b.r->uniformBinding;
      write.descriptorCount = 1;
      write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
      write.pBufferInfo = &bufferInfo;
      api.vkUpdateDescriptorSets(dev, 1, &write, 0, nullptr);
    }
  }

  auto destroyModule = [&](VkShaderModule m) { api.vkDestroyShaderModule(dev, m, nullptr); };
  Owned<VkShaderModule> vertexModule{module(vertex_.spirv), destroyModule};
  Owned<VkShaderModule> geometryModule{module(geometry_.spirv), destroyModule};
  const std::string vertexEntry = render::entryPointName(vertex_.spirv),
                    geometryEntry = render::entryPointName(geometry_.spirv);
  VkPipelineShaderStageCreateInfo stages[2] = {};
  for (auto& s : stages) s.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vertexModule.handle;
  stages[0].pName = vertexEntry.c_str();
  stages[1].stage = VK_SHADER_STAGE_GEOMETRY_BIT;
  stages[1].module = geometryModule.handle;
  stages[1].pName = geometryEntry.c_str();

  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  for (uint32_t i = 0; i < attrs.size(); ++i) {
    bindings.push_back({i, attrs[i].components * 4, VK_VERTEX_INPUT_RATE_VERTEX});
    attributes.push_back({attrs[i].location, i, program::wordFormat(attrs[i].kind, attrs[i].components), 0});
  }
  VkPipelineVertexInputStateCreateInfo vertexInput{};
  vertexInput.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  vertexInput.vertexBindingDescriptionCount = uint32_t(bindings.size());
  vertexInput.pVertexBindingDescriptions = bindings.data();
  vertexInput.vertexAttributeDescriptionCount = uint32_t(attributes.size());
  vertexInput.pVertexAttributeDescriptions = attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{};
  assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  assembly.topology = topology->topology;
  VkPipelineRasterizationStateCreateInfo raster = vk::discardedRasterization();
  VkPipelineRenderingCreateInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO;
  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.pNext = &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pRasterizationState = &raster;
  info.layout = layout.handle;
  Owned<VkPipeline> pipeline{VK_NULL_HANDLE, [&](VkPipeline p) { api.vkDestroyPipeline(dev, p, nullptr); }};
  vk::check(api.vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline.handle),
            "vkCreateGraphicsPipelines");
  device_->checkValidation("pipeline creation");

  if (count > 0)
    device_->submitAndWait([&](VkCommandBuffer cmd) {
      api.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle);
      for (size_t i = 0; i < blocks.size(); ++i)
        api.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout.handle, blocks[i].set, 1,
                                    &descriptorSets[i], 0, nullptr);
      std::vector<VkBuffer> buffers;
      for (const Attribute& a : attrs) buffers.push_back(a.buffer.handle());
      const std::vector<VkDeviceSize> offsets(buffers.size(), 0);
      if (!buffers.empty()) api.vkCmdBindVertexBuffers(cmd, 0, uint32_t(buffers.size()), buffers.data(), offsets.data());
      VkRenderingInfo renderingInfo{};
      renderingInfo.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
      renderingInfo.renderArea = {{0, 0}, {1, 1}};
      renderingInfo.layerCount = 1;
      api.vkCmdBeginRendering(cmd, &renderingInfo);
      const VkBuffer captureHandle = capture.handle(), counterHandle = counter.handle();
      const VkDeviceSize zero = 0;
      api.vkCmdBindTransformFeedbackBuffersEXT(cmd, 0, 1, &captureHandle, &zero, &captureBytes);
      api.vkCmdBeginTransformFeedbackEXT(cmd, 0, 0, nullptr, nullptr);
      api.vkCmdDraw(cmd, count, 1, 0, 0);
      api.vkCmdEndTransformFeedbackEXT(cmd, 0, 1, &counterHandle, &zero);
      api.vkCmdEndRendering(cmd);
      VkMemoryBarrier barrier{};
      barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
      barrier.srcAccessMask = VK_ACCESS_TRANSFORM_FEEDBACK_WRITE_BIT_EXT | VK_ACCESS_TRANSFORM_FEEDBACK_COUNTER_WRITE_BIT_EXT;
      barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;
      api.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFORM_FEEDBACK_BIT_EXT,
                               VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &barrier, 0, nullptr,
                               0, nullptr);
    });
  device_->checkValidation("the run");

  vk::HostView counterView, captureView;
  uint32_t written = 0;
  std::memcpy(&written, counterView.read(*device_, counter, 4), 4);
  const uint32_t vertices = uint32_t(std::min<VkDeviceSize>(written, captureBytes) / stride);
  const std::byte* bytes = vertices ? captureView.read(*device_, capture, VkDeviceSize(vertices) * stride) : nullptr;
  OutputReader read{
      [&](const Varying& out) {
        std::vector<float> values(size_t(vertices) * out.type.components());
        program::deliverOutput(values.data(), 0, bytes ? bytes + out.captureOffset : nullptr, stride, vertices,
                               out.type.components(), out);
        return values;
      },
      [&](const Varying& out) {
        std::vector<int32_t> values(size_t(vertices) * out.type.components());
        if (vertices)
          program::gatherWords(values.data(), size_t(out.type.components()) * 4, bytes + out.captureOffset, stride,
                               vertices, out.type.components());
        return values;
      }};
  const uint32_t each = verticesOf(g.outputPrimitive);
  const std::string members = "  \"primitive\": " + nlohmann::json(nameOf(g.outputPrimitive)).dump() +
                              ",\n  \"primitives\": " + std::to_string(vertices / each) + ",\n";
  return renderOutputs(device_->info().name, g.outputs, vertices, read, members);
}

}  // namespace

std::string runEmitted(const std::shared_ptr<Device>& device, CompileResult vertex, CompileResult geometry,
                       const Job& job, Primitive primitive, const std::vector<uint32_t>& indices) {
  Capture capture(device, std::move(vertex), std::move(geometry));
  return capture.run(job, primitive, indices);
}

}  // namespace cgvk::run
