// A harness for the preprocessor's tests: preprocess a string (or a file) and
// look at the spellings, the diagnostics' codes and their places.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "preprocess/preprocess.h"
#include "support/files.h"  // TempDir, for #include tests

namespace cgvk::test {

struct Prep {
  SourceManager sm;
  DiagList diags{sm};
  PreprocessResult result;
  uint32_t main = 0;

  // Preprocesses `text` as the file `name`.
  Prep& text(const std::string& source, const PreprocessOptions& options = {}, const std::string& name = "t.cg") {
    main = sm.add(name, source);
    result = preprocess(sm, main, options, diags);
    return *this;
  }
  // Preprocesses the file at `path`.
  Prep& file(const std::string& path, const PreprocessOptions& options = {}) {
    main = *sm.load(path);
    result = preprocess(sm, main, options, diags);
    return *this;
  }

  // The output's spellings joined by single spaces, Eof left out.
  std::string spelled() const {
    std::string s;
    for (const Token& t : result.tokens) {
      if (t.is(Tok::Eof)) break;
      if (!s.empty()) s += ' ';
      s += t.text;
    }
    return s;
  }
  std::vector<std::string> codes() const {
    std::vector<std::string> v;
    for (const Diagnostic& d : diags.all()) v.push_back(d.code);
    return v;
  }
  // The first diagnostic's message, or "" when there is none.
  std::string message() const { return diags.all().empty() ? "" : diags.all()[0].message; }
  bool clean() const { return diags.all().empty(); }
};

}  // namespace cgvk::test
