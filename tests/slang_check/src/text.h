// Small text helpers shared by the readers: numbers read as RetroArch's
// C library calls read them (strtod, strtol base 0), identifiers, quoting
// for messages, whole-file reading.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace slang_check {

bool startsWith(std::string_view text, std::string_view prefix);
std::string_view trim(std::string_view text);
// A GLSL identifier: [A-Za-z_][A-Za-z0-9_]*.
bool isIdentifier(std::string_view text);

// The whole token is a number, as strtod/strtof read it ("1", "-0.5", "1e3").
std::optional<double> parseNumber(std::string_view token);
// The whole token is an integer, as strtol(..., 0) reads it ("12", "0x10").
std::optional<long> parseInteger(std::string_view token);

// 'text' in single quotes, with \r, \t and other control characters spelled out,
// so a trailing carriage return shows in a message.
std::string quoteText(std::string_view text);
std::string describeFloat(double value);

// The file's bytes, or nothing when it cannot be read.
std::optional<std::string> readFile(const std::filesystem::path& path);
// Lines split at '\n' only, as RetroArch splits them: a '\r' stays in the line.
// A final line without '\n' counts; a file ending in '\n' has no empty last line.
std::vector<std::string> splitLines(const std::string& text);
// The same, with every '\r' removed wherever it sits, as RetroArch's
// .slang reader does.
std::vector<std::string> splitLinesDroppingCR(const std::string& text);

}  // namespace slang_check
