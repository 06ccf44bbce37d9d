// Scenario files (io/scenario.hpp) through loadScenario. The input is DIR/scenarios/input.yaml;
// the shipped robots are copied to DIR/models, so `robot: ../models/anymal/anymal.yaml` (as in
// scenarios/*.yaml) loads the real ANYmal, as do anymal_locked_haa.yaml and the hopper.
#include "fuzz_support.hpp"
#include "glissade/io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fz::fs::path dir = [] {
    const fz::fs::path& d = fz::workDirectory("scenario");
    for (const char* name : {"scenarios", "models/anymal", "models/hopper"}) fz::fs::create_directories(d / name);
    fz::copyFromSource(d / "models/anymal",
                       {"models/anymal/anymal.yaml", "models/anymal/anymal_locked_haa.yaml", "models/anymal/anymal.urdf"});
    fz::copyFromSource(d / "models/hopper", {"models/hopper/hopper.yaml", "models/hopper/hopper.urdf"});
    return d;
  }();
  const std::string file = fz::writeInput(dir / "scenarios/input.yaml", data, size);
  fz::expectInputErrorOnly([&] { (void)glissade::loadScenario(file); });
  return 0;
}
