// Central finite differences on the robot's manifolds (include/glissade/numerics/finite_differences.hpp),
// the reference to check derivatives against, for functions written in Python.
#include "bindings.hpp"

#include "glissade/numerics/finite_differences.hpp"

namespace glissade::python {

namespace {

/// The tangent dimension of a space named `space` at a point of `size` entries.
int tangentSize(const std::string& space, const Model* model, Eigen::Index size, const char* what) {
  if (space == "euclidean") return static_cast<int>(size);
  if (!model) throw py::value_error(std::string(what) + " '" + space + "' needs model=");
  const int expected = space == "configuration" ? model->nq() : space == "state" ? model->nq() + model->nv() : -1;
  if (expected < 0) throw py::value_error(std::string(what) + ": 'euclidean', 'configuration' or 'state' (got '" + space + "')");
  if (size != expected)
    throw py::value_error(std::string(what) + " '" + space + "': " + std::to_string(expected) + " entries expected, got " +
                          std::to_string(size));
  return space == "configuration" ? model->nv() : 2 * model->nv();
}

fd::Retraction retractionOf(const std::string& space, const Model* model) {
  if (space == "configuration") return fd::configurationRetraction(*model);
  if (space == "state") return fd::stateRetraction(*model);
  return fd::euclideanRetraction();
}

fd::Difference differenceOf(const std::string& space, const Model* model) {
  if (space == "configuration") return fd::configurationDifference(*model);
  if (space == "state") return fd::stateDifference(*model);
  return fd::euclideanDifference();
}

}  // namespace

void bindNumerics(py::module_& m) {
  m.def("finite_difference_jacobian", [](const py::function& f, const Eigen::VectorXd& x, const Model* model,
                                         const std::string& input, const std::string& output, double h) {
    if (!(h > 0.0)) throw py::value_error("h: a step > 0");
    const int nin = tangentSize(input, model, x.size(), "input");
    const Eigen::VectorXd y0 = py::cast<Eigen::VectorXd>(f(x));
    const int nout = tangentSize(output, model, y0.size(), "output");
    const fd::Function g = [&](const Eigen::VectorXd& at, Eigen::VectorXd& y) {
      y = py::cast<Eigen::VectorXd>(f(at));
      if (y.size() != y0.size()) throw py::value_error("f: returned a different size than at x");
    };
    return fd::centralDifference(g, x, nin, retractionOf(input, model), nout, differenceOf(output, model), h);
  }, py::arg("f"), py::arg("x"), py::arg("model") = nullptr, py::arg("input") = "euclidean", py::arg("output") = "euclidean",
     py::arg("h") = 1e-6,
     "Jacobian of y = f(x) by central differences with step h on manifolds: input and output are 'euclidean', "
     "'configuration' (q, tangent nv) or 'state' (x = (q, v), tangent 2 nv) of `model`. Column i is "
     "(f(x (+) h e_i) (-) f(x (+) -h e_i)) / (2 h) with both outputs differenced against f(x); (nout, nin).");
  m.def("relative_error", &fd::relativeError, py::arg("A"), py::arg("B"), py::arg("floor") = 1.0,
        "||A - B||_max / max(||B||_max, floor): the figure the derivative tests bound.");
}

}  // namespace glissade::python
