// The capacity plan and its validation as text tables (for people) and CSV (one row per grid cell,
// for scripts). docs/capacity.md says what each column means.
#pragma once

#include <string>

#include <capacity/capacity_plan.h>
#include <capacity/validation.h>

namespace gf::capacity {

std::string PlanText(const CapacityPlan& plan);
std::string PlanCsv(const CapacityPlan& plan);
std::string ValidationText(const Validation& validation);

}  // namespace gf::capacity
