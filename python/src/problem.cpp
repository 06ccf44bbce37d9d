// The problem layer (include/glissade/problem): activations, cost terms (the library's, and terms
// written in Python), cost stacks, the stage problem, the finite-difference check of a term.
#include "bindings.hpp"

#include <cmath>
#include <limits>
#include <mutex>

#include "glissade/problem/cost_registry.hpp"
#include "glissade/problem/cost_term_check.hpp"
#include "glissade/problem/stage_problem.hpp"
#include "glissade/problem/terms/applied_torque_term.hpp"
#include "glissade/problem/terms/base_velocity_term.hpp"
#include "glissade/problem/terms/contact_height_term.hpp"
#include "glissade/problem/terms/control_term.hpp"
#include "glissade/problem/terms/foot_clearance_term.hpp"
#include "glissade/problem/terms/joint_position_term.hpp"
#include "glissade/problem/terms/state_term.hpp"

namespace glissade::python {

namespace {

/// What a cost term written in Python sees of the point it is evaluated at (copies, made for the
/// call; `step` is valid during the call only).
struct PyStagePoint {
  double time = 0.0;
  Eigen::VectorXd x, u;
  const StepperData* step = nullptr;
  Matrix3X contactPosition;
  Eigen::MatrixXd contactJacobian;
  Eigen::VectorXd contactVelocity, gaps;
};

/// A cost term written in Python (duck-typed): `residual_size` (int), `depends_on_control` (bool,
/// default False), `needs` (optional: any of "contact_kinematics", "contact_velocities",
/// "contact_frames", "step_contact_derivatives": point.step's d_impulse_* and d_slip_velocity_* in
/// jacobians()), `residual(point) -> (nr,)`, `jacobians(point) -> (Rx (nr, ndx), Ru (nr, nu)
/// or None)`. Every call takes the GIL: a prototype, much slower than a C++ term. A Python
/// exception makes the residual NaN (a numerical failure for the solver) and is kept in
/// `last_error`.
class PythonCostTerm final : public CostTerm {
 public:
  explicit PythonCostTerm(py::object term) : term_(std::move(term)) {
    nr_ = py::cast<int>(term_.attr("residual_size"));
    if (nr_ < 1) throw py::value_error("a Python cost term needs residual_size >= 1");
    dependsOnControl_ = py::hasattr(term_, "depends_on_control") && py::cast<bool>(term_.attr("depends_on_control"));
    if (py::hasattr(term_, "needs"))
      for (const py::handle need : term_.attr("needs")) {
        const std::string n = py::cast<std::string>(need);
        if (n == "contact_kinematics") needs_.contactKinematics = true;
        else if (n == "contact_velocities") needs_.contactVelocities = needs_.contactKinematics = true;
        else if (n == "contact_frames") needs_.contactFrames = needs_.contactKinematics = true;
        else if (n == "step_contact_derivatives") needs_.stepContactDerivatives = true;
        else throw py::value_error("needs: contact_kinematics, contact_velocities, contact_frames or step_contact_derivatives (got '" +
                                   n + "')");
      }
  }
  ~PythonCostTerm() override {
    py::gil_scoped_acquire gil;
    term_ = py::object();
  }

  int residualSize() const override { return nr_; }
  bool dependsOnControl() const override { return dependsOnControl_; }
  StageNeeds needs() const override { return needs_; }

  void residual(const StagePoint& p, CostTermData& d) const override {
    py::gil_scoped_acquire gil;
    try {
      const Eigen::VectorXd r = py::cast<Eigen::VectorXd>(term_.attr("residual")(point(p)));
      if (r.size() != nr_) throw py::value_error("residual: " + std::to_string(nr_) + " entries expected");
      d.r = r;
    } catch (const std::exception& e) {
      fail(e.what(), d);
    }
  }

  void jacobians(const StagePoint& p, CostTermData& d) const override {
    py::gil_scoped_acquire gil;
    try {
      const py::tuple J = term_.attr("jacobians")(point(p));
      const Eigen::MatrixXd Rx = py::cast<Eigen::MatrixXd>(J[0]);
      if (Rx.rows() != nr_ || Rx.cols() != d.Rx.cols()) throw py::value_error("jacobians: Rx of (nr, ndx) expected");
      d.Rx = Rx;
      if (J[1].is_none()) {
        d.Ru.setZero();
      } else {
        const Eigen::MatrixXd Ru = py::cast<Eigen::MatrixXd>(J[1]);
        if (Ru.rows() != nr_ || Ru.cols() != d.Ru.cols()) throw py::value_error("jacobians: Ru of (nr, nu) expected");
        d.Ru = Ru;
      }
    } catch (const std::exception& e) {
      fail(e.what(), d);
    }
  }

