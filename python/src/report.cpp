// The HTML report (include/glissade/report/report.hpp).
#include "bindings.hpp"

#include <map>

#include "glissade/report/report.hpp"

namespace glissade::python {

void bindReport(py::module_& m) {
  m.def("report_html", py::overload_cast<const std::string&>(&reportHtml), py::arg("directory"),
        "The self-contained report page of a result directory (plan.json, optional summary.json, trajectory.json, mpc.json).");
  m.def("report_html_of_files", [](const std::map<std::string, std::string>& texts) {
    ResultFiles files("");
    for (const auto& [name, text] : texts) files.set(name, text);
    return reportHtml(files);
  }, py::arg("files"), "The report page of result files in memory: {'plan.json': text, 'summary.json': text, ...}.");
  m.def("write_report", &writeReport, py::arg("directory"), py::arg("file") = "",
        "Writes the report of a result directory (default DIR/report.html); returns the path.");
}

}  // namespace glissade::python
