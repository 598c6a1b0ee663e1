// bench/physics: how fast the World steps and propagates at the project's settings and at the
// authors' (timestep 0.001 s, 1000 steps per 1 s control), measured side by side in one run on a
// paper scene. A benchmark, not a test: it prints figures and asserts nothing.
//
//   build/bench/physics [--scene FILE] [--rounds N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <core/random.h>
#include <sim/push_cases.h>
#include <sim/scene_json.h>
#include <sim/world.h>

namespace {

using gf::sim::PhysicsSettings;
using gf::sim::World;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

struct Rates {
  double rest_steps_per_s;
  double push_steps_per_s;
  double propagations_per_s;  // of 1 s of sim time, from the push starts
};

// One round: steps at rest, steps while pushing, and 1 s propagations from each push start.
Rates Measure(World& world, const std::vector<gf::sim::PushCase>& pushes) {
  Rates r{};
  world.Reset();
  auto t0 = Clock::now();
  const int rest_steps = world.Propagate({0.0, 0.0, 0.0}, 1.0).steps;
  r.rest_steps_per_s = rest_steps / Seconds(t0);

  int push_steps = 0;
  double push_time = 0.0;
  for (const auto& push : pushes) {
    world.Reset();
    world.SetRobotPose(push.robot_start);
    // The scripted pushes start 3.5 cm short of their object: close the gap untimed.
    world.Propagate(push.segments.front().control, 0.4);
    t0 = Clock::now();
    push_steps += world.Propagate(push.segments.front().control, 1.0).steps;
    push_time += Seconds(t0);
  }
  r.push_steps_per_s = push_steps / push_time;
  // A propagation as a planner does it: restore a state, hold a control for 1 s.
  std::vector<gf::sim::WorldState> starts;
  for (const auto& push : pushes) {
    world.Reset();
    world.SetRobotPose(push.robot_start);
    starts.push_back(world.GetState());
  }
  t0 = Clock::now();
  for (size_t i = 0; i < pushes.size(); ++i) {
    world.SetState(starts[i]);
    world.Propagate(pushes[i].segments.front().control, 1.0);
  }
  r.propagations_per_s = static_cast<double>(pushes.size()) / Seconds(t0);
  return r;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_path = std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/paper/paper-s1.json";
  int rounds = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--scene" && i + 1 < argc) {
      scene_path = argv[++i];
    } else if (arg == "--rounds" && i + 1 < argc) {
      rounds = std::max(1, std::atoi(argv[++i]));
    } else {
      std::printf(
          "usage: physics [--scene FILE] [--rounds N]\n"
          "Measures World stepping and 1 s propagations at the project's physics settings and\n"
          "at the authors' (dt 0.001), side by side, and prints the ratio.\n");
      return arg == "--help" || arg == "-h" ? 0 : 2;
    }
  }
  auto scene = gf::sim::LoadScene(scene_path);
  if (!scene.ok()) {
    std::fprintf(stderr, "%s\n", scene.message().c_str());
    return 1;
  }
  // The scripted pushes' starts, plus random controls from the scene's start: the mix of resting
  // and pushing states a planner propagates from.
  auto pushes = gf::sim::MakePushCases(*scene, 8, 1);
  gf::core::Rng rng(7);
  for (int k = 0; k < 8; ++k) {
    gf::sim::PushCase wander;
    wander.robot_start = scene->robot;
    wander.segments.push_back(
        {{rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1)}, 1.0});
    pushes.push_back(wander);
  }
  const PhysicsSettings ours = PhysicsSettings::Fast();
  const PhysicsSettings authors = PhysicsSettings::Authors();
  auto ours_model = gf::sim::WorldModel::Create(*scene, ours);
  auto authors_model = gf::sim::WorldModel::Create(*scene, authors);
  if (!ours_model.ok() || !authors_model.ok()) {
    std::fprintf(stderr, "cannot build the model: %s%s\n", ours_model.message().c_str(),
                 authors_model.message().c_str());
    return 1;
  }
  World ours_world(**ours_model), authors_world(**authors_model);
  std::printf("scene %s, %zu starting states, %d rounds (medians; the two settings alternate)\n",
              scene->name.c_str(), pushes.size(), rounds);
  std::printf("ours:    %s\nauthors: %s\n", ours.Describe().c_str(), authors.Describe().c_str());
  std::vector<double> rest[2], push[2], prop[2], ratio;
  for (int k = 0; k < rounds; ++k) {
    const Rates a = Measure(authors_world, pushes);
    const Rates o = Measure(ours_world, pushes);
    rest[0].push_back(o.rest_steps_per_s);
    rest[1].push_back(a.rest_steps_per_s);
    push[0].push_back(o.push_steps_per_s);
    push[1].push_back(a.push_steps_per_s);
    prop[0].push_back(o.propagations_per_s);
    prop[1].push_back(a.propagations_per_s);
    ratio.push_back(o.propagations_per_s / a.propagations_per_s);
    std::printf("  round %d: propagations/s ours %.1f authors %.1f (%.2fx)\n", k + 1,
                o.propagations_per_s, a.propagations_per_s, ratio.back());
  }
  std::printf("%-28s %12s %12s\n", "", "ours", "authors");
  std::printf("%-28s %12.0f %12.0f\n", "mj_step/s at rest", Median(rest[0]), Median(rest[1]));
  std::printf("%-28s %12.0f %12.0f\n", "mj_step/s while pushing", Median(push[0]), Median(push[1]));
  std::printf("%-28s %12.1f %12.1f\n", "propagations/s of 1 s", Median(prop[0]), Median(prop[1]));
  std::printf("propagation speedup vs authors' settings: %.2fx\n", Median(ratio));
  return 0;
}
