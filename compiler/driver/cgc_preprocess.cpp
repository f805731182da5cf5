// -E, -M and the -MD include list through the preprocessor alone.
#include "driver/cgc_preprocess.h"

#include "preprocess/preprocess.h"

namespace cgvk::cgc {

PreprocessOutput preprocessSource(const std::string& source, const std::string& fileName, const Options& options,
                                  bool lineMarkers) {
  SourceManager sm;
  DiagList diags(sm);
  diags.noWarnings = options.noWarnings;
  uint32_t file = sm.add(fileName, source);
  PreprocessOptions po;
  po.defines = options.defines;
  po.includeDirs = options.includeDirs;
  PreprocessResult r = preprocess(sm, file, po, diags);
  PreprocessOutput out;
  if (!diags.hasErrors()) out.text = tokensToText(sm, r.tokens, lineMarkers);
  out.includedFiles = std::move(r.includedFiles);
  out.diagnostics = diags.take();
  return out;
}

}  // namespace cgvk::cgc
