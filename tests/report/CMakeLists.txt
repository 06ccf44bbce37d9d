# The report, through the built command-line tool: plans made by `glissade optimize` on the small
# scenarios of data/ (trajectories by `glissade track`), pages written by `glissade report`.
glissade_add_cli_test(NAME test_report_cli SOURCES test_report_cli.cpp report_fixture.cpp
  LIBS nlohmann_json::nlohmann_json LABELS unit)

# The page in headless Chromium (check_page.mjs, with playwright-core from the page's npm packages).
glissade_add_cli_test(NAME test_report_browser SOURCES test_report_browser.cpp report_fixture.cpp
  LIBS nlohmann_json::nlohmann_json LABELS acceptance)
if(TARGET test_report_browser)
  target_compile_definitions(test_report_browser PRIVATE
    GLISSADE_NODE="${GLISSADE_NODE}"
    GLISSADE_NODE_MODULES="$<TARGET_PROPERTY:glissade_report,GLISSADE_NODE_MODULES>"
    GLISSADE_CHECK_PAGE="${CMAKE_CURRENT_SOURCE_DIR}/check_page.mjs"
    GLISSADE_REPORT_SCREENSHOTS="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
endif()
