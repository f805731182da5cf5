// Cg/cgVK.h: devices, vertex data, runs and outputs, over the C++ runtime
// (cgvk::Device, cgvk::VertexProgram).
//
// A context makes its device when first needed; a program makes its
// VertexProgram at its first run and keeps it, so pipelines and buffers are
// built once and a later run uploads only the uniforms that changed and the
// bound vertex data (read again at every run, like cgGL's client arrays).
#include <cstring>
#include <new>

#include "Cg/cgVK.h"
#include "capi/state.h"

namespace cgvk::capi {
namespace {

// Runs `body`, turning the runtime's exceptions into Cg errors.
template <typename F>
bool guarded(Context* ctx, F body) {
  try {
    body();
    return true;
  } catch (const std::bad_alloc&) {
    setError(CG_MEMORY_ALLOC_ERROR, "out of memory", ctx);
  } catch (const std::exception& e) {
    setError(CG_PROGRAM_LOAD_ERROR, e.what(), ctx);
  }
  return false;
}

const std::shared_ptr<Device>& device(Context& c) {
  if (!c.device) {
    c.device = Device::create(c.deviceOptions);
    c.deviceName = c.device->info().name;
  }
  return c.device;
}

bool checkLayout(Param* q, int fsize, int stride, const void* data, uint32_t components) {
  Context* ctx = q->program->context;
  if (fsize < 1 || uint32_t(fsize) > components) {
    setError(CG_INVALID_PARAMETER_ERROR,
             q->name + " takes 1 to " + std::to_string(components) + " floats per vertex, not " + std::to_string(fsize),
             ctx);
    return false;
  }
  if (stride < 0 || (stride != 0 && size_t(stride) < size_t(fsize) * sizeof(float))) {
    setError(CG_INVALID_PARAMETER_ERROR,
             "stride " + std::to_string(stride) + " is less than " + std::to_string(fsize) + " floats", ctx);
    return false;
  }
  if (!data) {
    setError(CG_INVALID_POINTER_ERROR, "the data pointer is NULL", ctx);
    return false;
  }
  return true;
}

// Hands the runtime every uniform leaf set since the last run.
void uploadUniforms(Program& p) {
  const Reflection& r = p.reflection();
  for (size_t i = 0; i < r.uniforms.size(); ++i) {
    if (!p.dirty[i]) continue;
    const UniformMember& m = r.uniforms[i];
    const std::vector<double>& v = p.values[i];
    if (m.type.scalar == ScalarKind::Int || m.type.scalar == ScalarKind::UInt || m.type.scalar == ScalarKind::Bool) {
      std::vector<int32_t> ints(v.size());
      for (size_t k = 0; k < v.size(); ++k)
        ints[k] = m.type.scalar == ScalarKind::UInt ? static_cast<int32_t>(static_cast<uint32_t>(v[k]))
                                                    : static_cast<int32_t>(v[k]);
      p.runner->setUniform(m.path, std::span<const int32_t>(ints));
    } else {
      std::vector<float> floats(v.begin(), v.end());
      p.runner->setUniform(m.path, std::span<const float>(floats));
    }
    p.dirty[i] = false;
  }
}

// Gives the runtime each input's data for `count` vertices; packed data goes
// straight from the caller's memory, strided data is gathered first.
void uploadInputs(Program& p, int count) {
  const Reflection& r = p.reflection();
  std::vector<float> packed;
  for (const auto& [index, b] : p.bindings) {
    const size_t n = size_t(count) * size_t(b.fsize);
    const std::string& name = r.inputs[size_t(index)].name;
    if (b.stride == 0 || size_t(b.stride) == size_t(b.fsize) * sizeof(float)) {
      p.runner->setInput(name, std::span<const float>(b.data, n), uint32_t(b.fsize));
      continue;
    }
    packed.resize(n);
    const auto* bytes = reinterpret_cast<const unsigned char*>(b.data);
    for (int v = 0; v < count; ++v)
      std::memcpy(&packed[size_t(v) * size_t(b.fsize)], bytes + size_t(v) * size_t(b.stride),
                  size_t(b.fsize) * sizeof(float));
    p.runner->setInput(name, std::span<const float>(packed), uint32_t(b.fsize));
  }
}

}  // namespace
}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