  std::string lastError() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

 private:
  py::object point(const StagePoint& p) const {
    PyStagePoint s;
    s.time = p.time;
    s.x = p.x;
    s.u = p.u;
    s.step = p.step;
    if (needs_.contactKinematics) {
      s.contactPosition = p.kinematics.data.contactPosition;
      s.contactJacobian = p.kinematics.data.contactJacobian;
    }
    if (needs_.contactVelocities) s.contactVelocity = p.kinematics.contactVelocity;
    if (needs_.contactFrames) {
      s.gaps.resize(static_cast<Eigen::Index>(p.kinematics.frames.size()));
      for (std::size_t c = 0; c < p.kinematics.frames.size(); ++c) s.gaps[static_cast<Eigen::Index>(c)] = p.kinematics.frames[c].gap;
    }
    return py::cast(std::move(s));
  }
  void fail(const char* what, CostTermData& d) const {
    d.r.setConstant(std::numeric_limits<double>::quiet_NaN());
    d.Rx.setConstant(std::numeric_limits<double>::quiet_NaN());
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_.empty()) error_ = what;
  }

  py::object term_;
  int nr_ = 1;
  bool dependsOnControl_ = false;
  StageNeeds needs_;
  mutable std::mutex mutex_;
  mutable std::string error_;
};

/// A CostTerm from a library term or a Python object.
std::shared_ptr<const CostTerm> toTerm(const py::object& term) {
  if (py::isinstance<CostTerm>(term)) return py::cast<std::shared_ptr<CostTerm>>(term);
  return std::make_shared<const PythonCostTerm>(term);
}

std::vector<TimeWindow> toWindows(const std::vector<std::pair<double, double>>& windows) {
  std::vector<TimeWindow> out;
  for (const auto& [start, end] : windows) out.push_back({start, end});
  return out;
}

}  // namespace

