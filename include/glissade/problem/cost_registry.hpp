#pragma once
// The registry of cost-term types: scenario YAML `costs:` entries are dispatched by their key to a
// registered parser, which turns the entry's value into cost entries (cost_stack.hpp) of the
// running stages, the terminal stage, or both.
//
//   costs:
//     regularization: {...}    # key -> parser of the "regularization" type
//     foot_heights: [...]      # a key's value is whatever its parser reads (one term or a list)
//
// A new term type is one source file (the CostTerm, its parser and an example) and one line that
// registers it (builtin() for the library's own types, or add() on a registry of one's own that
// is then given to loadScenario); docs/extending.md. The built-in keys and their schemas are
// listed in include/glissade/io/scenario.hpp.
//
// Parsers read through CostParseContext: the strict YAML reader (errors name file, key and
// expectation) and helpers shared by every term type (weights of the state, per-joint values with
// patterns, time windows, base poses relative to the initial state).
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/model.hpp"
#include "glissade/problem/cost_stack.hpp"

namespace glissade {

/// Units of the cost weights (scenario `weight_unit`). For `robot`, from the robot's mass m
/// (Model::totalMass), leg length L (Model::legLength) and gravity g = |Model::gravity| > 0, a
/// weight w is given per robot unit s of its residual and is w / s^2 per SI unit, with s
///   L        [m]      for lengths (base position, contact heights, prismatic joint positions),
///   sqrt(gL) [m/s]    for linear velocities (base, prismatic joints),
///   sqrt(g/L) [1/s]   for angular velocities (base, revolute joints),
///   m g L    [N m]    for torques (revolute joints), m g [N] for forces (prismatic joints),
///   1                 for angles [rad],
/// and products of these for products (the clearance residual, a length times a velocity:
/// L sqrt(gL)). A cost w r^2 then has the same value for every robot doing the same motion in
/// these units (a Froude-similar motion: lengths in L, times in sqrt(L/g)), so one file of weights
/// serves robots of any mass and size. For `si` (the default) every unit is 1: weights per SI unit.
struct WeightUnits {
  double length = 1.0;           ///< [m]
  double linearVelocity = 1.0;   ///< [m/s]
  double angularVelocity = 1.0;  ///< [1/s]
  double torque = 1.0;           ///< [N m]
  double force = 1.0;            ///< [N]

  /// The robot units of `model` (above); std::invalid_argument without gravity or mass.
  static WeightUnits robot(const Model& model);
};

/// What a parser may use, and the helpers every term type shares.
struct CostParseContext {
  const YamlReader& yaml;
  const Model& model;
  const Eigen::VectorXd& initialState;  ///< x0 (nx) of the scenario
  /// [m] per length unit of the costs (scenario `length_unit`: 1 for m, Model::legLength for
  /// leg_length): base displacements, contact heights, clearances and commanded linear
  /// velocities (lengths per second) are read in this unit; weights stay per SI unit.
  double lengthUnit = 1.0;
  /// Units of the weights (scenario `weight_unit`). Every parser converts the weights it reads
  /// with the helpers below (weight, stateWeightScale, effortWeightScale), for its residual's unit.
  WeightUnits weightUnits;
  /// [s] the scenario's time step (> 0): terms on the step's impulses turn them into forces.
  double dt = 0.01;

  /// A weight w per `unit` of its residual, per SI unit: w / unit^2.
  double weight(double w, double unit) const { return w / (unit * unit); }
  /// 1 / s^2 per tangent coordinate of the state (2 nv): base position, orientation, linear and
  /// angular velocity, then each joint's position and velocity by its type (WeightUnits).
  Eigen::VectorXd stateWeightScale() const;
  /// 1 / s^2 per joint effort (nu): torque (revolute) or force (prismatic).
  Eigen::VectorXd effortWeightScale() const;
  /// x0 with zero velocity: the nominal state x_nom of references.
  Eigen::VectorXd restingState() const;
  /// Index of joint `name` (InputError at `key` when the robot has none).
  int joint(const std::string& name, const std::string& key) const;
  /// Index of contact point `name` (InputError at `key` when the robot has none).
  int contact(const std::string& name, const std::string& key) const;
  /// Indices of the optional list of contact point names `node` at `key` (non-empty); every
  /// contact point of the robot when `node` is undefined.
  std::vector<int> contacts(const YAML::Node& node, const std::string& key) const;
  /// Per-joint values (model/joint_values.hpp), starting from zeros.
  Eigen::VectorXd jointValues(const YAML::Node& node, const std::string& key) const;
  /// WEIGHTS of a state term (2 nv, tangent order; zeros when `node` is undefined), as written
  /// (per weightUnits; the state term's parsers convert them with stateWeightScale):
  ///   base_position [3], base_orientation [3], base_linear_velocity [3], base_angular_velocity
  ///   [3] (each optional, >= 0), joint_position and joint_velocity (per-joint values).
  Eigen::VectorXd stateWeights(const YAML::Node& node, const std::string& key) const;
  /// Optional `windows: [[t0, t1], ...]` [s] (empty when `node` is undefined); t0 < t1.
  std::vector<TimeWindow> windows(const YAML::Node& node, const std::string& key) const;
  /// Applies the optional `base_displacement` [lengthUnit, world] and `base_yaw` [deg] of mapping
  /// `node` to `reference` (nx).
  void applyBasePose(const YAML::Node& node, const std::string& key, Eigen::VectorXd& reference) const;
  /// The optional `name` of mapping `node`, else `fallback`.
  std::string name(const YAML::Node& node, const std::string& key, std::string fallback) const;
  /// Calls `read(entry, entryKey)` for every element of a list at `key`, or once for a single
  /// mapping (entryKey = key).
  void forEachEntry(const YAML::Node& node, const std::string& key,
                    const std::function<void(const YAML::Node&, const std::string&)>& read) const;
};

/// Where a parsed term goes.
enum class StagePlacement { Running, Terminal };

struct ParsedCostTerm {
  StagePlacement placement = StagePlacement::Running;
  std::string key;  ///< the YAML key it came from (for messages)
  CostEntry entry;
};

/// Parses the value `node` of the scenario key `key` ("costs.<name>") and appends its terms.
using CostTermParser =
    std::function<void(const CostParseContext& context, const YAML::Node& node, const std::string& key,
                       std::vector<ParsedCostTerm>& out)>;

struct CostTermType {
  CostTermParser parse;
  /// A valid YAML value of the key for the quadruped of models/anymal: documentation, and the
  /// input of the derivative test every registered type gets (tests/problem).
  std::string example;
};

class CostTermRegistry {
 public:
  /// The library's term types, under the keys of include/glissade/io/scenario.hpp.
  static CostTermRegistry builtin();

  /// Registers `key`. Throws std::invalid_argument for an empty or taken key or an empty parser.
  void add(const std::string& key, CostTermType type);
  /// The type registered under `key`, or null.
  const CostTermType* find(const std::string& key) const;
  std::vector<std::string> keys() const;

 private:
  std::map<std::string, CostTermType> types_;
};

/// The running and terminal cost stacks of a scenario.
struct ScenarioCosts {
  CostStack running;
  CostStack terminal;
};

/// Parses the mapping `node` at `key` ("costs") with `registry` into stacks, in file order.
/// Throws InputError for an unknown key (listing the registered ones) and for a term name used
/// twice in one stack.
ScenarioCosts parseCosts(const CostParseContext& context, const YAML::Node& node, const std::string& key,
                         const CostTermRegistry& registry);

}  // namespace glissade
