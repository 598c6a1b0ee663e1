#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <core/format.h>
#include <core/robot_geometry.h>
#include <sim/scene_render.h>

namespace gf::sim {
namespace {

constexpr double kFrontRoom = 0.22;  // metres drawn in front of the open side, for the arm
constexpr double kMargin = 0.03;
constexpr double kMovedThreshold = 0.002;  // metres; smaller motions get no "before" outline

constexpr const char* kSurfaceFill = "#f3ede2";
constexpr const char* kWallFill = "#5f6368";
constexpr const char* kObjectFill = "#4f7cb8";
constexpr const char* kGoalFill = "#2e9e48";
constexpr const char* kObjectStroke = "#1f2d3d";
constexpr const char* kRobotFill = "#e08a2c";
constexpr const char* kRobotStroke = "#7a4410";

std::string Num(double v) { return fmt::format("{:.1f}", v); }

// World metres -> picture pixels, with the open side at the bottom.
class View {
 public:
  View(const core::Shelf& shelf, int width_px, double header_px) : header_px_(header_px) {
    const double yaw = core::InwardYaw(shelf);
    up_ = {std::cos(yaw), std::sin(yaw)};
    right_ = {up_.y(), -up_.x()};
    // Extent of the shelf with its walls, in (right, up) coordinates.
    const core::AxisBox in = core::Interior(shelf);
    const double t = shelf.wall_thickness;
    lo_ = {1e9, 1e9};
    hi_ = {-1e9, -1e9};
    for (const core::Vec2& corner :
         {core::Vec2(in.min.x() - t, in.min.y() - t), core::Vec2(in.max.x() + t, in.min.y() - t),
          core::Vec2(in.min.x() - t, in.max.y() + t), core::Vec2(in.max.x() + t, in.max.y() + t)}) {
      const core::Vec2 v(corner.dot(right_), corner.dot(up_));
      lo_ = lo_.cwiseMin(v);
      hi_ = hi_.cwiseMax(v);
    }
    lo_ -= core::Vec2(kMargin, kMargin + kFrontRoom);
    hi_ += core::Vec2(kMargin, kMargin);
    scale_ = width_px / (hi_.x() - lo_.x());
    width_ = width_px;
    height_ = header_px + scale_ * (hi_.y() - lo_.y());
  }

  core::Vec2 operator()(const core::Vec2& p) const {
    return {scale_ * (p.dot(right_) - lo_.x()), header_px_ + scale_ * (hi_.y() - p.dot(up_))};
  }
  double Scale() const { return scale_; }
  double Width() const { return width_; }
  double Height() const { return height_; }

 private:
  core::Vec2 up_, right_, lo_, hi_;
  double scale_ = 1.0, width_ = 0.0, height_ = 0.0, header_px_ = 0.0;
};

std::string Polygon(const View& view, const std::array<core::Vec2, 4>& corners) {
  std::string points;
  for (const core::Vec2& c : corners) {
    const core::Vec2 p = view(c);
    points += Num(p.x()) + "," + Num(p.y()) + " ";
  }
  return "points=\"" + points + "\"";
}

void DrawShape(std::ostringstream& svg, const View& view, const core::Shape2& shape,
               const std::string& style) {
  if (const auto* c = std::get_if<core::Circle>(&shape)) {
    const core::Vec2 p = view(c->center);
    svg << "<circle cx=\"" << Num(p.x()) << "\" cy=\"" << Num(p.y()) << "\" r=\""
        << Num(c->radius * view.Scale()) << "\" " << style << "/>\n";
  } else {
    svg << "<polygon " << Polygon(view, core::Corners(std::get<core::OrientedBox>(shape))) << ' '
        << style << "/>\n";
  }
}

}  // namespace

std::string RenderSceneSvg(const core::Scene& scene, const RenderOptions& options) {
  const double header = 34.0;
  const View view(scene.shelf, options.width_px, header);
  const double s = view.Scale();
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Num(view.Width()) << "\" height=\""
      << Num(view.Height()) << "\" viewBox=\"0 0 " << Num(view.Width()) << ' ' << Num(view.Height())
      << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  const std::string title = options.title.empty() ? scene.name : options.title;
  svg << "<text x=\"12\" y=\"23\" font-size=\"17\" font-weight=\"bold\" fill=\"#202124\">"
      << core::EscapeXml(title) << "</text>\n";

  // Shelf surface and walls.
  const core::AxisBox in = core::Interior(scene.shelf);
  const core::OrientedBox surface{0.5 * (in.min + in.max), 0.0, 0.5 * (in.max.x() - in.min.x()),
                                  0.5 * (in.max.y() - in.min.y())};
  svg << "<polygon " << Polygon(view, core::Corners(surface)) << " fill=\"" << kSurfaceFill
      << "\"/>\n";
  for (const core::Wall& wall : core::Walls(scene.shelf)) {
    svg << "<polygon " << Polygon(view, core::Corners(wall.box)) << " fill=\"" << kWallFill
        << "\"/>\n";
  }
  // The open side: a dashed edge with a label.
  {
    const auto corners = core::Corners(surface);
    core::Vec2 a, b;
    double lowest = -1.0;  // the edge drawn lowest on the picture
    for (size_t i = 0; i < 4; ++i) {
      const core::Vec2 p = view(corners[i]), q = view(corners[(i + 1) % 4]);
      if (p.y() + q.y() > lowest) {
        lowest = p.y() + q.y();
        a = p;
        b = q;
      }
    }
    svg << "<line x1=\"" << Num(a.x()) << "\" y1=\"" << Num(a.y()) << "\" x2=\"" << Num(b.x())
        << "\" y2=\"" << Num(b.y())
        << "\" stroke=\"#9aa0a6\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/>\n";
    svg << "<text x=\"" << Num(std::max(a.x(), b.x()) - 6) << "\" y=\"" << Num(a.y() + 15)
        << "\" font-size=\"11\" fill=\"#80868b\" text-anchor=\"end\">open side ("
        << core::SideName(scene.shelf.open_side) << ")</text>\n";
  }

  const bool override_poses = options.object_poses.size() == scene.objects.size();
  const bool show_before = options.before_poses.size() == scene.objects.size();
  auto pose_of = [&](size_t i) {
    return override_poses ? options.object_poses[i] : scene.objects[i].pose;
  };

  // Where moved objects were, and how they moved.
  if (show_before) {
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const core::Pose2 now = pose_of(i), then = options.before_poses[i];
      if (std::hypot(now.x - then.x, now.y - then.y) < kMovedThreshold) continue;
      DrawShape(svg, view, core::FootprintAt(scene.objects[i], then),
                "fill=\"none\" stroke=\"#80868b\" stroke-width=\"1.2\" stroke-dasharray=\"4 3\"");
      const core::Vec2 a = view(then.position()), b = view(now.position());
      svg << "<line x1=\"" << Num(a.x()) << "\" y1=\"" << Num(a.y()) << "\" x2=\"" << Num(b.x())
          << "\" y2=\"" << Num(b.y()) << "\" stroke=\"#80868b\" stroke-width=\"1.2\"/>\n";
    }
  }

