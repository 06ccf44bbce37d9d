#include "glissade/io/json_reader.hpp"

#include "glissade/io/input_error.hpp"
#include "glissade/io/yaml_reader.hpp"

namespace glissade {

namespace {

/// The line of the first bracket that opens level kMaxJsonDepth + 1, or 0 if the text stays
/// within the limit (one pass; brackets inside strings do not count).
int lineTooDeep(std::string_view text) {
  int depth = 0, line = 1;
  bool inString = false, escaped = false;
  for (const char ch : text) {
    if (ch == '\n') ++line;
    if (inString) {
      if (escaped) escaped = false;
      else if (ch == '\\') escaped = true;
      else if (ch == '"') inString = false;
    } else if (ch == '"') {
      inString = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxJsonDepth) return line;
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  return 0;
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
  }
}

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw InputError(path, "", "a readable " + what + " (cannot read it)");
  return parseJson(path, *text);
}

}  // namespace glissade
