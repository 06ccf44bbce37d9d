#include "glissade/io/terrain_reader.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <sstream>

#include "glissade/io/input_error.hpp"
#include "glissade/io/scenario.hpp"

namespace glissade {

namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

void checkGridSize(const std::string& path, long long rows, long long cols) {
  if (rows < 2 || cols < 2)
    throw InputError(path, "", "a heightfield of at least 2 x 2 samples (got " + std::to_string(rows) + " x " + std::to_string(cols) + ")");
  if (rows * cols > kMaxHeightfieldSamples)
    throw InputError(path, "", "a heightfield of at most " + std::to_string(kMaxHeightfieldSamples) + " samples (got " +
                                   std::to_string(rows) + " x " + std::to_string(cols) + ")");
}

// A libpng read in progress: what libpng reports on a failure is kept for the message, and libpng
// then longjmps back to the setjmp of pngHeader or pngImage, functions that hold only plain C
// objects (no destructor is skipped by the jump).
struct PngRead {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = "";
  PngRead() {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, this, fail, ignore);
    if (png) info = png_create_info_struct(png);
  }
  ~PngRead() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
  PngRead(const PngRead&) = delete;
  PngRead& operator=(const PngRead&) = delete;
  static void fail(png_structp png, png_const_charp message) {
    auto* read = static_cast<PngRead*>(png_get_error_ptr(png));
    std::snprintf(read->message, sizeof read->message, "%s", message);
    png_longjmp(png, 1);
  }
  static void ignore(png_structp, png_const_charp) {}
};

bool pngHeader(PngRead& r, std::FILE* file, png_uint_32& width, png_uint_32& height, int& type, int& bits) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, file);
  png_read_info(r.png, r.info);
  width = png_get_image_width(r.png, r.info);
  height = png_get_image_height(r.png, r.info);
  type = png_get_color_type(r.png, r.info);
  bits = png_get_bit_depth(r.png, r.info);
  return true;
}

bool pngImage(PngRead& r, png_bytepp rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows);
  return true;
}

// Greyscale samples, 8-bit ones scaled by 257 to the 16-bit range.
HeightGrid readPng(const std::string& path) {
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  const std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path, "", "a readable heightfield image");
  png_byte signature[8];
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw InputError(path, "", "a PNG image (the file does not start with the PNG signature)");
  std::rewind(file.get());
  PngRead read;
  if (!read.info) throw InputError(path, "", "a PNG heightfield (libpng could not start)");
  png_uint_32 width = 0, height = 0;
  int type = 0, bits = 0;
  if (!pngHeader(read, file.get(), width, height, type, bits))
    throw InputError(path, "", std::string("a readable PNG heightfield: ") + read.message);
  if (type != PNG_COLOR_TYPE_GRAY || (bits != 8 && bits != 16))
    throw InputError(path, "", "an 8- or 16-bit greyscale PNG (no colour, alpha or palette; got colour type " +
                                   std::to_string(type) + ", " + std::to_string(bits) + " bits)");
  checkGridSize(path, height, width);
  const std::size_t rowBytes = png_get_rowbytes(read.png, read.info);
  std::vector<png_byte> bytes(rowBytes * height);
  std::vector<png_bytep> rows(height);
  for (png_uint_32 r = 0; r < height; ++r) rows[r] = bytes.data() + r * rowBytes;
  if (!pngImage(read, rows.data())) throw InputError(path, "", std::string("a readable PNG heightfield: ") + read.message);
  HeightGrid grid{static_cast<int>(height), static_cast<int>(width), std::vector<double>(std::size_t(width) * height), true};
  for (std::size_t i = 0; i < grid.values.size(); ++i)
    grid.values[i] = (bits == 16 ? (bytes[2 * i] << 8 | bytes[2 * i + 1]) : bytes[i] * 257) / 65535.0;
  return grid;
}

