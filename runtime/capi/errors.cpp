// The handle registry and the error state: cgGetError and its relatives.
#include <cstring>
#include <unordered_map>

#include "capi/state.h"

namespace cgvk::capi {
namespace {

struct Registry {
  std::unordered_map<uintptr_t, void*> objects;
  uintptr_t next = 1;  // never reused: a destroyed handle stays unknown forever
};

Registry& registry() {
  static Registry r;
  return r;
}

// Per thread, so that one thread's failure does not surface in another's
// cgGetError.
struct ErrorState {
  CGerror first = CG_NO_ERROR;
  CGerror last = CG_NO_ERROR;
  std::string detail;
  std::string text;  // cgGetLastErrorString's result, kept alive until the next call
};
thread_local ErrorState tErrors;

struct Callbacks {
  CGerrorCallbackFunc callback = nullptr;
  CGerrorHandlerFunc handler = nullptr;
  void* handlerData = nullptr;
};
Callbacks gCallbacks;

// Our own wording of what each code means.
const char* errorText(CGerror error) {
  switch (error) {
    case CG_NO_ERROR: return "no error";
    case CG_COMPILER_ERROR: return "the program failed to compile; see cgGetLastListing";
    case CG_INVALID_PARAMETER_ERROR: return "the parameter or argument is not valid for this call";
    case CG_INVALID_PROFILE_ERROR: return "the profile does not fit this call";
    case CG_PROGRAM_LOAD_ERROR: return "the program could not be loaded onto the device";
    case CG_PROGRAM_BIND_ERROR: return "the program could not be bound";
    case CG_PROGRAM_NOT_LOADED_ERROR: return "the program has not been loaded";
    case CG_UNSUPPORTED_GL_EXTENSION_ERROR: return "a required graphics API extension is missing";
    case CG_INVALID_VALUE_TYPE_ERROR: return "the value type is not valid";
    case CG_NOT_MATRIX_PARAM_ERROR: return "the parameter is not a matrix";
    case CG_INVALID_ENUMERANT_ERROR: return "the enumerant is not valid for this call";
    case CG_NOT_4x4_MATRIX_ERROR: return "the parameter is not a 4x4 matrix";
    case CG_FILE_READ_ERROR: return "the file could not be read";
    case CG_FILE_WRITE_ERROR: return "the file could not be written";
    case CG_NVPARSE_ERROR: return "nvparse failed";
    case CG_MEMORY_ALLOC_ERROR: return "out of memory";
    case CG_INVALID_CONTEXT_HANDLE_ERROR: return "the context handle is not a live context";
    case CG_INVALID_PROGRAM_HANDLE_ERROR: return "the program handle is not a live program";
    case CG_INVALID_PARAM_HANDLE_ERROR: return "the parameter handle is not a live parameter";
    case CG_UNKNOWN_PROFILE_ERROR: return "the profile is unknown";
    case CG_VAR_ARG_ERROR: return "the variable arguments are not valid";
    case CG_INVALID_DIMENSION_ERROR: return "the array dimension is out of range";
    case CG_ARRAY_PARAM_ERROR: return "the parameter is not an array";
    case CG_OUT_OF_ARRAY_BOUNDS_ERROR: return "the index is outside the array";
    case CG_CONFLICTING_TYPES_ERROR: return "the types conflict";
    case CG_CONFLICTING_PARAMETER_TYPES_ERROR: return "the parameter types conflict";
    case CG_PARAMETER_IS_NOT_SHARED_ERROR: return "the parameter is not shared";
    case CG_INVALID_PARAMETER_VARIABILITY_ERROR: return "the variability is not valid for the parameter";
    case CG_CANNOT_DESTROY_PARAMETER_ERROR: return "the parameter cannot be destroyed";
    case CG_NOT_ROOT_PARAMETER_ERROR: return "the parameter is not a top-level parameter";
    case CG_PARAMETERS_DO_NOT_MATCH_ERROR: return "the parameters do not match";
    case CG_IS_NOT_PROGRAM_PARAMETER_ERROR: return "the parameter does not belong to a program";
    case CG_INVALID_PARAMETER_TYPE_ERROR: return "the parameter type is not valid for this call";
    case CG_PARAMETER_IS_NOT_RESIZABLE_ARRAY_ERROR: return "the array cannot be resized";
    case CG_INVALID_SIZE_ERROR: return "the size is not valid";
    case CG_BIND_CREATES_CYCLE_ERROR: return "the connection would create a cycle";
    case CG_ARRAY_TYPES_DO_NOT_MATCH_ERROR: return "the array types do not match";
    case CG_ARRAY_DIMENSIONS_DO_NOT_MATCH_ERROR: return "the array dimensions do not match";
    case CG_ARRAY_HAS_WRONG_DIMENSION_ERROR: return "the array has the wrong dimension";
    case CG_TYPE_IS_NOT_DEFINED_IN_PROGRAM_ERROR: return "the type is not defined in the program";
    case CG_INVALID_EFFECT_HANDLE_ERROR: return "the effect handle is not valid";
    case CG_INVALID_STATE_HANDLE_ERROR: return "the state handle is not valid";
    case CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR: return "the state assignment handle is not valid";
    case CG_INVALID_PASS_HANDLE_ERROR: return "the pass handle is not valid";
    case CG_INVALID_ANNOTATION_HANDLE_ERROR: return "the annotation handle is not valid";
    case CG_INVALID_TECHNIQUE_HANDLE_ERROR: return "the technique handle is not valid";
    case CG_INVALID_PARAMETER_HANDLE_ERROR: return "the parameter handle is not valid";
    case CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR: return "the state assignment has the wrong type";
    case CG_INVALID_FUNCTION_HANDLE_ERROR: return "the function handle is not valid";
    case CG_INVALID_TECHNIQUE_ERROR: return "the technique is not valid";
    case CG_INVALID_POINTER_ERROR: return "a required pointer is NULL";
    case CG_NOT_ENOUGH_DATA_ERROR: return "the buffer holds fewer values than the parameter";
    case CG_NON_NUMERIC_PARAMETER_ERROR: return "the parameter is not numeric";
    case CG_ARRAY_SIZE_MISMATCH_ERROR: return "the array sizes differ";
    case CG_CANNOT_SET_NON_UNIFORM_PARAMETER_ERROR: return "only uniform parameters take values";
    case CG_DUPLICATE_NAME_ERROR: return "the name is already in use";
    case CG_INVALID_OBJ_HANDLE_ERROR: return "the object handle is not valid";
    case CG_INVALID_BUFFER_HANDLE_ERROR: return "the buffer handle is not valid";
    case CG_BUFFER_INDEX_OUT_OF_RANGE_ERROR: return "the buffer index is out of range";
    case CG_BUFFER_ALREADY_MAPPED_ERROR: return "the buffer is already mapped";
    case CG_BUFFER_UPDATE_NOT_ALLOWED_ERROR: return "the buffer may not be updated";
    case CG_GLSLG_UNCOMBINED_LOAD_ERROR: return "the geometry program must be combined first";
  }
  return nullptr;
}

uintptr_t encode(uintptr_t id, Kind kind) { return (id << 4) | static_cast<uintptr_t>(kind); }

Kind kindOf(uintptr_t handle) { return static_cast<Kind>(handle & 15); }

}  // namespace

std::recursive_mutex& apiMutex() {
  static std::recursive_mutex m;
  return m;
}

uintptr_t registerObject(Kind kind, void* object) {
  Registry& r = registry();
  uintptr_t handle = encode(r.next++, kind);
  r.objects[handle] = object;
  return handle;
}

void unregisterObject(uintptr_t handle) { registry().objects.erase(handle); }

void* peek(uintptr_t handle, Kind kind) {
  if (handle == 0 || kindOf(handle) != kind) return nullptr;
  auto it = registry().objects.find(handle);
  return it == registry().objects.end() ? nullptr : it->second;
}

Context* findContext(CGcontext handle) {
  auto* c = static_cast<Context*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::Context));
  if (!c) setError(CG_INVALID_CONTEXT_HANDLE_ERROR, handle ? "the context was destroyed or never made" : "the context is NULL");
  return c;
}

