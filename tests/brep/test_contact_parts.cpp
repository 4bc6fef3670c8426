// The exact engine's contact parts (brep/contact_parts.hpp) against closed forms: a bar 101 mm
// long whose end rubs the corner of a block of rock, 0.5 mm deep. Sliding along the block's
// edge its overlap stays 4 x 2 x 0.5 mm; pushed further over the block, the overlap grows out
// of the end of the bar it was found in, which the booleans on the rock around that end must
// not miss.
#include "brep/contact_parts.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_group.h>

#include "brep/exact_solid.hpp"
#include "core/base/pose.hpp"
#include "core/base/units.hpp"
#include "core/bit/bit.hpp"
#include "core/mesh/mesh.hpp"

namespace bitsim::brep {
namespace {

using core::Vec3;

core::Bit bar_bit() {
  core::Bit bit;
  core::Part bar;
  bar.name = "bar";
  bar.role = core::PartRole::blade;
  bar.blade = 1;
  bar.mesh = core::box_mesh({-1, -1, -0.5}, {100, 1, 5});
  bit.parts.push_back(bar);
  return bit;
}

// One step per translation, numbered from `first`.
std::vector<core::StepSpan> steps_to(const std::vector<Vec3>& translations, std::size_t first) {
  std::vector<core::StepSpan> window;
  for (const Vec3& t : translations) {
    core::StepSpan span;
    span.index = first + window.size();
    core::Pose pose;
    pose.translation = t;
    span.poses = {pose, pose};
    window.push_back(span);
  }
  return window;
}

std::vector<core::ContactRecord> measured(ContactParts& parts, const ExactSolid& rock,
                                          const std::vector<core::StepSpan>& window) {
  std::vector<core::StepInteractions> out(window.size());
  for (core::StepInteractions& step : out) step.parts.resize(1);
  tbb::task_group tasks;
  parts.measure(
      rock, window, "the test's steps", [](int, const core::Box&) { return true; }, out, tasks, [](double) {});
  tasks.wait();
  std::vector<core::ContactRecord> records;
  for (const core::StepInteractions& step : out) records.push_back(step.parts[0].contact);
  return records;
}

TEST(ContactParts, ABarRubbingABlockAtItsEndOverlapsItAsTheBoxesDo) {
  const core::Bit bit = bar_bit();
  ContactParts parts(bit);
  const ExactSolid rock = ExactSolid::from_mesh(core::box_mesh({-30, -3, -10}, {3, 3, 0}), "block");
  // Along the block's edge (the bar's last 4 mm over it), twice over, then pushed s mm further.
  const std::vector<Vec3> across{{0, 0, 0}, {0, 0.2, 0}, {0, 0.4, 0}, {0, 0.6, 0}, {0, 0.8, 0}};
  for (std::size_t window = 0; window < 2; ++window) {
    const std::vector<core::ContactRecord> records = measured(parts, rock, steps_to(across, 5 * window));
    for (std::size_t k = 0; k < records.size(); ++k) {
      SCOPED_TRACE("window " + std::to_string(window) + ", step " + std::to_string(k));
      EXPECT_NEAR(records[k].overlap_volume_mm3, 4, 1e-6);
      // The bar's bottom 4 x 2, its sides 2 x 4 x 0.5, its end 2 x 0.5.
      EXPECT_NEAR(records[k].area_mm2, 13, 1e-6);
      EXPECT_NEAR(records[k].max_penetration_mm, 0.5, 1e-6);
      EXPECT_EQ(records[k].patches, 1);
    }
  }
  const std::vector<double> further{3, 6};
  std::vector<Vec3> pushed;
  for (const double s : further) pushed.emplace_back(-s, 0.8, 0);
  const std::vector<core::ContactRecord> records = measured(parts, rock, steps_to(pushed, 10));
  for (std::size_t k = 0; k < records.size(); ++k) {
    SCOPED_TRACE("pushed " + std::to_string(further[k]) + " mm");
    const double length = 4 + further[k];
    EXPECT_NEAR(records[k].overlap_volume_mm3, length * 2 * 0.5, 1e-6);
    EXPECT_NEAR(records[k].area_mm2, 3 * length + 1, 1e-6);
  }
}

// The bar's flat bottom resting on a crest of rock (a block turned 45 deg about y, its top edge
// 0.3 mm into the bar): the overlap is a wedge whose vertices all lie on the patch's edge, and
// the deepest point of the bar's face is the crest's foot, 0.3 cos 45 deg from the rock's faces.
TEST(ContactParts, AFlatFaceOnACrestOfRockIsAsDeepAsTheCrestsFoot) {
  const core::Bit bit = bar_bit();
  ContactParts parts(bit);
  core::Pose turned;
  turned.rotation = Eigen::AngleAxisd(45 * core::deg, Vec3::UnitY()).toRotationMatrix();
  turned.translation = Vec3(50, 0, -0.2 - 5 * std::sqrt(2.0));  // the crest at z = -0.2, over x = 50
  const ExactSolid rock = ExactSolid::from_mesh(core::transformed(core::box_mesh({-5, -3, -5}, {5, 3, 5}), turned), "crest");
  const std::vector<core::ContactRecord> records = measured(parts, rock, steps_to({Vec3::Zero()}, 0));
  // The wedge: 0.3 mm high, 0.6 mm across at the bar's bottom, 2 mm long.
  EXPECT_NEAR(records[0].overlap_volume_mm3, 0.5 * 0.6 * 0.3 * 2, 1e-6);
  EXPECT_NEAR(records[0].max_penetration_mm, 0.3 * std::cos(45 * core::deg), 1e-6);
}

// A part the rock buries whole, and one that stays clear of it: no boolean tells either.
TEST(ContactParts, APartInsideTheRockOverlapsItWholeAndOneClearOfItNotAtAll) {
  const core::Bit bit = bar_bit();
  ContactParts parts(bit);
  const ExactSolid rock = ExactSolid::from_mesh(core::box_mesh({-50, -50, -50}, {150, 50, 10}), "slab");
  const std::vector<core::ContactRecord> records = measured(parts, rock, steps_to({{0, 0, 0}, {0, 0, 20}}, 0));
  EXPECT_NEAR(records[0].overlap_volume_mm3, 101 * 2 * 5.5, 1e-6);
  EXPECT_EQ(records[1].overlap_volume_mm3, 0);
  EXPECT_EQ(records[1].patches, 0);
}

}  // namespace
}  // namespace bitsim::brep