HeightGrid readText(const std::string& path) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw InputError(path, "", "a readable heightfield file");
  HeightGrid grid;
  std::istringstream lines(*text);
  std::string line;
  int lineNumber = 0;
  while (std::getline(lines, line)) {
    ++lineNumber;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    int count = 0;
    const char* p = line.c_str();
    while (*p) {
      while (*p == ' ' || *p == '\t' || *p == ',' || *p == '\r') ++p;
      if (!*p) break;
      char* end = nullptr;
      const double value = std::strtod(p, &end);
      if (end == p || !(*end == '\0' || *end == ' ' || *end == '\t' || *end == ',' || *end == '\r'))
        throw InputError(path, "line " + std::to_string(lineNumber), "numbers separated by commas or spaces");
      if (!std::isfinite(value) || !(std::abs(value) <= kMaxInputMagnitude))
        throw InputError(path, "line " + std::to_string(lineNumber), "finite heights (got " + std::string(p, static_cast<std::size_t>(end - p)) + ")");
      grid.values.push_back(value);
      ++count;
      p = end;
      if (static_cast<long long>(grid.values.size()) > kMaxHeightfieldSamples)
        throw InputError(path, "", "a heightfield of at most " + std::to_string(kMaxHeightfieldSamples) + " samples");
    }
    if (grid.rows == 0) grid.cols = count;
    if (count != grid.cols)
      throw InputError(path, "line " + std::to_string(lineNumber),
                       "rows of equal length (" + std::to_string(grid.cols) + " numbers like the first; got " + std::to_string(count) + ")");
    ++grid.rows;
  }
  checkGridSize(path, grid.rows, grid.cols);
  return grid;
}

class TerrainParser {
 public:
  explicit TerrainParser(const TerrainContext& c) : c_(c), y_(c.yaml) {}

  GroundGeometry parse(const YAML::Node& n, const std::string& key) const {
    y_.checkKeys(n, key, {"planes", "boxes", "heightfields", "patches"});
    GroundGeometry g;
    each(n, key, "planes", [&](const YAML::Node& e, const std::string& k) { g.planes.push_back(plane(e, k)); });
    each(n, key, "boxes", [&](const YAML::Node& e, const std::string& k) { g.boxes.push_back(box(e, k)); });
    each(n, key, "heightfields", [&](const YAML::Node& e, const std::string& k) { g.heightfields.push_back(heightfield(e, k)); });
    each(n, key, "patches", [&](const YAML::Node& e, const std::string& k) { g.patches.push_back(patch(e, k)); });
    if (g.planes.empty() && g.boxes.empty() && g.heightfields.empty()) y_.fail(key, "at least one plane, box or heightfield");
    return g;
  }

 private:
  template <typename F>
  void each(const YAML::Node& n, const std::string& key, const char* name, F&& f) const {
    const YAML::Node list = n[name];
    if (!list) return;
    const std::string k = joinKey(key, name);
    if (!list.IsSequence()) y_.fail(k, "a list" + YamlReader::found(list));
    for (std::size_t i = 0; i < list.size(); ++i) f(list[i], indexKey(k, i));
  }

  double coordinate(const YAML::Node& n, const std::string& key) const {
    return y_.bounded(n, key, c_.maxDistance, "m in magnitude");
  }
  template <int N>
  Eigen::Matrix<double, N, 1> coordinates(const YAML::Node& n, const std::string& key) const {
    return y_.bounded(n, key, N, c_.maxDistance, "m in magnitude");
  }
  template <int N>
  Eigen::Matrix<double, N, 1> sizes(const YAML::Node& n, const std::string& key) const {
    const Eigen::Matrix<double, N, 1> v = coordinates<N>(n, key);
    for (int i = 0; i < N; ++i)
      if (!(v[i] > 0.0)) y_.fail(indexKey(key, i), "a size > 0 m (got " + formatNumber(v[i]) + ")");
    return v;
  }
  static double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

  GroundPlane plane(const YAML::Node& n, const std::string& key) const {
    y_.checkKeys(n, key, {"point", "normal", "incline", "uphill"});
    GroundPlane p;
    p.point = coordinates<3>(y_.required(n, key, "point"), joinKey(key, "point"));
    if (n["normal"]) {
      if (n["incline"] || n["uphill"]) y_.fail(key, "either normal or incline (and uphill), not both");
      const Vec3 normal = y_.numbers(n["normal"], joinKey(key, "normal"), 3);
      if (!(normal.norm() > 1e-9)) y_.fail(joinKey(key, "normal"), "a non-zero vector");
      p.normal = normal.normalized();
    } else {
      const double incline = radians(y_.inRange(y_.required(n, key, "incline"), joinKey(key, "incline"), 0.0, 80.0));
      const double uphill = n["uphill"] ? radians(y_.inRange(n["uphill"], joinKey(key, "uphill"), -360.0, 360.0)) : 0.0;
      p.normal << -std::sin(incline) * std::cos(uphill), -std::sin(incline) * std::sin(uphill), std::cos(incline);
    }
    return p;
  }