void cgVKSetDevice(CGcontext context, const char* name) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  if (c->device) {
    setError(CG_INVALID_PARAMETER_ERROR, "the context's device exists already (" + c->deviceName + ")", c);
    return;
  }
  c->deviceOptions.select = name ? name : "";
}

void cgVKSetValidation(CGcontext context, CGbool enable) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  if (c->device) {
    setError(CG_INVALID_PARAMETER_ERROR, "the context's device exists already (" + c->deviceName + ")", c);
    return;
  }
  c->deviceOptions.validation = enable != CG_FALSE;
  c->deviceOptions.failOnValidation = true;
}

const char* cgVKGetDeviceString(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c || !guarded(c, [&] { device(*c); })) return nullptr;
  return c->deviceName.c_str();
}

void cgVKSetParameterPointer(CGparameter param, int fsize, int stride, const float* data) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return;
  if (q->shape != Param::Shape::Leaf || q->input < 0) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is not a varying input", q->program->context);
    return;
  }
  if (!checkLayout(q, fsize, stride, data, q->type.components())) return;
  q->program->bindings[q->input] = InputBinding{data, fsize, stride};
}

void cgVKRunVertexProgram(CGprogram program, int vertexCount) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p) return;
  Context* ctx = p->context;
  if (!ensureCompiled(*p)) {
    if (!p->compiled) setError(CG_PROGRAM_NOT_LOADED_ERROR, "the program is not compiled: call cgCompileProgram", ctx);
    return;
  }
  if (p->reflection().stage != Stage::Vertex) {
    setError(CG_INVALID_PROFILE_ERROR, "only vertex programs (spirvv) run with cgVKRunVertexProgram", ctx);
    return;
  }
  if (vertexCount < 0) {
    setError(CG_INVALID_PARAMETER_ERROR, "the vertex count " + std::to_string(vertexCount) + " is negative", ctx);
    return;
  }
  const Reflection& r = p->reflection();
  for (size_t i = 0; i < r.inputs.size(); ++i)
    if (!p->bindings.count(int(i))) {
      setError(CG_INVALID_PARAMETER_ERROR,
               "varying input " + r.inputs[i].name + " (" + r.inputs[i].semantic +
                   ") has no data: bind it with cgVKSetParameterPointer",
               ctx);
      return;
    }
  guarded(ctx, [&] {
    if (!p->runner) p->runner = VertexProgram::fromCompiled(device(*ctx), p->result);
    p->vertexCount = 0;
    uploadUniforms(*p);
    uploadInputs(*p, vertexCount);
    p->runner->run(uint32_t(vertexCount));
    p->vertexCount = vertexCount;
    p->ran = true;
  });
}

int cgVKGetVertexCount(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  return p ? p->vertexCount : 0;
}

void cgVKGetParameterOutput(CGparameter param, int fsize, int stride, float* data) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return;
  Program& p = *q->program;
  if (q->shape != Param::Shape::Leaf || q->output < 0) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is not a varying output", p.context);
    return;
  }
  if (!p.ran) {
    setError(CG_INVALID_PARAMETER_ERROR, "the program has not run: call cgVKRunVertexProgram first", p.context);
    return;
  }
  const uint32_t components = q->type.components();
  if (!checkLayout(q, fsize, stride, data, components)) return;
  guarded(p.context, [&] {
    std::vector<float> values = p.runner->output(p.reflection().outputs[size_t(q->output)].name);
    const size_t step = stride ? size_t(stride) : size_t(fsize) * sizeof(float);
    auto* out = reinterpret_cast<unsigned char*>(data);
    for (int v = 0; v < p.vertexCount; ++v)
      std::memcpy(out + size_t(v) * step, &values[size_t(v) * components], size_t(fsize) * sizeof(float));
  });
}

}  // extern "C"
