// The objects behind the Cg C API's handles, the handle registry, and the
// error state.
//
// A handle is a number, never a pointer: the registry maps it to its object
// while the object lives, and numbers are not reused, so a destroyed or
// made-up handle is found missing instead of being followed. One lock guards
// every object; the API functions take it for their whole call (Guard).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "Cg/cg.h"
#include "Cg/cgVK.h"
#include "cgvk/render.h"
#include "cgvk/runtime.h"
#include "cgc_args/cgc_options.h"
#include "effects/effect.h"

namespace cgvk::capi {

enum class Kind : uintptr_t {
  Context = 1, Program = 2, Parameter = 3, Buffer = 4, Effect = 5, Technique = 6, Pass = 7, Annotation = 8,
  StateAssignment = 9, State = 10
};

struct Context;
struct Program;
struct Effect;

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

// Every value, binding and texture set through the API is stamped with the
// next number of one process-wide counter; each consumer on the device (a
// form of a vertex program, a drawn pair) keeps the stamps it was given, so
// a run or draw sends only what changed since its last one, and of two
// programs sharing a uniform name the later value wins.
uint64_t nextStamp();

// Host data bound to a varying input with cgVKSetParameterPointer.
struct InputBinding {
  const void* data = nullptr;  // floats, ints or unsigned ints, as `kind` says
  int fsize = 0;               // values a vertex
  int stride = 0;              // bytes
  uint64_t stamp = 0;
  ScalarKind kind = ScalarKind::Float;
};

// A texture given to a sampler parameter (cgVKSetTextureParameter).
struct TextureData {
  std::vector<Image> pictures;  // one, or a 3D texture's slices, a cube's faces, an array's layers
  uint64_t stamp = 0;           // 0: no pictures yet
  Sampling sampling;            // cgVKSetSamplerState
};

// A buffer (cgCreateBuffer): bytes a program reads as its BUFFER[n] once
// cgSetProgramBuffer binds it there. Its stamp changes with its bytes.
struct Buffer {
  uintptr_t handle = 0;
  Context* context = nullptr;
  std::vector<std::byte> bytes;
  uint64_t stamp = 0;
  bool mapped = false;
};

// What one device-side consumer holds of a program's state: the stamps of
// the uniforms, inputs (with the vertices read), textures and buffers it was
// given.
struct Uploaded {
  std::vector<uint64_t> uniforms;                        // by reflection uniform
  std::map<int, std::pair<uint64_t, uint32_t>> inputs;   // by reflection input: stamp, vertices
  std::vector<uint64_t> textures;                        // by reflection sampler
  std::map<uint32_t, std::pair<uintptr_t, uint64_t>> buffers;  // by buffer index: the buffer and stamp sent
};

// One form of a vertex program on the device, made at its first run.
struct Runner {
  std::shared_ptr<VertexProgram> program;
  Uploaded uploaded;
  std::string failure;  // why the form cannot be made, once that is known
};

// A vertex+fragment pair, or a set with geometry and/or tessellation
// programs between them, as drawn by cgVKDrawPrograms, kept by the vertex
// program under the geometry (0 for none) and fragment programs' handles
// (a vertex domain program's tessellation programs are its combined
// program's).
struct DrawPair {
  std::shared_ptr<RenderProgram> render;
  CGVKenum format = CG_VK_RGBA8;
  Uploaded vertex, geometry, fragment, tessControl, tessEval;
};
using DrawKey = std::pair<uintptr_t, uintptr_t>;  // geometry (or 0), fragment

struct Program {
  uintptr_t handle = 0;
  Context* context = nullptr;
  std::string source;
  std::string fileName;  // names the source in messages; quoted includes start from its folder
  CGprofile profile = CG_PROFILE_UNKNOWN;
  std::string entry;
  std::vector<std::string> args;
  int outputVertices = -1;  // cgSetProgramOutputVertices: -po Vertices=N, or -1

  // A combined program (cgCombinePrograms) has no source of its own: its
  // domain programs, copies of those combined, in the order given. A
  // domain program points to the combined program that owns it.
  std::vector<std::unique_ptr<Program>> domains;
  Program* combinedIn = nullptr;
  bool isCombined() const { return !domains.empty(); }
  // A program of an effect's compile statement: the effect owns it.
  Effect* effect = nullptr;

