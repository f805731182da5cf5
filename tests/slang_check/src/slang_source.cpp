#include "slang_source.h"

#include "text.h"

#include <algorithm>

namespace slang_check {
namespace {

constexpr unsigned kMaxIncludeDepth = 64;

class Reader {
public:
  Reader(Target target, SlangText& text, Issues& issues) : target_(target), text_(text), issues_(issues) {}

  // RetroArch's rules: the root file's first line starts with "#version ";
  // a line that starts with "#include " names a file between double
  // quotes, resolved against the including file's folder.
  bool read(const std::filesystem::path& path, bool root, const Origin& from) {
    std::optional<std::string> content = readFile(path);
    if (!content) {
      if (root) issues_.error("file-unreadable", "cannot read " + path.string());
      else issues_.error("include-missing", describe(from) + ": #include names " + path.string() + ", which cannot be read");
      return false;
    }
    std::filesystem::path canonical = std::filesystem::weakly_canonical(path);
    if (std::find(stack_.begin(), stack_.end(), canonical) != stack_.end() || stack_.size() >= kMaxIncludeDepth) {
      issues_.error("include-cycle", describe(from) + ": #include of " + path.string() +
                                         " makes a cycle; RetroArch does not stop such a chain");
      return false;
    }
    stack_.push_back(canonical);
    text_.files.push_back(path);
    std::vector<std::string> lines = splitLinesDroppingCR(*content);
    std::string shown = path.filename().string();
    std::string display = path.string();
    if (lines.empty()) {
      // RetroArch's reader fails on a file with no lines, included or not.
      if (root) issues_.error("version-first-line", display + " is empty; its first line must be the #version line");
      else issues_.error("include-empty", describe(from) + ": #include of the empty file " + display +
                                              "; RetroArch's reader fails on a file with no lines");
      stack_.pop_back();
      return false;
    }
    size_t first = 0;
    if (root) {
      if (!startsWith(lines[0], "#version ")) {
        // RetroArch stops reading the file here, before any compile.
        issues_.error("version-first-line", display + ":1: the first line must be the #version line (RetroArch "
                                                      "requires it there), found " + quoteText(lines[0]));
        stack_.pop_back();
        return false;
      } else if (lines[0] != "#version 450" && !startsWith(lines[0], "#version 310 es")) {
        issues_.warning("version-not-recommended", display + ":1: " + quoteText(lines[0]) +
                                                       "; the spec recommends #version 450 or #version 310 es");
      }
      add(lines[0], {display, 1});
      add("#extension GL_GOOGLE_cpp_style_line_directive : require", {});
      if (target_ == Target::Latest) {
        add("#define _HAS_ORIGINALASPECT_UNIFORMS", {});
        add("#define _HAS_FRAMETIME_UNIFORMS", {});
      }
      first = 1;
    }
    add(lineDirective(unsigned(first + 1), shown), {});
    for (size_t i = first; i < lines.size(); ++i) {
      const std::string& line = lines[i];
      Origin here{display, unsigned(i + 1)};
      bool include = startsWith(line, "#include ");
      bool optional = target_ == Target::Latest && startsWith(line, "#pragma include_optional ");
      if (include || optional) {
        if (!include_(line, path, here, optional)) ok_ = false;
        add(lineDirective(unsigned(i + 2), shown), {});
      } else if (line.find("#endif") != std::string::npos || line.find("#pragma") != std::string::npos) {
        // As RetroArch does: #line again after lines that can end a skipped
        // #if block, where glslang may have ignored an earlier #line.
        add(line, here);
        add(lineDirective(unsigned(i + 2), shown), {});
      } else {
        add(line, here);
      }
    }
    stack_.pop_back();
    return true;
  }

private:
  bool include_(const std::string& line, const std::filesystem::path& from, const Origin& here, bool optional) {
    size_t open = line.find('"');
    size_t close = open == std::string::npos ? open : line.find('"', open + 1);
    if (close == std::string::npos) {
      issues_.error("include-syntax", describe(here) + ": " + quoteText(line) + " does not name a file in double quotes");
      return false;
    }
    std::filesystem::path name(line.substr(open + 1, close - open - 1));
    if (name.is_absolute())
      issues_.warning("include-absolute", describe(here) + ": #include of an absolute path; the spec wants a path "
                                                           "relative to the including file");
    std::filesystem::path target = name.is_absolute() ? name : from.parent_path() / name;
    std::error_code ec;
    if (optional && !std::filesystem::exists(target, ec)) return true;
    return read(target, false, here);
  }

public:
  // False once an include failed: RetroArch then rejects the whole file.
  bool ok() const { return ok_; }

private:

  static std::string lineDirective(unsigned line, const std::string& file) {
    return "#line " + std::to_string(line) + " \"" + file + "\"";
  }

  void add(std::string line, Origin origin) {
    text_.lines.push_back(std::move(line));
    text_.origins.push_back(std::move(origin));
  }

  Target target_;
  SlangText& text_;
  Issues& issues_;
  std::vector<std::filesystem::path> stack_;
  bool ok_ = true;
};

}  // namespace

const char* stageName(Stage stage) { return stage == Stage::Vertex ? "vertex" : "fragment"; }

std::string describe(const Origin& origin) {
  if (origin.line == 0) return origin.file;
  return origin.file + ":" + std::to_string(origin.line);
}

bool readSlangText(const std::filesystem::path& path, Target target, SlangText& text, Issues& issues) {
  Reader reader(target, text, issues);
  return reader.read(path, true, {}) && reader.ok();
}

std::string stageSource(const SlangText& text, Stage stage) {
  std::string source;
  if (text.lines.empty()) return source;
  source += text.lines[0];
  source += '\n';
  const std::string expected = std::string("#pragma stage ") + stageName(stage);
  bool active = true;
  for (size_t i = 1; i < text.lines.size(); ++i) {
    const std::string& line = text.lines[i];
    if (startsWith(line, "#pragma stage ")) {
      active = line == expected;
    } else if (startsWith(line, "#pragma name ") || startsWith(line, "#pragma format ")) {
      // RetroArch drops these lines before compiling.
    } else if (active) {
      source += line;
    }
    source += '\n';
  }
  return source;
}

}  // namespace slang_check
