#include "source/source.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cgvk {

uint32_t SourceManager::add(std::string name, std::string text) {
  auto f = std::make_unique<File>();
  f->name = std::move(name);
  f->text = std::move(text);
  const char* begin = f->text.data();
  const char* end = begin + f->text.size();
  // Counted first for one block, not a doubling series; memchr both times,
  // which scans a line at a time where std::count goes byte by byte.
  auto nextLine = [end](const char* p) { return static_cast<const char*>(std::memchr(p, '\n', end - p)); };
  size_t lines = 1;
  for (const char* p = begin; (p = nextLine(p)) != nullptr; ++p) ++lines;
  f->lineStarts.reserve(lines);
  f->lineStarts.push_back(0);
  for (const char* p = begin; (p = nextLine(p)) != nullptr;) f->lineStarts.push_back(static_cast<uint32_t>(++p - begin));
  files_.push_back(std::move(f));
  return static_cast<uint32_t>(files_.size());
}

void adviseHugePages(const void* block, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t kHugePage = uintptr_t{2} << 20;
  if (bytes < 2 * kHugePage) return;
  uintptr_t begin = (reinterpret_cast<uintptr_t>(block) + kHugePage - 1) & ~(kHugePage - 1);
  uintptr_t end = (reinterpret_cast<uintptr_t>(block) + bytes) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)block;
  (void)bytes;
#endif
}

ReadStatus readFile(const std::string& path, size_t maxBytes, std::string* text) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return ReadStatus::Unreadable;  // opens, but reads nothing
  std::ifstream in(path, std::ios::binary);
  if (!in) return ReadStatus::Unreadable;
  text->clear();
  char chunk[1 << 16];
  while (text->size() <= maxBytes) {
    in.read(chunk, sizeof chunk);
    text->append(chunk, static_cast<size_t>(in.gcount()));
    if (!in) break;
  }
  if (in.bad()) return ReadStatus::Unreadable;
  if (text->size() <= maxBytes) return ReadStatus::Ok;
  text->resize(maxBytes + 1);
  return ReadStatus::TooLarge;
}

std::optional<uint32_t> SourceManager::load(const std::string& path) {
  std::string text;
  if (readFile(path, kMaxFileBytes, &text) != ReadStatus::Ok) return std::nullopt;
  return add(path, std::move(text));
}

void SourceManager::addLineDirective(uint32_t file, uint32_t offset, uint32_t line, std::string name) {
  files_[file - 1]->directives.push_back({offset, line, std::move(name)});
}

SourceLocation SourceManager::resolve(Loc loc) const {
  SourceLocation out;
  if (!loc.valid() || loc.file > files_.size()) return out;
  const File& f = *files_[loc.file - 1];
  auto it = std::upper_bound(f.lineStarts.begin(), f.lineStarts.end(), loc.offset);
  uint32_t lineIndex = static_cast<uint32_t>(it - f.lineStarts.begin()) - 1;
  out.file = f.name;
  out.line = lineIndex + 1;
  out.column = loc.offset - f.lineStarts[lineIndex] + 1;
  // The last #line directive before this place renumbers it.
  for (auto d = f.directives.rbegin(); d != f.directives.rend(); ++d) {
    if (d->offset > loc.offset) continue;
    auto dl = std::upper_bound(f.lineStarts.begin(), f.lineStarts.end(), d->offset);
    uint32_t dLineIndex = static_cast<uint32_t>(dl - f.lineStarts.begin()) - 1;
    out.line = d->line + (lineIndex - dLineIndex);
    if (!d->name.empty()) out.file = d->name;
    break;
  }
  return out;
}

std::string_view SourceManager::lineText(Loc loc) const {
  if (!loc.valid() || loc.file > files_.size()) return {};
  const File& f = *files_[loc.file - 1];
  auto it = std::upper_bound(f.lineStarts.begin(), f.lineStarts.end(), loc.offset);
  uint32_t start = *(it - 1);
  uint32_t end = start;
  while (end < f.text.size() && f.text[end] != '\n' && f.text[end] != '\r') ++end;
  return std::string_view(f.text).substr(start, end - start);
}

}  // namespace cgvk
