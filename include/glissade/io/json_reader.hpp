#pragma once
// The one JSON reader of the boundary (plan.json, summary.json, trajectory.json and the other
// files a command reads back): every failure is an InputError naming the file.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace glissade {

/// Deepest nesting of arrays and objects a JSON input may have (the files glissade writes nest
/// at most 5 deep); deeper input is refused before it is parsed, so nothing downstream recurses
/// without bound.
inline constexpr int kMaxJsonDepth = 64;

/// Parses `text` read from `file`: InputError(file) for invalid JSON (with the parser's position),
/// for a number past the largest double (1e400: it would read as infinity) and for nesting deeper
/// than kMaxJsonDepth (with the line).
nlohmann::json parseJson(const std::string& file, std::string_view text);

/// Reads and parses the JSON file `path`; `what` names the kind of file for messages (e.g.
/// "plan file"). InputError(path) when it cannot be read or parsed.
nlohmann::json readJsonFile(const std::string& path, const std::string& what);

}  // namespace glissade
