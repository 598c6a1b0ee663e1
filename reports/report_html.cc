#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <core/chart_style.h>
#include <core/format.h>
#include <reports/report_html.h>
#include <reports/report_tables.h>

namespace gf::reports {
namespace {

constexpr const char* kStateColour[][2] = {{"planning", "#60a5fa"},
                                           {"executing", "#34d399"},
                                           {"waiting", "#f59e0b"},
                                           {"speculating", "#a78bfa"}};

std::string Num(double v) { return fmt::format("{:.1f}", v); }
double D(size_t n) { return static_cast<double>(n); }

// Grouped bars per scene, one per condition, with error bars; `value` gives (mean, low, high).
struct BarSeries {
  std::string name;
  std::map<std::string, std::array<double, 3>> by_scene;
};

std::string BarChart(const std::string& title, const std::string& unit,
                     const std::vector<std::string>& scenes, const std::vector<BarSeries>& series,
                     double fixed_max) {
  const double w = 920, h = 300, left = 56, right = 16, top = 34, bottom = 54;
  double max = fixed_max;
  if (max <= 0) {
    for (const auto& s : series)
      for (const auto& [scene, v] : s.by_scene)
        max = std::max({max, v[0], std::isnan(v[2]) ? 0.0 : v[2]});
    max = max <= 0 ? 1.0 : max * 1.08;
  }
  const double step = core::AxisStep(max, 5);
  max = std::ceil(max / step) * step;
  const double plot_w = w - left - right, plot_h = h - top - bottom;
  auto y = [&](double v) { return top + plot_h * (1.0 - v / max); };
  std::string svg = fmt::format(
      "<svg class=\"chart\" viewBox=\"0 0 {} {}\" role=\"img\" aria-label=\"{}\">"
      "<text x=\"{}\" y=\"20\" class=\"title\">{}</text>",
      w, h, core::EscapeXml(title), left, core::EscapeXml(title));
  for (double v = 0; v <= max + 1e-9; v += step) {
    svg += fmt::format(
        "<line x1=\"{}\" x2=\"{}\" y1=\"{}\" y2=\"{}\" class=\"grid\"/>"
        "<text x=\"{}\" y=\"{}\" class=\"tick\" text-anchor=\"end\">{}{}</text>",
        left, w - right, Num(y(v)), Num(y(v)), left - 6, Num(y(v) + 4),
        unit == "%" ? fmt::format("{:.0f}", v) : fmt::format("{:g}", v), unit == "%" ? "%" : "");
  }
  const double group_w = plot_w / D(std::max<size_t>(1, scenes.size()));
  const double bar_w = std::min(28.0, group_w * 0.8 / D(std::max<size_t>(1, series.size())));
  for (size_t i = 0; i < scenes.size(); ++i) {
    const double gx = left + group_w * D(i) + (group_w - bar_w * D(series.size())) / 2;
    for (size_t k = 0; k < series.size(); ++k) {
      auto it = series[k].by_scene.find(scenes[i]);
      if (it == series[k].by_scene.end()) continue;
      const auto [v, lo, hi] = it->second;
      const double x = gx + bar_w * D(k);
      svg += fmt::format(
          "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" rx=\"2\">"
          "<title>{} {}: {:.1f}{} [{:.1f}, {:.1f}]</title></rect>",
          Num(x + 1), Num(y(v)), Num(bar_w - 2), Num(std::max(0.0, y(0) - y(v))),
          core::SeriesColour(k), core::EscapeXml(series[k].name), core::EscapeXml(scenes[i]), v,
          unit, lo, hi);
      const double cx = x + bar_w / 2;
      if (std::isnan(lo) || std::isnan(hi)) continue;  // one run: no interval
      svg += fmt::format("<path d=\"M{0} {1}V{2}M{3} {1}H{4}M{3} {2}H{4}\" class=\"err\"/>",
                         Num(cx), Num(y(lo)), Num(y(hi)), Num(cx - 4), Num(cx + 4));
    }
    svg += fmt::format("<text x=\"{}\" y=\"{}\" class=\"tick\" text-anchor=\"middle\">{}</text>",
                       Num(left + group_w * (D(i) + 0.5)), h - bottom + 18,
                       core::EscapeXml(scenes[i]));
  }
  double lx = left;
  for (size_t k = 0; k < series.size(); ++k) {
    svg += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{}\" rx=\"2\"/>"
        "<text x=\"{}\" y=\"{}\" class=\"legend\">{}</text>",
        Num(lx), h - 20, core::SeriesColour(k), Num(lx + 16), h - 10,
        core::EscapeXml(series[k].name));
    lx += 30 + 7.0 * D(series[k].name.size());
  }
  return svg + "</svg>";
}

std::string TimelineChart(const Timeline& t) {
  const double w = 920, left = 86, right = 16, lane_h = 22, top = 30;
  std::vector<std::string> lanes = {"operator"};
  lanes.insert(lanes.end(), t.lanes.begin(), t.lanes.end());
  const double h = top + lane_h * D(lanes.size()) + 30;
  const double length = std::max(t.length_s, 1.0);
  const double plot_w = w - left - right;
  auto x = [&](double s) { return left + plot_w * s / length; };
  std::map<std::string, size_t> lane_index, robot_colour;
  for (size_t i = 0; i < lanes.size(); ++i) lane_index[lanes[i]] = i;
  for (size_t i = 0; i < t.lanes.size(); ++i) robot_colour[t.lanes[i]] = i;
  std::string svg = fmt::format(
      "<svg class=\"chart\" viewBox=\"0 0 {} {}\" role=\"img\" aria-label=\"timeline\">"
      "<text x=\"{}\" y=\"18\" class=\"title\">{}</text>",
      w, Num(h), left, core::EscapeXml(t.title));
  const double step = core::AxisStep(length, 8);
  for (double s = 0; s <= length + 1e-9; s += step) {
    svg += fmt::format(
        "<line x1=\"{0}\" x2=\"{0}\" y1=\"{1}\" y2=\"{2}\" class=\"grid\"/>"
        "<text x=\"{0}\" y=\"{3}\" class=\"tick\" text-anchor=\"middle\">{4:g} s</text>",
        Num(x(s)), top - 4, Num(h - 26), Num(h - 12), s);
  }
  for (size_t i = 0; i < lanes.size(); ++i) {
    svg += fmt::format("<text x=\"{}\" y=\"{}\" class=\"lane\" text-anchor=\"end\">{}</text>",
                       left - 8, Num(top + lane_h * D(i) + 15), core::EscapeXml(lanes[i]));
  }
  for (const Segment& s : t.segments) {
    auto lane = lane_index.find(s.lane);
    if (lane == lane_index.end()) continue;
    const char* colour = "#9ca3af";
    if (s.lane == "operator") {
      auto c = robot_colour.find(s.kind);
      colour = c == robot_colour.end() ? "#6b7280" : core::SeriesColour(c->second + 3);
    } else {
      for (const auto& [kind, c] : kStateColour)
        if (s.kind == kind) colour = c;
    }
    const double y = top + lane_h * D(lane->second) + 3, width = x(s.end_s) - x(s.start_s);
    svg += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" rx=\"2\">"
        "<title>{} {}: {:.1f}-{:.1f} s</title></rect>",
        Num(x(s.start_s)), Num(y), Num(std::max(0.8, width)), lane_h - 6, colour,
        core::EscapeXml(s.lane),
        core::EscapeXml(s.lane == "operator" ? "serving " + s.kind : s.kind), s.start_s, s.end_s);
    if (s.lane == "operator" && width > 22) {  // which robot the operator served
      svg += fmt::format("<text x=\"{}\" y=\"{}\" class=\"inbar\">{}</text>", Num(x(s.start_s) + 3),
                         Num(y + 12), core::EscapeXml(s.kind));
    }
  }
  return svg + "</svg>";
}

