// Cg/cgVK.h: devices, vertex data, runs and outputs, over the C++ runtime
// (cgvk::Device, cgvk::VertexProgram). Drawing is in draw.cpp.
//
// A context makes its device when first needed. A program keeps up to two
// forms of itself on the device, each made at its first run: the graphics
// one (transform feedback) and the compute one (VertexOutputMode::Compute).
// The context's run mode picks one per run. Each form is given only the
// uniforms and bindings that changed since its last run (upload.h).
#include <atomic>
#include <new>

#include "Cg/cgVK.h"
#include "capi/state.h"
#include "capi/upload.h"
#include "program/compute_program.h"

namespace cgvk::capi {

uint64_t nextStamp() {
  static std::atomic<uint64_t> counter{0};
  return ++counter;
}

bool guarded(Context* ctx, const std::function<void()>& body) {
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

const std::shared_ptr<Device>& contextDevice(Context& c) {
  if (!c.device) {
    c.device = Device::create(c.deviceOptions);
    c.deviceName = c.device->info().name;
  }
  return c.device;
}

bool checkLayout(Param* q, int fsize, int stride, const void* data, uint32_t components, const char* unit) {
  Context* ctx = q->program->context;
  if (fsize < 1 || uint32_t(fsize) > components) {
    setError(CG_INVALID_PARAMETER_ERROR,
             q->name + " takes 1 to " + std::to_string(components) + " " + unit + " per vertex, not " +
                 std::to_string(fsize),
             ctx);
    return false;
  }
  if (stride < 0 || (stride != 0 && size_t(stride) < size_t(fsize) * sizeof(float))) {
    setError(CG_INVALID_PARAMETER_ERROR,
             "stride " + std::to_string(stride) + " is less than " + std::to_string(fsize) + " " + unit, ctx);
    return false;
  }
  if (!data) {
    setError(CG_INVALID_POINTER_ERROR, "the data pointer is NULL", ctx);
    return false;
  }
  return true;
}

Observers& observers() {
  static Observers o;
  return o;
}

void dropDeviceState(Program& p) {
  if (observers().programDropped) observers().programDropped(p);
  p.graphics = Runner{};
  p.compute = Runner{};
  p.last = nullptr;
  p.vertexCount = 0;
  p.pairs.clear();
  forEachProgram(*p.context, [&](Program& other) {
    std::erase_if(other.pairs, [&](const auto& entry) {
      return entry.first.first == p.handle || entry.first.second == p.handle;
    });
  });
}

void forEachProgram(Context& c, const std::function<void(Program&)>& f) {
  for (const auto& p : c.programs) {
    f(*p);
    for (const auto& d : p->domains) f(*d);
  }
}

Program* domainOf(Program& combined, Stage stage) {
  for (const auto& d : combined.domains)
    if (d->compiled && d->reflection().stage == stage) return d.get();
  return nullptr;
}

namespace {

Runner& graphicsRunner(Program& p) {
  if (!p.graphics.program) p.graphics.program = VertexProgram::fromCompiled(contextDevice(*p.context), p.result);
  return p.graphics;
}

// The compute form, compiled and made at its first use; nullptr, with the
// reason in p.compute.failure, when the program has none.
Runner* computeRunner(Program& p) {
  Runner& r = p.compute;
  if (r.program) return &r;
  if (!r.failure.empty()) return nullptr;
  const std::shared_ptr<Device>& device = contextDevice(*p.context);
  CompileOptions options = program::computeOptions(p.compileOptions, program::vulkanDevice(device));
  CompileResult module = cgvk::compile(p.source, p.fileName, options);
  if (!module.ok() || hasErrors(module.diagnostics)) {
    r.failure = renderDiagnostics(module.diagnostics, DiagnosticFormat::Cgc);
    while (!r.failure.empty() && r.failure.back() == '\n') r.failure.pop_back();
    if (r.failure.empty()) r.failure = "the compiler made no compute form";
    return nullptr;
  }
  try {
    r.program = VertexProgram::fromCompiledCompute(device, std::move(module));
  } catch (const Error& e) {
    r.failure = e.what();
    return nullptr;
  }
  return &r;
}

// The form the context's run mode picks for a run of `count` vertices.
Runner& chooseRunner(Program& p, uint32_t count) {
  const Context& c = *p.context;
  if (c.runMode == CG_VK_RUN_GRAPHICS) return graphicsRunner(p);
  if (c.runMode == CG_VK_RUN_COMPUTE) {
    if (Runner* r = computeRunner(p)) return *r;
    throw Error("the program has no compute form (CG_VK_RUN_COMPUTE): " + p.compute.failure);
  }
  if (count >= uint32_t(c.computeThreshold))
    if (Runner* r = computeRunner(p)) return *r;
  return graphicsRunner(p);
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
  if (!c || !guarded(c, [&] { contextDevice(*c); })) return nullptr;
  return c->deviceName.c_str();
}

namespace {

void setPointer(CGparameter param, int size, int stride, const void* data, ScalarKind kind, const char* unit) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return;
  if (q->shape != Param::Shape::Leaf || q->input < 0) {
    setError(CG_INVALID_PARAMETER_ERROR, q->name + " is not a varying input", q->program->context);
    return;
  }
  if (!checkLayout(q, size, stride, data, q->type.components(), unit)) return;
  q->program->bindings[q->input] = InputBinding{data, size, stride, nextStamp(), kind};
}

}  // namespace

void cgVKSetParameterPointer(CGparameter param, int fsize, int stride, const float* data) {
  setPointer(param, fsize, stride, data, ScalarKind::Float, "floats");
}

void cgVKSetParameterPointeri(CGparameter param, int isize, int stride, const int* data) {
  setPointer(param, isize, stride, data, ScalarKind::Int, "ints");
}

void cgVKSetParameterPointerui(CGparameter param, int usize, int stride, const unsigned int* data) {
  setPointer(param, usize, stride, data, ScalarKind::UInt, "unsigned ints");
}

void cgVKSetRunMode(CGcontext context, CGVKenum mode) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  if (mode != CG_VK_RUN_AUTO && mode != CG_VK_RUN_GRAPHICS && mode != CG_VK_RUN_COMPUTE) {
    setError(CG_INVALID_ENUMERANT_ERROR, "the run mode must be CG_VK_RUN_AUTO, CG_VK_RUN_GRAPHICS or CG_VK_RUN_COMPUTE", c);
    return;
  }
  c->runMode = mode;
}

CGVKenum cgVKGetRunMode(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  return c ? c->runMode : CG_VK_RUN_NONE;
}

void cgVKSetComputeThreshold(CGcontext context, int vertices) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  if (vertices < 1) {
    setError(CG_INVALID_PARAMETER_ERROR, "the compute threshold " + std::to_string(vertices) + " is less than 1", c);
    return;
  }
  c->computeThreshold = vertices;
}

