# gf_reports: reports for fleet managers and researchers over the database (docs/metrics.md):
# the report model and its text, CSV, JSON and HTML (SVG) forms.
# reports -> analytics, core.
find_package(fmt REQUIRED)
add_library(gf_reports
  paper_tables.cc
  report.cc
  report_html.cc
  report_json.cc
  report_tables.cc
  report_text.cc
)
target_link_libraries(gf_reports
  PUBLIC gf_analytics gf_core nlohmann_json::nlohmann_json
  PRIVATE gf_warnings fmt::fmt)
