#include "glissade/io/json_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "glissade/io/input_error.hpp"
#include "glissade/io/yaml_reader.hpp"

namespace glissade {

namespace {

/// Scans `text` once, calling visit(i) for each character outside strings; visit returns how many
/// further characters it consumed, or kFound to stop. The line of the character where it stopped,
/// or 0 if it never did.
constexpr std::size_t kFound = static_cast<std::size_t>(-1);
template <class Visit>
int lineWhere(std::string_view text, Visit visit) {
  int line = 1;
  bool inString = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '\n') ++line;
    if (inString) {
      if (escaped) escaped = false;
      else if (ch == '\\') escaped = true;
      else if (ch == '"') inString = false;
    } else if (ch == '"') {
      inString = true;
    } else {
      const std::size_t consumed = visit(i);
      if (consumed == kFound) return line;
      i += consumed;
    }
  }
  return 0;
}

/// The line of the first bracket that opens level kMaxJsonDepth + 1, or 0 if the text stays
/// within the limit.
int lineTooDeep(std::string_view text) {
  int depth = 0;
  return lineWhere(text, [&](std::size_t i) {
    if (text[i] == '[' || text[i] == '{') return ++depth > kMaxJsonDepth ? kFound : 0;
    if (text[i] == ']' || text[i] == '}') --depth;
    return std::size_t{0};
  });
}

/// The line of the first number token that is past the largest double (1e400), or 0 if there is
/// none.
int lineOfOverflow(std::string_view text) {
  return lineWhere(text, [&](std::size_t i) {
    if (text[i] != '-' && (text[i] < '0' || text[i] > '9')) return std::size_t{0};
    std::size_t end = i;
    while (end < text.size() && std::strchr("0123456789+-.eE", text[end]) != nullptr) ++end;
    const std::string token(text.substr(i, end - i));
    return std::isfinite(std::strtod(token.c_str(), nullptr)) ? end - i - 1 : kFound;
  });
}

}  // namespace

nlohmann::json parseJson(const std::string& file, std::string_view text) {
  if (const int line = lineTooDeep(text); line > 0)
    throw InputError(file, "", "JSON nested at most " + std::to_string(kMaxJsonDepth) + " deep (deeper at line " +
                                   std::to_string(line) + ")");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, "", std::string("valid JSON (") + e.what() + ")");
  } catch (const nlohmann::json::exception& e) {  // out_of_range.406: a number past the largest double (1e400)
    const int line = lineOfOverflow(text);
    throw InputError(file, "", std::string("valid JSON with finite numbers (") + e.what() +
                                   (line > 0 ? ", line " + std::to_string(line) : std::string()) + ")");
  }
}

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw InputError(path, "", "a readable " + what + " (cannot read it)");
  return parseJson(path, *text);
}

}  // namespace glissade
