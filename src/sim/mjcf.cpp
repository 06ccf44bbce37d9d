#include "glissade/sim/mjcf.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <mujoco/mujoco.h>

#include "glissade/contact/terrain.hpp"
#include "glissade/model/xml_escape.hpp"

namespace glissade {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("MjcfOptions: " + what);
}

// The world (x, y) rectangle a box covers (its bounding rectangle when yawed).
struct Rectangle {
  Eigen::Vector2d min, max;
};

Rectangle footprint(const GroundBox& b) {
  const double c = std::abs(std::cos(b.yaw)), s = std::abs(std::sin(b.yaw));
  const Eigen::Vector2d reach(c * b.halfExtents.x() + s * b.halfExtents.y(), s * b.halfExtents.x() + c * b.halfExtents.y());
  return {b.centre.head<2>() - reach, b.centre.head<2>() + reach};
}

Rectangle footprint(const GroundHeightfield& f) { return {f.origin, f.origin + Eigen::Vector2d(f.sizeX, f.sizeY)}; }

// Whether the interiors of a rectangle and a friction patch intersect.
bool overlaps(const Rectangle& r, const FrictionPatch& p) {
  return (p.min.array() < r.max.array()).all() && (p.max.array() > r.min.array()).all();
}

bool overlapsAnyPatch(const Rectangle& r, const std::vector<FrictionPatch>& patches) {
  return std::any_of(patches.begin(), patches.end(), [&](const FrictionPatch& p) { return overlaps(r, p); });
}

// The primitives and patches must be valid as a Terrain's (contact/terrain.hpp, which throws
// naming the field) and representable (mujocoGroundProblem).
void validateGround(const GroundGeometry& g) {
  if (g.planes.empty() && g.boxes.empty() && g.heightfields.empty()) return;  // no ground
  const Terrain valid(g);
  const std::string problem = mujocoGroundProblem(g);
  require(problem.empty(), problem);
}

void validate(const MjcfOptions& o) {
  require(o.timestep > 0.0, "timestep must be > 0 s");
  require(o.friction >= 0.0, "friction must be >= 0");
  validateGround(o.ground);
  const ContactSoftness& c = o.contact;
  require(c.timeConstant > 0.0, "contact.timeConstant must be > 0 s");
  require(c.dampingRatio > 0.0, "contact.dampingRatio must be > 0");
  require(c.impedanceMin > 0.0 && c.impedanceMin < 1.0, "contact.impedanceMin must be in (0, 1)");
  require(c.impedanceMax > 0.0 && c.impedanceMax < 1.0, "contact.impedanceMax must be in (0, 1)");
  require(c.impedanceWidth > 0.0, "contact.impedanceWidth must be > 0 m");
  require(c.impedanceMidpoint > 0.0 && c.impedanceMidpoint < 1.0, "contact.impedanceMidpoint must be in (0, 1)");
  require(c.impedancePower >= 1.0, "contact.impedancePower must be >= 1");
  require(o.solverIterations >= 1, "solverIterations must be >= 1");
  require(o.solverTolerance >= 0.0, "solverTolerance must be >= 0");
  require(o.noslipIterations >= 0, "noslipIterations must be >= 0");
}

// Principal moments and axes of a rotational inertia C = R diag(moments) R^T, R a rotation.
// MuJoCo gets these (diaginertia + quat) rather than fullinertia: its compiler (2.2.2) diagonalizes
// fullinertia with a Jacobi iteration that stops once the next rotation is below ~1e-6 rad, which
// reproduces C only to ~1e-7 relative.
struct PrincipalInertia {
  Vec3 moments;
  Eigen::Quaterniond axes;
};

PrincipalInertia principal(const Mat3& C) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(C);
  Mat3 R = eig.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  return {eig.eigenvalues(), Eigen::Quaterniond(R)};
}

