#include "stepper_fixture.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "glissade/model/robot_loader.hpp"

namespace glissade::testing {

Model shippedRobot(const std::string& name) {
  return loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/" + name + "/" + name + ".yaml");
}

Model anymalWithKnees() {
  const std::string source = std::string(GLISSADE_SOURCE_DIR) + "/models/anymal/";
  std::ifstream in(source + "anymal.yaml");
  std::stringstream yaml;
  yaml << in.rdbuf();
  std::string text = yaml.str();
  const std::string urdf = "urdf: anymal.urdf";
  text.replace(text.find(urdf), urdf.size(), "urdf: " + source + "anymal.urdf");
  text += "contacts:\n";
  for (const char* leg : {"LF", "LH", "RF", "RH"})
    text += std::string("  - {name: ") + leg + "_KNEE, link: " + leg + "_SHANK, radius: 0.04}\n";
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "glissade_anymal_knees.yaml";
  std::ofstream(file) << text;
  return loadRobot(file.string());
}

Model box(double mass, double side, const Vec3& gravity) {
  ModelSpec spec;
  spec.name = "box";
  BodySpec base;
  base.name = "box";
  const double I = mass * side * side / 6.0;
  base.inertia = {mass, Vec3::Zero(), I * Mat3::Identity()};
  spec.bodies.push_back(base);
  const double h = 0.5 * side;
  int k = 0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) spec.contacts.push_back({"corner" + std::to_string(k++), 0, Vec3(sx * h, sy * h, -h), 0.0});
  spec.effortLimit.resize(0);
  spec.velocityLimit.resize(0);
  spec.positionLower.resize(0);
  spec.positionUpper.resize(0);
  spec.qNominal = Eigen::VectorXd::Zero(7);
  spec.qNominal << 0.0, 0.0, h, 0.0, 0.0, 0.0, 1.0;
  spec.gravity = gravity;
  return Model::build(std::move(spec));
}

Eigen::VectorXd standingState(const Model& model, double height) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(model.nq() + model.nv());
  x.head(model.nq()) = model.qNominal();
  x[2] += height;
  return x;
}

StepperOptions preciseOptions() {
  StepperOptions options;
  options.contact.qp.tolerance = 1e-14;
  return options;
}

}  // namespace glissade::testing
