// The names that give a sampler or a uniform its meaning
// (slang_reflection.cpp): the texture semantics and their size uniforms,
// the built-in uniforms with the types RetroArch requires, and the names a
// preset adds (pass aliases and lookup textures, slang_process.cpp).
#pragma once

#include "target.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slang_check {

enum class TextureSemantic { Original, Source, OriginalHistory, PassOutput, PassFeedback, User };
const char* textureSemanticName(TextureSemantic semantic);

struct TextureRef {
  TextureSemantic semantic = TextureSemantic::Source;
  unsigned index = 0;
};
std::string describe(const TextureRef& ref);  // "Source", "PassOutput1"

enum class ScalarKind { Float, Int, UInt };

struct UniformType {
  ScalarKind kind = ScalarKind::Float;
  unsigned vecsize = 1;
  unsigned columns = 1;
};
bool operator==(const UniformType& a, const UniformType& b);
std::string glslTypeName(const UniformType& type);  // "mat4", "vec4", "uint", ...

struct BuiltinUniform {
  std::string name;
  UniformType type;
  bool newerThan1_14 = false;
};
// In slang_reflection.cpp's order; Target::RetroArch1_14 gives the five of 1.14.
std::vector<BuiltinUniform> builtinUniforms(Target target);
std::optional<BuiltinUniform> findBuiltinUniform(const std::string& name, Target target);

inline const UniformType kFloat{ScalarKind::Float, 1, 1};
inline const UniformType kVec4{ScalarKind::Float, 4, 1};

struct NameMatch {
  std::optional<TextureRef> ref;  // how RetroArch reads the name, when it does
  std::string problem;            // set when the index is not plain decimal
};
// Samplers: Original, Source, OriginalHistory#, PassOutput#, PassFeedback#, User#.
NameMatch matchTextureName(const std::string& name);
// Size uniforms: OriginalSize, SourceSize, OriginalHistorySize#,
// PassOutputSize#, PassFeedbackSize#, UserSize#.
NameMatch matchTextureSizeName(const std::string& name);

// The names a preset adds: for each pass alias NAME (of passes 0..current),
// NAME and NAMEFeedback as samplers, NAMESize and NAMEFeedbackSize as size
// uniforms; for each lookup texture ID, ID and IDSize. RetroArch looks these
// up before the built-in names.
struct PresetNames {
  std::map<std::string, TextureRef> textures;
  std::map<std::string, TextureRef> sizes;
  // False (and a message naming the clash) when a name is already taken.
  bool addAlias(const std::string& alias, unsigned pass, std::string& clash);
  bool addLut(const std::string& id, unsigned index, std::string& clash);
};

}  // namespace slang_check
