#include "issues.h"

#include <algorithm>

namespace slang_check {

void Issues::error(std::string rule, std::string message, std::string stage) {
  list_.push_back({Severity::Error, std::move(rule), std::move(message), std::move(stage)});
}

void Issues::warning(std::string rule, std::string message) {
  list_.push_back({Severity::Warning, std::move(rule), std::move(message), {}});
}

void Issues::append(const Issues& other) {
  list_.insert(list_.end(), other.list_.begin(), other.list_.end());
}

bool Issues::hasErrors() const {
  return std::any_of(list_.begin(), list_.end(), [](const Issue& i) { return i.severity == Severity::Error; });
}

bool Issues::has(const std::string& rule) const {
  return std::any_of(list_.begin(), list_.end(), [&](const Issue& i) { return i.rule == rule; });
}

}  // namespace slang_check