void bindProblem(py::module_& m) {
  py::class_<PyStagePoint>(m, "StagePoint", "What a Python cost term is evaluated at (copies; `step` valid during the call).")
      .def_readonly("time", &PyStagePoint::time, "absolute time [s]")
      .def_readonly("x", &PyStagePoint::x, "(nx,) state")
      .def_readonly("u", &PyStagePoint::u, "(nu,) control, empty in the terminal stage")
      .def_property_readonly("step", [](const PyStagePoint& p) { return p.step; }, py::return_value_policy::reference,
                             "StepperData of the step from (x, u), None in the terminal stage")
      .def_readonly("contact_position", &PyStagePoint::contactPosition, "(3, nc) at q (needs contact_kinematics)")
      .def_readonly("contact_jacobian", &PyStagePoint::contactJacobian, "(3 nc, nv) world (needs contact_kinematics)")
      .def_readonly("contact_velocity", &PyStagePoint::contactVelocity, "(3 nc,) J v (needs contact_velocities)")
      .def_readonly("gaps", &PyStagePoint::gaps, "(nc,) [m] (needs contact_frames)");

  py::class_<Activation>(m, "Activation", "a(r): weighted quadratic, or the bounds penalty of limits (activation.hpp).")
      .def_static("quadratic", &Activation::quadratic, py::arg("weights"), "sum w_i r_i^2")
      .def_static("bounds", &Activation::bounds, py::arg("weights"), py::arg("lower"), py::arg("upper"),
                  "sum w_i e_i^2, e_i the excess of r_i beyond [lower_i, upper_i]")
      .def_property_readonly("size", &Activation::size)
      .def_property_readonly("weights", &Activation::weights)
      .def("evaluate", [](const Activation& a, const Eigen::VectorXd& r) {
        if (r.size() != a.size()) throw py::value_error("r: " + std::to_string(a.size()) + " entries expected");
        Eigen::VectorXd g(a.size()), h(a.size());
        const double value = a.evaluate(r, &g, &h);
        return py::make_tuple(value, g, h);
      }, py::arg("r"), "(a(r), gradient, Hessian diagonal)");

  py::class_<CostTerm, std::shared_ptr<CostTerm>>(m, "CostTerm",
                                                  "A residual r(x, u, t) with its Jacobians (cost_term.hpp). The library's "
                                                  "terms derive from it; a Python term is any object with residual_size, "
                                                  "residual(point) and jacobians(point).")
      .def_property_readonly("residual_size", &CostTerm::residualSize)
      .def_property_readonly("depends_on_control", &CostTerm::dependsOnControl);
  py::class_<StateTerm, CostTerm, std::shared_ptr<StateTerm>>(m, "StateTerm", "r = x (-) reference (2 nv,)")
      .def(py::init<const Model&, Eigen::VectorXd>(), py::arg("model"), py::arg("reference"))
      .def_property_readonly("reference", &StateTerm::reference);
  py::class_<ControlTerm, CostTerm, std::shared_ptr<ControlTerm>>(m, "ControlTerm", "r = u (nu,), before saturation")
      .def(py::init<const Model&>(), py::arg("model"));
  py::class_<JointPositionTerm, CostTerm, std::shared_ptr<JointPositionTerm>>(m, "JointPositionTerm",
                                                                              "r = joint positions (nu,)")
      .def(py::init<const Model&>(), py::arg("model"));
  py::class_<AppliedTorqueTerm, CostTerm, std::shared_ptr<AppliedTorqueTerm>>(m, "AppliedTorqueTerm",
                                                                              "r = saturated torques u_hat (nu,) [N m]")
      .def(py::init<const Model&>(), py::arg("model"));
  py::class_<ContactHeightTerm, CostTerm, std::shared_ptr<ContactHeightTerm>>(m, "ContactHeightTerm",
                                                                              "r = z of a contact sphere's centre - height [m]")
      .def(py::init<const Model&, int, double>(), py::arg("model"), py::arg("contact"), py::arg("height"));
  py::class_<BaseVelocityTerm, CostTerm, std::shared_ptr<BaseVelocityTerm>>(
      m, "BaseVelocityTerm", "r = base twist in the heading frame - command (6,): [vx, vy, vz] [m/s], [wx, wy, wz] [rad/s]")
      .def(py::init<const Model&, const Vec6&>(), py::arg("model"), py::arg("command"))
      .def_property_readonly("command", &BaseVelocityTerm::command);
  py::class_<FootClearanceTerm, CostTerm, std::shared_ptr<FootClearanceTerm>>(
      m, "FootClearanceTerm", "r_c = max(0, clearance - gap_c) v_xy,c (2 per contact point)")
      .def(py::init<const Model&, std::vector<int>, double>(), py::arg("model"), py::arg("contacts"), py::arg("clearance"));

  py::class_<CostStack>(m, "CostStack", "Named cost terms with activations and time windows [s] (cost_stack.hpp).")
      .def(py::init<>())
      .def("add", [](CostStack& s, const std::string& name, const py::object& term, const Activation& activation,
                     const std::vector<std::pair<double, double>>& windows) {
        s.add({name, toTerm(term), activation, toWindows(windows)});
      }, py::arg("name"), py::arg("term"), py::arg("activation"), py::arg("windows") = std::vector<std::pair<double, double>>{},
         "Adds a term (a library CostTerm or a Python term) under a unique name; windows: [(start, end), ...] [s].")
      .def_property_readonly("names", [](const CostStack& s) {
        std::vector<std::string> names;
        for (const CostEntry& e : s.entries()) names.push_back(e.name);
        return names;
      })
      .def("term", [](const CostStack& s, const std::string& name) -> std::shared_ptr<CostTerm> {
        const int i = s.find(name);
        if (i < 0) throw py::key_error(name);
        return std::const_pointer_cast<CostTerm>(s.entries()[i].term);
      }, py::arg("name"))
      .def("activation", [](const CostStack& s, const std::string& name) {
        const int i = s.find(name);
        if (i < 0) throw py::key_error(name);
        return s.entries()[i].activation;
      }, py::arg("name"))
      .def("windows", [](const CostStack& s, const std::string& name) {
        const int i = s.find(name);
        if (i < 0) throw py::key_error(name);
        std::vector<std::pair<double, double>> out;
        for (const TimeWindow& w : s.entries()[i].windows) out.emplace_back(w.start, w.end);
        return out;
      }, py::arg("name"))
      .def("python_error", [](const CostStack& s, const std::string& name) {
        const int i = s.find(name);
        if (i < 0) throw py::key_error(name);
        const auto* term = dynamic_cast<const PythonCostTerm*>(s.entries()[i].term.get());
        return term ? term->lastError() : std::string();
      }, py::arg("name"), "the first exception a Python term raised during evaluation ('' if none)")
      .def("__len__", &CostStack::size)
      .def("__contains__", [](const CostStack& s, const std::string& name) { return s.find(name) >= 0; });

  py::class_<ScenarioCosts>(m, "ScenarioCosts", "The running and terminal cost stacks of a problem.")
      .def(py::init<>())
      .def(py::init([](CostStack running, CostStack terminal) { return ScenarioCosts{std::move(running), std::move(terminal)}; }),
           py::arg("running"), py::arg("terminal"))
      .def_readwrite("running", &ScenarioCosts::running)
      .def_readwrite("terminal", &ScenarioCosts::terminal);

  m.def("cost_term_keys", [] { return CostTermRegistry::builtin().keys(); }, "scenario keys of the library's cost term types");
  m.def("cost_term_example", [](const std::string& key) {
    const CostTermRegistry registry = CostTermRegistry::builtin();
    const CostTermType* type = registry.find(key);
    if (!type) throw py::key_error(key);
    return type->example;
  }, py::arg("key"), "an example YAML value of a scenario cost key (for models/anymal)");

  py::class_<ShootingProblem>(m, "ShootingProblem", "The problem the solver sees (problem/shooting_problem.hpp).")
      .def_property_readonly("nx", &ShootingProblem::nx)
      .def_property_readonly("ndx", &ShootingProblem::ndx)
      .def_property_readonly("nu", &ShootingProblem::nu)
      .def_property_readonly("horizon", &ShootingProblem::horizon, "N knots")
      .def_property_readonly("dt", &ShootingProblem::timeStep, "[s] per knot")
      .def_property("start_time", &ShootingProblem::startTime, &ShootingProblem::setStartTime, "absolute time of knot 0 [s]")
      .def_property_readonly("cost_part_names", [](const ShootingProblem& p) {
        std::vector<std::string> names;
        for (int i = 0; i < p.costPartCount(); ++i) names.push_back(p.costPartName(i));
        return names;
      });
  py::class_<StageProblem, ShootingProblem>(m, "StageProblem",
                                            "One running stage per knot (the contact step + the running costs) and a "
                                            "terminal stage (stage_problem.hpp).")
      .def(py::init<const Model&, const StepperOptions&, CostStack, CostStack, int>(), py::arg("model"),
           py::arg("stepper"), py::arg("running"), py::arg("terminal"), py::arg("horizon"), py::keep_alive<1, 2>())
      .def("time", &StageProblem::time, py::arg("n"), "absolute time of knot n [s]")
      .def_property_readonly("stepper_options", [](const StageProblem& p) { return p.stepper().options(); });

  py::class_<CostTermCheck>(m, "CostTermCheck", "Relative errors of a term's derivatives against central differences.")
      .def_readonly("residual_x", &CostTermCheck::residualX)
      .def_readonly("residual_u", &CostTermCheck::residualU)
      .def_readonly("gradient_x", &CostTermCheck::gradientX)
      .def_readonly("gradient_u", &CostTermCheck::gradientU)
      .def_readonly("gauss_newton", &CostTermCheck::gaussNewton)
      .def_readonly("value", &CostTermCheck::value)
      .def_readonly("evaluated", &CostTermCheck::evaluated)
      .def_property_readonly("worst", &CostTermCheck::worst);
  m.def("check_cost_term", [](std::shared_ptr<Stepper> stepper, const py::object& term, const Activation& activation, double t,
                              const Eigen::VectorXd& x, const Eigen::VectorXd& u, double h) {
    if (x.size() != stepper->nx() || u.size() != stepper->nu()) throw py::value_error("x: (nx,) and u: (nu,) expected");
    const CostEntry entry{"checked", toTerm(term), activation, {}};
    py::gil_scoped_release release;
    return checkCostTerm(stepper, entry, t, x, u, h);
  }, py::arg("stepper"), py::arg("term"), py::arg("activation"), py::arg("t"), py::arg("x"), py::arg("u"), py::arg("h") = 1e-6,
     "A term (library or Python) against central differences on the state manifold (cost_term_check.hpp).");
}

}  // namespace glissade::python
