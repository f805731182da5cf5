#include "support/files.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cgvk::test {

namespace fs = std::filesystem;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool writeFile(const std::string& path, const std::string& text) {
  std::error_code ec;
  fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  std::ofstream out(path, std::ios::binary);
  out << text;
  return bool(out.flush());
}

std::vector<uint32_t> readWords(const std::string& path) {
  std::string bytes = readFile(path);
  std::vector<uint32_t> words(bytes.size() / 4);
  if (!words.empty()) std::memcpy(words.data(), bytes.data(), words.size() * 4);
  return words;
}

bool writeWords(const std::string& path, const std::vector<uint32_t>& words) {
  return writeFile(path, std::string(reinterpret_cast<const char*>(words.data()), words.size() * 4));
}

// The build names both folders (tests/support/CMakeLists.txt), so that a test
// finds its files wherever ctest runs it from.
std::string sourcePath(const std::string& relative) { return std::string(CGVK_SOURCE_DIR) + "/" + relative; }
std::string binPath(const std::string& name) { return std::string(CGVK_BIN_DIR) + "/" + name; }

TempDir::TempDir(const std::string& name) {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = (base && *base ? std::string(base) : fs::temp_directory_path().string()) + "/cgvk-" + name + "-XXXXXX";
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary folder like " + pattern);
  root_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(root_, ec);
}

std::string TempDir::write(const std::string& relative, const std::string& text) const {
  std::string p = path(relative);
  if (!writeFile(p, text)) throw std::runtime_error("cannot write " + p);
  return p;
}

}  // namespace cgvk::test
