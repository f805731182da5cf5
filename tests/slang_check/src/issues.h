// What the checker found: errors (a rule broken) and warnings (something
// RetroArch accepts but that is probably not what the author meant), each
// with the short name of its rule (README.md lists them) and a message that
// names the member, sampler, key or line at fault.
#pragma once

#include <string>
#include <vector>

namespace slang_check {

enum class Severity { Error, Warning };

struct Issue {
  Severity severity = Severity::Error;
  std::string rule;     // e.g. "vertex-input-location"
  std::string message;  // e.g. "vertex input 'Color' is at location 2; ..."
  std::string stage;    // "vertex" or "fragment" for compile errors, else empty
};

class Issues {
public:
  void error(std::string rule, std::string message, std::string stage = {});
  void warning(std::string rule, std::string message);
  void append(const Issues& other);

  bool hasErrors() const;
  bool has(const std::string& rule) const;
  const std::vector<Issue>& all() const { return list_; }

private:
  std::vector<Issue> list_;
};

}  // namespace slang_check
