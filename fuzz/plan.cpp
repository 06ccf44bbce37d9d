// plan.json and trajectory.json files (io/plan_io.hpp) through readPlanJson.
#include "fuzz_support.hpp"
#include "glissade/io/plan_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fz::fs::path dir = fz::workDirectory("plan");
  const std::string file = fz::writeInput(dir / "plan.json", data, size);
  fz::expectInputErrorOnly([&] { (void)glissade::readPlanJson(file); });
  return 0;
}
