// glissade report DIR [--out FILE]: the self-contained HTML page of a result directory
// (report/report.hpp, docs/report.md).
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "glissade/report/report.hpp"

namespace glissade::cli {

Command addReport(CLI::App& app) {
  struct Args {
    std::string directory, out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "report", "Write a self-contained HTML page of DIR (plan.json; summary.json, trajectory.json, mpc.json when present)");
  sub->add_option("directory", args->directory, "result directory of glissade optimize")->required()->type_name("DIR");
  sub->add_option("--out", args->out, "the HTML file to write (default: DIR/report.html)")->check(outputFile())->type_name("FILE");
  return {sub, [args] {
            std::cout << writeReport(args->directory, args->out) << "\n";
            return 0;
          }};
}

}  // namespace glissade::cli
