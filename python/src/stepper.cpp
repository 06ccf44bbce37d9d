// Grounds, the contact options and the contact step of Algorithm 1 with its exact derivatives
// (include/glissade/contact, stepper).
#include "bindings.hpp"

#include <array>

#include "glissade/contact/contact_model.hpp"
#include "glissade/problem/contact_coefficients.hpp"
#include "glissade/problem/initial_guess.hpp"
#include "glissade/stepper/input_saturation.hpp"
#include "glissade/stepper/stepper.hpp"

namespace glissade::python {

namespace {

using ConstRef = Eigen::Ref<const Eigen::VectorXd>;

void requireSize(const ConstRef& v, Eigen::Index n, const char* name) {
  if (v.size() != n)
    throw py::value_error(std::string(name) + ": " + std::to_string(n) + " entries expected, got " + std::to_string(v.size()));
}

// The step's arguments are taken as numpy arrays and mapped without copies (cheaper per call than
// the general Eigen conversions: the contact step is called in Python loops).
using VectorOut = py::array_t<double, py::array::c_style>;
using MatrixOut = py::array_t<double, py::array::f_style>;
using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// An input vector of n entries: a 1-D C-contiguous float64 array as it is (no numpy call), or
/// anything else converted (kept alive in `converted`).
Eigen::Map<const Eigen::VectorXd> vectorOf(const py::object& a, Eigen::Index n, const char* name, py::object& converted) {
  const double* data = nullptr;
  Eigen::Index size = -1;
  if (py::isinstance<VectorOut>(a)) {  // float64, C-contiguous
    const auto& array = static_cast<const py::array&>(a);
    if (array.ndim() == 1) {
      data = static_cast<const double*>(array.data());
      size = array.shape(0);
    }
  }
  if (!data) {
    InArray array = InArray::ensure(a);
    if (!array) throw py::type_error(std::string(name) + ": an array of numbers");
    if (array.ndim() == 1) {
      data = array.data();
      size = array.shape(0);
    }
    converted = std::move(array);
  }
  if (size != n) throw py::value_error(std::string(name) + ": " + std::to_string(n) + " entries expected");
  return {data, n};
}

Eigen::Map<Eigen::VectorXd> outputOf(VectorOut& a, Eigen::Index n, const char* name) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(std::string(name) + ": " + std::to_string(n) + " entries expected, got " + std::to_string(a.size()));
  if (!a.writeable()) throw py::value_error(std::string(name) + ": a writable array");
  return {a.mutable_data(), n};
}

Eigen::Map<Eigen::MatrixXd> outputOf(MatrixOut& a, Eigen::Index rows, Eigen::Index cols, const char* name) {
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols)
    throw py::value_error(std::string(name) + ": (" + std::to_string(rows) + ", " + std::to_string(cols) + ") expected");
  if (!a.writeable()) throw py::value_error(std::string(name) + ": a writable array");
  return {a.mutable_data(), rows, cols};
}

/// The StepStatus members of the module, returned as they are (casting an enum by value makes a
/// new Python object per call).
struct StatusObjects {
  std::array<py::object, 4> members;
  py::object of(StepStatus s) const { return members[static_cast<std::size_t>(s)]; }
};

}  // namespace