int cgVKGetComputeThreshold(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  return c ? c->computeThreshold : 0;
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
  if (p->isCombined() || p->reflection().stage != Stage::Vertex) {
    setError(CG_INVALID_PROFILE_ERROR,
             p->isCombined() ? "a combined program is drawn (cgVKDrawPrograms); its vertex domain program "
                               "(cgGetProgramDomainProgram) runs with cgVKRunVertexProgram"
                             : "only vertex programs (spirvv) run with cgVKRunVertexProgram",
             ctx);
    return;
  }
  if (vertexCount < 0) {
    setError(CG_INVALID_PARAMETER_ERROR, "the vertex count " + std::to_string(vertexCount) + " is negative", ctx);
    return;
  }
  if (!inputsBound(*p)) return;
  p->last = nullptr;
  p->vertexCount = 0;
  guarded(ctx, [&] {
    const auto count = uint32_t(vertexCount);
    Runner& runner = chooseRunner(*p, count);
    sendUniforms(*p, *runner.program, runner.uploaded, [](size_t) { return false; });
    sendInputs(*p, *runner.program, runner.uploaded, count);
    runner.program->run(count);
    p->last = &runner;
    p->vertexCount = vertexCount;
  });
}

CGVKenum cgVKGetLastRunMode(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p || !p->last) return CG_VK_RUN_NONE;
  return p->last == &p->compute ? CG_VK_RUN_COMPUTE : CG_VK_RUN_GRAPHICS;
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
  if (!p.last) {
    setError(CG_INVALID_PARAMETER_ERROR, "the program has not run: call cgVKRunVertexProgram first", p.context);
    return;
  }
  const uint32_t components = q->type.components();
  if (!checkLayout(q, fsize, stride, data, components)) return;
  guarded(p.context, [&] {
    p.last->program->outputStrided(p.reflection().outputs[size_t(q->output)].name, data, uint32_t(fsize),
                                   size_t(stride));
  });
}

}  // extern "C"
