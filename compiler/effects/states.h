// The standard states of grammar/effect_states.def as a table: which a pass
// or a sampler_state may assign, with what values.
#pragma once

#include <string_view>
#include <vector>

#include "effects/effect.h"

namespace cgvk::effects {

struct StateInfo {
  enum class Kind : uint8_t { Bool, Int, Float, Sampler, Texture, Program };
  // What a Vulkan runtime does with it (the table's Vulkan column).
  enum class Vulkan : uint8_t { Mapped, Sampler, Binding, Ignored, Refused, Program };
  const char* name;
  Kind kind;
  uint8_t minValues, maxValues;
  bool indexed;
  const char* enumerants;  // space-separated spellings, or "" (numbers and bools only)
  Domain domain;           // Program states
  Vulkan vulkan;
  const char* how;       // the pipeline or sampler field, or why it is ignored or refused
  const char* accepted;  // Refused: the one value that passes ("false"), or ""
};

// The state called `name` (without regard to case) a pass (samplerState
// false) or a sampler_state block assigns; nullptr for none.
const StateInfo* findState(std::string_view name, bool samplerState);

// The canonical spelling of enumerant `name` of the state's set (without
// regard to case), or an empty view.
std::string_view findEnumerant(const StateInfo& state, std::string_view name);

// "int2", "bool4", "float4x4" for error messages.
std::string stateTypeName(const StateInfo& state);

// Sets the statement's targetProfile (cgvk's profile for its domain) from
// the profile written: `latest`, a profile of cgc's (spirvv, glslf) or one of
// NVIDIA's (vp40, arbfp1, gp4gp, vs_3_0: grammar/profiles.def). A profile of
// another domain, or one nobody knows, is an error; a domain cgvk has no
// profile for leaves targetProfile empty and says why in `refused`.
bool resolveProfile(CompileStatement& c, std::string* error);

// The function compile statement `c` calls: a definition whose head names the
// statement's profile (`gp5tcp PATCH_16 void main(...)`, Cg's profile-qualified
// functions), else the first of its name; nullptr for none.
const Function* entryFunction(const std::vector<Function>& functions, const CompileStatement& c);

bool equalsNoCase(std::string_view a, std::string_view b);

}  // namespace cgvk::effects
