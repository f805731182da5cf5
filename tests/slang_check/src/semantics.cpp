#include "semantics.h"

#include <cstdlib>

namespace slang_check {

const char* textureSemanticName(TextureSemantic semantic) {
  switch (semantic) {
    case TextureSemantic::Original: return "Original";
    case TextureSemantic::Source: return "Source";
    case TextureSemantic::OriginalHistory: return "OriginalHistory";
    case TextureSemantic::PassOutput: return "PassOutput";
    case TextureSemantic::PassFeedback: return "PassFeedback";
    case TextureSemantic::User: return "User";
  }
  return "?";
}

std::string describe(const TextureRef& ref) {
  std::string name = textureSemanticName(ref.semantic);
  if (ref.semantic == TextureSemantic::Original || ref.semantic == TextureSemantic::Source) return name;
  return name + std::to_string(ref.index);
}

bool operator==(const UniformType& a, const UniformType& b) {
  return a.kind == b.kind && a.vecsize == b.vecsize && a.columns == b.columns;
}

std::string glslTypeName(const UniformType& type) {
  std::string scalar = type.kind == ScalarKind::Float ? "float" : type.kind == ScalarKind::Int ? "int" : "uint";
  std::string prefix = type.kind == ScalarKind::Float ? "" : type.kind == ScalarKind::Int ? "i" : "u";
  if (type.columns > 1) {
    std::string m = prefix + "mat" + std::to_string(type.columns);
    if (type.columns != type.vecsize) m += "x" + std::to_string(type.vecsize);
    return m;
  }
  if (type.vecsize > 1) return prefix + "vec" + std::to_string(type.vecsize);
  return scalar;
}

std::vector<BuiltinUniform> builtinUniforms(Target target) {
  const UniformType uint1{ScalarKind::UInt, 1, 1};
  std::vector<BuiltinUniform> all = {
      // RetroArch 1.14 (slang_reflection.cpp: semantic_uniform_names).
      {"MVP", {ScalarKind::Float, 4, 4}, false},
      {"OutputSize", kVec4, false},
      {"FinalViewportSize", kVec4, false},
      {"FrameCount", uint1, false},
      {"FrameDirection", {ScalarKind::Int, 1, 1}, false},
      // Later RetroArch (1.15: Rotation; later: the rest).
      {"FrameTimeDelta", uint1, true},
      {"OriginalFPS", kFloat, true},
      {"Rotation", uint1, true},
      {"OriginalAspect", kFloat, true},
      {"OriginalAspectRotated", kFloat, true},
      {"TotalSubFrames", uint1, true},
      {"CurrentSubFrame", uint1, true},
  };
  if (target == Target::Latest) return all;
  std::vector<BuiltinUniform> old;
  for (const BuiltinUniform& u : all)
    if (!u.newerThan1_14) old.push_back(u);
  return old;
}

std::optional<BuiltinUniform> findBuiltinUniform(const std::string& name, Target target) {
  for (const BuiltinUniform& u : builtinUniforms(target))
    if (u.name == name) return u;
  return std::nullopt;
}

namespace {

struct Pattern {
  const char* name;
  TextureSemantic semantic;
  bool array;
};

// RetroArch compares the whole name for Original and Source and a prefix for
// the arrays, reading the rest with strtoul(rest, 0): "PassOutput" alone is
// PassOutput0, "PassOutput010" is PassOutput8 (octal), "UserLUT" is User0.
// The checker takes the arrays' index only as plain decimal digits.
NameMatch match(const std::string& name, const Pattern* patterns, size_t count) {
  NameMatch out;
  for (size_t i = 0; i < count; ++i) {
    const Pattern& p = patterns[i];
    std::string stem = p.name;
    if (!p.array) {
      if (name == stem) {
        out.ref = TextureRef{p.semantic, 0};
        return out;
      }
      continue;
    }
    if (name.compare(0, stem.size(), stem) != 0) continue;
    std::string rest = name.substr(stem.size());
    unsigned index = unsigned(std::strtoul(rest.c_str(), nullptr, 0));
    out.ref = TextureRef{p.semantic, index};
    bool digits = !rest.empty() && rest.find_first_not_of("0123456789") == std::string::npos;
    bool plain = digits && (rest == "0" || rest[0] != '0');
    if (!plain)
      out.problem = "'" + name + "' has no plain decimal index after '" + stem + "'; RetroArch reads it as " +
                    stem + std::to_string(index);
    return out;
  }
  return out;
}

}  // namespace

NameMatch matchTextureName(const std::string& name) {
  static const Pattern patterns[] = {
      {"Original", TextureSemantic::Original, false},
      {"Source", TextureSemantic::Source, false},
      {"OriginalHistory", TextureSemantic::OriginalHistory, true},
      {"PassOutput", TextureSemantic::PassOutput, true},
      {"PassFeedback", TextureSemantic::PassFeedback, true},
      {"User", TextureSemantic::User, true},
  };
  return match(name, patterns, std::size(patterns));
}

NameMatch matchTextureSizeName(const std::string& name) {
  static const Pattern patterns[] = {
      {"OriginalSize", TextureSemantic::Original, false},
      {"SourceSize", TextureSemantic::Source, false},
      {"OriginalHistorySize", TextureSemantic::OriginalHistory, true},
      {"PassOutputSize", TextureSemantic::PassOutput, true},
      {"PassFeedbackSize", TextureSemantic::PassFeedback, true},
      {"UserSize", TextureSemantic::User, true},
  };
  return match(name, patterns, std::size(patterns));
}

namespace {

bool addUnique(std::map<std::string, TextureRef>& map, const std::string& name, TextureRef ref, std::string& clash) {
  auto [it, inserted] = map.emplace(name, ref);
  if (!inserted) {
    clash = "'" + name + "' is already " + describe(it->second) + "'s name";
    return false;
  }
  return true;
}

}  // namespace

bool PresetNames::addAlias(const std::string& alias, unsigned pass, std::string& clash) {
  return addUnique(textures, alias, {TextureSemantic::PassOutput, pass}, clash) &&
         addUnique(sizes, alias + "Size", {TextureSemantic::PassOutput, pass}, clash) &&
         addUnique(textures, alias + "Feedback", {TextureSemantic::PassFeedback, pass}, clash) &&
         addUnique(sizes, alias + "FeedbackSize", {TextureSemantic::PassFeedback, pass}, clash);
}

bool PresetNames::addLut(const std::string& id, unsigned index, std::string& clash) {
  return addUnique(textures, id, {TextureSemantic::User, index}, clash) &&
         addUnique(sizes, id + "Size", {TextureSemantic::User, index}, clash);
}

}  // namespace slang_check