std::string WaitHistogram(const std::vector<double>& waits) {
  const double w = 920, h = 240, left = 56, right = 16, top = 34, bottom = 40;
  std::string svg = fmt::format(
      "<svg class=\"chart\" viewBox=\"0 0 {} {}\" role=\"img\" aria-label=\"waits\">"
      "<text x=\"{}\" y=\"20\" class=\"title\">How long robots waited for an answer ({} "
      "requests)</text>",
      w, h, left, waits.size());
  if (waits.empty()) return svg + "</svg>";
  std::vector<double> sorted = waits;
  std::sort(sorted.begin(), sorted.end());
  const double max = std::max(1.0, sorted.back());
  const double width = core::AxisStep(max, 20);
  const int bins = static_cast<int>(std::ceil(max / width + 1e-9));
  std::vector<int> counts(static_cast<size_t>(std::max(bins, 1)), 0);
  for (double v : waits) {
    counts[std::min(counts.size() - 1, static_cast<size_t>(v / width))]++;
  }
  const int top_count = *std::max_element(counts.begin(), counts.end());
  const double plot_w = w - left - right, plot_h = h - top - bottom;
  const double bw = plot_w / D(counts.size());
  for (size_t i = 0; i < counts.size(); ++i) {
    const double bh = plot_h * counts[i] / std::max(1, top_count);
    svg += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#f59e0b\" rx=\"1\">"
        "<title>{:g}-{:g} s: {}</title></rect>",
        Num(left + bw * D(i) + 1), Num(top + plot_h - bh), Num(std::max(1.0, bw - 2)), Num(bh),
        width * D(i), width * D(i + 1), counts[i]);
  }
  const double tick = core::AxisStep(max, 8);
  for (double s = 0; s <= bins * width + 1e-9; s += tick) {
    svg +=
        fmt::format("<text x=\"{}\" y=\"{}\" class=\"tick\" text-anchor=\"middle\">{:g} s</text>",
                    Num(left + plot_w * s / (bins * width)), h - bottom + 16, s);
  }
  const double median = sorted[sorted.size() / 2];
  const double p90 = sorted[std::min(sorted.size() - 1, sorted.size() * 9 / 10)];
  for (const auto& [label, v] : {std::pair{"median", median}, std::pair{"p90", p90}}) {
    const double mx = left + plot_w * v / (bins * width);
    svg += fmt::format(
        "<line x1=\"{0}\" x2=\"{0}\" y1=\"{1}\" y2=\"{2}\" class=\"marker\"/>"
        "<text x=\"{3}\" y=\"{4}\" class=\"legend\">{5} {6:.1f} s</text>",
        Num(mx), top, Num(top + plot_h), Num(mx + 4), top + 12, label, v);
  }
  return svg + "</svg>";
}