void bindStepper(py::module_& m) {
  py::class_<Ground, std::shared_ptr<Ground>>(m, "Ground",
                                              "The ground the contacts act against: gaps, contact frames and their derivatives "
                                              "(include/glissade/contact/ground.hpp).")
      .def_property_readonly("type", &Ground::type)
      .def("height", &Ground::height, py::arg("x"), py::arg("y"), "height of the surface below (x, y) [m]")
      .def("frame", [](const Ground& g, const Vec3& centre, double radius) {
        GroundQuery q;
        g.query(centre, radius, q);
        ContactFrame f;
        contactFrame(q, f);
        return py::make_tuple(f.gap, Mat3(f.rotation), Vec3(f.gapGradient));
      }, py::arg("centre"), py::arg("radius"),
         "(gap [m], rotation (3, 3) with columns t1 t2 n, gap gradient (3,)) of a sphere of `radius` at `centre` [m]");
  py::class_<FlatGround, Ground, std::shared_ptr<FlatGround>>(m, "FlatGround", "The plane z = height [m].")
      .def(py::init<double>(), py::arg("height") = 0.0)
      .def_property_readonly("ground_height", py::overload_cast<>(&FlatGround::height, py::const_));

  py::enum_<FrictionModel>(m, "FrictionModel", "Relaxed: the paper's convex cone program (1); Coulomb: exact Coulomb friction.")
      .value("RELAXED", FrictionModel::Relaxed)
      .value("COULOMB", FrictionModel::Coulomb);

  py::class_<ContactOptions>(m, "ContactOptions", "The contact model of the step (include/glissade/contact/contact_model.hpp).")
      .def(py::init<>())
      .def_readwrite("mu", &ContactOptions::mu, "friction coefficient, > 0")
      .def_readwrite("c1", &ContactOptions::c1, "correction exponent amplitude of eq. (2)")
      .def_readwrite("c2", &ContactOptions::c2, "correction gap sharpness [1/m] (default: the paper's 20; "
                     "a robot's own: robot_contact_coefficients)")
      .def_readwrite("c3", &ContactOptions::c3, "correction denominator [kg] (default: the paper's 10)")
      .def_readwrite("drift_compensation", &ContactOptions::driftCompensation)
      .def_readwrite("friction", &ContactOptions::friction)
      .def_property("ground", [](const ContactOptions& o) { return std::const_pointer_cast<Ground>(o.ground); },
                    [](ContactOptions& o, std::shared_ptr<Ground> g) {
                      if (!g) throw py::value_error("ground: a Ground is required");
                      o.ground = std::move(g);
                    })
      .def_property("solver_tolerance", [](const ContactOptions& o) { return o.qp.tolerance; },
                    [](ContactOptions& o, double t) { o.qp.tolerance = t; }, "target residual of the cone solver")
      .def("validate", [](const ContactOptions& o) {
        if (const char* bad = invalidContactOption(o)) throw py::value_error(std::string("ContactOptions: ") + bad);
      }, "raises ValueError for an option out of its range");

  m.def("robot_contact_coefficients", [](const Model& model) {
    const ContactCoefficients c = robotContactCoefficients(model);
    return py::make_tuple(c.c2, c.c3);
  }, py::arg("model"),
     "(c2 [1/m], c3 [kg]) of eq. (2) derived from the robot, the defaults of its scenarios "
     "(include/glissade/problem/contact_coefficients.hpp); ANYmal: (20, 10)");

  py::class_<StepperOptions>(m, "StepperOptions", "Options of the contact step (include/glissade/stepper/stepper.hpp).")
      .def(py::init<>())
      .def_readwrite("dt", &StepperOptions::dt, "time step [s], > 0")
      .def_readwrite("contact", &StepperOptions::contact)
      .def_readwrite("saturate_inputs", &StepperOptions::saturateInputs, "apply eq. (7) with the effort limits")
      .def_readwrite("warm_start_contacts", &StepperOptions::warmStartContacts);

  py::enum_<StepStatus> stepStatus(m, "StepStatus");
  stepStatus.value("OK", StepStatus::Ok)
      .value("CONTACT_INEXACT", StepStatus::ContactInexact)
      .value("MASS_MATRIX_FAILURE", StepStatus::MassMatrixFailure)
      .value("NON_FINITE", StepStatus::NonFinite)
      .def_property_readonly("usable", [](StepStatus s) { return usable(s); }, "the result may be used");
  StatusObjects statuses;
  statuses.members = {stepStatus.attr("OK"), stepStatus.attr("CONTACT_INEXACT"), stepStatus.attr("MASS_MATRIX_FAILURE"),
                      stepStatus.attr("NON_FINITE")};  // in the order of the C++ values

  py::enum_<ContactRegime>(m, "ContactRegime")
      .value("SEPARATED", ContactRegime::Separated)
      .value("STICK", ContactRegime::Stick)
      .value("SLIDE", ContactRegime::Slide)
      .value("BOUNDARY", ContactRegime::Boundary);

  py::class_<ContactState>(m, "ContactState", "One contact after a step, world frame.")
      .def_readonly("gap", &ContactState::gap, "[m] at the half step")
      .def_readonly("impulse", &ContactState::impulse, "(3,) [N s]")
      .def_readonly("velocity", &ContactState::velocity, "(3,) contact-point velocity after the step [m/s]")
      .def_readonly("normal", &ContactState::normal, "(3,) ground normal")
      .def_property_readonly("regime", [](const ContactState& s) { return s.regime.regime; })
      .def_property_readonly("regime_margin", [](const ContactState& s) { return s.regime.margin; },
                             "distance to the nearest regime boundary [-] (cone_qp.hpp)");

  py::class_<StepperData>(m, "StepperData",
                          "The outputs of the last step (views, valid while this object lives) and the step's workspace.")
      .def_property_readonly("applied_torque", [](StepperData& d) -> Eigen::VectorXd& { return d.appliedTorque; },
                             py::return_value_policy::reference_internal, "(nu,) u_hat [N m]")
      .def_property_readonly("saturation_slope", [](StepperData& d) -> Eigen::VectorXd& { return d.saturationSlope; },
                             py::return_value_policy::reference_internal, "(nu,) d u_hat / d u")
      .def_property_readonly("contact_jacobian", [](StepperData& d) -> Eigen::MatrixXd& { return d.contactJacobian; },
                             py::return_value_policy::reference_internal, "(3 nc, nv) in the contact frames, at the half step")
      .def_property_readonly("gaps", [](StepperData& d) -> Eigen::VectorXd& { return d.gaps; },
                             py::return_value_policy::reference_internal, "(nc,) [m] at the half step")
      .def_property_readonly("mu", [](StepperData& d) -> Eigen::VectorXd& { return d.mu; },
                             py::return_value_policy::reference_internal,
                             "(nc,) Coulomb coefficient of each contact at the half step: the ground's where it sets one, else "
                             "the contact options' mu [-]")
      .def_property_readonly("impulses", [](StepperData& d) -> Eigen::VectorXd& { return d.f; },
                             py::return_value_policy::reference_internal, "(3 nc,) contact frames (t1, t2, n) [N s]")
      .def_property_readonly("velocities", [](StepperData& d) -> Eigen::VectorXd& { return d.y; },
                             py::return_value_policy::reference_internal, "(3 nc,) contact frames, after the step [m/s]")
      .def_property_readonly("d_impulse_dx", [](StepperData& d) -> Eigen::MatrixXd& { return d.dImpulse_dx; },
                             py::return_value_policy::reference_internal,
                             "(3 nc, ndx) d impulses / d x after Stepper.contact_derivatives [N s per unit]")
      .def_property_readonly("d_impulse_du", [](StepperData& d) -> Eigen::MatrixXd& { return d.dImpulse_du; },
                             py::return_value_policy::reference_internal, "(3 nc, nu) d impulses / d u after Stepper.contact_derivatives")
      .def_property_readonly("d_slip_velocity_dx", [](StepperData& d) -> Eigen::MatrixXd& { return d.dSlipVelocity_dx; },
                             py::return_value_policy::reference_internal,
                             "(2 nc, ndx) d (t1, t2 velocities after the step) / d x after Stepper.contact_derivatives [m/s per unit]")
      .def_property_readonly("d_slip_velocity_du", [](StepperData& d) -> Eigen::MatrixXd& { return d.dSlipVelocity_du; },
                             py::return_value_policy::reference_internal,
                             "(2 nc, nu) d (t1, t2 velocities after the step) / d u after Stepper.contact_derivatives")
      .def_property_readonly("contacts", [](const StepperData& d) { return d.contacts; }, "ContactState of every contact (copies)")
      .def_property_readonly("frames", [](const StepperData& d) {
        std::vector<Mat3> R;
        for (const ContactFrame& f : d.frames) R.push_back(f.rotation);
        return R;
      }, "contact frame rotations (3, 3) per contact, columns t1 t2 n");

  m.def("saturate_input", [](const Model& model, const ConstRef& u) {
    requireSize(u, model.nu(), "u");
    Eigen::VectorXd uHat(model.nu()), slope(model.nu());
    saturateInput(u, model.effortLimit(), uHat, &slope);
    return py::make_tuple(uHat, slope);
  }, py::arg("model"), py::arg("u"),
     "(u_hat, d u_hat / d u), each (nu,): eq. (7), u_hat = u_max tanh(2 u / u_max) with the model's effort limits [N m]");
  m.def("unsaturate_input", [](const Model& model, const ConstRef& uHat) {
    requireSize(uHat, model.nu(), "u_hat");
    Eigen::VectorXd u(model.nu());
    unsaturateInput(uHat, model.effortLimit(), u);
    return u;
  }, py::arg("model"), py::arg("u_hat"), "the control u (nu,) whose saturation is u_hat (clipped inside the limits)");
  m.def("gravity_compensation", [](const Model& model, const ConstRef& q, std::shared_ptr<Ground> ground) {
    requireSize(q, model.nq(), "q");
    if (!ground) ground = std::make_shared<FlatGround>(0.0);
    return gravityCompensation(model, q, *ground);
  }, py::arg("model"), py::arg("q"), py::arg("ground") = nullptr,
     "Joint torques (nu,) [N m] that hold q still on the supporting contacts, least-norm contact forces "
     "(problem/initial_guess.hpp); ground: a flat ground at 0 m by default.");

  py::class_<Stepper, std::shared_ptr<Stepper>>(m, "Stepper", py::dynamic_attr(),
                                                "The contact step x+ = f(x, u) of Algorithm 1 and its exact derivatives "
                                                "(include/glissade/stepper/stepper.hpp). x = (q, v), u before saturation [N m].")
      .def(py::init([](std::shared_ptr<Model> model, const StepperOptions& options) {
             if (!(options.dt > 0.0)) throw py::value_error("StepperOptions.dt: a time step > 0 s");
             if (const char* bad = invalidContactOption(options.contact))
               throw py::value_error(std::string("StepperOptions.contact: ") + bad);
             return std::make_shared<Stepper>(*model, options);
           }),
           py::arg("model"), py::arg("options") = StepperOptions{}, py::keep_alive<1, 2>())
      .def_property_readonly("nx", &Stepper::nx)
      .def_property_readonly("ndx", &Stepper::ndx)
      .def_property_readonly("nu", &Stepper::nu)
      .def_property_readonly("options", &Stepper::options)
      .def("create_data", &Stepper::createData)
      .def("step", [statuses](const Stepper& s, StepperData& d, const py::object& x, const py::object& u) {
        py::object xc, uc;
        Eigen::VectorXd next(s.nx());
        const StepStatus status = s.step(d, vectorOf(x, s.nx(), "x", xc), vectorOf(u, s.nu(), "u", uc), next);
        return py::make_tuple(next, statuses.of(status));
      }, py::arg("data"), py::arg("x"), py::arg("u"), "(x_next (nx,), StepStatus)")
      .def("step_into", [statuses](const Stepper& s, StepperData& d, const py::object& x, const py::object& u, VectorOut& out) {
        py::object xc, uc;
        const StepStatus status = s.step(d, vectorOf(x, s.nx(), "x", xc), vectorOf(u, s.nu(), "u", uc), outputOf(out, s.nx(), "out"));
        return statuses.of(status);
      }, py::arg("data"), py::arg("x"), py::arg("u"), py::arg("out").noconvert(),
         "The step into `out` (a writable C-contiguous float64 array of nx, written in place: no allocation); "
         "returns the StepStatus.")
      .def("step_derivatives", [statuses](const Stepper& s, StepperData& d, const py::object& x, const py::object& u) {
        py::object xc, uc;
        Eigen::VectorXd next(s.nx());
        Eigen::MatrixXd A(s.ndx(), s.ndx()), B(s.ndx(), s.nu());
        const StepStatus status = s.stepDerivatives(d, vectorOf(x, s.nx(), "x", xc), vectorOf(u, s.nu(), "u", uc), next, A, B);
        return py::make_tuple(next, A, B, statuses.of(status));
      }, py::arg("data"), py::arg("x"), py::arg("u"),
         "(x_next, A = d x_next / d x (ndx, ndx), B = d x_next / d u (ndx, nu), StepStatus), tangent spaces")
      .def("contact_derivatives", &Stepper::contactDerivatives, py::arg("data"),
           "The impulse and slip-velocity derivatives of the step the last step_derivatives on `data` took, into "
           "data.d_impulse_dx, d_impulse_du, d_slip_velocity_dx and d_slip_velocity_du")
      .def("step_derivatives_into", [statuses](const Stepper& s, StepperData& d, const py::object& x, const py::object& u,
                                               VectorOut& out, MatrixOut& A, MatrixOut& B) {
        py::object xc, uc;
        const StepStatus status = s.stepDerivatives(d, vectorOf(x, s.nx(), "x", xc), vectorOf(u, s.nu(), "u", uc),
                                                    outputOf(out, s.nx(), "out"), outputOf(A, s.ndx(), s.ndx(), "A"),
                                                    outputOf(B, s.ndx(), s.nu(), "B"));
        return statuses.of(status);
      }, py::arg("data"), py::arg("x"), py::arg("u"), py::arg("out").noconvert(), py::arg("A").noconvert(),
         py::arg("B").noconvert(),
         "The step and its derivatives into `out`, `A`, `B` (writable float64; A and B Fortran-ordered, e.g. "
         "numpy.zeros((ndx, ndx), order='F')), in place; returns the StepStatus.");
}

}  // namespace glissade::python
