#include <algorithm>
#include <sstream>

#include <core/robot_geometry.h>
#include <sim/mjcf.h>

namespace gf::sim {
namespace {

// Collision channels. Two geoms collide when (contype_a & conaffinity_b) | (contype_b &
// conaffinity_a) is non-zero.
constexpr int kWallBit = 1;
constexpr int kSurfaceBit = 2;
constexpr int kRobotBit = 4;
constexpr int kObjectBit = 8;

struct Channels {
  int contype;
  int conaffinity;
};

constexpr Channels kWall{kWallBit, 0};
constexpr Channels kSurface{kSurfaceBit, 0};
constexpr Channels kRobot{kRobotBit, kWallBit};
constexpr Channels kWholeObject{kObjectBit, kWallBit | kSurfaceBit | kRobotBit | kObjectBit};
// With proxies a cylinder touches the surface and the robot itself, and everything else through
// its sphere.
constexpr Channels kProxiedCylinder{0, kSurfaceBit | kRobotBit};
constexpr Channels kSphereProxy{kObjectBit, kWallBit | kObjectBit};

class Xml {
 public:
  Xml() { out_.precision(17); }
  template <typename T>
  Xml& operator<<(const T& v) {
    out_ << v;
    return *this;
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

Xml& operator<<(Xml& xml, const Channels& c) {
  return xml << " contype=\"" << c.contype << "\" conaffinity=\"" << c.conaffinity << '"';
}

const char* SolverName(Solver s) {
  switch (s) {
    case Solver::kNewton:
      return "Newton";
    case Solver::kCG:
      return "CG";
    case Solver::kPGS:
      return "PGS";
  }
  return "Newton";
}

void AddShelf(Xml& xml, const core::Shelf& shelf) {
  const core::AxisBox interior = core::Interior(shelf);
  const core::Vec2 mid = 0.5 * (interior.min + interior.max);
  const core::Vec2 half = 0.5 * (interior.max - interior.min);
  // A plane: MuJoCo collides it with cylinders and boxes analytically and steadily (a box surface
  // goes through the general convex collider, whose single wandering contact makes resting
  // cylinders creep). Objects pushed past the open side are caught by the validity rules.
  xml << "    <geom name=\"surface\" type=\"plane\" pos=\"" << mid.x() << ' ' << mid.y() << ' '
      << shelf.surface_z << "\" size=\"" << half.x() << ' ' << half.y()
      << " 0.01\" friction=\"0 0 0\"" << kSurface << "/>\n";
  const double h = shelf.wall_height;
  for (const core::Wall& wall : core::Walls(shelf)) {
    xml << "    <geom name=\"wall_" << core::SideName(wall.side) << "\" type=\"box\" pos=\""
        << wall.box.center.x() << ' ' << wall.box.center.y() << ' ' << shelf.surface_z + 0.5 * h
        << "\" size=\"" << wall.box.half_x << ' ' << wall.box.half_y << ' ' << 0.5 * h
        << "\" friction=\"" << kWallFriction << " 0 0\"" << kWall << "/>\n";
  }
}

void AddRobot(Xml& xml, const core::Scene& scene) {
  const double z = scene.shelf.surface_z + kRobotPlaneHeight;
  const double inward = core::InwardYaw(scene.shelf);
  xml << "    <body name=\"robot\">\n"
      << "      <joint name=\"robot_x\" type=\"slide\" axis=\"1 0 0\" armature=\"" << kRobotArmature
      << "\"/>\n"
      << "      <joint name=\"robot_y\" type=\"slide\" axis=\"0 1 0\" armature=\"" << kRobotArmature
      << "\"/>\n"
      << "      <joint name=\"robot_yaw\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\""
      << inward - core::kRobotYawLimit << ' ' << inward + core::kRobotYawLimit << "\" armature=\""
      << kRobotArmature << "\"/>\n"
      << "      <inertial pos=\"0 0 " << z << "\" mass=\"" << kRobotMass
      << "\" diaginertia=\"1 1 1\"/>\n";
  for (const core::RobotPart& part : core::Hand(scene.hand).parts) {
    xml << "      <geom name=\"robot_" << part.name << "\" type=\"box\" pos=\""
        << 0.5 * (part.x_min + part.x_max) << ' ' << 0.5 * (part.y_min + part.y_max) << ' ' << z
        << "\" size=\"" << 0.5 * (part.x_max - part.x_min) << ' ' << 0.5 * (part.y_max - part.y_min)
        << ' ' << kRobotHalfHeight << "\" friction=\"" << kRobotFriction << " 0 0\"" << kRobot
        << "/>\n";
  }
  xml << "    </body>\n";
}

void AddObject(Xml& xml, const core::Scene& scene, size_t index, bool proxies) {
  const core::SceneObject& o = scene.objects[index];
  const bool cylinder = o.shape == core::ObjectShape::kCylinder;
  const double m = o.mass;
  // Solid cylinder or box about its centre.
  const double yaw_inertia = cylinder ? 0.5 * m * o.radius * o.radius
                                      : m * (o.size_x * o.size_x + o.size_y * o.size_y) / 12.0;
  const double wide = cylinder ? 0.0 : std::max(o.size_x, o.size_y);
  const double tilt_inertia = cylinder
                                  ? m * (3.0 * o.radius * o.radius + o.height * o.height) / 12.0
                                  : m * (wide * wide + o.height * o.height) / 12.0;
  const std::string name = "object_" + std::to_string(index);
  xml << "    <body name=\"" << name << "\" pos=\"" << o.pose.x << ' ' << o.pose.y << ' '
      << scene.shelf.surface_z + 0.5 * o.height << "\" euler=\"0 0 " << o.pose.yaw << "\">\n"
      << "      <freejoint name=\"" << name << "\"/>\n"
      << "      <inertial pos=\"0 0 0\" mass=\"" << m << "\" diaginertia=\"" << tilt_inertia << ' '
      << tilt_inertia << ' ' << yaw_inertia << "\"/>\n";
  const double mu = o.surface_friction();
  if (cylinder) {
    xml << "      <geom name=\"" << name << "\" type=\"cylinder\" size=\"" << o.radius << ' '
        << 0.5 * o.height << "\" friction=\"" << mu << " 0 0\""
        << (proxies ? kProxiedCylinder : kWholeObject) << "/>\n";
    if (proxies) {
      xml << "      <geom name=\"" << name << "_proxy\" type=\"sphere\" size=\"" << o.radius
          << "\" pos=\"0 0 " << kRobotPlaneHeight - 0.5 * o.height << "\" friction=\"" << mu
          << " 0 0\"" << kSphereProxy << "/>\n";
    }
  } else {
    xml << "      <geom name=\"" << name << "\" type=\"box\" size=\"" << 0.5 * o.size_x << ' '
        << 0.5 * o.size_y << ' ' << 0.5 * o.height << "\" friction=\"" << mu << " 0 0\""
        << kWholeObject << "/>\n";
  }
  xml << "    </body>\n";
}

}  // namespace

std::string BuildMjcf(const core::Scene& scene, const PhysicsSettings& settings) {
  const size_t n = scene.objects.size();
  Xml xml;
  xml << "<mujoco model=\"guidefleet\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << "  <option timestep=\"" << settings.timestep_s << "\" integrator=\"Euler\" solver=\""
      << SolverName(settings.solver) << "\" iterations=\"" << settings.solver_iterations
      << "\" tolerance=\"" << settings.solver_tolerance << "\" cone=\"pyramidal\" gravity=\"0 0 "
      << -kGravity
      << "\"/>\n"
      // Room for a handful of contacts per object, four constraint rows each.
      << "  <size nconmax=\"" << 50 + 10 * n << "\" njmax=\"" << 200 + 40 * n << "\"/>\n"
      << "  <default><geom condim=\"3\"/></default>\n"
      << "  <worldbody>\n";
  AddShelf(xml, scene.shelf);
  AddRobot(xml, scene);
  for (size_t i = 0; i < n; ++i) AddObject(xml, scene, i, settings.sphere_proxies);
  xml << "  </worldbody>\n</mujoco>\n";
  return xml.str();
}

}  // namespace gf::sim