  bool compiled = false;
  cgc::Options options;      // cgc's view of args, for the listing header
  CompileOptions compileOptions;  // what compiled `result`, to compile the other forms
  CompileResult result;      // vertex programs: the transform-feedback module
  std::string compiledText;  // CG_COMPILED_PROGRAM, made when first asked for
  std::string profileName;

  std::vector<std::unique_ptr<Param>> params;  // every parameter
  std::vector<Param*> roots;                   // top level, in order
  std::vector<Param*> leaves;                  // depth-first leaf order
  std::vector<std::vector<double>> values;     // per reflection uniform: every component, row-major
  std::vector<uint64_t> valueStamps;           // per reflection uniform: 0 until set
  std::map<int, InputBinding> bindings;        // by reflection input index
  std::vector<TextureData> textures;           // by reflection sampler index
  std::map<uint32_t, uintptr_t> buffers;       // by buffer index n: the CGbuffer bound there

  // Device state, dropped when the program is compiled again (dropDeviceState).
  Runner graphics, compute;            // the two forms a run may take
  Runner* last = nullptr;              // the form of the last successful run
  int vertexCount = 0;                 // of the last run
  std::map<DrawKey, std::unique_ptr<DrawPair>> pairs;

  const Reflection& reflection() const { return result.reflection; }
};

// An effect (cgCreateEffect): the file as the effect reader read it, its
// techniques and passes as handles, and the program of each compile
// statement, made when a technique is validated or a pass's program is asked
// for (effects.cpp).
struct Technique;
// An annotation of an effect parameter, technique or pass (annotations.cpp),
// its values kept in each type a getter returns.
struct Annotation {
  uintptr_t handle = 0;
  Effect* effect = nullptr;
  const effects::Annotation* read = nullptr;
  const std::vector<Annotation*>* siblings = nullptr;  // the list it is in
  std::vector<float> floats;
  std::vector<int> ints;
  std::vector<CGbool> bools;
};
// A state a pass or sampler_state assigns (one per name and kind in a
// context; `info` null for a state outside the standard table), and one
// assignment of it (state_assignments.cpp), the values of its last read kept
// for the pointer a getter returns.
struct State {
  uintptr_t handle = 0;
  Context* context = nullptr;
  std::string name;
  const effects::StateInfo* info = nullptr;
  bool sampler = false;
};
struct Pass;
struct StateAssignment {
  uintptr_t handle = 0;
  Effect* effect = nullptr;
  Pass* pass = nullptr;      // a pass's, or
  Param* sampler = nullptr;  // a sampler parameter's
  const effects::StateAssignment* read = nullptr;
  State* state = nullptr;
  const std::vector<StateAssignment*>* siblings = nullptr;
  std::vector<float> floats;
  std::vector<int> ints;
  std::vector<CGbool> bools;
};
struct Pass {
  uintptr_t handle = 0;
  Technique* technique = nullptr;
  size_t index = 0;  // in the technique's passes
  std::vector<Annotation*> annotations;
  std::vector<StateAssignment*> states;
  const effects::Pass& pass() const;
};
struct Technique {
  uintptr_t handle = 0;
  Effect* effect = nullptr;
  size_t index = 0;  // in the effect's techniques
  bool validated = false;
  std::vector<std::unique_ptr<Pass>> passes;
  std::vector<Annotation*> annotations;
  const effects::Technique& technique() const;
};
struct Effect {
  uintptr_t handle = 0;
  Context* context = nullptr;
  std::string fileName;
  effects::EffectResult read;
  std::vector<std::unique_ptr<Technique>> techniques;
  std::vector<Program*> programs;  // by compile statement; nullptr until made
  // The effect's parameters: a program no compile made and no handle names,
  // its reflection made from the effect's uniform globals (effect_params.cpp).
  std::unique_ptr<Program> parameters;
  std::vector<std::unique_ptr<Annotation>> annotations;  // every one of the effect
  std::map<std::string, std::vector<Annotation*>> parameterAnnotations;  // by effect parameter
  std::vector<std::unique_ptr<StateAssignment>> stateAssignments;       // every one of the effect
  std::map<std::string, std::vector<StateAssignment*>> samplerStates;   // by effect sampler parameter
};

struct Context {
  uintptr_t handle = 0;
  std::vector<std::unique_ptr<Program>> programs;
  std::vector<std::unique_ptr<Effect>> effects;
  std::vector<std::unique_ptr<State>> states;  // those the effects' assignments assign
  std::vector<std::unique_ptr<Buffer>> buffers;
  std::string lastListing;
  bool haveListing = false;
  CGenum autoCompile = CG_COMPILE_IMMEDIATE;
  CGenum parameterSetting = CG_IMMEDIATE_PARAMETER_SETTING;
  DeviceOptions deviceOptions;
  std::shared_ptr<Device> device;  // made at first use
  std::string deviceName;

