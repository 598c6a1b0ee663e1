// BuildMjcf: the MuJoCo model (MJCF text) of a scene under given physics settings.
//
// The world holds the shelf surface (a plane at surface_z), its three walls, the robot and one
// free-jointed body per object. The robot is a single body - palm, two open fingers and a forearm
// from core/robot_geometry.h - on world-frame slide joints x and y and a yaw hinge through the
// end-effector point, so its joint positions are exactly the end-effector pose; the World drives
// it by writing joint velocities. Friction follows the paper: each object's surface friction
// (default 0.5) against the surface, the robot and other objects, 1.0 against walls.
// Names are stable and used by WorldModel: bodies "robot" and "object_<index>", world geoms
// "surface" and "wall_<side>".
#pragma once

#include <string>

#include <core/scene.h>
#include <sim/physics_settings.h>

namespace gf::sim {

// Height of the robot's plane (its geoms' centre, and the sphere proxies') above the surface:
// mid-height of the paper's 10 cm objects.
inline constexpr double kRobotPlaneHeight = 0.05;
inline constexpr double kRobotHalfHeight = 0.02;
// Heavy, as a position-controlled arm is to these objects: contacts barely slow it down.
inline constexpr double kRobotMass = 20.0;
inline constexpr double kRobotArmature = 100.0;
inline constexpr double kWallFriction = 1.0;
inline constexpr double kRobotFriction = 0.5;
inline constexpr double kGravity = 9.81;

std::string BuildMjcf(const core::Scene& scene, const PhysicsSettings& settings);

}  // namespace gf::sim
