// The cgvk runtime: runs compiled Cg programs on a Vulkan device.
//
//   auto device = cgvk::Device::create();              // lavapipe unless asked otherwise
//   auto program = cgvk::VertexProgram::fromFile(device, "keyframe.cg", opts);
//   program->setUniform("keyFrameBlend", {0.53f});
//   program->setUniform("light.eyePosition", {0, 0, 5});
//   program->setInput("POSITION", positions, 3);        // by semantic or parameter name
//   program->run(vertexCount);
//   std::vector<float> pos = program->output("oPosition");  // 4 floats per vertex
//
// Errors (a missing input, an unknown uniform, a wrong size, a compile error,
// no Vulkan device) throw cgvk::Error with a message naming the item.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/compiler.h"

namespace cgvk {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A compile error, with the compiler's diagnostics.
class CompileError : public Error {
 public:
  CompileError(std::string message, std::vector<Diagnostic> diagnostics)
      : Error(std::move(message)), diagnostics(std::move(diagnostics)) {}
  std::vector<Diagnostic> diagnostics;
};

// The runtime opens the Vulkan loader (libvulkan.so.1, or the file that
// $CGVK_VULKAN_LOADER names) when the first device is created, so a
// machine without one gets an Error rather than a program that cannot start.
struct DeviceOptions {
  // Which device: "" picks lavapipe (llvmpipe) if present, else the first
  // device; otherwise a device index ("1") or a name substring ("H100").
  // The environment variable CGVK_DEVICE, when set, overrides an empty value.
  std::string select;
  // Enables the Khronos validation layer; every message it sends is kept
  // (validationMessages()) and, with failOnValidation, thrown as an Error.
  bool validation = false;
  bool failOnValidation = true;
  // Times each submit on the device with two timestamp queries, at the start
  // and the end of its commands (Device::lastDeviceSeconds()), for profiling
  // what a run costs the device apart from submitting and waiting for it.
  // Creating the device fails if its queue has no timestamps.
  bool timestamps = false;
  // Polls for each submit's completion for up to this many microseconds
  // before sleeping on its fence. A thread woken by a GPU's fence may resume
  // tens of microseconds after the work ends, a part of short runs; polling
  // keeps a core busy meanwhile (not for CPU devices such as lavapipe,
  // whose own threads need the cores). 0: sleep at once. kSpinAuto, the
  // default: 2000 on a GPU where the host has more than one core, else 0,
  // as CUDA's default schedule spins where cores outnumber contexts.
  static constexpr uint32_t kSpinAuto = 0xffffffffu;
  uint32_t spinMicroseconds = kSpinAuto;
};

struct DeviceInfo {
  std::string name;        // "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string driverName;  // "llvmpipe"
  std::string type;        // "cpu", "discrete-gpu", "integrated-gpu", "virtual-gpu", "other"
  uint32_t apiVersion = 0;
  uint32_t index = 0;      // index among the instance's physical devices
};

// A Vulkan device. Thread-safe: programs on several threads may share one
// (their runs are serialized on its queue).
class Device {
 public:
  static std::shared_ptr<Device> create(const DeviceOptions& options = {});
  virtual ~Device() = default;
  virtual const DeviceInfo& info() const = 0;
  // Messages the validation layer has sent so far.
  virtual std::vector<std::string> validationMessages() const = 0;
  // With DeviceOptions::timestamps, the device's time from the start to the
  // end of the last submit's commands (a run, or an upload or read-back copy
  // of one), in seconds; otherwise, or before any submit, a negative value.
  virtual double lastDeviceSeconds() const = 0;
};

// How a VertexProgram evaluates its program (RunOptions::mode).
enum class RunMode : uint8_t {
  Auto,      // Compute for runs of at least RunOptions::computeThreshold vertices, else Graphics
  Graphics,  // a vertex shader whose outputs transform feedback captures (the default)
  Compute,   // the program's compute form (VertexOutputMode::Compute): every input and
             // output a storage buffer, one invocation per vertex, all cores or SMs busy
};

struct RunOptions {
  RunMode mode = RunMode::Graphics;
  // Auto: runs of at least this many vertices go through compute. Auto
  // compiles both forms and keeps each input in both, so prefer Compute for
  // programs that only ever run large batches.
  uint32_t computeThreshold = 4096;
};

// A vertex program ready to run: compiled, with its pipeline, its uniform
// block and its vertex inputs. Not thread-safe: use one per thread.
//
// The contract is the same in every RunMode: results are the same values
// (tests/runtime/compute_test.cpp compares them), pipelines and buffers are
// made once and grown only when a larger run needs it, and only uniforms set
// since the last run are uploaded.
class VertexProgram {
 public:
  // With a RunMode (RunOptions above); the overloads without one use Graphics.
  static std::shared_ptr<VertexProgram> fromSource(std::shared_ptr<Device> device, std::string_view source,
                                                   std::string_view fileName, const CompileOptions& options,
                                                   const RunOptions& run);
  static std::shared_ptr<VertexProgram> fromFile(std::shared_ptr<Device> device, const std::string& path,
                                                 const CompileOptions& options, const RunOptions& run);
  // From a module already compiled with VertexOutputMode::Compute.
  static std::shared_ptr<VertexProgram> fromCompiledCompute(std::shared_ptr<Device> device,
                                                            CompileResult computeModule);

