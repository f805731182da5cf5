// cgc's command, start to finish: parse the command line, read the input,
// then preprocess only (-E, -M) or compile, check, and write the program,
// listing, reflection and dependency files the options ask for.
#include "cgc_driver.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "spirv_tools/spirv_tools.h"
#include "cgvk/compiler.h"
#include "cgc_args/cgc_listing.h"
#include "cgc_args/cgc_options.h"
#include "diag/diag.h"
#include "effects/effect.h"
#include "source/source.h"

namespace cgvk::cgc {

namespace {

void commandError(std::ostream& err, const std::string& message) { err << "cgc: error: " << message << "\n"; }

bool fail(std::string* error, std::string text) {
  *error = std::move(text);
  return false;
}

// Reads the program, at most SourceManager::kMaxFileBytes of it: /dev/zero
// or an endless pipe must end in an error, not in memory exhaustion.
bool readInput(const Options& o, std::istream& in, std::string* text, std::string* error) {
  constexpr size_t kMax = SourceManager::kMaxFileBytes;
  const std::string tooLarge = "input '" + o.input + "' is larger than the limit of " +
                               std::to_string(kMax >> 20) + " MiB";
  if (o.input == "-") {
    text->clear();
    char chunk[1 << 16];
    while (text->size() <= kMax && in.read(chunk, sizeof chunk).gcount() > 0)
      text->append(chunk, static_cast<size_t>(in.gcount()));
    if (in.bad()) return fail(error, "cannot read standard input");
    if (text->size() > kMax) return fail(error, tooLarge);
    return true;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(o.input, ec))
    return fail(error, "cannot read input file '" + o.input + "': it is a directory");
  switch (readFile(o.input, kMax, text)) {
    case ReadStatus::Ok: return true;
    case ReadStatus::TooLarge: return fail(error, tooLarge);
    case ReadStatus::Unreadable: break;
  }
  return fail(error, "cannot read input file '" + o.input + "': " + std::strerror(errno));
}

// The name diagnostics and #line markers give the input.
std::string displayName(const Options& o) { return o.input == "-" ? "<stdin>" : o.input; }

bool writeFile(const std::string& path, const std::string& bytes, std::string* error) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (f) f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) {
    *error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  return true;
}

// Applies -nowarn=, -nowarn, -strict and -Werror, in that order, so that a
// warning switched off stays off under -Werror.
void filterDiagnostics(const Options& o, std::vector<Diagnostic>& diags) {
  std::erase_if(diags, [&](const Diagnostic& d) {
    if (d.severity != Severity::Warning) return false;
    return o.noWarnings || std::find(o.noWarnCodes.begin(), o.noWarnCodes.end(), d.code) != o.noWarnCodes.end();
  });
  for (auto& d : diags) {
    if (d.severity != Severity::Warning) continue;
    bool strict = o.strict && strictMakesError(d.code);
    if (strict || o.warningsAsErrors) d.severity = Severity::Error;
  }
}

Diagnostic driverError(const Options& o, DiagId id, std::string message, bool internal) {
  Diagnostic d;
  d.code = diagInfo(id).code;
  d.location.file = displayName(o);
  d.message = std::move(message);
  d.internal = internal;
  return d;
}

class Run {
 public:
  Run(const Options& o, const Target& t, std::ostream& out, std::ostream& err) : o_(o), t_(t), out_(out), err_(err) {}
  // Diagnostics found before the compile (an effect's), reported with its own.
  Run(const Options& o, const Target& t, std::ostream& out, std::ostream& err, std::vector<Diagnostic> earlier)
      : o_(o), t_(t), out_(out), err_(err), earlier_(std::move(earlier)) {}

  int preprocess(const std::string& source) {
    cgvk::PreprocessOutput pp = cgvk::preprocessOnly(source, displayName(o_), compileOptions(o_, t_), !o_.noLineMarkers);
    filterDiagnostics(o_, pp.diagnostics);
    if (!report(pp.diagnostics)) return kExitProgramError;
    if (o_.deps.only) return writeDependencies(pp.includedFiles, true) ? kExitSuccess : kExitUsage;
    if (o_.deps.alongside && !writeDependencies(pp.includedFiles, false)) return kExitUsage;
    std::string why;
    if (o_.output.empty()) out_ << pp.text;
    else if (!write(o_.output, pp.text, &why)) return fail(why);
    return kExitSuccess;
  }

