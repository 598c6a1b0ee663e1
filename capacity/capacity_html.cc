#include <algorithm>
#include <cmath>
#include <map>

#include <capacity/capacity_html.h>
#include <capacity/capacity_text.h>
#include <fmt/format.h>

#include <core/chart_style.h>
#include <core/format.h>

namespace gf::capacity {
namespace {

std::string FanOutChart(const CapacityPlan& plan, operator_queue::Policy policy,
                        const Validation* validation) {
  // Lines by operator count: (robots per operator, idle per run).
  std::map<int, std::vector<std::pair<double, double>>> lines;
  double max_x = 1.0;
  double max_y = plan.options.idle_target_s * 1.5;
  for (const auto& c : plan.cells) {
    if (c.policy != policy || !c.simulated) continue;
    const double x = static_cast<double>(c.robots) / c.operators;
    lines[c.operators].emplace_back(x, c.result.paper_idle_per_run_s);
    max_x = std::max(max_x, x);
  }
  for (const auto& [m, points] : lines) {
    for (const auto& [x, y] : points)
      max_y = std::max(max_y, std::min(y, 4.0 * plan.options.idle_target_s + 60.0));
  }
  if (validation != nullptr) {
    for (const auto& r : validation->rows) {
      if (!std::isnan(r.measured_paper_interval.high)) {
        max_y = std::max(max_y, r.measured_paper_interval.high);
      }
    }
  }
  const double w = 900, h = 380, left = 60, right = 150, top = 34, bottom = 46;
  const double xstep = core::AxisStep(max_x, 8), ystep = core::AxisStep(max_y, 6);
  max_x = std::ceil(max_x / xstep) * xstep;
  max_y = std::ceil(max_y / ystep) * ystep;
  const double pw = w - left - right, ph = h - top - bottom;
  auto X = [&](double v) { return left + pw * v / max_x; };
  auto Y = [&](double v) { return top + ph * (1.0 - std::min(v, max_y) / max_y); };
  std::string svg = fmt::format(
      "<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}' font-family='sans-serif' "
      "font-size='12'>\n<text x='{}' y='20' font-size='14' font-weight='bold'>The paper's idle "
      "time per run against robots per operator, policy {}</text>\n",
      w, h, left, operator_queue::PolicyName(policy));
  for (double v = 0; v <= max_y + 1e-9; v += ystep) {
    svg += fmt::format(
        "<line x1='{0}' x2='{1}' y1='{2:.1f}' y2='{2:.1f}' stroke='#e5e7eb'/><text x='{3}' "
        "y='{4:.1f}' text-anchor='end'>{5}</text>\n",
        left, left + pw, Y(v), left - 6, Y(v) + 4, core::FormatNumber(v, 4));
  }
  for (double v = 0; v <= max_x + 1e-9; v += xstep) {
    svg += fmt::format("<text x='{:.1f}' y='{}' text-anchor='middle'>{}</text>\n", X(v),
                       top + ph + 16, core::FormatNumber(v, 4));
  }
  svg += fmt::format(
      "<text x='{}' y='{}' text-anchor='middle'>robots per operator (N / M)</text>\n<text "
      "transform='translate(16,{}) rotate(-90)' text-anchor='middle'>paper idle s per run</text>\n",
      left + pw / 2, h - 8, top + ph / 2);
  svg += fmt::format(
      "<line x1='{0}' x2='{1}' y1='{2:.1f}' y2='{2:.1f}' stroke='#111' stroke-dasharray='5,4'/>"
      "<text x='{3}' y='{4:.1f}'>target {5} s</text>\n",
      left, left + pw, Y(plan.options.idle_target_s), left + 6, Y(plan.options.idle_target_s) - 5,
      core::FormatNumber(plan.options.idle_target_s, 4));
  size_t k = 0;
  for (auto& [m, points] : lines) {
    std::sort(points.begin(), points.end());
    std::string path;
    for (const auto& [x, y] : points) path += fmt::format("{:.1f},{:.1f} ", X(x), Y(y));
    svg += fmt::format("<polyline fill='none' stroke='{0}' stroke-width='2' points='{1}'/>\n",
                       core::SeriesColour(k), path);
    for (const auto& [x, y] : points) {
      svg += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='2.5' fill='{}'/>\n", X(x), Y(y),
                         core::SeriesColour(k));
    }
    svg += fmt::format("<text x='{}' y='{}' fill='{}'>M = {}</text>\n", left + pw + 6,
                       top + 30 + 15 * static_cast<double>(k), core::SeriesColour(k), m);
    ++k;
  }
  if (validation != nullptr) {
    for (const auto& r : validation->rows) {
      const double x = static_cast<double>(r.robots) / validation->operators;
      if (std::isnan(r.measured_paper_idle_s)) continue;
      if (!std::isnan(r.measured_paper_interval.low)) {
        svg += fmt::format(
            "<line x1='{0:.1f}' x2='{0:.1f}' y1='{1:.1f}' y2='{2:.1f}' "
            "stroke='#111' stroke-width='1.5'/>\n",
            X(x), Y(std::max(0.0, r.measured_paper_interval.low)),
            Y(r.measured_paper_interval.high));
      }
      svg += fmt::format(
          "<rect x='{:.1f}' y='{:.1f}' width='7' height='7' fill='#111'><title>{}: measured "
          "{:.1f} s</title></rect>\n",
          X(x) - 3.5, Y(r.measured_paper_idle_s) - 3.5, core::EscapeXml(r.condition),
          r.measured_paper_idle_s);
      svg += fmt::format(
          "<circle cx='{:.1f}' cy='{:.1f}' r='5' fill='none' stroke='#111' stroke-width='1.5'>"
          "<title>{}: its simulation {:.1f} s</title></circle>\n",
          X(x), Y(r.fit.paper_idle_per_run_s), core::EscapeXml(r.condition),
          r.fit.paper_idle_per_run_s);
    }
    const double legend = top + 36 + 15 * static_cast<double>(k);
    svg += fmt::format(
        "<rect x='{}' y='{}' width='7' height='7' fill='#111'/><text x='{}' y='{}'>measured "
        "(95%)</text>\n<circle cx='{}' cy='{}' r='5' fill='none' stroke='#111' "
        "stroke-width='1.5'/><text x='{}' y='{}'>simulated</text>\n",
        left + pw + 6, legend, left + pw + 18, legend + 7, left + pw + 9.5, legend + 22,
        left + pw + 18, legend + 26);
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace

std::string CapacityHtml(const CapacityPlan& plan, const Validation* validation) {
  std::string html =
      "<!doctype html>\n<html><head><meta charset='utf-8'><title>guidefleet capacity</title>"
      "<style>body{font-family:sans-serif;margin:24px;max-width:1000px}pre{background:#f8fafc;"
      "padding:8px;overflow-x:auto}</style></head><body>\n<h1>How many operators a fleet "
      "needs</h1>\n";
  html += fmt::format("<p>From {}.</p>\n", core::EscapeXml(plan.source));
  html +=
      "<p>Lines: a fleet in service, simulated (robots start their runs at staggered instants and "
      "go on). The dashed line is the idle target of the operators-needed table.";
  if (validation != nullptr) {
    html += fmt::format(
        " Squares: the measured experiment's conditions with their 95% intervals, one operator; "
        "circles: the same experiment simulated (its groups of robots starting together, drawn "
        "from condition {}). Experiments that start a group's robots together make them ask at "
        "the same moments, so they wait more than a fleet in service.",
        core::EscapeXml(validation->fit_condition));
  }
  html += "</p>\n";
  for (const auto p : plan.options.policies) html += FanOutChart(plan, p, validation);
  html += "<h2>The figures</h2>\n<pre>" + core::EscapeXml(PlanText(plan)) + "</pre>\n";
  if (validation != nullptr) {
    html +=
        "<h2>Validation</h2>\n<pre>" + core::EscapeXml(ValidationText(*validation)) + "</pre>\n";
  }
  html += "</body></html>\n";
  return html;
}

}  // namespace gf::capacity