  static std::shared_ptr<VertexProgram> fromSource(std::shared_ptr<Device> device, std::string_view source,
                                                   std::string_view fileName, const CompileOptions& options);
  static std::shared_ptr<VertexProgram> fromFile(std::shared_ptr<Device> device, const std::string& path,
                                                 const CompileOptions& options);
  // From a module already compiled with VertexOutputMode::TransformFeedback.
  static std::shared_ptr<VertexProgram> fromCompiled(std::shared_ptr<Device> device, CompileResult captureModule);
  virtual ~VertexProgram() = default;

  virtual const Reflection& reflection() const = 0;

  // Sets a uniform leaf by its full path ("keyFrameBlend", "light.eyePosition",
  // "lights[1].color"). Matrices are given row by row (row-major). A leaf
  // that is an array takes all its elements at once; "name[i]" sets one.
  // Int and bool leaves take integers. A uniform never set keeps its
  // default initializer, or 0. Only the uniform bytes are uploaded again
  // at the next run.
  virtual void setUniform(std::string_view path, std::span<const float> values) = 0;
  virtual void setUniform(std::string_view path, std::span<const int32_t> values) = 0;
  virtual void setUniform(std::string_view path, std::span<const uint32_t> values) = 0;  // uint above 2^31 - 1
  void setUniform(std::string_view path, std::initializer_list<float> values) {
    setUniform(path, std::span<const float>(values.begin(), values.size()));
  }

  // Binds a varying input, named by semantic ("TEXCOORD1", "COLOR" meaning
  // COLOR0; case does not matter) or parameter name ("positionB"), to
  // `componentsPerVertex` values per vertex. Fewer components than the input
  // has are allowed: the missing ones read (0, 0, 0, 1), as in Cg on OpenGL.
  // The data is copied into device memory at once. Float data for an int
  // input must hold whole numbers.
  virtual void setInput(std::string_view semanticOrName, std::span<const float> data,
                        uint32_t componentsPerVertex) = 0;
  virtual void setInput(std::string_view semanticOrName, std::span<const int32_t> data,
                        uint32_t componentsPerVertex) = 0;
  // Unsigned values, for uint inputs above 2^31 - 1 (an int input takes
  // those up to 2^31 - 1).
  virtual void setInput(std::string_view semanticOrName, std::span<const uint32_t> data,
                        uint32_t componentsPerVertex) = 0;
  // The same from strided host memory (an interleaved vertex array):
  // `vertices` vertices whose `componentsPerVertex` floats start
  // `strideBytes` apart (0: packed). Each value is read once, straight into
  // device memory, with no packed copy in between.
  virtual void setInputStrided(std::string_view semanticOrName, const float* data, size_t vertices,
                               uint32_t componentsPerVertex, size_t strideBytes) = 0;

  // Runs the program over `vertexCount` vertices; every input must be bound
  // with at least that many vertices.
  virtual void run(uint32_t vertexCount) = 0;

  // An output of the last run, named by parameter path or semantic: the
  // values the program wrote, type.components() floats per vertex.
  // Int outputs convert to float here; outputInts() gives them exactly.
  virtual std::vector<float> output(std::string_view nameOrSemantic) const = 0;
  // An int, unsigned or bool output of the last run, exactly.
  virtual std::vector<int32_t> outputInts(std::string_view nameOrSemantic) const = 0;
  // The same floats as output(), written into the caller's memory with no
  // vector in between (an interleaved vertex array): the first
  // `floatsPerVertex` (1 to type.components()) of each of vertexCount()
  // vertices, `strideBytes` apart (0: packed). Throws cgvk::Error for an
  // unknown name, a width the output does not have, a stride shorter than a
  // vertex's floats or null `data` with vertices to write.
  virtual void outputStrided(std::string_view nameOrSemantic, float* data, uint32_t floatsPerVertex,
                             size_t strideBytes) const = 0;

  // Vertices of the last run (0 before the first).
  virtual uint32_t vertexCount() const = 0;

  // The device the program runs on.
  virtual std::shared_ptr<Device> device() const = 0;
};

}  // namespace cgvk
