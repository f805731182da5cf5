// Files for tests: reading and writing whole files, the project's own files
// by their path in the source tree, the built programs, and a scratch folder
// of a test's own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cgvk::test {

// The whole file as bytes; "" when it cannot be read.
std::string readFile(const std::string& path);
// Writes `text` to `path`, making the folders above it; false when it cannot.
bool writeFile(const std::string& path, const std::string& text);
// A SPIR-V binary as words (a trailing partial word dropped); none when it cannot be read.
std::vector<uint32_t> readWords(const std::string& path);
bool writeWords(const std::string& path, const std::vector<uint32_t>& words);

// A file of the source tree by its path from the root ("samples/keyframe/C6E3v_keyFrame.cg").
std::string sourcePath(const std::string& relative);
// A program the build wrote to its bin folder ("cgvk-run", "cgvk_bulge").
std::string binPath(const std::string& name);

// A fresh folder under $TMPDIR (else the system's temporary folder), removed
// with everything in it when the object goes. Each object has its own, so
// tests that ctest runs in parallel never share one.
class TempDir {
 public:
  explicit TempDir(const std::string& name = "test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // The folder itself, without a trailing slash.
  const std::string& root() const { return root_; }
  // A path inside the folder.
  std::string path(const std::string& relative) const { return root_ + "/" + relative; }
  // Writes a file inside the folder (making the folders above it); returns its path.
  std::string write(const std::string& relative, const std::string& text) const;
  std::string read(const std::string& relative) const { return readFile(path(relative)); }

 private:
  std::string root_;
};

}  // namespace cgvk::test
