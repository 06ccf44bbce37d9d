// Model, Data, the rigid-body kernels and the state manifold (include/glissade/model, dynamics).
#include "bindings.hpp"

#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/kinematics_derivatives.hpp"
#include "glissade/dynamics/rnea.hpp"
#include "glissade/dynamics/rnea_derivatives.hpp"
#include "glissade/model/data.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/model/state.hpp"

namespace glissade::python {

namespace {

using Vector = Eigen::VectorXd;
using ConstRef = Eigen::Ref<const Eigen::VectorXd>;

void requireSize(const ConstRef& v, Eigen::Index n, const char* name) {
  if (v.size() != n)
    throw py::value_error(std::string(name) + ": " + std::to_string(n) + " entries expected, got " + std::to_string(v.size()));
}

}  // namespace

void bindModel(py::module_& m) {
  py::class_<ContactPoint>(m, "ContactPoint", "A contact sphere: radius [m] at offset [m] in the frame of body `body`.")
      .def_readonly("name", &ContactPoint::name)
      .def_readonly("body", &ContactPoint::body)
      .def_readonly("offset", &ContactPoint::offset)
      .def_readonly("radius", &ContactPoint::radius)
      .def("__repr__", [](const ContactPoint& c) { return "ContactPoint('" + c.name + "', body " + std::to_string(c.body) + ")"; });

  // Data: the kernels' results, as views into the workspace (valid while the Data lives).
  py::class_<Data>(m, "Data", "Workspace of the rigid-body kernels (include/glissade/model/data.hpp).")
      .def_property_readonly("M", [](Data& d) -> Eigen::MatrixXd& { return d.M; }, py::return_value_policy::reference_internal,
                             "(nv, nv) joint-space inertia matrix (crba)")
      .def_property_readonly("tau", [](Data& d) -> Eigen::VectorXd& { return d.tau; }, py::return_value_policy::reference_internal,
                             "(nv,) generalized forces (rnea)")
      .def_property_readonly("contact_position", [](Data& d) -> Matrix3X& { return d.contactPosition; },
                             py::return_value_policy::reference_internal, "(3, ncontacts) sphere centres, world [m]")
      .def_property_readonly("contact_jacobian", [](Data& d) -> Eigen::MatrixXd& { return d.contactJacobian; },
                             py::return_value_policy::reference_internal, "(3 ncontacts, nv) world translational Jacobian")
      .def_property_readonly("dtau_dq", [](Data& d) -> Eigen::MatrixXd& { return d.dtau_dq; },
                             py::return_value_policy::reference_internal, "(nv, nv) (rnea_derivatives)")
      .def_property_readonly("dtau_dv", [](Data& d) -> Eigen::MatrixXd& { return d.dtau_dv; },
                             py::return_value_policy::reference_internal, "(nv, nv) (rnea_derivatives)")
      .def_property_readonly("dcontact_velocity_dq", [](Data& d) -> Eigen::MatrixXd& { return d.dContactVelocity_dq; },
                             py::return_value_policy::reference_internal, "(3 ncontacts, nv) d(J v)/dq (contact_velocity_derivative)")
      .def("body_placement", [](const Data& d, int i) {
        if (i < 0 || i >= static_cast<int>(d.oMi.size())) throw py::index_error("body index out of range");
        Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
        T.topLeftCorner<3, 3>() = d.oMi[i].R;
        T.topRightCorner<3, 1>() = d.oMi[i].p;
        return T;
      }, py::arg("body"), "(4, 4) world placement of body i (forward_kinematics)");

  py::class_<Model, std::shared_ptr<Model>>(m, "Model",
                                            "The robot: an immutable kinematic tree with a floating base, 1-DoF joints and "
                                            "contact spheres (include/glissade/model/model.hpp). SI units.")
      .def_property_readonly("name", &Model::name)
      .def_property_readonly("nq", &Model::nq, "configuration size: base position (3), quaternion x y z w (4), joints")
      .def_property_readonly("nv", &Model::nv, "velocity size: base linear and angular velocity (base frame), joints")
      .def_property_readonly("nu", &Model::nu, "number of actuated joints")
      .def_property_readonly("nx", [](const Model& s) { return s.nq() + s.nv(); }, "state size nq + nv")
      .def_property_readonly("ndx", [](const Model& s) { return 2 * s.nv(); }, "state tangent size 2 nv")
      .def_property_readonly("nbodies", &Model::nbodies)
      .def_property_readonly("ncontacts", &Model::ncontacts)
      .def_property_readonly("contacts", &Model::contacts, "the contact points (feet first, then the others)")
      .def_property_readonly("joint_names", &Model::jointNames, "actuated joints in velocity order")
      .def_property_readonly("body_names", [](const Model& s) {
        std::vector<std::string> names;
        for (const BodySpec& b : s.bodies()) names.push_back(b.name);
        return names;
      })
      .def_property_readonly("total_mass", &Model::totalMass, "[kg]")
      .def_property_readonly("gravity", &Model::gravity, "[m/s^2], world")
      .def_property_readonly("effort_limit", &Model::effortLimit, "(nu,) [N m]")
      .def_property_readonly("velocity_limit", &Model::velocityLimit, "(nu,) [rad/s]")
      .def_property_readonly("position_lower", &Model::positionLower, "(nu,) [rad]")
      .def_property_readonly("position_upper", &Model::positionUpper, "(nu,) [rad]")
      .def_property_readonly("q_nominal", &Model::qNominal, "(nq,) the standing configuration")
      .def("joint_index", &Model::jointIndex, py::arg("name"), "index of a joint in [0, nu), or -1")
      .def("contact_index", &Model::contactIndex, py::arg("name"), "index of a contact point, or -1")
      .def("body_index", &Model::bodyIndex, py::arg("name"), "index of a body by link name, or -1")
      .def("create_data", &Model::createData, "a workspace for the kernels (one per thread)")
      .def("__repr__", [](const Model& s) {
        return "Model('" + s.name() + "', nq " + std::to_string(s.nq()) + ", nv " + std::to_string(s.nv()) + ", " +
               std::to_string(s.ncontacts()) + " contacts)";
      });

  m.def("load_robot", [](const std::string& path) { return std::make_shared<Model>(loadRobot(path)); }, py::arg("path"),
        "Loads the robot of a robot YAML file (and its URDF). Raises InputError naming file and key.");

  m.def("forward_kinematics", [](const Model& model, Data& d, const ConstRef& q) {
    requireSize(q, model.nq(), "q");
    forwardKinematics(model, d, q);
  }, py::arg("model"), py::arg("data"), py::arg("q"), "Body placements and motion subspaces at q (nq,).");
  m.def("contact_kinematics", &contactKinematics, py::arg("model"), py::arg("data"),
        "Contact sphere centres and world Jacobians (after forward_kinematics): data.contact_position, data.contact_jacobian.");
  m.def("crba", &crba, py::arg("model"), py::arg("data"), "Joint-space inertia matrix into data.M (after forward_kinematics).");
  m.def("rnea", [](const Model& model, Data& d, const ConstRef& v, const ConstRef& a, std::optional<Vector> forces) {
    requireSize(v, model.nv(), "v");
    requireSize(a, model.nv(), "a");
    if (forces) {
      requireSize(*forces, 3 * model.ncontacts(), "contact_forces");
      rnea(model, d, v, a, *forces);
    } else {
      rnea(model, d, v, a);
    }
    return Vector(d.tau);
  }, py::arg("model"), py::arg("data"), py::arg("v"), py::arg("a"), py::arg("contact_forces") = py::none(),
     "Inverse dynamics tau = M a + h(q, v) - J^T F (nv,) [N, N m] after forward_kinematics (and contact_kinematics with "
     "contact forces F (3 ncontacts,), world [N]).");
  m.def("nonlinear_effects", [](const Model& model, Data& d, const ConstRef& v) {
    requireSize(v, model.nv(), "v");
    Vector h(model.nv());
    nonlinearEffects(model, d, v, h);
    return h;
  }, py::arg("model"), py::arg("data"), py::arg("v"), "h(q, v): Coriolis, centrifugal and gravity terms (nv,).");
  m.def("rnea_derivatives", [](const Model& model, Data& d, const ConstRef& v, const ConstRef& a, std::optional<Vector> forces) {
    requireSize(v, model.nv(), "v");
    requireSize(a, model.nv(), "a");
    if (forces) {
      requireSize(*forces, 3 * model.ncontacts(), "contact_forces");
      rneaDerivatives(model, d, v, a, *forces);
    } else {
      rneaDerivatives(model, d, v, a);
    }
  }, py::arg("model"), py::arg("data"), py::arg("v"), py::arg("a"), py::arg("contact_forces") = py::none(),
     "d tau/dq and d tau/dv into data.dtau_dq, data.dtau_dv, and M into data.M (tangent space).");
  m.def("contact_velocity_derivative", [](const Model& model, Data& d, const ConstRef& v) {
    requireSize(v, model.nv(), "v");
    contactVelocityDerivative(model, d, v);
  }, py::arg("model"), py::arg("data"), py::arg("v"), "d(J v)/dq into data.dcontact_velocity_dq.");

  m.def("integrate", [](const Model& model, const ConstRef& q, const ConstRef& dq) {
    requireSize(q, model.nq(), "q");
    requireSize(dq, model.nv(), "dq");
    Vector out(model.nq());
    integrate(model, q, dq, out);
    return out;
  }, py::arg("model"), py::arg("q"), py::arg("dq"), "q (+) dq on the configuration manifold (include/glissade/model/state.hpp).");
  m.def("difference", [](const Model& model, const ConstRef& q0, const ConstRef& q1) {
    requireSize(q0, model.nq(), "q0");
    requireSize(q1, model.nq(), "q1");
    Vector out(model.nv());
    difference(model, q0, q1, out);
    return out;
  }, py::arg("model"), py::arg("q0"), py::arg("q1"), "q1 (-) q0 (nv,).");
  m.def("state_integrate", [](const Model& model, const ConstRef& x, const ConstRef& dx) {
    requireSize(x, model.nq() + model.nv(), "x");
    requireSize(dx, 2 * model.nv(), "dx");
    Vector out(model.nq() + model.nv());
    stateIntegrate(model, x, dx, out);
    return out;
  }, py::arg("model"), py::arg("x"), py::arg("dx"), "x (+) dx for x = (q, v).");
  m.def("state_difference", [](const Model& model, const ConstRef& x0, const ConstRef& x1) {
    requireSize(x0, model.nq() + model.nv(), "x0");
    requireSize(x1, model.nq() + model.nv(), "x1");
    Vector out(2 * model.nv());
    stateDifference(model, x0, x1, out);
    return out;
  }, py::arg("model"), py::arg("x0"), py::arg("x1"), "x1 (-) x0 (2 nv,).");
}

}  // namespace glissade::python
