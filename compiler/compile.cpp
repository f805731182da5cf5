// The whole compile, as one short function: preprocess -> parse -> check ->
// lower -> validate -> optimize. Each phase lives in its own folder.
#include <algorithm>
#include <string>

#include "spirv_tools/spirv_tools.h"
#include "cgvk/compiler.h"
#include "diag/diag.h"
#include "preprocess/preprocess.h"
#include "sema/sema.h"
#include "lower/lower.h"
#include "syntax/parser.h"

namespace cgvk {

namespace {

// Limits a source file to what a shader could plausibly be; a larger input
// is refused before any phase allocates per byte.
constexpr size_t kMaxSourceBytes = SourceManager::kMaxFileBytes;

struct Session {
  SourceManager sm;
  DiagList diags{sm};
  uint32_t file = 0;

  Session(std::string_view source, std::string_view fileName, const CompileOptions& o) {
    diags.noWarnings = o.noWarnings;
    diags.warningsAsErrors = o.warningsAsErrors;
    // A refused source is not kept: its line table alone would be large.
    bool tooLarge = source.size() > kMaxSourceBytes;
    file = sm.add(std::string(fileName), tooLarge ? std::string() : std::string(source));
    if (tooLarge)
      diags.report(DiagId::LimitExceeded, Loc{},
                   "source file is larger than the limit of " + std::to_string(kMaxSourceBytes >> 20) + " MiB");
  }
};

// Pragmas cgc and its users' tools knew (grammar/pragmas.def); others are
// ignored with C0106.
constexpr std::string_view kKnownPragmas[] = {
#define PRAGMA(name, what) name,
#include "pragmas.def"
#undef PRAGMA
};

void warnUnknownPragmas(const PreprocessResult& pp, DiagList& diags) {
  for (const Pragma& p : pp.pragmas) {
    if (p.tokens.empty()) continue;
    std::string_view name = p.tokens[0].text;
    bool known = false;
    for (std::string_view k : kKnownPragmas) known |= name == k;
    if (!known)
      diags.report(DiagId::UnknownPragma, p.tokens[0].where(), "unknown pragma '" + std::string(name) + "' ignored",
                   static_cast<uint32_t>(name.size()));
  }
}

PreprocessOptions ppOptions(const CompileOptions& o) {
  PreprocessOptions p;
  p.defines = o.defines;
  p.includeDirs = o.includeDirs;
  return p;
}

// The phases, in order; compile() adds the guard around them.
CompileResult compilePhases(std::string_view source, std::string_view fileName, const CompileOptions& options) {
  CompileResult result;
  Session s(source, fileName, options);
  // Moved out, not copied: the result holds the module and the reflection.
  auto done = [&] {
    result.diagnostics = s.diags.take();
    if (hasErrors(result.diagnostics)) result.spirv.clear();
    return std::move(result);
  };
  if (s.diags.hasErrors()) return done();

  PreprocessResult pp = preprocess(s.sm, s.file, ppOptions(options), s.diags);
  result.includedFiles = std::move(pp.includedFiles);
  if (s.diags.hasErrors()) return done();

  warnUnknownPragmas(pp, s.diags);

  // After syntax errors the rest of the program is still checked, for more
  // errors in one run; the entry point is then not required (it may be what failed).
  std::unique_ptr<TranslationUnit> tu = parse(std::move(pp.tokens), s.diags);
  bool syntaxErrors = s.diags.hasErrors();

  TypeTable types;
  SemaOptions sema;
  sema.entry = options.entry;
  sema.stage = options.stage;
  sema.checkEntry = !options.noEntry && !syntaxErrors;
  sema.geometryVertices = options.geometryVertices;
  sema.geometryInvocations = options.geometryInvocations;
  sema.geometryInput = options.geometryInput;
  sema.geometryOutput = options.geometryOutput;
  sema.tessVertices = options.tessVertices;
  sema.tessellationWords = options.tessellationWords;
  std::unique_ptr<EntryInterface> iface = check(*tu, types, sema, s.diags);
  if (!iface || s.diags.hasErrors() || options.noEntry || syntaxErrors) return done();
  if (options.stage != Stage::Vertex && options.vertexMode != VertexOutputMode::Graphics) {
    s.diags.report(DiagId::UnsupportedFeature, Loc{}, "transform feedback and compute batch modes are for vertex programs");
    return done();
  }

  if (options.computeVertices > 4 || options.computeVertices == 3) {
    s.diags.report(DiagId::UnsupportedFeature, Loc{},
                   "computeVertices is " + std::to_string(options.computeVertices) +
                       "; an invocation runs 1, 2 or 4 vertices (0 takes 1)");
    return done();
  }

  LowerOptions lowering;
  lowering.vertexMode = options.vertexMode;
  lowering.computeVertices = std::max(1u, options.computeVertices);
  lowering.computeWideStores = options.computeWideStores;
  if (options.computeLocalSize != 0) lowering.computeLocalSize = options.computeLocalSize;
  lowering.inlineCalls = options.optimizationLevel > 0;
  std::vector<uint32_t> spirv = lower(*tu, *iface, types, lowering, s.diags, &result.reflection);
  if (s.diags.hasErrors() || spirv.empty()) return done();

  auto env = spirv_tools::parseTargetEnv(options.targetEnv);
  if (!env) {
    s.diags.report(DiagId::UnsupportedFeature, Loc{},
                   "unknown target environment '" + options.targetEnv + "'; use vulkan1.0, vulkan1.1, vulkan1.2 or vulkan1.3");
    return done();
  }
  std::string message;
  bool invalid = false;
  bool ok = options.validate
                ? spirv_tools::validateAndOptimize(spirv, options.optimizationLevel, *env, &message, &invalid)
                : spirv_tools::optimizeUnvalidated(spirv, options.optimizationLevel, *env, &message);
  if (!ok) {
    s.diags.internal(Loc{}, (invalid ? "the generated SPIR-V fails validation: " : "optimization failed: ") + message);
    return done();
  }
  result.spirv = std::move(spirv);
  return done();
}

}  // namespace

CompileResult compile(std::string_view source, std::string_view fileName, const CompileOptions& options) {
  // No input may end the host program: an exception escaping a phase is a
  // bug of ours, reported as an internal error like any other.
  try {
    return compilePhases(source, fileName, options);
  } catch (const std::exception& e) {
    SourceManager sm;
    DiagList diags{sm};
    sm.add(std::string(fileName), std::string());
    diags.internal(Loc{}, std::string("unexpected exception: ") + e.what());
    CompileResult r;
    r.diagnostics = diags.take();
    return r;
  }
}

CompileResult compileFile(const std::string& path, const CompileOptions& options) {
  // Reads one byte past the limit at most, so that compile() reports it and
  // a file that never ends (/dev/zero) does not exhaust memory.
  std::string text;
  if (readFile(path, kMaxSourceBytes, &text) == ReadStatus::Unreadable) {
    CompileResult r;
    Diagnostic d;
    d.severity = diagInfo(DiagId::CannotReadFile).severity;
    d.code = diagInfo(DiagId::CannotReadFile).code;
    d.location.file = path;
    d.message = "cannot read input file '" + path + "'";
    r.diagnostics.push_back(d);
    return r;
  }
  return compile(text, path, options);
}

PreprocessOutput preprocessOnly(std::string_view source, std::string_view fileName, const CompileOptions& options,
                                bool lineMarkers) {
  PreprocessOutput out;
  Session s(source, fileName, options);
  if (!s.diags.hasErrors()) {
    PreprocessResult pp = preprocess(s.sm, s.file, ppOptions(options), s.diags);
    out.includedFiles = pp.includedFiles;
    if (!s.diags.hasErrors()) out.text = tokensToText(s.sm, pp.tokens, lineMarkers);
  }
  out.diagnostics = s.diags.take();
  return out;
}

std::string disassemble(const std::vector<uint32_t>& spirv) { return spirv_tools::disassemble(spirv); }

const char* versionString() { return CGVK_VERSION; }

}  // namespace cgvk
