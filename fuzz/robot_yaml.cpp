// Robot YAML files (model/robot_loader.hpp) through loadRobot. The input is DIR/robot.yaml; the
// URDF files of the shipped robots and of the tests (tests/model/data) are copied next to it, so
// `urdf: anymal.urdf`, `urdf: leg.urdf` or `urdf: bad_mimic.urdf` name real files.
#include "fuzz_support.hpp"
#include "glissade/model/robot_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fz::fs::path dir = [] {
    const fz::fs::path& d = fz::workDirectory("robot_yaml");
    for (const char* source : {"models/anymal", "models/hopper", "tests/model/data"})
      for (const auto& entry : fz::fs::directory_iterator(fz::fs::path(GLISSADE_SOURCE_DIR) / source))
        if (entry.path().extension() == ".urdf") fz::fs::copy_file(entry.path(), d / entry.path().filename());
    return d;
  }();
  const std::string file = fz::writeInput(dir / "robot.yaml", data, size);
  fz::expectInputErrorOnly([&] { (void)glissade::loadRobot(file); });
  return 0;
}