// Shortest text that reads back as exactly `x` (std::to_chars: round trip, locale independent).
std::string num(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string text(const Vec3& v) { return num(v.x()) + ' ' + num(v.y()) + ' ' + num(v.z()); }

// In MuJoCo's order: w x y z.
std::string text(const Eigen::Quaterniond& q) {
  return num(q.w()) + ' ' + num(q.x()) + ' ' + num(q.y()) + ' ' + num(q.z());
}

// Contact attributes of the feet and the ground, with Coulomb coefficient `mu`. Apart from the
// friction of a ground geom in a friction patch they are equal on both geoms of a contact, so
// MuJoCo's mixing of the two leaves them unchanged.
std::string contactAttributes(const MjcfOptions& o, double mu) {
  const ContactSoftness& c = o.contact;
  return " condim=\"3\" friction=\"" + num(mu) + " 0 0\" solref=\"" + num(c.timeConstant) + ' ' +
         num(c.dampingRatio) + "\" solimp=\"" + num(c.impedanceMin) + ' ' + num(c.impedanceMax) + ' ' +
         num(c.impedanceWidth) + ' ' + num(c.impedanceMidpoint) + ' ' + num(c.impedancePower) + '"';
}

// What MuJoCo's hfield stores of a heightfield: the lowest height and the elevation range (1 m
// when every height is equal: MuJoCo's sizes must be > 0), the samples mapping to [0, 1] between.
struct Elevation {
  double lowest, range;
};

Elevation elevation(const GroundHeightfield& f) {
  const auto [low, high] = std::minmax_element(f.heights.begin(), f.heights.end());
  return {*low, *high > *low ? *high - *low : 1.0};
}

class MjcfWriter {
 public:
  MjcfWriter(const Model& model, const MjcfOptions& options)
      : model_(model), options_(options), contact_(contactAttributes(options, options.friction)), children_(model.nbodies()) {
    os_.imbue(std::locale::classic());
    assets_.imbue(std::locale::classic());
    ground_.imbue(std::locale::classic());
    for (int i = 1; i < model.nbodies(); ++i) children_[model.body(i).parent].push_back(i);
  }

  std::string document() {
    os_ << "<mujoco model=\"" << escapeXml(model_.name()) << "\">\n"
        << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n"
        << "  <option timestep=\"" << num(options_.timestep) << "\" gravity=\"" << text(model_.gravity())
        << "\" cone=\"" << (options_.ellipticCones ? "elliptic" : "pyramidal") << "\" iterations=\""
        << options_.solverIterations << "\" tolerance=\"" << num(options_.solverTolerance)
        << "\" noslip_iterations=\"" << options_.noslipIterations << "\"/>\n";
    ground();
    if (!assets_.str().empty()) os_ << "  <asset>\n" << assets_.str() << "  </asset>\n";
    os_ << "  <worldbody>\n" << ground_.str();
    body(0, 2);
    os_ << "  </worldbody>\n  <actuator>\n";
    for (const std::string& joint : model_.jointNames())
      os_ << "    <motor name=\"" << escapeXml(joint) << "\" joint=\"" << escapeXml(joint) << "\" gear=\"1\"/>\n";
    os_ << "  </actuator>\n</mujoco>\n";
    return os_.str();
  }

 private:
  // The ground's geoms into ground_ and its heightfields' hfields into assets_ (see the header).
  void ground() {
    const GroundGeometry& g = options_.ground;
    for (const GroundPlane& p : g.planes) {
      if (g.patches.empty()) {
        geom("plane", " size=\"0 0 1\" pos=\"" + text(p.point) + "\" zaxis=\"" + text(p.normal) + '"', options_.friction);
        continue;
      }
      Eigen::Vector2d low = g.patches[0].min, high = g.patches[0].max;
      for (const FrictionPatch& patch : g.patches) {
        low = low.cwiseMin(patch.min);
        high = high.cwiseMax(patch.max);
      }
      const Eigen::Vector2d reach = Eigen::Vector2d::Constant(kGroundTileReach);
      tiles(low - reach, high + reach, p.point.z() - kGroundTileReach, p.point.z());
    }
    for (const GroundBox& b : g.boxes) {
      if (overlapsAnyPatch(footprint(b), g.patches))  // yaw 0 (validateGround)
        tiles(b.centre.head<2>() - b.halfExtents.head<2>(), b.centre.head<2>() + b.halfExtents.head<2>(),
              b.centre.z() - b.halfExtents.z(), b.centre.z() + b.halfExtents.z());
      else
        box(b.centre, b.halfExtents, b.yaw, options_.friction);
    }
    for (const GroundHeightfield& f : g.heightfields) {
      const Elevation e = elevation(f);
      const std::string name = nextGroundName();
      assets_ << "    <hfield name=\"" << name << "\" nrow=\"" << f.rows << "\" ncol=\"" << f.cols << "\" size=\""
              << num(f.sizeX / 2) << ' ' << num(f.sizeY / 2) << ' ' << num(e.range) << ' ' << num(e.lowest - f.base)
              << "\"/>\n";
      const Vec3 centre(f.origin.x() + f.sizeX / 2, f.origin.y() + f.sizeY / 2, e.lowest);
      geom(name, "hfield", " hfield=\"" + name + "\" pos=\"" + text(centre) + '"', options_.friction);
    }
  }

  // The world-aligned box [min, max] x [bottom, top] cut along every patch boundary that crosses
  // it, each piece with the friction at its centre.
  void tiles(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double bottom, double top) {
    const std::vector<double> xs = cuts(min.x(), max.x(), 0), ys = cuts(min.y(), max.y(), 1);
    for (std::size_t j = 0; j + 1 < ys.size(); ++j)
      for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
        const Vec3 low(xs[i], ys[j], bottom), high(xs[i + 1], ys[j + 1], top);
        const Vec3 centre = (low + high) / 2;
        box(centre, (high - low) / 2, 0.0, frictionAt(centre.head<2>()));
      }
  }

  // lo, every patch boundary along `axis` strictly between lo and hi, and hi, increasing.
  std::vector<double> cuts(double lo, double hi, int axis) const {
    std::vector<double> c = {lo, hi};
    for (const FrictionPatch& p : options_.ground.patches)
      for (double v : {p.min[axis], p.max[axis]})
        if (v > lo && v < hi) c.push_back(v);
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    return c;
  }

  // The Coulomb coefficient at `point`: a patch's, else the options' friction (as the contact step's).
  double frictionAt(const Eigen::Vector2d& point) const {
    return frictionCoefficient(patchFriction(options_.ground.patches, point.x(), point.y()), options_.friction);
  }

  void box(const Vec3& centre, const Vec3& halfExtents, double yaw, double mu) {
    geom("box", " size=\"" + text(halfExtents) + "\" pos=\"" + text(centre) + "\" euler=\"0 0 " + num(yaw) + '"', mu);
  }

  void geom(const std::string& type, const std::string& shape, double mu) { geom(nextGroundName(), type, shape, mu); }

  // A ground geom; it takes precedence over the foot (priority) when their frictions differ.
  void geom(const std::string& name, const std::string& type, const std::string& shape, double mu) {
    ground_ << "    <geom name=\"" << name << "\" type=\"" << type << '"' << shape << " contype=\"0\" conaffinity=\"1\""
            << (mu != options_.friction ? " priority=\"1\"" : "") << contactAttributes(options_, mu) << "/>\n";
  }

  std::string nextGroundName() {
    const int i = groundGeoms_++;
    return i == 0 ? std::string("ground") : "ground_" + std::to_string(i);
  }

  // Body i and its subtree, indented by `depth` levels; children in increasing index order, which
  // reproduces the depth-first pre-order of the Model.
  void body(int i, int depth) {
    const std::string pad(2 * depth, ' ');
    const BodySpec& b = model_.body(i);
    if (i == 0) {
      os_ << pad << "<body name=\"" << escapeXml(b.name) << "\">\n" << pad << "  <freejoint name=\"floating_base\"/>\n";
    } else {
      os_ << pad << "<body name=\"" << escapeXml(b.name) << "\" pos=\"" << text(b.placement.p) << "\" quat=\""
          << text(Eigen::Quaterniond(b.placement.R)) << "\">\n"
          << pad << "  <joint name=\"" << escapeXml(b.jointName) << "\" type=\""
          << (b.jointType == JointType::Revolute ? "hinge" : "slide") << "\" pos=\"0 0 0\" axis=\"" << text(b.axis)
          << "\" armature=\"0\" damping=\"0\" stiffness=\"0\" frictionloss=\"0\"/>\n";
    }
    const PrincipalInertia principalInertia = principal(b.inertia.inertiaCom);
    os_ << pad << "  <inertial pos=\"" << text(b.inertia.com) << "\" mass=\"" << num(b.inertia.mass) << "\" diaginertia=\""
        << text(principalInertia.moments) << "\" quat=\"" << text(principalInertia.axes) << "\"/>\n";
    for (const ContactPoint& foot : model_.contacts()) {
      if (foot.body != i) continue;
      const double radius = std::max(foot.radius, kMinimumFootRadius);
      os_ << pad << "  <site name=\"" << escapeXml(foot.name) << "\" pos=\"" << text(foot.offset) << "\" size=\""
          << num(radius) << "\"/>\n"
          << pad << "  <geom name=\"" << escapeXml(foot.name) << "\" type=\"sphere\" pos=\"" << text(foot.offset)
          << "\" size=\"" << num(radius) << "\" contype=\"1\" conaffinity=\"0\"" << contact_ << "/>\n";
    }
    for (int c : children_[i]) body(c, depth + 1);
    os_ << pad << "</body>\n";
  }

  const Model& model_;
  const MjcfOptions& options_;
  const std::string contact_;
  std::ostringstream os_;
  std::ostringstream assets_;
  std::ostringstream ground_;
  int groundGeoms_ = 0;
  std::vector<std::vector<int>> children_;
};

}  // namespace