  int compile(const std::string& source) {
    CompileResult r = cgvk::compile(source, displayName(o_), compileOptions(o_, t_));
    filterDiagnostics(o_, r.diagnostics);
    std::string why;
    if (o_.noEntry) return checkOnly(r);
    if (!r.ok() || hasErrors(r.diagnostics)) {
      report(r.diagnostics);
      if (!writeListing(nullptr, r.diagnostics, &why)) return fail(why);
      return kExitProgramError;
    }
    // Every module is validated for the chosen target before it is written
    // (issue 5, item 5): compile() validated it for t_.env, after optimizing
    // too, and reported a failure as an internal error (CV900).
    std::string program;
    if (!o_.noCode && !emitProgram(r, &program, &why)) {
      r.diagnostics.push_back(driverError(o_, DiagId::UnsupportedFeature, why, false));
      report(r.diagnostics);
      return kExitProgramError;
    }
    report(r.diagnostics);
    if (!writeListing(&r.reflection, r.diagnostics, &why)) return fail(why);
    if (!o_.reflect.empty() && !write(o_.reflect, reflectionJson(r.reflection, o_, t_), &why)) return fail(why);
    if (o_.deps.alongside && !writeDependencies(r.includedFiles, false)) return kExitUsage;
    if (o_.noCode) return kExitSuccess;
    if (o_.output.empty()) out_ << program;
    else if (!write(o_.output, program, &why)) return fail(why);
    return kExitSuccess;
  }

 private:
  // A file an option names (-o, -l, -reflect, -MF), where "-" is standard
  // output with what the file would hold (a SPIR-V binary for spirvv and
  // spirvf), as for spirv-as, spirv-opt and gcc's -MF.
  bool write(const std::string& path, const std::string& bytes, std::string* why) {
    if (path != "-") return writeFile(path, bytes, why);
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out_.flush();
    if (!out_) *why = "cannot write to standard output";
    return static_cast<bool>(out_);
  }

  // The listing file: header (when the program compiled) and every message.
  bool writeListing(const Reflection* r, const std::vector<Diagnostic>& diags, std::string* why) {
    if (o_.listing.empty()) return true;
    std::string text = r ? listingHeader(*r, o_, "#") : "";
    text += renderDiagnostics(diags, DiagnosticFormat::Cgc);
    return write(o_.listing, text, why);
  }

  // -noentry: the library checks every function and makes no module;
  // nothing is written but the listing and the dependency rule.
  int checkOnly(const CompileResult& r) {
    bool ok = report(r.diagnostics);
    std::string why;
    if (!writeListing(nullptr, r.diagnostics, &why)) return fail(why);
    if (ok && o_.deps.alongside && !writeDependencies(r.includedFiles, false)) return kExitUsage;
    return ok ? kExitSuccess : kExitProgramError;
  }

  // The program as the profile writes it: a SPIR-V binary for -o, else text
  // headed by the listing header in the language's comment syntax.
  bool emitProgram(const CompileResult& r, std::string* program, std::string* why) {
    if (t_.profile->language == Language::Spirv && !o_.output.empty()) {
      program->assign(reinterpret_cast<const char*>(r.spirv.data()), r.spirv.size() * sizeof(uint32_t));
      return true;
    }
    return programText(r, o_, t_, program, why);
  }

  // Diagnostics on standard error; JSON always prints its array so tools can parse it.
  bool report(const std::vector<Diagnostic>& diags) {
    std::vector<Diagnostic> all = std::move(earlier_);
    earlier_.clear();
    all.insert(all.end(), diags.begin(), diags.end());
    if (!all.empty() || o_.diagnosticFormat == DiagnosticFormat::Json)
      err_ << renderDiagnostics(all, o_.diagnosticFormat);
    return !hasErrors(all);
  }

  bool writeDependencies(const std::vector<std::string>& included, bool toStdoutByDefault) {
    std::string rule = dependencyRule(o_, t_, o_.input, included);
    if (toStdoutByDefault && o_.deps.file.empty()) {
      out_ << rule;
      return true;
    }
    std::string why;
    if (write(dependencyFilePath(o_), rule, &why)) return true;
    commandError(err_, why);
    return false;
  }

  int fail(const std::string& why) {
    commandError(err_, why);
    return kExitUsage;
  }