  GroundBox box(const YAML::Node& n, const std::string& key) const {
    y_.checkKeys(n, key, {"centre", "size", "yaw"});
    GroundBox b;
    b.centre = coordinates<3>(y_.required(n, key, "centre"), joinKey(key, "centre"));
    b.halfExtents = 0.5 * sizes<3>(y_.required(n, key, "size"), joinKey(key, "size"));
    if (n["yaw"]) b.yaw = radians(y_.inRange(n["yaw"], joinKey(key, "yaw"), -360.0, 360.0));
    return b;
  }

  GroundHeightfield heightfield(const YAML::Node& n, const std::string& key) const {
    y_.checkKeys(n, key, {"file", "origin", "size", "height_range", "base"});
    const std::string file = y_.string(y_.required(n, key, "file"), joinKey(key, "file"));
    const std::string path = (fs::path(c_.directory) / file).lexically_normal().string();
    const bool png = lowercase(fs::path(file).extension().string()) == ".png";
    GroundHeightfield f;
    f.origin = coordinates<2>(y_.required(n, key, "origin"), joinKey(key, "origin"));
    const Eigen::Vector2d size = sizes<2>(y_.required(n, key, "size"), joinKey(key, "size"));
    f.sizeX = size.x();
    f.sizeY = size.y();
    double lo = 0.0, hi = 1.0;
    if (png) {
      const std::string k = joinKey(key, "height_range");
      const Eigen::Vector2d range = coordinates<2>(y_.required(n, key, "height_range"), k);
      if (!(range[0] < range[1])) y_.fail(k, "[lo, hi] with lo < hi (got [" + formatNumber(range[0]) + ", " + formatNumber(range[1]) + "])");
      lo = range[0];
      hi = range[1];
    } else if (n["height_range"]) {
      y_.fail(joinKey(key, "height_range"), "no height range for a text heightfield (its heights are in m as written)");
    }
    const HeightGrid grid = readHeightGrid(path);
    f.rows = grid.rows;
    f.cols = grid.cols;
    f.heights.resize(grid.values.size());
    for (int r = 0; r < grid.rows; ++r)  // file row 0 is the far edge (y = origin_y + size_y)
      for (int c = 0; c < grid.cols; ++c) {
        const double v = grid.values[static_cast<std::size_t>(r) * grid.cols + c];
        const double z = grid.normalized ? lo + (hi - lo) * v : v;
        if (!(std::abs(z) <= c_.maxDistance))
          throw InputError(path, "row " + std::to_string(r + 1) + ", column " + std::to_string(c + 1),
                           "heights of at most " + formatNumber(c_.maxDistance) + " m in magnitude (got " + formatNumber(z) + ")");
        f.heights[static_cast<std::size_t>(grid.rows - 1 - r) * grid.cols + c] = z;
      }
    const double lowest = *std::min_element(f.heights.begin(), f.heights.end());
    if (n["base"]) {
      f.base = coordinate(n["base"], joinKey(key, "base"));
      if (!(f.base < lowest))
        y_.fail(joinKey(key, "base"), "a height below the lowest sample " + formatNumber(lowest) + " m (got " + formatNumber(f.base) + ")");
    } else {
      f.base = lowest - c_.robotSize;
    }
    return f;
  }

  FrictionPatch patch(const YAML::Node& n, const std::string& key) const {
    y_.checkKeys(n, key, {"min", "max", "mu"});
    FrictionPatch p;
    p.min = coordinates<2>(y_.required(n, key, "min"), joinKey(key, "min"));
    p.max = coordinates<2>(y_.required(n, key, "max"), joinKey(key, "max"));
    if (!(p.min.array() <= p.max.array()).all()) y_.fail(joinKey(key, "max"), "a corner at or beyond min in x and y");
    p.mu = y_.inRange(y_.required(n, key, "mu"), joinKey(key, "mu"), kMinFriction, kMaxFriction);
    return p;
  }

  const TerrainContext& c_;
  const YamlReader& y_;
};

}  // namespace

HeightGrid readHeightGrid(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw InputError(path, "", "a heightfield file (PNG, CSV or text) that exists");
  return lowercase(fs::path(path).extension().string()) == ".png" ? readPng(path) : readText(path);
}

GroundGeometry parseTerrain(const TerrainContext& context, const YAML::Node& node, const std::string& key) {
  return TerrainParser(context).parse(node, key);
}

}  // namespace glissade
