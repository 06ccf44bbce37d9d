// glissade check-model ROBOT.yaml [--samples N] [--tol T] [--seed S] [--json FILE]
// Our dynamics against MuJoCo on random states (sim/check_model.hpp).
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/sim/check_model.hpp"
#include "glissade/sim/mujoco_model.hpp"

namespace glissade::cli {

namespace {

struct CheckModelArguments {
  std::string robot;
  std::string json;
  CheckModelOptions options;
};

void print(const CheckModelReport& report, std::ostream& os) {
  os << "check-model " << report.model << ": glissade vs MuJoCo " << mujocoVersion() << " on "
     << report.options.samples << " random states (seed " << report.options.seed << ")\n"
     << "relative error = max|A-B| / max(max|B|, 1), B = MuJoCo\n\n"
     << std::left << std::setw(18) << "quantity" << std::setw(20) << "worst rel. error" << std::setw(10)
     << "sample" << "verdict\n";
  for (int k = 0; k < kCheckedQuantityCount; ++k) {
    const auto q = static_cast<CheckedQuantity>(k);
    os << std::setw(18) << checkedQuantityLabel(q) << std::setw(20) << std::scientific << std::setprecision(2)
       << report[q].relative << std::setw(10) << report[q].sample << (report.passed(q) ? "ok" : "FAILED") << "\n";
  }
  os << std::defaultfloat << std::setprecision(6) << "\n"
     << (report.passed() ? "PASSED: every quantity within " : "FAILED: not every quantity within ")
     << report.options.tolerance << "\n";
}

}  // namespace

Command addCheckModel(CLI::App& app) {
  auto args = std::make_shared<CheckModelArguments>();
  CLI::App* sub = app.add_subcommand("check-model", "Compare glissade's dynamics with MuJoCo on random states");
  sub->add_option("robot", args->robot, "robot YAML file")->required()->type_name("ROBOT.yaml");
  sub->add_option("--samples", args->options.samples, "number of random states (1 to 1e6)")
      ->check(numberIn(1.0, 1e6))
      ->type_name("N")
      ->capture_default_str();
  sub->add_option("--tol", args->options.tolerance, "largest accepted relative error (>= 0)")
      ->check(numberIn(0.0))
      ->type_name("T")
      ->capture_default_str();
  sub->add_option("--seed", args->options.seed, "seed of the random states")->type_name("S")->capture_default_str();
  sub->add_option("--json", args->json, "also write the report as JSON to FILE")->check(outputFile())->type_name("FILE");
  return {sub, [args] {
            const Model model = loadRobot(args->robot);
            CheckModelReport report;
            try {
              report = checkModel(model, args->options);
            } catch (const MujocoLoadError& e) {
              std::cerr << "error: " << args->robot << ": MuJoCo cannot represent this robot: " << e.what() << "\n";
              return 1;
            }
            print(report, std::cout);
            if (!args->json.empty()) writeFileAtomically(args->json, toJson(report));
            return report.passed() ? 0 : 1;
          }};
}

}  // namespace glissade::cli