  const Options& o_;
  const Target& t_;
  std::ostream& out_;
  std::ostream& err_;
  std::vector<Diagnostic> earlier_;
};

// A .cgfx file (docs/cgc.md, "Effects"): -reflect writes the effect as JSON
// with each compile statement's program compiled; -entry NAME compiles the
// program of the first pass (in technique order, or the pass -po
// technique=T,pass=P names) whose compile statement calls NAME, with its
// arguments bound, or -po program=K's compile statement (its index in the
// JSON); an entry no compile statement calls is compiled as the profile
// (-profile) says, from the effect's declarations.
class EffectRun {
 public:
  struct Choice {
    std::string technique, pass, program;  // -po technique=, pass=, program=
  };
  EffectRun(const Options& o, Choice choice, std::ostream& out, std::ostream& err)
      : o_(o), technique_(std::move(choice.technique)), pass_(std::move(choice.pass)),
        program_(std::move(choice.program)), out_(out), err_(err) {}

  int run(const std::string& source) {
    Target plain;
    std::string why;
    if (resolveTarget(o_, &plain, &why) != TargetError::None) return commandError(err_, why), kExitUsage;
    fx_ = effects::readEffect(source, displayName(o_), compileOptions(o_, plain));
    filterDiagnostics(o_, fx_.diagnostics);
    // Reported with the program's, in one list (one JSON array); alone where no program follows.
    bool entryGiven = std::find(o_.args.begin(), o_.args.end(), "-entry") != o_.args.end();
    bool programFollows = !hasErrors(fx_.diagnostics) && (o_.reflect.empty() || entryGiven);
    if (!programFollows && (!fx_.diagnostics.empty() || o_.diagnosticFormat == DiagnosticFormat::Json))
      err_ << renderDiagnostics(fx_.diagnostics, o_.diagnosticFormat);
    if (hasErrors(fx_.diagnostics)) return kExitProgramError;
    int status = kExitSuccess;
    if (!o_.reflect.empty()) status = reflect();
    if (status != kExitSuccess || (!o_.reflect.empty() && !entryGiven)) return status;
    return compileEntry();
  }

 private:
  // The program of compile statement `k` as cgc's options for it.
  bool programOptions(size_t k, Options* o, std::string* text, std::string* why) {
    effects::ProgramSource ps;
    if (!effects::programSource(fx_, k, &ps, why)) return false;
    *o = plainOptions(ps.entry, ps.profile);
    *text = std::move(ps.text);
    return true;
  }

  // The effect's text is preprocessed already: no -D or -I again.
  Options plainOptions(const std::string& entry, const std::string& profile) const {
    Options o = o_;
    o.entry = entry;
    o.profileName = profile;
    o.defines.clear();
    o.includeDirs.clear();
    o.reflect.clear();
    return o;
  }

  int reflect() {
    std::vector<std::string> reflections, errors;
    bool ok = true;
    for (size_t k = 0; k < fx_.effect.programs.size(); ++k) {
      Options o;
      Target t;
      std::string text, why;
      if (!programOptions(k, &o, &text, &why) || resolveTarget(o, &t, &why) != TargetError::None) {
        reflections.emplace_back();
        errors.push_back(why);
        ok = false;
        continue;
      }
      CompileResult r = cgvk::compile(text, displayName(o_), compileOptions(o, t));
      filterDiagnostics(o_, r.diagnostics);
      if (!r.ok()) {
        err_ << renderDiagnostics(r.diagnostics, o_.diagnosticFormat);
        reflections.emplace_back();
        std::string first;
        for (const Diagnostic& d : r.diagnostics)
          if (d.severity == Severity::Error && first.empty()) first = d.code + ": " + d.message;
        errors.push_back(first);
        ok = false;
        continue;
      }
      reflections.push_back(reflectionJson(r.reflection, o, t));
      errors.emplace_back();
    }
    std::string doc = effects::effectJson(fx_, reflections, errors);
    std::string why;
    if (o_.reflect == "-") out_ << doc;
    else if (!writeFile(o_.reflect, doc, &why)) return commandError(err_, why), kExitUsage;
    return ok ? kExitSuccess : kExitProgramError;
  }

