// LiveView: each robot's live picture for displays (the terminal's fleet tiles) - the running
// job's scene, the latest poses while executing and the latest action's outcome - joined with the
// registry's worker records when read. Bookkeeping only; not thread-safe: the Fleet calls it under
// its lock.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <orchestrator/fleet_view.h>

namespace gf::orchestrator {

class LiveView {
 public:
  // Forgets what was shown of `robot_id` (it joined again).
  void Forget(const std::string& robot_id) { views_.erase(robot_id); }
  // A fresh picture for a new job on `scene_json`.
  void StartJob(const std::string& robot_id, const std::string& scene_json);
  // The latest poses (objects' x, y in scene order), stamped `pose_ns`.
  void SetPoses(const std::string& robot_id, double x, double y, double yaw,
                const std::vector<double>& objects_xy, int64_t pose_ns);
  void SetLastAction(const std::string& robot_id, const std::string& action_json);

  // One view per worker, in the workers' order; an idle worker shows no scene.
  std::vector<RobotView> Robots(const std::vector<WorkerInfo>& workers) const;

 private:
  std::map<std::string, RobotView> views_;
};

}  // namespace gf::orchestrator