std::string HtmlTable(const Table& t) {
  std::string out = "<h3>" + core::EscapeXml(t.title) + "</h3>";
  if (t.rows.empty()) return out + "<p class=\"none\">none</p>";
  out += "<table><thead><tr>";
  for (const auto& h : t.headers) out += "<th>" + core::EscapeXml(h) + "</th>";
  out += "</tr></thead><tbody>";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (const auto& c : row) out += "<td>" + core::EscapeXml(c) + "</td>";
    out += "</tr>";
  }
  return out + "</tbody></table>";
}

constexpr const char* kStyle = R"(
body { font: 14px/1.45 "DejaVu Sans", system-ui, sans-serif; color: #1d2330; background: #f4f5f7; margin: 0; }
header { background: #1d2330; color: #fff; padding: 14px 24px; }
header h1 { margin: 0; font-size: 20px; } header p { margin: 4px 0 0; color: #c9cfdb; }
main { max-width: 980px; margin: 0 auto; padding: 16px 24px 40px; }
section { background: #fff; border: 1px solid #d9dde5; border-radius: 8px; padding: 12px 16px; margin: 14px 0; }
h2 { font-size: 16px; margin: 4px 0 10px; } h3 { font-size: 14px; margin: 14px 0 6px; }
.chart { width: 100%; height: auto; display: block; margin: 6px 0; }
.chart .title { font-weight: bold; font-size: 13px; } .chart .tick, .chart .legend, .chart .lane { font-size: 11px; fill: #4b5263; }
.chart .grid { stroke: #e5e7eb; } .chart .err { stroke: #1d2330; stroke-width: 1.3; fill: none; }
.chart .marker { stroke: #1d2330; stroke-dasharray: 4 3; }
.chart .inbar { font-size: 10px; fill: #fff; pointer-events: none; }
table { border-collapse: collapse; width: 100%; font-size: 12.5px; margin-bottom: 6px; }
th, td { padding: 4px 8px; border-bottom: 1px solid #eceef2; text-align: right; white-space: nowrap; }
th:first-child, td:first-child { text-align: left; } th { background: #f7f8fa; }
.scroll { overflow-x: auto; } .none, .note { color: #6b7385; }
.key span { display: inline-block; margin-right: 14px; } .key i { display: inline-block; width: 12px; height: 12px; border-radius: 2px; margin-right: 5px; vertical-align: -1px; }
)";

}  // namespace

std::string ReportHtml(const Report& r, bool live) {
  std::vector<std::string> scenes;
  std::vector<BarSeries> success, planning;
  std::map<std::string, size_t> series_of;
  for (const SceneRow& s : r.scenes) {
    if (std::find(scenes.begin(), scenes.end(), s.scene) == scenes.end()) scenes.push_back(s.scene);
    const std::string name = s.condition + " (" + s.planner + ")";
    auto [it, fresh] = series_of.emplace(name, success.size());
    if (fresh) {
      success.push_back({name, {}});
      planning.push_back({name, {}});
    }
    success[it->second].by_scene[s.scene] = {100.0 * s.success.rate, 100.0 * s.success.ci.low,
                                             100.0 * s.success.ci.high};
    planning[it->second].by_scene[s.scene] = {s.planning_s.mean, s.planning_s.ci.low,
                                              s.planning_s.ci.high};
  }
  const std::string experiments = fmt::format("{}", fmt::join(r.experiments, ", "));
  std::string out =
      "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">";
  if (live) out += "<meta http-equiv=\"refresh\" content=\"5\">";
  out += "<title>guidefleet report</title><style>" + std::string(kStyle) + "</style></head><body>";
  out += "<header><h1>guidefleet report</h1><p>" + core::EscapeXml(r.database) + " · " +
         core::EscapeXml(experiments) + (live ? " · live, refreshing every 5 s" : "") +
         "</p></header><main>";
  out += "<section><h2>Success and planning time per scene</h2>";
  out += BarChart("Success rate per scene, 95% Wilson intervals", "%", scenes, success, 100.0);
  out += BarChart("Overall planning time per scene (s), mean and 95% interval", " s", scenes,
                  planning, 0.0);
  out += "</section>";
  out += "<section><h2>Where robots waited</h2>";
  out +=
      "<p class=\"key\"><span><i style=\"background:#60a5fa\"></i>planning</span>"
      "<span><i style=\"background:#34d399\"></i>executing</span>"
      "<span><i style=\"background:#f59e0b\"></i>waiting for the operator</span>"
      "<span>top lane: the operator's focus, coloured by the robot served</span></p>";
  for (const Timeline& t : r.timelines) out += TimelineChart(t);
  if (r.timelines.empty()) out += "<p class=\"none\">no robot states recorded</p>";
  if (r.timelines_left_out > 0) {
    out += fmt::format("<p class=\"note\">{} more groups are not drawn.</p>", r.timelines_left_out);
  }
  out += WaitHistogram(r.waits_s);
  out += "</section><section><h2>Tables</h2><div class=\"scroll\">";
  for (const Table& t : ReportTables(r)) out += HtmlTable(t);
  out += "</div></section></main></body></html>\n";
  return out;
}

}  // namespace gf::reports
