// Reading a .slang file as RetroArch's glslang_read_shader_file does: the
// #version line first, #include "file" expanded in place (relative to the
// including file), the #extension and #line lines RetroArch adds so that
// glslang's messages name the right file and line; and splitting the result
// into the vertex and fragment stages at #pragma stage.
#pragma once

#include "issues.h"
#include "target.h"

#include <filesystem>
#include <string>
#include <vector>

namespace slang_check {

struct Origin {
  std::string file;   // the file's name as the messages show it
  unsigned line = 0;  // 1-based; 0 for a line the reader added
};

struct SlangText {
  std::vector<std::string> lines;  // the expanded text, one entry a line
  std::vector<Origin> origins;     // where each line came from
  std::vector<std::filesystem::path> files;  // the file and every file it includes
};

enum class Stage { Vertex, Fragment };
const char* stageName(Stage stage);

// False when RetroArch's reader fails (the issues say why): the file cannot
// be read, its first line is not #version, an include is missing, empty,
// malformed or makes a cycle.
bool readSlangText(const std::filesystem::path& path, Target target, SlangText& text, Issues& issues);

// The source glslang compiles for one stage: the #version line, then every
// line before the first #pragma stage and the lines under this stage's
// pragma; other lines (and #pragma name/format) become empty lines.
std::string stageSource(const SlangText& text, Stage stage);

// "file:line" for messages.
std::string describe(const Origin& origin);

}  // namespace slang_check
