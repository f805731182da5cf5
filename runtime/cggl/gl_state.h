// cgGL's state: the GL objects each Cg program has (its shader, the GL
// programs of the sets it is linked in), the link cache, and what is bound
// and enabled on the calling thread.
//
// Design: each bound set of programs (vertex, fragment, geometry) is one GL
// program, linked at the bind or enable that completes a new set and cached
// by the set's handles, so an application's own glDrawArrays draws with it.
// Uniform values are the C API's (capi/state.h); a GL program is given the
// values whose stamps changed since it was last given them, when it is made
// current and, while it is current, whenever one is set.
#pragma once

#include <epoxy/gl.h>

#include <array>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "Cg/cgGL.h"
#include "capi/state.h"

namespace cgvk::cggl {

using capi::Program;
using capi::Param;

// The stages cgGL binds, in set order.
enum class Slot : int { Vertex = 0, Fragment = 1, Geometry = 2, TessControl = 3, TessEval = 4 };
constexpr int kSlots = 5;

// A loaded program: its GLSL and GL shader object, the GLSL names of its
// uniforms (by reflection uniform), samplers (by reflection sampler) and
// their texture units.
struct Loaded {
  void* glContext = nullptr;  // the context it was loaded in: its objects are deleted only there
  Slot slot = Slot::Vertex;
  GLuint shader = 0;
  std::string glsl;
  std::vector<std::string> uniformNames;  // "" for a uniform the module does not read
  std::vector<std::string> samplerNames;
  std::vector<int> units;  // by reflection sampler
  std::array<uintptr_t, kSlots> lastSet{};  // the set it was last made current in
};

// One linked GL program: the locations of its programs' uniforms and the
// stamps of the values it was given.
struct Linked {
  void* glContext = nullptr;
  GLuint program = 0;
  std::array<uintptr_t, kSlots> members{};  // program handles, 0 for none
  std::array<std::vector<GLint>, kSlots> locations;
  std::array<std::vector<uint64_t>, kSlots> sent;
};

// A texture given to a sampler parameter.
struct TextureBinding {
  GLuint texture = 0;
  bool enabled = false;
};

struct State {
  std::map<uintptr_t, Loaded> loaded;                           // by program handle
  std::map<std::array<uintptr_t, kSlots>, Linked> links;        // by set
  std::map<uintptr_t, TextureBinding> textures;                  // by parameter handle
  std::map<uintptr_t, bool> manageTextures;                      // by context handle; default true
  std::map<uintptr_t, CGGLglslversion> glslVersions;            // by context handle
  bool debug = false;
};
State& state();  // guarded by the C API's lock

// The calling thread's bindings.
struct ThreadState {
  std::array<uintptr_t, kSlots> bound{};
  std::array<bool, kSlots> enabled{};
  std::array<uintptr_t, kSlots> current{};  // the set of the GL program made current; none if all 0
  std::array<std::array<float, 16>, 3> matrices{};  // modelview, projection, texture (core contexts)
  bool matricesSet = false;
  GLsizei pointerVertices = 0;
  // The GL context the objects below belong to: they are dropped (not
  // deleted: theirs is gone) when another is current.
  void* glContext = nullptr;
  GLuint vertexArray = 0;                          // the library's, on core contexts with none bound
  std::map<GLuint, GLuint> pointerBuffers;         // by attribute location: the buffer holding its copy
};
ThreadState& thread();

// An enumerant argument's value as the caller passed it: a C caller may pass
// any int, which C++ may not load as a CGGLenum beyond its values' range.
template <typename E>
int rawValue(const E& e) {
  static_assert(sizeof(E) == sizeof(int));
  int v;
  std::memcpy(&v, &e, sizeof v);
  return v;
}

// context.cpp: whether a GL context is current (EGL or GLX), its version
// (major * 10 + minor), whether it is a core context.
bool contextCurrent();
// The current context's handle (EGL's or GLX's), nullptr for none; and the
// thread's objects of another context forgotten.
void* currentContext();
void forgetOtherContexts();
int glVersion();
bool coreContext();
// The slot of a profile cgGL drives, false for others.
bool slotOf(CGprofile profile, Slot* slot);
// Records `error` (with `detail`) for the program's context.
void fail(CGerror error, const std::string& detail, capi::Context* context = nullptr);

// load.cpp: the program loaded (loading it first); nullptr with the error
// set; unloading it; the texture unit of its sampler `sampler`.
Loaded* load(Program& program);
void unload(uintptr_t handle);
int textureUnit(const Program& program, int sampler);

// bind.cpp: the GL program of the thread's bound and enabled set made
// current (0 where none is); the current link given changed values.
void activate();
void sendValues(Linked& linked);
// The thread's current link (nullptr for none), looked up by its set so that
// a link another thread dropped is never followed.
Linked* currentLink();
// The C API's observers set to cgGL's (at the first use of cgGL's state).
void installObservers();
// The texture units of the program's samplers, and binding each enabled
// texture (textures.cpp).
void bindTextures(Program& program, const Loaded& loaded);

}  // namespace cgvk::cggl