  // Objects.
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const core::SceneObject& object = scene.objects[i];
    const core::Pose2 pose = pose_of(i);
    DrawShape(svg, view, core::FootprintAt(object, pose),
              std::string("fill=\"") + (object.goal ? kGoalFill : kObjectFill) + "\" stroke=\"" +
                  kObjectStroke + "\" stroke-width=\"1.2\"");
    const core::Vec2 c = view(pose.position());
    const double size = std::clamp(0.55 * core::EnclosingRadius(object) * s, 8.0, 14.0);
    svg << "<text x=\"" << Num(c.x()) << "\" y=\"" << Num(c.y() + 0.36 * size) << "\" font-size=\""
        << Num(size) << "\" fill=\"#ffffff\" text-anchor=\"middle\" font-weight=\"bold\">"
        << core::EscapeXml(object.name) << "</text>\n";
  }

  // The end-effector path and the gripper.
  if (options.robot_path.size() >= 2) {
    svg << "<polyline fill=\"none\" stroke=\"" << kRobotFill
        << "\" stroke-width=\"2\" stroke-dasharray=\"5 3\" points=\"";
    for (const core::Vec2& p : options.robot_path) {
      const core::Vec2 q = view(p);
      svg << Num(q.x()) << ',' << Num(q.y()) << ' ';
    }
    svg << "\"/>\n";
  }
  const core::Pose2 robot = options.robot.value_or(scene.robot);
  svg << "<g opacity=\"0.92\">\n";
  for (const core::OrientedBox& part : core::RobotFootprint(scene.hand, robot)) {
    svg << "<polygon " << Polygon(view, core::Corners(part)) << " fill=\"" << kRobotFill
        << "\" stroke=\"" << kRobotStroke << "\" stroke-width=\"1\"/>\n";
  }
  svg << "</g>\n";
  const core::Vec2 ee = view(robot.position());
  svg << "<circle cx=\"" << Num(ee.x()) << "\" cy=\"" << Num(ee.y()) << "\" r=\"3\" fill=\""
      << kRobotStroke << "\"/>\n";

  // Scale bar: 10 cm.
  const double bar = 0.10 * s;
  const double y = view.Height() - 12.0;
  svg << "<line x1=\"12\" y1=\"" << Num(y) << "\" x2=\"" << Num(12 + bar) << "\" y2=\"" << Num(y)
      << "\" stroke=\"#202124\" stroke-width=\"2\"/>\n"
      << "<text x=\"" << Num(16 + bar) << "\" y=\"" << Num(y + 4)
      << "\" font-size=\"11\" fill=\"#202124\">10 cm</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

core::Status WriteSceneImage(const core::Scene& scene, const RenderOptions& options,
                             const std::filesystem::path& path) {
  const std::string svg = RenderSceneSvg(scene, options);
  const std::string ext = path.extension().string();
  if (ext == ".png") return WritePng(svg, path);
  if (ext != ".svg") {
    return core::Status::Error(path.string() + ": unknown image type '" + ext +
                               "'; use .svg or .png");
  }
  std::ofstream out(path, std::ios::binary);
  out << svg;
  out.close();
  if (!out) return core::Status::Error(path.string() + ": cannot write");
  return core::Status::Ok();
}

}  // namespace gf::sim