std::string mujocoGroundProblem(const GroundGeometry& g) {
  for (std::size_t i = 0; i < g.planes.size(); ++i)
    if (!g.patches.empty() && g.planes[i].normal != Vec3::UnitZ())
      return "ground.planes[" + std::to_string(i) + "] is not horizontal (normal (0, 0, 1)): MuJoCo's friction is "
             "per geom, and friction patches can only be cut out of horizontal planes";
  for (std::size_t i = 0; i < g.boxes.size(); ++i)
    if (g.boxes[i].yaw != 0.0 && overlapsAnyPatch(footprint(g.boxes[i]), g.patches))
      return "ground.boxes[" + std::to_string(i) + "] is yawed and overlaps a friction patch: only boxes of yaw 0 "
             "can be cut along a patch's (world-aligned) boundary";
  for (std::size_t i = 0; i < g.heightfields.size(); ++i)
    if (overlapsAnyPatch(footprint(g.heightfields[i]), g.patches))
      return "ground.heightfields[" + std::to_string(i) + "] overlaps a friction patch: MuJoCo's friction is per "
             "geom and a heightfield cannot be cut";
  return "";
}

std::string toMjcf(const Model& model, const MjcfOptions& options) {
  validate(options);
  return MjcfWriter(model, options).document();
}

MujocoModel compileMjcf(const Model& model, const MjcfOptions& options, const std::string& name) {
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(model, options), name);
  mjModel* m = mujoco.model();
  const std::vector<GroundHeightfield>& fields = options.ground.heightfields;
  for (std::size_t k = 0; k < fields.size(); ++k) {  // MuJoCo's hfield k is heightfield k
    const Elevation e = elevation(fields[k]);
    float* data = m->hfield_data + m->hfield_adr[k];
    for (std::size_t i = 0; i < fields[k].heights.size(); ++i)
      data[i] = static_cast<float>((fields[k].heights[i] - e.lowest) / e.range);
  }
  return mujoco;
}

}  // namespace glissade
