#pragma once
// The `terrain:` section of a scenario (io/scenario.hpp) and the heightfield files it names: the
// geometry of a Terrain (contact/terrain.hpp). Schema (every key checked; lengths in m, angles in
// degrees, world frame, z up):
//
//   terrain:
//     planes:                          # half-spaces below a plane (a floor, a slope)
//       - {point: [x, y, z], normal: [nx, ny, nz]}   # any non-zero normal, normalized on reading
//       - {point: [x, y, z], incline: deg, uphill: deg}
//                                      # or a slope: rising at `incline` (0 to 80) towards the
//                                      # heading `uphill` (0 = +x, 90 = +y; default 0)
//     boxes:                           # steps, stair treads, platforms
//       - {centre: [x, y, z], size: [sx, sy, sz] (full sizes > 0), yaw: deg (default 0)}
//     heightfields:
//       - {file: rough.png | rough.csv,  # relative to the scenario file
//          origin: [x, y] (the corner of least x and y), size: [sx, sy] (> 0),
//          height_range: [lo, hi],     # PNG only: pixel value 0 -> lo, the largest value (255 or
//                                      # 65535) -> hi [m], lo < hi
//          base: z}                    # bottom of the solid (default: the lowest height minus one
//                                      # robot size L)
//     patches:                         # friction on top of the scenario's mu (later on top)
//       - {min: [x, y], max: [x, y], mu: m (1e-3 to 10, like mu)}
//   At least one plane, box or heightfield. Coordinates are within kMaxDistanceInRobotSizes robot
//   sizes of the origin, like every scenario position; a box's sizes and a heightfield's size and
//   heights likewise.
//
// Heightfield files: a grid of rows x cols samples, 2 <= rows, cols and rows * cols <=
// kMaxHeightfieldSamples. The file's first row is the far edge y = origin_y + size_y (as a map is
// drawn: north up), its last row y = origin_y; its first column is x = origin_x.
//   .png: 8- or 16-bit greyscale (no colour, no alpha, not palette), read with libpng; the
//         values map linearly onto height_range.
//   .csv / .txt (any other extension): one row per line, numbers separated by commas and/or white
//         space, every row as long as the first; heights in m as written (no height_range);
//         empty lines and lines starting with # are skipped.
// Errors are InputErrors naming the scenario file and key, or the heightfield file and its line
// / what is wrong with it (exit code 2 at the command line).
#include <string>

#include <yaml-cpp/yaml.h>

#include "glissade/contact/ground.hpp"
#include "glissade/io/yaml_reader.hpp"

namespace glissade {

/// Most samples of one heightfield.
inline constexpr long long kMaxHeightfieldSamples = 1000000;

/// A grid of samples as a heightfield file stores it, in file order (row 0 first).
struct HeightGrid {
  int rows = 0;
  int cols = 0;
  std::vector<double> values;  ///< rows * cols, row-major; PNG: in [0, 1]; text: as written
  bool normalized = false;     ///< PNG (values in [0, 1], to map onto a height range)
};

/// Reads a heightfield file (the formats above); InputError naming `path` on any problem.
HeightGrid readHeightGrid(const std::string& path);

/// What the terrain section's limits derive from.
struct TerrainContext {
  const YamlReader& yaml;
  std::string directory;    ///< of the scenario file: heightfield paths are relative to it
  double robotSize = 1.0;   ///< L [m] (the scenario's robot)
  double maxDistance = 1e3; ///< largest coordinate magnitude [m]
};

/// The geometry of the `terrain` node at `key` (validated as a Terrain would be, with messages
/// naming the key).
GroundGeometry parseTerrain(const TerrainContext& context, const YAML::Node& node, const std::string& key);

}  // namespace glissade
