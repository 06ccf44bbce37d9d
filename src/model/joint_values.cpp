#include "glissade/model/joint_values.hpp"

namespace glissade {

bool globMatch(std::string_view pattern, std::string_view name) {
  // Greedy matching with backtracking to the last star only: O(|pattern| |name|) at worst.
  std::size_t p = 0, n = 0, star = std::string_view::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] != '*' && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

void readJointValues(const YamlReader& yaml, const YAML::Node& node, const std::string& key, const Model& model,
                     Eigen::VectorXd& values) {
  if (!node.IsMap()) {
    values.setConstant(yaml.nonNegative(node, key));
    return;
  }
  for (const auto& [pattern, value] : yaml.entries(node, key)) {
    const double x = yaml.nonNegative(value, joinKey(key, pattern));
    bool any = false;
    for (int j = 0; j < model.nu(); ++j)
      if (globMatch(pattern, model.jointNames()[j])) {
        values[j] = x;
        any = true;
      }
    if (!any) yaml.fail(joinKey(key, pattern), "a joint name or pattern matching a joint of '" + model.name() + "'");
  }
}

}  // namespace glissade
