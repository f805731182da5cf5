// The file maps in the headers stay true: every source file a header's
// comments name (lower_impl.h's "split by area: lower_types.cpp ...",
// pp_internal.h's table, "// ---- check_call.cpp" above a group of
// declarations) exists, so that renaming or moving a file without its map
// fails here rather than leaving the map to mislead. And the maps of shared
// state (*_impl.h, *_internal.h) are whole: every file of the folder that
// includes one is named in it, so that a file split off cannot go unlisted.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/files.h"

namespace cgvk::test {
namespace {

namespace fs = std::filesystem;

// The folders a name in a comment may be relative to: the header's own, the
// project's root, the layer's root (compiler/, runtime/, tools/), its public
// headers, and grammar/ for the tables.
bool resolves(const fs::path& root, const fs::path& header, const std::string& name) {
  const fs::path layer = root / fs::relative(header, root).begin()->string();
  for (const fs::path& base : {header.parent_path(), root, layer, layer / "include", root / "grammar"})
    if (fs::exists(base / name)) return true;
  return false;
}

// Every "NAME.cpp", "NAME.h" or "NAME.def" (with or without folders) in the
// header's // comments that names no file: "header:line: NAME".
std::vector<std::string> staleNames(const fs::path& root, const fs::path& header) {
  static const std::regex kFileName(R"([A-Za-z0-9_/.-]*[A-Za-z0-9_]\.(cpp|h|def)\b)");
  std::vector<std::string> stale;
  std::istringstream text(readFile(header.string()));
  std::string line;
  for (int n = 1; std::getline(text, line); ++n) {
    size_t comment = line.find("//");
    if (comment == std::string::npos) continue;
    std::string words = line.substr(comment + 2);
    for (std::sregex_iterator m(words.begin(), words.end(), kFileName), end; m != end; ++m)
      if (!resolves(root, header, m->str()))
        stale.push_back(fs::relative(header, root).string() + ":" + std::to_string(n) + ": " + m->str());
  }
  return stale;
}

TEST(FileMaps, EveryFileAHeaderNamesExists) {
  const fs::path root = sourcePath("");
  size_t headers = 0, named = 0;
  std::vector<std::string> stale;
  for (const char* layer : {"compiler", "runtime", "tools"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / layer)) {
      if (entry.path().extension() != ".h") continue;
      ++headers;
      std::vector<std::string> found = staleNames(root, entry.path());
      stale.insert(stale.end(), found.begin(), found.end());
      named += readFile(entry.path().string()).find(".cpp") != std::string::npos;
    }
  }
  EXPECT_GT(headers, 50u) << "the source folders were not found under " << root;
  EXPECT_GT(named, 5u) << "no header names its files: the scan reads nothing";
  for (const std::string& s : stale) ADD_FAILURE() << s << " names no file of the project";
}

TEST(FileMaps, SharedStateHeadersNameEveryFileThatIncludesThem) {
  const fs::path root = sourcePath("");
  size_t maps = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root / "compiler")) {
    const std::string name = entry.path().filename().string();
    if (!name.ends_with("_impl.h") && !name.ends_with("_internal.h")) continue;
    ++maps;
    const std::string map = readFile(entry.path().string());
    const std::string include = "/" + name + "\"";  // #include "layer/NAME"
    for (const auto& file : fs::directory_iterator(entry.path().parent_path())) {
      if (file.path().extension() != ".cpp") continue;
      if (readFile(file.path().string()).find(include) == std::string::npos) continue;
      EXPECT_NE(map.find(file.path().filename().string()), std::string::npos)
          << fs::relative(entry.path(), root).string() << " does not name " << file.path().filename().string()
          << ", which includes it";
    }
  }
  EXPECT_GE(maps, 4u);  // lower_impl.h, sema_impl.h, parser_impl.h, pp_internal.h
}

}  // namespace
}  // namespace cgvk::test
