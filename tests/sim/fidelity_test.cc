#include <cstdio>

#include <gtest/gtest.h>

#include <sim/fidelity.h>

#include "test_scenes.h"

namespace gf::sim {
namespace {

// The project's fast physics settings reproduce the authors' (timestep 0.001) within 1 cm on every
// object of every well-conditioned push of a fixed, seeded set on the ten paper scenes.
TEST(FidelityTest, FastSettingsAgreeWithTheAuthorsWithinOneCentimetre) {
  std::vector<core::Scene> scenes;
  for (int i = 1; i <= 10; ++i) scenes.push_back(testing::PaperScene(i));
  const FidelityReport report = CompareToAuthors(scenes, PhysicsSettings::Fast(), 10, 100);
  std::printf(
      "fidelity: %zu pushes, %zu well-conditioned; largest error %.2f mm (all pushes: %.2f mm); "
      "reference %.2f s, fast %.2f s\n",
      report.cases.size(), report.well_conditioned, 1000.0 * report.worst_conditioned_error_m,
      1000.0 * report.worst_error_m, report.reference_seconds, report.candidate_seconds);
  ASSERT_GE(report.well_conditioned, 20u);
  size_t moved = 0;
  for (const FidelityCase& c : report.cases) {
    if (!c.well_conditioned()) continue;
    moved += c.largest_motion_m > 0.01;
    EXPECT_LE(c.candidate_error_m, 0.01) << c.scene << " push at object " << c.target_object;
  }
  // The pushes really move things: this is not agreement on objects at rest.
  EXPECT_GE(moved, 20u);
}

}  // namespace
}  // namespace gf::sim
