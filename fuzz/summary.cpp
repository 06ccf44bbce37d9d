// summary.json, as the report reads it (report/report.hpp): reportHtml of a result directory with
// a fixed valid plan.json (corpus/plan/tiny_hop.json, a 3-knot hopper plan written by glissade
// optimize) and the input as summary.json.
#include "fuzz_support.hpp"
#include "glissade/report/report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fz::fs::path dir = [] {
    const fz::fs::path& d = fz::workDirectory("summary");
    fz::fs::copy_file(fz::fs::path(GLISSADE_SOURCE_DIR) / "fuzz/corpus/plan/tiny_hop.json", d / "plan.json");
    return d;
  }();
  fz::writeInput(dir / "summary.json", data, size);
  fz::expectInputErrorOnly([&] { (void)glissade::reportHtml(dir.string()); });
  return 0;
}
