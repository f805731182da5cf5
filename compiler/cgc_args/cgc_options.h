// cgc's command line: the option table, its parser, profiles and -po options.
//
// Kept out of tools/cgc/main.cpp so the unit tests can drive the parser directly.
// Nothing here reads files or prints; errors come back as one-line messages.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spirv_tools/spirv_tools.h"
#include "cgvk/compiler.h"

namespace cgvk::cgc {

// What a profile makes: SPIR-V, or source text through SPIRV-Cross.
enum class Language : uint8_t { Spirv, Glsl, Hlsl, Msl };

struct Profile {
  const char* name;  // "spirvv"
  Language language;
  Stage stage;
  const char* summary;  // for -help
};

// The supported profiles, in -help order.
const std::vector<Profile>& profiles();
const Profile* findProfile(std::string_view name);
// "spirvv, spirvf, glslv, ..." for error messages.
std::string profileList();
// The stage of one of NVIDIA's hardware or DirectX profiles that cgvk does
// not generate ("arbvp1": Vertex), or nothing for another name.
std::optional<Stage> legacyProfileStage(std::string_view name);
// The profile of `language` for `stage` ("glslv" for Glsl and Vertex), or
// nullptr where the language has none.
const Profile* profileFor(Language language, Stage stage);

// gcc's dependency-output flags (-M -MM -MD -MMD -MP -MF -MT -MQ).
struct DependencyOptions {
  bool only = false;          // -M / -MM: print dependencies instead of compiling
  bool alongside = false;     // -MD / -MMD: write them while compiling
  bool skipSystem = false;    // -MM / -MMD: leave out files under system folders
  bool phonyTargets = false;  // -MP
  std::string file;           // -MF
  std::vector<std::string> targets;  // -MT as given, -MQ already quoted for make
  bool any() const { return only || alongside; }
};

struct Options {
  std::string input;          // "-" reads standard input
  std::string profileName = "spirvv";
  std::string entry = "main";
  std::string output;         // -o
  std::string listing;        // -l
  std::string reflect;        // -reflect
  std::vector<Define> defines;   // -D and -U in command-line order
  std::vector<std::string> includeDirs;
  bool preprocessOnly = false;   // -E
  bool noLineMarkers = false;    // -P
  int optimizationLevel = 1;     // -O0..-O3
  bool quiet = false;
  bool noCode = false;
  bool noEntry = false;
  bool strict = false;
  bool noWarnings = false;
  std::vector<std::string> noWarnCodes;  // -nowarn=N,...: "C7011"
  bool warningsAsErrors = false;
  bool fastMath = false;
  std::vector<std::string> profileOptions;  // -po items, unparsed until the profile is known
  DiagnosticFormat diagnosticFormat = DiagnosticFormat::Cgc;
  DependencyOptions deps;
  bool help = false;
  bool version = false;
  std::vector<std::string> args;  // the command line as given, for the listing header
};

// Parses argv[1..]. Returns nullopt and sets `error` for a malformed command
// line (an unknown option, a missing or bad argument, no or two input files),
// which cgc answers with exit status 2.
std::optional<Options> parseCommandLine(const std::vector<std::string>& args, std::string* error);

// What the profile and its -po options resolve to.
struct Target {
  const Profile* profile = nullptr;
  spirv_tools::TargetEnv env = spirv_tools::TargetEnv::Vulkan1_0;
  spirv_tools::CrossOptions cross;
  // Geometry profiles: -po Vertices=, Invocations= and the primitive words.
  uint32_t geometryVertices = 0;
  uint32_t geometryInvocations = 1;
  std::optional<InputPrimitive> geometryInput;
  std::optional<OutputPrimitive> geometryOutput;
  // Tessellation profiles: -po Vertices= (a control program's output
  // control points) and the words (-po PATCH_16, -po QUADS).
  uint32_t tessVertices = 0;
  std::vector<std::string> tessellationWords;
};

enum class TargetError : uint8_t { None, UnknownProfile, BadProfileOption };

// Resolves -profile and -po. An unknown or unsupported profile is an error in
// the program's build (exit status 1); a -po item that does not parse or does
// not apply to the profile is a malformed command line (exit status 2).
TargetError resolveTarget(const Options& options, Target* target, std::string* error);

// The CompileOptions the library gets for these options.
CompileOptions compileOptions(const Options& options, const Target& target);

// `cgc -help`: every option and profile.
std::string helpText();

// Make-quoting for -MQ and for dependency names ($ -> $$, blank -> '\ ', # -> \#).
std::string quoteForMake(std::string_view text);

}  // namespace cgvk::cgc
