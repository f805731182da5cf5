// Source files and places in them.
//
// A Loc is a (file, byte offset) pair; the SourceManager owns the text and
// turns a Loc into file name, line and column, honouring #line directives.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/diagnostics.h"

namespace cgvk {

struct Loc {
  uint32_t file = 0;    // 0: no place (built-in or command line)
  uint32_t offset = 0;  // byte offset into the file's text
  bool valid() const { return file != 0; }
};

enum class ReadStatus : uint8_t { Ok, Unreadable, TooLarge };

// A block of a compile's memory larger than what is kept between compiles
// (a large program's token vectors) is new memory every time,
// and each 4 KiB page of it a fault: 16,500 faults of some 12 us each for a
// 116,666-line program's tokens on the virtual machines we measured. Where
// the system gives transparent huge pages to memory that asks for them
// (Linux's "madvise" setting, Debian's default), this asks for the block's
// 2 MiB-aligned middle, which is then faulted in 2 MiB at a time. A hint:
// blocks under 4 MiB, other systems and a refusal are left as they are.
void adviseHugePages(const void* block, size_t bytes);

// Reads a whole file into `text`; a file larger than `maxBytes` (or a device
// that never ends) stops after maxBytes + 1 bytes with TooLarge. A folder is
// Unreadable.
ReadStatus readFile(const std::string& path, size_t maxBytes, std::string* text);

class SourceManager {
 public:
  // Adds a file's text; returns its id (>= 1).
  uint32_t add(std::string name, std::string text);
  // Reads and adds a file; nullopt when it cannot be read or is larger than
  // kMaxFileBytes (an #include of /dev/zero would otherwise never end).
  std::optional<uint32_t> load(const std::string& path);
  // Largest file load() reads: the same bound compile() sets on its source.
  static constexpr size_t kMaxFileBytes = size_t{64} << 20;

  const std::string& name(uint32_t file) const { return files_[file - 1]->name; }
  std::string_view text(uint32_t file) const { return files_[file - 1]->text; }
  size_t fileCount() const { return files_.size(); }

  // `#line N "name"` seen at `offset`: the line after it is line N.
  void addLineDirective(uint32_t file, uint32_t offset, uint32_t line, std::string name);

  SourceLocation resolve(Loc loc) const;
  std::string_view lineText(Loc loc) const;

 private:
  struct LineDirective {
    uint32_t offset;  // offset of the first byte of the line that becomes `line`
    uint32_t line;
    std::string name;
  };
  struct File {
    std::string name;
    std::string text;
    std::vector<uint32_t> lineStarts;
    std::vector<LineDirective> directives;
  };
  std::vector<std::unique_ptr<File>> files_;
};

}  // namespace cgvk
