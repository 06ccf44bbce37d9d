#pragma once
// The parts of the glissade module (module.cpp calls them in order) and what they share.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "glissade/model/model.hpp"
#include "glissade/model/spatial.hpp"
#include "glissade/solver/ilqr.hpp"

namespace glissade::python {

namespace py = pybind11;

void bindModel(py::module_& m);     // Model, Data, the rigid-body kernels, the state manifold
void bindNumerics(py::module_& m);  // finite differences on the manifolds
void bindStepper(py::module_& m);   // grounds, contact and stepper options, the contact step
void bindProblem(py::module_& m);   // activations, cost terms (also in Python), stacks, stages
void bindSolver(py::module_& m);    // iLQR
void bindIo(py::module_& m);        // scenarios, guesses, plans and metrics, the optimize pipeline
void bindSim(py::module_& m);       // tracking in MuJoCo, MPC
void bindReport(py::module_& m);    // the HTML report

/// The names of a problem's cost parts, in the order of IterationStatistics::costParts.
std::vector<std::string> costPartNames(const ShootingProblem& problem);
/// One iteration's statistics as a dict (the keys of IterationStatistics in snake case, cost_parts by name).
py::dict iterationDict(const IterationStatistics& statistics, const std::vector<std::string>& partNames);

/// Equally sized vectors as one (count x size) array (a copy); size < 0: the first row's (0 when
/// there is none).
py::array_t<double> stackRows(std::span<const Eigen::VectorXd> rows, Eigen::Index size = -1);
/// 3 x n matrices as one (count x n x 3) array (a copy); n < 0: the first matrix's (0 when there is none).
py::array_t<double> stackPoints(std::span<const Matrix3X> points, Eigen::Index n = -1);
/// The rows of a (count x size) array as vectors.
std::vector<Eigen::VectorXd> rowsOf(const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>& a);

}  // namespace glissade::python
