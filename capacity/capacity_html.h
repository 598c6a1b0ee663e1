// The capacity plan as one HTML page: the fan-out curves (idle time per run against robots per
// operator, one line per operator count, for each policy) with the measured points of a validation
// beside them, and the operators-needed table. Self-contained (inline SVG, no scripts).
#pragma once

#include <string>

#include <capacity/capacity_plan.h>
#include <capacity/validation.h>

namespace gf::capacity {

// `validation` may be null: the page then has no measured points.
std::string CapacityHtml(const CapacityPlan& plan, const Validation* validation);

}  // namespace gf::capacity
