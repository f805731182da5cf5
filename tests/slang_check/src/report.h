// The checker's output: one line a pass ("FILE: ok (...)" or
// "FILE: error: ... [rule]"), or one JSON object an input.
#pragma once

#include "checker.h"

#include <nlohmann/json.hpp>

#include <string>

namespace slang_check {

// quiet: only the error lines.
std::string textReport(const CheckResult& result, bool quiet);
nlohmann::json jsonReport(const CheckResult& result);

}  // namespace slang_check
