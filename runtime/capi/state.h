// The objects behind the Cg C API's handles, the handle registry, and the
// error state.
//
// A handle is a number, never a pointer: the registry maps it to its object
// while the object lives, and numbers are not reused, so a destroyed or
// made-up handle is found missing instead of being followed. One lock guards
// every object; the API functions take it for their whole call (Guard).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "Cg/cg.h"
#include "cgvk/runtime.h"
#include "driver/cgc_options.h"

namespace cgvk::capi {

enum class Kind : uintptr_t { Context = 1, Program = 2, Parameter = 3 };

struct Context;
struct Program;

// One parameter: a leaf (scalar, vector, matrix or sampler) or an aggregate
// (struct or array) rebuilt from the reflection's leaf paths.
struct Param {
  enum class Shape : uint8_t { Leaf, Struct, Array };
  enum class Role : uint8_t { Varying, Uniform, Sampler, Aggregate };

  uintptr_t handle = 0;
  Program* program = nullptr;
  Param* parent = nullptr;
  std::vector<Param*> children;  // struct members in order, or array elements
  std::string name;              // full path: "light.eyePosition", "lights[1]"
  Shape shape = Shape::Leaf;
  Role role = Role::Aggregate;
  ValueType type;                // leaves
  std::string semantic;          // varyings: "POSITION", "TEXCOORD1"
  int input = -1;                // index in reflection().inputs
  int output = -1;               // index in reflection().outputs
  int uniform = -1;              // index in reflection().uniforms
  int element = -1;              // the element of an array uniform leaf, or -1
  int sampler = -1;              // index in reflection().samplers
  int ordinal = 0;               // position among the program's leaves
  CGtype cgType() const;
};

// Host data bound to a varying input with cgVKSetParameterPointer.
struct InputBinding {
  const float* data = nullptr;
  int fsize = 0;
  int stride = 0;  // bytes
};

struct Program {
  uintptr_t handle = 0;
  Context* context = nullptr;
  std::string source;
  std::string fileName;  // names the source in messages; quoted includes start from its folder
  CGprofile profile = CG_PROFILE_UNKNOWN;
  std::string entry;
  std::vector<std::string> args;

  bool compiled = false;
  cgc::Options options;      // cgc's view of args, for the listing header
  CompileResult result;      // vertex programs: the transform-feedback module
  std::string compiledText;  // CG_COMPILED_PROGRAM, made when first asked for
  std::string profileName;

  std::vector<std::unique_ptr<Param>> params;  // every parameter
  std::vector<Param*> roots;                   // top level, in order
  std::vector<Param*> leaves;                  // depth-first leaf order
  std::vector<std::vector<double>> values;     // per reflection uniform: every component, row-major
  std::vector<bool> dirty;                     // per reflection uniform: not yet given to the runtime
  std::map<int, InputBinding> bindings;        // by reflection input index

  std::shared_ptr<VertexProgram> runner;  // made at the first run
  int vertexCount = 0;                    // of the last run
  bool ran = false;                       // a run succeeded since the last compile

  const Reflection& reflection() const { return result.reflection; }
};

struct Context {
  uintptr_t handle = 0;
  std::vector<std::unique_ptr<Program>> programs;
  std::string lastListing;
  bool haveListing = false;
  CGenum autoCompile = CG_COMPILE_IMMEDIATE;
  DeviceOptions deviceOptions;
  std::shared_ptr<Device> device;  // made at first use
  std::string deviceName;
};

// The one lock every API function holds for its whole call. Recursive, so an
// error callback may call the API again on the same thread.
std::recursive_mutex& apiMutex();
using Guard = std::lock_guard<std::recursive_mutex>;

// Registry: handles in and out. The lookups return nullptr for an unknown
// handle and record the matching CG_INVALID_*_HANDLE_ERROR.
uintptr_t registerObject(Kind kind, void* object);
void unregisterObject(uintptr_t handle);
Context* findContext(CGcontext handle);
Program* findProgram(CGprogram handle);
Param* findParam(CGparameter handle);
// The same without recording an error (cgIsContext and friends).
void* peek(uintptr_t handle, Kind kind);

inline CGcontext toHandle(const Context* c) { return c ? reinterpret_cast<CGcontext>(c->handle) : nullptr; }
inline CGprogram toHandle(const Program* p) { return p ? reinterpret_cast<CGprogram>(p->handle) : nullptr; }
inline CGparameter toHandle(const Param* p) { return p ? reinterpret_cast<CGparameter>(p->handle) : nullptr; }

// Records an error for the calling thread, with details for
// cgGetLastErrorString, and calls the error callback and handler.
void setError(CGerror error, const std::string& detail = {}, Context* context = nullptr);

// Destroys a program's parameters, unregistering their handles.
void dropParams(Program& program);
// Builds a compiled program's parameters from its reflection (params.cpp).
void buildParams(Program& program);
// Compiles the program; false (with the error recorded) on failure (compile.cpp).
bool compileProgram(Program& program);
// Compiles a program that CG_COMPILE_LAZY left uncompiled; false if that fails.
bool ensureCompiled(Program& program);

// Type tables (types.cpp).
CGtype typeOf(const ValueType& type);
const char* typeString(CGtype type);
CGtype typeFromString(const char* name);
CGresource resourceOfSemantic(const std::string& semantic);
const char* resourceString(CGresource resource);
CGresource resourceFromString(const char* name);

}  // namespace cgvk::capi
