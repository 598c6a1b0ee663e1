#include <orchestrator/live_view.h>

namespace gf::orchestrator {

void LiveView::StartJob(const std::string& robot_id, const std::string& scene_json) {
  RobotView& v = views_[robot_id];
  v = RobotView{};
  v.scene_json = scene_json;
}

void LiveView::SetPoses(const std::string& robot_id, double x, double y, double yaw,
                        const std::vector<double>& objects_xy, int64_t pose_ns) {
  RobotView& v = views_[robot_id];
  v.robot_x = x;
  v.robot_y = y;
  v.robot_yaw = yaw;
  v.objects_xy = objects_xy;
  v.pose_ns = pose_ns;
}

void LiveView::SetLastAction(const std::string& robot_id, const std::string& action_json) {
  views_[robot_id].last_action_json = action_json;
}

std::vector<RobotView> LiveView::Robots(const std::vector<WorkerInfo>& workers) const {
  std::vector<RobotView> out;
  out.reserve(workers.size());
  for (const WorkerInfo& w : workers) {
    auto v = views_.find(w.robot_id);
    RobotView view = v == views_.end() ? RobotView{} : v->second;
    view.worker = w;
    if (w.job_id.empty()) view.scene_json.clear();
    out.push_back(std::move(view));
  }
  return out;
}

}  // namespace gf::orchestrator
