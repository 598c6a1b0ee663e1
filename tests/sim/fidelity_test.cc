#include <cstdio>

#include <gtest/gtest.h>

#include <core/robot_geometry.h>
#include <sim/fidelity.h>

#include "test_scenes.h"

namespace gf::sim {
namespace {

// The project's fast physics settings reproduce the authors' (timestep 0.001) on a fixed, seeded
// set of pushes on the ten paper scenes with the prototype's hand: on the well-conditioned pushes
// (those the reference reproduces itself on), nine in ten within 1 cm and none beyond 5 cm. A few
// pushes that pass the conditioning test are still sensitive to the timestep (docs/physics.md:
// at seed 100, 36 of 38 within 1 cm, the worst 3.8 cm), so the bound is not "every push".
TEST(FidelityTest, FastSettingsAgreeWithTheAuthorsWithinOneCentimetre) {
  std::vector<core::Scene> scenes;
  for (int i = 1; i <= 10; ++i) scenes.push_back(testing::PaperScene(i));
  ASSERT_EQ(scenes.front().hand, core::HandKind::kPrototype);
  const FidelityReport report = CompareToAuthors(scenes, PhysicsSettings::Fast(), 10, 100);
  size_t moved = 0;
  for (const FidelityCase& c : report.cases) {
    if (!c.well_conditioned()) continue;
    moved += c.largest_motion_m > 0.01;
    EXPECT_LE(c.candidate_error_m, 0.05) << c.scene << " push at object " << c.target_object;
  }
  std::printf(
      "fidelity: %zu pushes, %zu well-conditioned, %zu of them within 1 cm; largest error %.2f mm "
      "(all pushes: %.2f mm); reference %.2f s, fast %.2f s\n",
      report.cases.size(), report.well_conditioned, report.well_conditioned_within_tolerance,
      1000.0 * report.worst_conditioned_error_m, 1000.0 * report.worst_error_m,
      report.reference_seconds, report.candidate_seconds);
  ASSERT_GE(report.well_conditioned, 30u);
  EXPECT_EQ(kFidelityTolerance, 0.01);
  EXPECT_GE(10 * report.well_conditioned_within_tolerance, 9 * report.well_conditioned);
  // The pushes really move things: this is not agreement on objects at rest.
  EXPECT_GE(moved, 20u);
}

}  // namespace
}  // namespace gf::sim