  int compileEntry() {
    std::string why;
    if (!program_.empty()) {
      size_t k = 0;
      auto [end, ec] = std::from_chars(program_.data(), program_.data() + program_.size(), k);
      if (ec != std::errc() || end != program_.data() + program_.size() || k >= fx_.effect.programs.size())
        return commandError(err_, "-po program=" + program_ + ": the effect has " +
                                      std::to_string(fx_.effect.programs.size()) + " compile statements"), kExitUsage;
      Options o;
      std::string text;
      if (!programOptions(k, &o, &text, &why)) return commandError(err_, why), kExitProgramError;
      return compileWith(o, text);
    }
    const effects::Technique* tech = nullptr;
    for (const effects::Technique& t : fx_.effect.techniques)
      if (technique_.empty() || t.name == technique_) {
        tech = &t;
        break;
      }
    if (!technique_.empty() && !tech)
      return commandError(err_, "the effect has no technique '" + technique_ + "'"), kExitProgramError;
    bool passFound = pass_.empty();
    for (const effects::Technique& t : fx_.effect.techniques) {
      if (!technique_.empty() && &t != tech) continue;
      for (size_t n = 0; n < t.passes.size(); ++n) {
        const effects::Pass& p = t.passes[n];
        if (!pass_.empty() && p.name != pass_ && std::to_string(n) != pass_) continue;
        passFound = true;
        for (const effects::StateAssignment& s : p.states) {
          if (s.program < 0) continue;
          auto k = static_cast<size_t>(s.program);
          if (fx_.effect.programs[k].entry != o_.entry) continue;
          Options o;
          std::string text;
          if (!programOptions(k, &o, &text, &why)) return commandError(err_, why), kExitProgramError;
          return compileWith(o, text);
        }
      }
    }
    if (!passFound)
      return commandError(err_, "technique '" + tech->name + "' has no pass '" + pass_ + "'"), kExitProgramError;
    if (!technique_.empty() || !pass_.empty())
      return commandError(err_, "no compile statement of the pass chosen calls '" + o_.entry + "'"), kExitProgramError;
    return compileWith(plainOptions(o_.entry, o_.profileName), fx_.programText);
  }

  int compileWith(const Options& o, const std::string& text) {
    Target t;
    std::string why;
    switch (resolveTarget(o, &t, &why)) {
      case TargetError::None: break;
      case TargetError::UnknownProfile: commandError(err_, why); return kExitProgramError;
      case TargetError::BadProfileOption: commandError(err_, why); return kExitUsage;
    }
    return Run(o, t, out_, err_, fx_.diagnostics).compile(text);
  }

  const Options& o_;
  std::string technique_, pass_, program_;
  std::ostream& out_;
  std::ostream& err_;
  effects::EffectResult fx_;
};

bool isEffectFile(const std::string& path) {
  if (path.size() < 5) return false;
  std::string ext = path.substr(path.size() - 5);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".cgfx";
}

}  // namespace

int runCgc(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  std::string error;
  std::optional<Options> options = parseCommandLine(args, &error);
  if (!options) {
    commandError(err, error);
    return kExitUsage;
  }
  // An effect's -po technique=T, pass=P and program=K choose its program; the rest are the profile's.
  EffectRun::Choice choice;
  if (isEffectFile(options->input)) {
    std::erase_if(options->profileOptions, [&](const std::string& item) {
      if (item.rfind("technique=", 0) == 0) return choice.technique = item.substr(10), true;
      if (item.rfind("pass=", 0) == 0) return choice.pass = item.substr(5), true;
      if (item.rfind("program=", 0) == 0) return choice.program = item.substr(8), true;
      return false;
    });
  }
  const Options& o = *options;
  if (o.help) {
    out << helpText();
    return kExitSuccess;
  }
  if (o.version) {
    out << "cgc version " << versionString() << " (cgvk: Cg to SPIR-V, GLSL, HLSL and MSL)\n";
    if (o.input.empty()) return kExitSuccess;
  }
  Target target;
  switch (resolveTarget(o, &target, &error)) {
    case TargetError::None: break;
    case TargetError::UnknownProfile: commandError(err, error); return kExitProgramError;
    case TargetError::BadProfileOption: commandError(err, error); return kExitUsage;
  }
  std::string source;
  if (!readInput(o, in, &source, &error)) {
    commandError(err, error);
    return kExitUsage;
  }
  Run run(o, target, out, err);
  if (o.preprocessOnly || o.deps.only) return run.preprocess(source);
  if (isEffectFile(o.input)) return EffectRun(o, choice, out, err).run(source);
  return run.compile(source);
}

}  // namespace cgvk::cgc
