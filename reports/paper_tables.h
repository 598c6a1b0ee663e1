// PaperTables: our runs beside the paper's Fig. 6, Table I and Table II (paper_figures.h), for
// `guidefleet report --paper` (docs/metrics.md, "Beside the paper").
//
// Each of a report's conditions is matched to the paper's method by what it ran, never by its
// name: one robot with an operator is GRTC-HITL, with the heuristic GRTC-Heuristic, with NAMO
// GRTC-NAMO, without guidance RRT or KPIECE by its planner; an operator's conditions with one robot
// and with four are Table II's individual and parallel guidance. Every matching condition is a row
// of its own under the paper's (named experiment/condition), so nothing is pooled behind the
// reader's back; conditions that match nothing (scripted guidance, eight robots) are left out.
#pragma once

#include <vector>

#include <reports/report.h>
#include <reports/report_tables.h>

namespace gf::reports {

std::vector<Table> PaperTables(const Report& report);

}  // namespace gf::reports
