// The standard library's functions, from grammar/stdlib.def.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cgvk {

enum class BuiltinFn : uint16_t {
  None = 0,
#define BUILTIN(id, name, sig, flags, fop, iop) id,
#include "stdlib.def"
#undef BUILTIN
  Mul,      // resolved by hand: every vector/matrix shape pairing
  Texture,  // tex1D..texRECT with proj/lod/bias/grad and shadow forms (sema/check_texture.cpp)
  EmitVertex,    // a geometry program's emitVertex(v : SEMANTIC, ...) (sema/check_geometry.cpp)
  RestartStrip,  // and restartStrip()
  Count
};

// The texture functions' forms (Cg 3.1 standard library, "Texture map functions").
enum class TexForm : uint8_t { Plain, Proj, Lod, Bias, Grad, Fetch, Size };

// INT: T may be int, picking intOp; BITS: T and V are int or uint only,
// keeping the argument's signedness (the gp5 bit functions); NOMATRIX: no
// matrix form (grammar/stdlib.def).
enum BuiltinFlags : uint8_t { NONE = 0, INT = 1, FRAG = 2, GLSL = 4, BITS = 8, NOMATRIX = 16 };

struct BuiltinInfo {
  BuiltinFn id;
  const char* name;
  const char* signature;
  uint8_t flags;
  uint32_t floatOp;  // GLSL.std.450 instruction, 0 when lowering spells it out
  uint32_t intOp;
};

// A signature's pieces: "T(T,&T)" is result "T", params {"T", "&T"}.
struct BuiltinSignature {
  std::string result;
  std::vector<std::string> params;
};

const BuiltinInfo& builtinInfo(BuiltinFn fn);
// `fn`'s signature, split once for the whole table.
const BuiltinSignature& builtinSignature(BuiltinFn fn);
// Every table entry with this name (overloads), in table order; empty if none.
const std::vector<const BuiltinInfo*>& builtinsNamed(std::string_view name);
// Whether parameter `i` of `fn` is an out parameter (`&T` in its signature).
bool builtinOutParam(BuiltinFn fn, size_t i);
bool isBuiltinName(std::string_view name);
// For a GLSL spelling (flag GLSL): what Cg has instead, for warning CV100.
const char* glslSpellingNote(std::string_view name);

}  // namespace cgvk
