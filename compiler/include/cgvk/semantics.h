// Cg's varying semantics, from the one table of them (grammar/semantics.def):
// what the compiler binds each semantic to and what the runtime compares
// and looks up, so that both spell and place a semantic the same way.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "cgvk/reflection.h"

namespace cgvk {

// Where a semantic is used: a stage and a direction.
enum class SemanticUse : uint8_t {
  VertexIn, VertexOut, FragmentIn, FragmentOut, GeometryIn, GeometryOut,
  TessControlIn, TessControlOut, TessEvalIn, TessEvalOut
};

// The use of a varying of `stage`, an output or an input: what its semantic is
// resolved for (grammar/semantics.def). A new stage adds its case here.
inline SemanticUse semanticUse(Stage stage, bool output) {
  switch (stage) {
    case Stage::Vertex: return output ? SemanticUse::VertexOut : SemanticUse::VertexIn;
    case Stage::Fragment: return output ? SemanticUse::FragmentOut : SemanticUse::FragmentIn;
    case Stage::Geometry: return output ? SemanticUse::GeometryOut : SemanticUse::GeometryIn;
    case Stage::TessControl: return output ? SemanticUse::TessControlOut : SemanticUse::TessControlIn;
    case Stage::TessEval: return output ? SemanticUse::TessEvalOut : SemanticUse::TessEvalIn;
  }
  return SemanticUse::VertexIn;
}

struct SemanticInfo {
  std::string canonical;  // "POSITION", "TEXCOORD1", "COLOR0"
  int32_t location = -1;  // the Vulkan location; -1 for a built-in
  std::string builtin;    // "Position", ... or ""
  uint32_t index = 0;     // the semantic's index (CLP3: 3)
};

// Resolves a semantic as written (case-insensitive, aliases allowed) for one
// use; nullopt when the semantic is unknown or not available there. `known`,
// where given, tells which: true when the name exists in some other use.
std::optional<SemanticInfo> resolveSemantic(std::string_view written, SemanticUse use, bool* known = nullptr);

// A semantic as written, spelled the same way whatever the stage: upper
// case, aliases folded (DIFFUSE is COLOR0, TEX3 TEXCOORD3, VPOS WPOS, DEPR
// DEPTH), an indexed base with its index (COLOR is COLOR0) and another
// without (POSITION0 is POSITION).
struct SemanticName {
  std::string canonical;  // a name the table lacks: upper case, aliases folded
  std::string base;       // "TEXCOORD" of TEXCOORD3; the whole name where the table lacks it
  uint32_t index = 0;
  bool known = false;     // the table has the base with that index in some use
};
SemanticName nameSemantic(std::string_view written);

// nameSemantic(written).canonical: two spellings name one semantic when
// these are equal.
std::string canonicalSemantic(std::string_view written);

// The semantic a built-in (a SPIR-V BuiltIn's name, "FragCoord") stands for
// in `use`, canonically spelled ("WPOS"); empty when none does.
std::string builtinSemantic(std::string_view builtin, SemanticUse use);

// The semantic bound to Vulkan location `location` in `use` ("COLOR2" for a
// fragment output at 2), the table's first where several share it; empty
// when none is.
std::string semanticAtLocation(int32_t location, SemanticUse use);

}  // namespace cgvk
