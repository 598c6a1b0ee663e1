// The report as one self-contained HTML file (inline CSS and SVG, no external assets): success and
// planning time per scene with intervals, a timeline per group of robots with the operator's focus
// on top, the distribution of waits, and every table. `live` adds a 5 s refresh (the terminal's
// /reports page).
#pragma once

#include <string>

#include <reports/report.h>

namespace gf::reports {

std::string ReportHtml(const Report& report, bool live = false);

}  // namespace gf::reports
