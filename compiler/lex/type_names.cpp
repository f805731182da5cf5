// Built-in type names over grammar/types.def; see type_names.h.
#include "lex/type_names.h"

namespace cgvk {

namespace {

struct Scalar {
  std::string_view spelling;
  ScalarKind kind;
};
constexpr Scalar kScalars[] = {
#define SCALAR_TYPE(spelling, kind) {spelling, ScalarKind::kind},
#define SAMPLER_TYPE(spelling, dim)
#define OTHER_TYPE(spelling, kind)
#define GLSL_TYPE_PREFIX(glsl, cg, matrix)
#include "types.def"
#undef SCALAR_TYPE
#undef SAMPLER_TYPE
#undef OTHER_TYPE
#undef GLSL_TYPE_PREFIX
};

struct Other {
  std::string_view spelling;
  BuiltinTypeName::Kind kind;
  SamplerDim dim;
};
constexpr Other kOthers[] = {
#define SCALAR_TYPE(spelling, kind)
#define SAMPLER_TYPE(spelling, dim) {spelling, BuiltinTypeName::Kind::Sampler, SamplerDim::dim},
#define OTHER_TYPE(spelling, kind) {spelling, BuiltinTypeName::Kind::kind, SamplerDim::Dim2D},
#define GLSL_TYPE_PREFIX(glsl, cg, matrix)
#include "types.def"
#undef SCALAR_TYPE
#undef SAMPLER_TYPE
#undef OTHER_TYPE
#undef GLSL_TYPE_PREFIX
};

struct GlslPrefix {
  std::string_view glsl;
  std::string_view cg;
  bool matrix;
};
constexpr GlslPrefix kGlslPrefixes[] = {
#define SCALAR_TYPE(spelling, kind)
#define SAMPLER_TYPE(spelling, dim)
#define OTHER_TYPE(spelling, kind)
#define GLSL_TYPE_PREFIX(glsl, cg, matrix) {glsl, cg, matrix},
#include "types.def"
#undef SCALAR_TYPE
#undef SAMPLER_TYPE
#undef OTHER_TYPE
#undef GLSL_TYPE_PREFIX
};

struct GlslType {
  std::string_view glsl, cg;
};
constexpr GlslType kGlslTypes[] = {
#define SCALAR_TYPE(spelling, kind)
#define SAMPLER_TYPE(spelling, dim)
#define OTHER_TYPE(spelling, kind)
#define GLSL_TYPE_PREFIX(glsl, cg, matrix)
#define GLSL_TYPE(glsl, cg) {glsl, cg},
#include "types.def"
#undef SCALAR_TYPE
#undef SAMPLER_TYPE
#undef OTHER_TYPE
#undef GLSL_TYPE_PREFIX
#undef GLSL_TYPE
};

// A size digit within [low, 4] (Cg's vectors and matrices have 1 to 4, GLSL's 2 to 4).
bool size(char c, char low) { return c >= low && c <= '4'; }

}  // namespace

std::optional<BuiltinTypeName> builtinTypeName(std::string_view name) {
  for (const Other& o : kOthers)
    if (name == o.spelling) {
      BuiltinTypeName t;
      t.kind = o.kind;
      t.dim = o.dim;
      return t;
    }
  for (const Scalar& s : kScalars) {
    if (name.substr(0, s.spelling.size()) != s.spelling) continue;
    std::string_view shape = name.substr(s.spelling.size());
    BuiltinTypeName t;
    t.scalar = s.kind;
    if (shape.empty()) return t;
    if (shape.size() == 1 && size(shape[0], '1')) {
      t.kind = BuiltinTypeName::Kind::Vector;
      t.cols = static_cast<uint32_t>(shape[0] - '0');
      return t;
    }
    if (shape.size() == 3 && size(shape[0], '1') && shape[1] == 'x' && size(shape[2], '1')) {
      t.kind = BuiltinTypeName::Kind::Matrix;
      t.rows = static_cast<uint32_t>(shape[0] - '0');
      t.cols = static_cast<uint32_t>(shape[2] - '0');
      return t;
    }
  }
  return std::nullopt;
}

std::string_view scalarBaseName(ScalarKind kind) {
  for (const Scalar& s : kScalars)
    if (s.kind == kind) return s.spelling;
  return "float";
}

std::string_view samplerTypeName(SamplerDim dim) {
  for (const Other& o : kOthers)
    if (o.kind == BuiltinTypeName::Kind::Sampler && o.dim == dim) return o.spelling;
  return "sampler";
}

std::string glslTypeName(std::string_view name) {
  for (const GlslType& t : kGlslTypes)
    if (name == t.glsl) return std::string(t.cg);
  // GLSL's matCxR has C columns of R rows; Cg's floatCxR has C rows of R:
  // the same shape seen transposed, as SPIR-V tools map HLSL's float2x3 to
  // GLSL's mat2x3, so constructors written for one fit the other.
  for (const GlslPrefix& p : kGlslPrefixes) {
    if (name.substr(0, p.glsl.size()) != p.glsl) continue;
    std::string_view rest = name.substr(p.glsl.size());
    if (rest.size() == 1 && size(rest[0], '2'))
      return std::string(p.cg) + rest[0] + (p.matrix ? std::string("x") + rest[0] : "");
    if (p.matrix && rest.size() == 3 && size(rest[0], '2') && rest[1] == 'x' && size(rest[2], '2'))
      return std::string(p.cg) + std::string(rest);
  }
  return "";
}

}  // namespace cgvk
