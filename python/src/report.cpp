// The HTML report (include/glissade/report/report.hpp).
#include "bindings.hpp"

#include "glissade/report/report.hpp"

namespace glissade::python {

void bindReport(py::module_& m) {
  m.def("report_html", &reportHtml, py::arg("directory"),
        "The self-contained report page of a result directory (plan.json, optional summary.json, trajectory.json, mpc.json).");
  m.def("write_report", &writeReport, py::arg("directory"), py::arg("file") = "",
        "Writes the report of a result directory (default DIR/report.html); returns the path.");
}

}  // namespace glissade::python
