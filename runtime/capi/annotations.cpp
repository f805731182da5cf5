// Annotations: the `<type name = value; ...>` lists of an effect's
// parameters, techniques and passes as CGannotation handles, their values in
// the type the annotation declares (`float UIMin = 0;` is a float annotation
// of value 0.0, whatever the literal's own type).
#include <cmath>
#include <cstring>

#include "capi/state.h"

namespace cgvk::capi {
namespace {

// The kind of value a declared type holds, by its scalar family.
enum class Family : uint8_t { Float, Int, Bool, String, Other };

Family familyOf(const std::string& type) {
  if (type == "string") return Family::String;
  CGtype t = typeFromString(type.c_str());
  if (t == CG_UNKNOWN_TYPE) return Family::Other;
  auto starts = [&](const char* s) { return type.rfind(s, 0) == 0; };
  if (starts("bool")) return Family::Bool;
  if (starts("int") || starts("uint")) return Family::Int;
  if (starts("float") || starts("half") || starts("fixed")) return Family::Float;
  return Family::Other;
}

Annotation* findAnnotation(CGannotation handle) {
  auto* a = static_cast<Annotation*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::Annotation));
  if (!a)
    setError(CG_INVALID_ANNOTATION_HANDLE_ERROR,
             handle ? "the annotation's effect was destroyed, or the handle was never made" : "the annotation is NULL");
  return a;
}

CGannotation first(const std::vector<Annotation*>* list) {
  return list && !list->empty() ? toHandle(list->front()) : nullptr;
}

CGannotation named(const std::vector<Annotation*>* list, const char* name, Context* ctx) {
  if (!name) {
    setError(CG_INVALID_PARAMETER_ERROR, "the name is NULL", ctx);
    return nullptr;
  }
  if (list)
    for (Annotation* a : *list)
      if (a->read->name == name) return toHandle(a);
  return nullptr;
}

// The annotations of a parameter: an effect parameter's, or none.
const std::vector<Annotation*>* parameterAnnotations(const Param& q) {
  if (!isEffectParameter(q) || q.parent) return nullptr;
  const auto& map = q.program->effect->parameterAnnotations;
  auto it = map.find(q.name);
  return it == map.end() ? nullptr : &it->second;
}

// The values of `a` if it is of `family`, else nullptr; `nvalues` their count.
template <typename T>
const T* values(CGannotation ann, int* nvalues, Family family, const std::vector<T> Annotation::*cache) {
  Guard g(apiMutex());
  Annotation* a = findAnnotation(ann);
  if (nvalues) *nvalues = 0;
  if (!a) return nullptr;
  if (!nvalues) {
    setError(CG_INVALID_PARAMETER_ERROR, "nvalues is NULL", a->effect->context);
    return nullptr;
  }
  const std::vector<T>& v = a->*cache;
  if (familyOf(a->read->type) != family || v.empty()) return nullptr;
  *nvalues = static_cast<int>(v.size());
  return v.data();
}

}  // namespace

std::vector<Annotation*> makeAnnotations(Effect& e, const std::vector<effects::Annotation>& list) {
  std::vector<Annotation*> made;
  for (const effects::Annotation& read : list) {
    auto a = std::make_unique<Annotation>();
    a->effect = &e;
    a->read = &read;
    a->siblings = nullptr;
    for (const effects::Scalar& s : read.value.scalars) {
      a->floats.push_back(static_cast<float>(s.number));
      a->ints.push_back(static_cast<int>(std::trunc(s.number)));
      a->bools.push_back(s.number != 0 ? CG_TRUE : CG_FALSE);
    }
    a->handle = registerObject(Kind::Annotation, a.get());
    made.push_back(a.get());
    e.annotations.push_back(std::move(a));
  }
  return made;
}