Program* findProgram(CGprogram handle) {
  auto* p = static_cast<Program*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::Program));
  if (!p) setError(CG_INVALID_PROGRAM_HANDLE_ERROR, handle ? "the program was destroyed or never made" : "the program is NULL");
  return p;
}

Param* findParam(CGparameter handle) {
  auto* p = static_cast<Param*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::Parameter));
  if (!p)
    setError(CG_INVALID_PARAM_HANDLE_ERROR,
             handle ? "the parameter's program was destroyed or recompiled, or the handle was never made"
                    : "the parameter is NULL");
  return p;
}

Buffer* findBuffer(CGbuffer handle) {
  auto* b = static_cast<Buffer*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::Buffer));
  if (!b) setError(CG_INVALID_BUFFER_HANDLE_ERROR, handle ? "the buffer was destroyed or never made" : "the buffer is NULL");
  return b;
}

Effect* findEffect(CGeffect handle) {
  auto* e = static_cast<Effect*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::Effect));
  if (!e) setError(CG_INVALID_EFFECT_HANDLE_ERROR, handle ? "the effect was destroyed or never made" : "the effect is NULL");
  return e;
}

Technique* findTechnique(CGtechnique handle) {
  auto* t = static_cast<Technique*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::Technique));
  if (!t)
    setError(CG_INVALID_TECHNIQUE_HANDLE_ERROR,
             handle ? "the technique's effect was destroyed, or the handle was never made" : "the technique is NULL");
  return t;
}

