// The report as JSON: the same content as the text, field names stable (docs/metrics.md).
#pragma once

#include <nlohmann/json.hpp>

#include <reports/report.h>

namespace gf::reports {

nlohmann::ordered_json ReportJson(const Report& report);

}  // namespace gf::reports