void buildAnnotations(Effect& e) {
  for (const effects::Parameter& p : e.read.effect.parameters)
    if (!p.annotations.empty()) e.parameterAnnotations[p.name] = makeAnnotations(e, p.annotations);
  for (const auto& t : e.techniques) {
    t->annotations = makeAnnotations(e, t->technique().annotations);
    for (const auto& p : t->passes) p->annotations = makeAnnotations(e, p->pass().annotations);
  }
  // Each annotation's list, for cgGetNextAnnotation.
  for (auto& [name, list] : e.parameterAnnotations)
    for (Annotation* a : list) a->siblings = &list;
  for (const auto& t : e.techniques) {
    for (Annotation* a : t->annotations) a->siblings = &t->annotations;
    for (const auto& p : t->passes)
      for (Annotation* a : p->annotations) a->siblings = &p->annotations;
  }
}

void dropAnnotations(Effect& e) {
  for (const auto& a : e.annotations) unregisterObject(a->handle);
  e.annotations.clear();
  e.parameterAnnotations.clear();
}

}  // namespace cgvk::capi

using namespace cgvk::capi;

extern "C" {

CGannotation cgGetFirstParameterAnnotation(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? first(parameterAnnotations(*q)) : nullptr;
}

CGannotation cgGetNamedParameterAnnotation(CGparameter param, const char* name) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? named(parameterAnnotations(*q), name, q->program->context) : nullptr;
}

CGannotation cgGetFirstTechniqueAnnotation(CGtechnique tech) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  return t ? first(&t->annotations) : nullptr;
}

CGannotation cgGetNamedTechniqueAnnotation(CGtechnique tech, const char* name) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  return t ? named(&t->annotations, name, t->effect->context) : nullptr;
}

CGannotation cgGetFirstPassAnnotation(CGpass pass) {
  Guard g(apiMutex());
  Pass* p = findPass(pass);
  return p ? first(&p->annotations) : nullptr;
}

CGannotation cgGetNamedPassAnnotation(CGpass pass, const char* name) {
  Guard g(apiMutex());
  Pass* p = findPass(pass);
  return p ? named(&p->annotations, name, p->technique->effect->context) : nullptr;
}

// A .cgfx has no syntax for annotations of the effect itself (NVIDIA's
// runtime makes them with cgCreateEffectAnnotation, which cgvk does not
// offer): an effect read from a file has none.
CGannotation cgGetFirstEffectAnnotation(CGeffect effect) {
  Guard g(apiMutex());
  findEffect(effect);
  return nullptr;
}

CGannotation cgGetNamedEffectAnnotation(CGeffect effect, const char* name) {
  Guard g(apiMutex());
  Effect* e = findEffect(effect);
  return e ? named(nullptr, name, e->context) : nullptr;
}

CGannotation cgGetNextAnnotation(CGannotation ann) {
  Guard g(apiMutex());
  Annotation* a = findAnnotation(ann);
  if (!a) return nullptr;
  const std::vector<Annotation*>& list = *a->siblings;
  for (size_t i = 0; i + 1 < list.size(); ++i)
    if (list[i] == a) return toHandle(list[i + 1]);
  return nullptr;
}

CGbool cgIsAnnotation(CGannotation ann) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(ann), Kind::Annotation) ? CG_TRUE : CG_FALSE;
}

const char* cgGetAnnotationName(CGannotation ann) {
  Guard g(apiMutex());
  Annotation* a = findAnnotation(ann);
  return a ? a->read->name.c_str() : nullptr;
}

CGtype cgGetAnnotationType(CGannotation ann) {
  Guard g(apiMutex());
  Annotation* a = findAnnotation(ann);
  return a ? typeFromString(a->read->type.c_str()) : CG_UNKNOWN_TYPE;
}

const char* cgGetStringAnnotationValue(CGannotation ann) {
  Guard g(apiMutex());
  Annotation* a = findAnnotation(ann);
  if (!a || familyOf(a->read->type) != Family::String) return nullptr;
  return a->read->value.text.c_str();
}

const float* cgGetFloatAnnotationValues(CGannotation ann, int* nvalues) {
  return values(ann, nvalues, Family::Float, &Annotation::floats);
}

const int* cgGetIntAnnotationValues(CGannotation ann, int* nvalues) {
  return values(ann, nvalues, Family::Int, &Annotation::ints);
}

const CGbool* cgGetBoolAnnotationValues(CGannotation ann, int* nvalues) {
  return values(ann, nvalues, Family::Bool, &Annotation::bools);
}

}  // extern "C"
