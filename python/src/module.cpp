// glissade._glissade: the module's entry point, the exceptions and the array helpers.
#include "bindings.hpp"

#include "glissade/io/atomic_file.hpp"

#include "glissade/io/input_error.hpp"

namespace glissade::python {

py::array_t<double> stackRows(std::span<const Eigen::VectorXd> rows, Eigen::Index size) {
  if (size < 0) size = rows.empty() ? 0 : rows.front().size();
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(size)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (Eigen::Index j = 0; j < size; ++j) a(i, j) = rows[i][j];
  return out;
}

py::array_t<double> stackPoints(std::span<const Matrix3X> points, Eigen::Index n) {
  if (n < 0) n = points.empty() ? 0 : points.front().cols();
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(n), py::ssize_t{3}});
  auto a = out.mutable_unchecked<3>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (Eigen::Index c = 0; c < n; ++c)
      for (int k = 0; k < 3; ++k) a(i, c, k) = points[i](k, c);
  return out;
}

std::vector<Eigen::VectorXd> rowsOf(const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>& a) {
  std::vector<Eigen::VectorXd> rows;
  for (Eigen::Index i = 0; i < a.rows(); ++i) rows.emplace_back(a.row(i).transpose());
  return rows;
}

}  // namespace glissade::python

PYBIND11_MODULE(_glissade, m) {
  using namespace glissade::python;
  m.doc() = "glissade: trajectory optimization for legged robots through hard, sliding contacts (C++ core).";
  // Bad input: glissade.InputError, a ValueError with the file, the key and what was expected.
  static py::exception<glissade::InputError> inputError(m, "InputError", PyExc_ValueError);
  inputError.attr("__doc__") =
      "Bad input (a file, a key, an argument): a ValueError whose message names the file and the key; "
      "attributes file, key and expected.";
  // A file that could not be written: glissade.WriteError, an OSError naming the path and the reason.
  static py::exception<glissade::WriteError> writeError(m, "WriteError", PyExc_OSError);
  writeError.attr("__doc__") = "An output file could not be written: an OSError naming the path and the system's reason.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const glissade::InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(inputError.ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("key") = e.key();
      error.attr("expected") = e.expected();
      PyErr_SetObject(inputError.ptr(), error.ptr());
    } catch (const glissade::WriteError& e) {
      PyErr_SetString(writeError.ptr(), e.what());
    }
  });
  bindModel(m);
  bindNumerics(m);
  bindStepper(m);
  bindProblem(m);
  bindSolver(m);
  bindIo(m);
#if GLISSADE_WITH_MUJOCO
  bindSim(m);
#endif
#if GLISSADE_WITH_REPORT
  bindReport(m);
#endif
  m.attr("__version__") = GLISSADE_VERSION;
  m.attr("with_mujoco") = bool(GLISSADE_WITH_MUJOCO);
  m.attr("with_report") = bool(GLISSADE_WITH_REPORT);
#ifdef NDEBUG
  m.attr("assertions") = false;
#else
  m.attr("assertions") = true;  // a Debug build: benchmarks refuse to report from it
#endif
}
