#pragma once
// Strict YAML access for the boundary: every failure is an InputError naming the file, the dotted
// key (e.g. "costs.goal.base_position[2]") and what was expected, with the line when known.
// Unknown keys are errors (checkKeys), not silently ignored.
//
// Limits every value read here meets, whatever its key (the keys add their own, tighter limits):
//  - a number is finite and at most kMaxInputMagnitude in magnitude: no quantity of any glissade
//    input is larger (masses, lengths, weights, gains, rates, times in SI units), and squares
//    and products of such numbers stay far from overflow;
//  - a string is at most kMaxStringBytes long (a path is at most PATH_MAX); a name (name())
//    at most kMaxNameBytes, without control characters (it is printed and written to outputs).
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "glissade/io/input_error.hpp"

namespace glissade {

/// Largest magnitude of a number in a YAML input.
inline constexpr double kMaxInputMagnitude = 1e15;
/// Longest string value [bytes].
inline constexpr std::size_t kMaxStringBytes = 4096;
/// Longest name (scenario, robot, contact point) [bytes].
inline constexpr std::size_t kMaxNameBytes = 256;

/// The content of a regular file, or nothing if it cannot be read (also when reading fails
/// part way, e.g. /proc/self/mem).
std::optional<std::string> readTextFile(const std::string& path);

/// Parses the YAML file `path` whose root must be a mapping; `what` names the kind of file for
/// messages (e.g. "robot YAML file").
YAML::Node loadYamlFile(const std::string& path, const std::string& what);

/// "key.name" (or "name" at the root) and "key[i]".
std::string joinKey(const std::string& key, const std::string& name);
std::string indexKey(const std::string& key, std::size_t i);
/// A number as the messages print it.
std::string formatNumber(double x);

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

  /// The entries of a mapping with unique scalar keys, in file order.
  std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& node, const std::string& key) const;
  /// `node` must be a mapping whose keys are all in `allowed`.
  void checkKeys(const YAML::Node& node, const std::string& key, std::initializer_list<std::string_view> allowed) const;
  /// map[name], which must exist.
  YAML::Node required(const YAML::Node& map, const std::string& key, const char* name) const;

  /// A finite number of magnitude at most kMaxInputMagnitude.
  double number(const YAML::Node& node, const std::string& key) const;
  double positive(const YAML::Node& node, const std::string& key) const;
  double nonNegative(const YAML::Node& node, const std::string& key) const;
  /// A number in [lo, hi].
  double inRange(const YAML::Node& node, const std::string& key, double lo, double hi) const;
  int integer(const YAML::Node& node, const std::string& key, int lo, int hi) const;
  bool boolean(const YAML::Node& node, const std::string& key) const;
  /// A scalar of at most kMaxStringBytes.
  std::string string(const YAML::Node& node, const std::string& key) const;
  /// A non-empty string of at most kMaxNameBytes without control characters.
  std::string name(const YAML::Node& node, const std::string& key) const;
  /// A list of exactly n numbers.
  Eigen::VectorXd numbers(const YAML::Node& node, const std::string& key, int n) const;
  /// A number of magnitude at most `limit`, else "at most <limit> <what> (got x)" at `key`, with
  /// `what` its unit and what it is measured from (e.g. "m from the origin").
  double bounded(const YAML::Node& node, const std::string& key, double limit, const std::string& what) const;
  /// A list of exactly n such numbers (a failure names the entry: key[i]).
  Eigen::VectorXd bounded(const YAML::Node& node, const std::string& key, int n, double limit,
                          const std::string& what) const;

  /// " (got ...)" describing a node, with its line when known.
  static std::string found(const YAML::Node& n);

 private:
  std::string file_;
};

}  // namespace glissade
