#include "glissade/io/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include <yaml-cpp/depthguard.h>

namespace glissade {

std::optional<std::string> readTextFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  // A read error part way (an I/O error, /proc/self/mem) throws from inside the stream buffer
  // even without an exception mask: it is a file that cannot be read, like any other.
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad()) return std::nullopt;
    return text;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

YAML::Node loadYamlFile(const std::string& path, const std::string& what) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw InputError(path, "", "a readable " + what + " (cannot read it)");
  YAML::Node root;
  try {
    root = YAML::Load(*text);
  } catch (const YAML::DeepRecursion& e) {  // its own message says "bad file"
    throw InputError(path, "",
                     "YAML nested less deeply (line " + std::to_string(e.mark.line + 1) + ", column " +
                         std::to_string(e.mark.column + 1) + ": deeper than the parser's nesting limit)");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "",
                     "valid YAML (line " + std::to_string(e.mark.line + 1) + ", column " +
                         std::to_string(e.mark.column + 1) + ": " + e.msg + ")");
  }
  if (!root.IsMap()) throw InputError(path, "", "a " + what + " whose top level is a YAML mapping");
  return root;
}

std::string joinKey(const std::string& key, const std::string& name) { return key.empty() ? name : key + "." + name; }
std::string indexKey(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

std::string formatNumber(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string YamlReader::found(const YAML::Node& n) {
  std::string what;
  if (!n.IsDefined() || n.IsNull())
    what = "nothing";
  else if (n.IsScalar() && n.Scalar().size() <= 80)
    what = "'" + n.Scalar() + "'";
  else if (n.IsScalar())  // a message names the value, it does not repeat a megabyte of it
    what = "a scalar of " + std::to_string(n.Scalar().size()) + " bytes starting '" + n.Scalar().substr(0, 40) + "'";
  else if (n.IsSequence())
    what = n.size() == 0 ? "an empty list" : "a list of " + std::to_string(n.size()) + " entries";
  else
    what = "a mapping";
  const YAML::Mark mark = n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
  return " (got " + what + (mark.is_null() ? std::string() : ", line " + std::to_string(mark.line + 1)) + ")";
}

void YamlReader::fail(const std::string& key, const std::string& expected) const {
  throw InputError(file_, key, expected);
}

std::vector<std::pair<std::string, YAML::Node>> YamlReader::entries(const YAML::Node& node,
                                                                    const std::string& key) const {
  if (!node.IsMap()) fail(key, "a mapping" + found(node));
  std::vector<std::pair<std::string, YAML::Node>> out;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) fail(key, "a mapping with plain keys" + found(kv.first));
    const std::string& k = kv.first.Scalar();
    if (!seen.insert(k).second) fail(joinKey(key, k), "a key given once (duplicate key)");
    out.emplace_back(k, kv.second);
  }
  return out;
}

void YamlReader::checkKeys(const YAML::Node& node, const std::string& key,
                           std::initializer_list<std::string_view> allowed) const {
  for (const auto& entry : entries(node, key)) {
    if (std::find(allowed.begin(), allowed.end(), entry.first) != allowed.end()) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    fail(joinKey(key, entry.first), "one of the keys " + list + " (unknown key)");
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key, const char* name) const {
  if (!map.IsMap()) fail(key, "a mapping" + found(map));
  YAML::Node n = map[name];
  if (!n.IsDefined()) fail(joinKey(key, name), "a value for this required key (missing)");
  return n;
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  double x = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, x) || !std::isfinite(x))
    fail(key, "a finite number" + found(node));
  if (!(std::abs(x) <= kMaxInputMagnitude))
    fail(key, "a number of magnitude at most " + formatNumber(kMaxInputMagnitude) + " (got " + formatNumber(x) + ")");
  return x;
}

double YamlReader::positive(const YAML::Node& node, const std::string& key) const {
  const double x = number(node, key);
  if (!(x > 0.0)) fail(key, "a positive number (got " + formatNumber(x) + ")");
  return x;
}

double YamlReader::nonNegative(const YAML::Node& node, const std::string& key) const {
  const double x = number(node, key);
  if (!(x >= 0.0)) fail(key, "a number >= 0 (got " + formatNumber(x) + ")");
  return x;
}

double YamlReader::inRange(const YAML::Node& node, const std::string& key, double lo, double hi) const {
  const double x = number(node, key);
  if (!(x >= lo && x <= hi))
    fail(key, "a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "] (got " + formatNumber(x) + ")");
  return x;
}

double YamlReader::bounded(const YAML::Node& node, const std::string& key, double limit, const std::string& what) const {
  const double x = number(node, key);
  if (!(std::abs(x) <= limit)) fail(key, "at most " + formatNumber(limit) + " " + what + " (got " + formatNumber(x) + ")");
  return x;
}

Eigen::VectorXd YamlReader::bounded(const YAML::Node& node, const std::string& key, int n, double limit,
                                    const std::string& what) const {
  const Eigen::VectorXd v = numbers(node, key, n);
  for (int i = 0; i < n; ++i)
    if (!(std::abs(v[i]) <= limit))
      fail(indexKey(key, i), "at most " + formatNumber(limit) + " " + what + " (got " + formatNumber(v[i]) + ")");
  return v;
}

int YamlReader::integer(const YAML::Node& node, const std::string& key, int lo, int hi) const {
  long long x = 0;
  if (!node.IsScalar() || !YAML::convert<long long>::decode(node, x) || x < lo || x > hi)
    fail(key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + found(node));
  return static_cast<int>(x);
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& key) const {
  bool b = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b)) fail(key, "true or false" + found(node));
  return b;
}

std::string YamlReader::string(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(key, "a string" + found(node));
  if (node.Scalar().size() > kMaxStringBytes)
    fail(key, "a string of at most " + std::to_string(kMaxStringBytes) + " bytes (got " + std::to_string(node.Scalar().size()) +
                  ")");
  return node.Scalar();
}

std::string YamlReader::name(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(key, "a name" + found(node));
  const std::string& s = node.Scalar();
  if (s.empty() || s.size() > kMaxNameBytes)
    fail(key, "a name of 1 to " + std::to_string(kMaxNameBytes) + " bytes (got " + std::to_string(s.size()) + ")");
  if (std::any_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
    fail(key, "a name without control characters");
  return s;
}

Eigen::VectorXd YamlReader::numbers(const YAML::Node& node, const std::string& key, int n) const {
  if (!node.IsSequence() || static_cast<int>(node.size()) != n)
    fail(key, "a list of " + std::to_string(n) + " numbers" + found(node));
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = number(node[i], indexKey(key, i));
  return v;
}

}  // namespace glissade
