// libFuzzer target: raw bytes through the preprocessor and the parser, then
// the diagnostics through every renderer and the tokens back to text (cgc -E).
// Finds crashes, hangs, unbounded memory and internal errors in the front end.
#include <cstddef>
#include <cstdint>
#include <string>

#include "diag/diag.h"
#include "fuzz_support.h"
#include "preprocess/preprocess.h"
#include "syntax/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace cgvk;
  SourceManager sm;
  DiagList diags(sm);
  // A folder that does not exist: quoted includes of the input find nothing
  // beside it, so runs do not depend on the fuzzer's working directory.
  uint32_t file = sm.add("/nonexistent/fuzz.cg", std::string(reinterpret_cast<const char*>(data), size));
  PreprocessResult pp = preprocess(sm, file, PreprocessOptions{}, diags);
  if (!diags.hasErrors()) (void)tokensToText(sm, pp.tokens, true);
  std::unique_ptr<TranslationUnit> tu = parse(pp.tokens, diags);
  std::vector<Diagnostic> all = diags.take();
  test::abortOnInternalError(all, "preprocess+parse");
  test::abortOnEmptyDiagnostic(all, "preprocess+parse");
  for (DiagnosticFormat f : {DiagnosticFormat::Cgc, DiagnosticFormat::Clang, DiagnosticFormat::Json})
    (void)renderDiagnostics(all, f);
  return 0;
}