Pass* findPass(CGpass handle) {
  auto* p = static_cast<Pass*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::Pass));
  if (!p)
    setError(CG_INVALID_PASS_HANDLE_ERROR,
             handle ? "the pass's effect was destroyed, or the handle was never made" : "the pass is NULL");
  return p;
}

void setError(CGerror error, const std::string& detail, Context* context) {
  ErrorState& e = tErrors;
  if (e.first == CG_NO_ERROR) e.first = error;
  e.last = error;
  e.detail = detail;
  // Called with the lock held; the lock is recursive, so they may call back in.
  if (gCallbacks.callback) gCallbacks.callback();
  if (gCallbacks.handler) gCallbacks.handler(toHandle(context), error, gCallbacks.handlerData);
}

}  // namespace cgvk::capi

using namespace cgvk::capi;

extern "C" {

CGerror cgGetError(void) {
  ErrorState& e = tErrors;
  CGerror last = e.last;
  e = ErrorState{};
  return last;
}

CGerror cgGetFirstError(void) {
  ErrorState& e = tErrors;
  CGerror first = e.first;
  e.first = CG_NO_ERROR;
  return first;
}

const char* cgGetErrorString(CGerror error) {
  // A caller may pass any number; reading it as a CGerror outside the
  // enumeration's range would be undefined, so its bits are read as an int.
  int code;
  static_assert(sizeof code == sizeof error);
  std::memcpy(&code, &error, sizeof code);
  const char* text = code >= CG_NO_ERROR && code <= CG_GLSLG_UNCOMBINED_LOAD_ERROR
                         ? errorText(static_cast<CGerror>(code))
                         : nullptr;
  return text ? text : "unknown error code";
}

const char* cgGetLastErrorString(CGerror* error) {
  ErrorState& e = tErrors;
  if (error) *error = e.last;
  std::string text = cgGetErrorString(e.last);
  if (e.last != CG_NO_ERROR && !e.detail.empty()) text += ": " + e.detail;
  e.first = e.last = CG_NO_ERROR;
  e.detail.clear();
  e.text = std::move(text);
  return e.text.c_str();
}

void cgSetErrorCallback(CGerrorCallbackFunc func) {
  Guard g(apiMutex());
  gCallbacks.callback = func;
}

CGerrorCallbackFunc cgGetErrorCallback(void) {
  Guard g(apiMutex());
  return gCallbacks.callback;
}

void cgSetErrorHandler(CGerrorHandlerFunc func, void* data) {
  Guard g(apiMutex());
  gCallbacks.handler = func;
  gCallbacks.handlerData = data;
}

CGerrorHandlerFunc cgGetErrorHandler(void** data) {
  Guard g(apiMutex());
  if (data) *data = gCallbacks.handlerData;
  return gCallbacks.handler;
}

const char* cgGetString(CGenum sname) {
  Guard g(apiMutex());
  if (sname == CG_VERSION) return "3.1.0013 (cgvk " CGVK_VERSION_STRING ")";
  setError(CG_INVALID_ENUMERANT_ERROR, "cgGetString takes CG_VERSION");
  return nullptr;
}

}  // extern "C"
