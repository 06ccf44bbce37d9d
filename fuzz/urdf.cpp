// URDF files (glissade's own XML and URDF reader, src/model/xml.hpp and urdf.hpp, and the model
// built from them) through loadRobot: the input is the URDF that the shipped ANYmal robot YAML
// names, so a mutated anymal.urdf reaches the tree, inertia and limit checks.
#include "fuzz_support.hpp"
#include "glissade/model/robot_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fz::fs::path dir = [] {
    const fz::fs::path& d = fz::workDirectory("urdf");
    fz::copyFromSource(d, {"models/anymal/anymal.yaml"});  // urdf: anymal.urdf
    return d;
  }();
  static const std::string robot = (dir / "anymal.yaml").string();
  fz::writeInput(dir / "anymal.urdf", data, size);
  fz::expectInputErrorOnly([&] { (void)glissade::loadRobot(robot); });
  return 0;
}
