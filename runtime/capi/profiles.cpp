// The Cg API's profiles: each CGprofile value and its name (NVIDIA's values
// for NVIDIA's names), and the cgc profile a program of it compiles under
// (compiler/cgc_args, from grammar/profiles.def): the profile itself, or for
// NVIDIA's OpenGL assembly profiles the GLSL profile of their stage.
#include <iterator>

#include "capi/state.h"

namespace cgvk::capi {
namespace {

struct ProfileName {
  CGprofile profile;
  const char* name;
};
// cgc's profiles first, then NVIDIA's OpenGL names; of two names of one
// value (gp4fp, gpu_fp) the first is the one cgGetProfileString gives.
constexpr ProfileName kProfileNames[] = {
    {CG_PROFILE_SPIRVV, "spirvv"},   {CG_PROFILE_SPIRVF, "spirvf"},   {CG_PROFILE_SPIRVG, "spirvg"},
    {CG_PROFILE_SPIRVTC, "spirvtc"}, {CG_PROFILE_SPIRVTE, "spirvte"}, {CG_PROFILE_GLSLV, "glslv"},
    {CG_PROFILE_GLSLF, "glslf"},     {CG_PROFILE_GLSLG, "glslg"},     {CG_PROFILE_GLSLTC, "glsltc"},
    {CG_PROFILE_GLSLTE, "glslte"},   {CG_PROFILE_HLSLV, "hlslv"},     {CG_PROFILE_HLSLF, "hlslf"},
    {CG_PROFILE_MSLV, "mslv"},       {CG_PROFILE_MSLF, "mslf"},
    {CG_PROFILE_ARBVP1, "arbvp1"},   {CG_PROFILE_ARBFP1, "arbfp1"},   {CG_PROFILE_VP20, "vp20"},
    {CG_PROFILE_FP20, "fp20"},       {CG_PROFILE_VP30, "vp30"},       {CG_PROFILE_FP30, "fp30"},
    {CG_PROFILE_VP40, "vp40"},       {CG_PROFILE_FP40, "fp40"},       {CG_PROFILE_GP4VP, "gp4vp"},
    {CG_PROFILE_GP4FP, "gp4fp"},     {CG_PROFILE_GP4GP, "gp4gp"},     {CG_PROFILE_GP5VP, "gp5vp"},
    {CG_PROFILE_GP5FP, "gp5fp"},     {CG_PROFILE_GP5GP, "gp5gp"},     {CG_PROFILE_GP5TCP, "gp5tcp"},
    {CG_PROFILE_GP5TEP, "gp5tep"},   {CG_PROFILE_GPU_VP, "gpu_vp"},   {CG_PROFILE_GPU_FP, "gpu_fp"},
    {CG_PROFILE_GPU_GP, "gpu_gp"},
};

}  // namespace

const char* profileName(CGprofile profile) {
  for (const ProfileName& p : kProfileNames)
    if (p.profile == profile) return p.name;
  return nullptr;
}

CGprofile profileNamed(std::string_view name) {
  for (const ProfileName& p : kProfileNames)
    if (name == p.name) return p.profile;
  return CG_PROFILE_UNKNOWN;
}

const cgc::Profile* compileProfile(CGprofile profile) {
  const char* name = profileName(profile);
  if (!name) return nullptr;
  if (const cgc::Profile* p = cgc::findProfile(name)) return p;
  std::optional<Stage> stage = cgc::legacyProfileStage(name);
  return stage ? cgc::profileFor(cgc::Language::Glsl, *stage) : nullptr;
}

std::string profileNames() {
  std::string names;
  for (const ProfileName& p : kProfileNames) {
    const bool last = &p == std::end(kProfileNames) - 1;
    names += std::string(names.empty() ? "" : last ? " and " : ", ") + p.name;
  }
  return names;
}

}  // namespace cgvk::capi
