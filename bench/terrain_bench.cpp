// Time per ground query of one contact sphere (contact/terrain.hpp): gap, normal and normal
// Jacobian (argument 0), and with the contact frame and its derivatives (contactFrame) after it
// (argument 1), which is what the contact step does per contact and step. Inputs (points near the surface) are generated before timing and
// cycled through; "heightfield": 128 x 128 samples of ±4 cm bumps over 4 m x 4 m; "stairs": a
// floor and three treads; "flat": the flat ground, for reference.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "glissade/contact/flat_ground.hpp"
#include "glissade/contact/terrain.hpp"

namespace {

using glissade::Vec3;

glissade::GroundHeightfield bumps() {
  glissade::GroundHeightfield f;
  f.origin << -2.0, -2.0;
  f.sizeX = f.sizeY = 4.0;
  f.rows = f.cols = 128;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> h(-0.04, 0.04);
  for (int i = 0; i < f.rows * f.cols; ++i) f.heights.push_back(h(rng));
  f.base = -0.5;
  return f;
}

void query(benchmark::State& state, const glissade::Ground& ground) {
  const bool withFrame = state.range(0) == 1;
  constexpr int kPoints = 256;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> xy(-1.9, 1.9), z(-0.03, 0.08);
  std::vector<Vec3> points;
  for (int i = 0; i < kPoints; ++i) {
    const double x = xy(rng), y = xy(rng);
    points.emplace_back(x, y, ground.height(x, y) + z(rng));
  }
  glissade::GroundQuery q;
  glissade::ContactFrame frame;
  for (int i = 0; i < kPoints; ++i) ground.query(points[i], 0.02, q);  // warm-up
  long n = 0;
  for (auto _ : state) {
    ground.query(points[n++ % kPoints], 0.02, q);
    if (withFrame) glissade::contactFrame(q, frame);
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(frame);
  }
  state.SetItemsProcessed(n);
}

void BM_GroundQueryHeightfield(benchmark::State& state) {
  glissade::GroundGeometry g;
  g.heightfields.push_back(bumps());
  query(state, glissade::Terrain(g));
}
BENCHMARK(BM_GroundQueryHeightfield)->Arg(0)->Arg(1);

void BM_GroundQueryStairs(benchmark::State& state) {
  glissade::GroundGeometry g;
  g.planes.push_back({Vec3::Zero(), Vec3::UnitZ()});
  for (int k = 0; k < 3; ++k) g.boxes.push_back({Vec3(0.2 + 0.25 * k + 1.0, 0.0, 0.05 * (k + 1)), Vec3(1.0, 2.0, 0.05 * (k + 1)), 0.0});
  query(state, glissade::Terrain(g));
}
BENCHMARK(BM_GroundQueryStairs)->Arg(0)->Arg(1);

void BM_GroundQueryFlat(benchmark::State& state) { query(state, glissade::FlatGround(0.0)); }
BENCHMARK(BM_GroundQueryFlat)->Arg(0)->Arg(1);

}  // namespace