  CGVKenum runMode = CG_VK_RUN_AUTO;
  int computeThreshold = 4096;

  // The framebuffer draws go to, and the picture of the last draw.
  int width = 0, height = 0;
  CGVKenum format = CG_VK_RGBA8;
  std::array<float, 4> clear = {0, 0, 0, 0};
  Image picture;
  bool havePicture = false;
  // cgVKSetAutoClear(CG_FALSE): draws go onto `target`, which holds the
  // picture (with its depth and stencil) while `targetHolds`.
  bool autoClear = true;
  std::shared_ptr<RenderTarget> target;
  bool targetHolds = false;

  // The pass cgSetPassState made current, and the state it evaluated over
  // `passBase` (OpenGL's initial state, with cgVKSetPassDepthTest's depth test).
  Pass* currentPass = nullptr;
  RenderState passBase = RenderState::openGL();
  RenderState passState = RenderState::openGL();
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
Buffer* findBuffer(CGbuffer handle);
Effect* findEffect(CGeffect handle);
Technique* findTechnique(CGtechnique handle);
Pass* findPass(CGpass handle);
// The same without recording an error (cgIsContext and friends).
void* peek(uintptr_t handle, Kind kind);

inline CGcontext toHandle(const Context* c) { return c ? reinterpret_cast<CGcontext>(c->handle) : nullptr; }
inline CGprogram toHandle(const Program* p) { return p ? reinterpret_cast<CGprogram>(p->handle) : nullptr; }
inline CGparameter toHandle(const Param* p) { return p ? reinterpret_cast<CGparameter>(p->handle) : nullptr; }
inline CGbuffer toHandle(const Buffer* b) { return b ? reinterpret_cast<CGbuffer>(b->handle) : nullptr; }
inline CGeffect toHandle(const Effect* e) { return e ? reinterpret_cast<CGeffect>(e->handle) : nullptr; }
inline CGtechnique toHandle(const Technique* t) { return t ? reinterpret_cast<CGtechnique>(t->handle) : nullptr; }
inline CGpass toHandle(const Pass* p) { return p ? reinterpret_cast<CGpass>(p->handle) : nullptr; }
inline CGannotation toHandle(const Annotation* a) { return a ? reinterpret_cast<CGannotation>(a->handle) : nullptr; }
inline CGstate toHandle(const State* s) { return s ? reinterpret_cast<CGstate>(s->handle) : nullptr; }
inline CGstateassignment toHandle(const StateAssignment* s) {
  return s ? reinterpret_cast<CGstateassignment>(s->handle) : nullptr;
}
// Sends the buffers bound to `p` (cgSetProgramBuffer) whose bytes changed
// since `held` was given them to `stage` of `render` (buffers.cpp).
void sendBuffers(const Program& p, Stage stage, RenderProgram& render, Uploaded& held);
// Destroys a buffer, leaving the programs it was bound to without it.
void destroyBuffer(Buffer* buffer);

// Records an error for the calling thread, with details for
// cgGetLastErrorString, and calls the error callback and handler.
void setError(CGerror error, const std::string& detail = {}, Context* context = nullptr);

// Destroys a program's parameters, unregistering their handles.
void dropParams(Program& program);
// What a layer over the API that keeps state of its own per program (cgGL's
// GL objects) is told: a program's device state dropped (compiled again or
// destroyed), a uniform value of a program set. Called with the API's lock
// held (cgvk.cpp).
struct Observers {
  void (*programDropped)(Program& program) = nullptr;
  void (*valueSet)(Program& program) = nullptr;
};
Observers& observers();
// Drops a program's runners and the draw pairs it takes part in, telling
// the observers (cgvk.cpp).
void dropDeviceState(Program& program);
// Calls `f` on each program of the context, domain programs included.
void forEachProgram(Context& context, const std::function<void(Program&)>& f);
// A combined program's domain program of `stage`, or nullptr.
Program* domainOf(Program& combined, Stage stage);
// Destroys a program (and a combined program's domains), unregistering it
// (programs.cpp).
void destroyProgram(Program* program);
// Destroys an effect with its programs, techniques and passes (effects.cpp).
void destroyEffect(Effect* effect);
// Effect parameters (effect_params.cpp): made from the effect's globals,
// dropped with it; whether a parameter is one; a value or texture set on one
// given to the same-named uniforms and samplers of the effect's programs;
// all of them given to a program of the effect just compiled.
void buildEffectParams(Effect& effect);
void dropEffectParams(Effect& effect);
bool isEffectParameter(const Param& param);
void shareEffectValue(const Param& param);
void shareEffectValues(Effect& effect, Program& program);
// The annotations of an effect's parameters, techniques and passes, made
// once they are, and dropped with them (annotations.cpp).
void buildAnnotations(Effect& effect);
void dropAnnotations(Effect& effect);
// The state assignments of an effect's passes and samplers, made once they
// are and dropped with them; the context's states, dropped with it
// (state_assignments.cpp).
void buildStateAssignments(Effect& effect);
void dropStateAssignments(Effect& effect);
void dropStates(Context& context);
// A state assignment's value with the effect parameters' current values
// (its value at read time where it no longer evaluates), and the spelling
// of an enumerant OpenGL gives `number` (nullptr for none)
// (state_assignments.cpp).
effects::Value currentStateValue(StateAssignment& assignment);
const char* glEnumerantName(double number);
// Pass state (pass_state.cpp): the render state a pass's assignments give
// now, over `base`; false with `why` set where one cannot be expressed. The states of a pass that Vulkan cannot express, as listing
// lines ("file(line): pass p0: FogEnable: fixed-function fog: ...").
bool passRenderState(Pass& pass, const RenderState& base, RenderState* state, std::string* why);
std::vector<std::string> refusedStates(Pass& pass);
// The compile statement a pass assigns to `domain`, or -1 (effects.cpp).
int passStatement(const Pass& pass, effects::Domain domain);
// The program of compile statement `index` of the effect, made and compiled
// at its first use; nullptr, with the error recorded, where cgvk cannot make
// one (effects.cpp).
Program* effectProgram(Effect& effect, size_t index);
// The context's device, made at first use; throws cgvk::Error (cgvk.cpp).
const std::shared_ptr<Device>& contextDevice(Context& context);
// Runs `body`, turning the runtime's exceptions into Cg errors; false when
// it threw (cgvk.cpp).
bool guarded(Context* context, const std::function<void()>& body);
// Checks an fsize/stride/pointer triple of the cgVK calls (cgvk.cpp): `fsize`
// values of 4 bytes (`unit` names them in messages) a vertex.
bool checkLayout(Param* param, int fsize, int stride, const void* data, uint32_t components,
                 const char* unit = "floats");
// Builds a compiled program's parameters from its reflection (params.cpp).
void buildParams(Program& program);
// Compiles the program; false (with the error recorded) on failure (programs.cpp).
bool compileProgram(Program& program);
// A compiled program's module as cgc writes it: a vertex program's without
// the capture the runtime runs (programs.cpp).
CompileResult plainModule(const Program& program);
// Compiles a program that CG_COMPILE_LAZY left uncompiled; false if that fails.
bool ensureCompiled(Program& program);

// Profiles (profiles.cpp): a profile's name (nullptr for one cgvk lacks),
// the profile of a name (CG_PROFILE_UNKNOWN), the cgc profile its programs
// compile under (NVIDIA's OpenGL names: the GLSL profile of their stage),
// and every name, as a sentence lists them.
const char* profileName(CGprofile profile);
CGprofile profileNamed(std::string_view name);
const cgc::Profile* compileProfile(CGprofile profile);
std::string profileNames();

// Type tables (types.cpp).
CGtype typeOf(const ValueType& type);
const char* typeString(CGtype type);
CGtype typeFromString(const char* name);
CGresource resourceOfSemantic(const std::string& semantic);
const char* resourceString(CGresource resource);
CGresource resourceFromString(const char* name);

}  // namespace cgvk::capi
