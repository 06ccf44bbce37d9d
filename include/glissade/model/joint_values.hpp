#pragma once
// Per-joint numbers in YAML files (cost weights, tracking gains): one number for every joint, or a
// mapping from joint names or patterns to numbers, '*' standing for any (possibly empty) text
// ("*_HFE", "LF_*", "*"); later entries override earlier ones. Every value must be >= 0, and every
// pattern must match a joint of the model (InputError naming file and key otherwise).
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/model.hpp"

namespace glissade {

/// Whether `name` matches `pattern` ('*': any text). Linear in the lengths times the stars.
bool globMatch(std::string_view pattern, std::string_view name);

/// Reads `node` (at `key`) as above into `values` (nu, in the model's joint order); joints not
/// named by a mapping keep their value.
void readJointValues(const YamlReader& yaml, const YAML::Node& node, const std::string& key, const Model& model,
                     Eigen::VectorXd& values);

}  // namespace glissade
