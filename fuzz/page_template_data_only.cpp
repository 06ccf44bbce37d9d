// The report page template for builds without the report component (GLISSADE_WITH_REPORT=OFF, no
// Node.js): only the data placeholder, so the summary target runs the real src/report/report.cpp
// without the bundled page. Builds with the component link glissade_report itself.
#include "page_template.hpp"

namespace glissade::report_page {

const std::string_view kTemplate = "<script type=\"application/json\">@GLISSADE_REPORT_DATA@</script>\n";

}  // namespace glissade::report_page
