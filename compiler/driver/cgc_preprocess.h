// cgc's uses of the preprocessor on its own: -E, -M/-MM, and the include list
// that -MD/-MMD write (CompileResult does not report included files).
#pragma once

#include <string>
#include <vector>

#include "cgvk/diagnostics.h"
#include "driver/cgc_options.h"

namespace cgvk::cgc {

struct PreprocessOutput {
  std::string text;                        // the program after preprocessing (-E)
  std::vector<std::string> includedFiles;  // every file #include opened, in order
  std::vector<Diagnostic> diagnostics;
};

// Preprocesses `source` (named `fileName`) with the -D, -U and -I of `options`;
// `lineMarkers` keeps #line markers in `text` (-E without -P).
PreprocessOutput preprocessSource(const std::string& source, const std::string& fileName, const Options& options,
                                  bool lineMarkers);

}  // namespace cgvk::cgc
