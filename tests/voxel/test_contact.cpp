// Contact measures of the voxel engine against closed forms: a square punch pressed into flat
// rock (inside the band and deeper than it), two punches in one part, a punch held clear.
#include "voxel/contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <openvdb/tools/Composite.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/Prune.h>

#include "../core/mesh_shapes.hpp"
#include "core/mesh/mesh.hpp"
#include "voxel/part_surface.hpp"
#include "voxel/rock_sampler.hpp"
#include "voxel_test_support.hpp"

namespace bitsim::voxel {
namespace {

constexpr double h = 0.25;
constexpr double side = 10;  // punch face, mm

VoxelFrame frame() { return test_frame(h); }

// Rock filling z < 0 over a block much wider than the punch.
Grid::Ptr flat_rock() {
  const auto transform = openvdb::math::Transform::createLinearTransform(h);
  return openvdb::tools::createLevelSetBox<Grid>(openvdb::BBoxd({-30, -30, -20}, {30, 30, 0}), *transform, 3.0);
}

PartSurface punch(double bottom_z, double offset_x = 0) {
  return make_part_surface(test::box_mesh({offset_x - side / 2, -side / 2, bottom_z}, {offset_x + side / 2, side / 2, bottom_z + 8}),
                           1.5 * h, 8 * h / 3, 3);
}

const Grid& rock() {
  static const Grid::Ptr grid = flat_rock();
  return *grid;
}

const AirClearance& air() {
  static const AirClearance bound(rock(), frame());
  return bound;
}

const LeafMap& leaves() {
  static const LeafMap map(rock());
  return map;
}

ContactRock indexed_rock() { return {rock(), air(), leaves()}; }

ContactMeasure measure(const PartSurface& part) {
  ClearanceMemory memory;
  return measure_contact(indexed_rock(), part, core::Pose{}, frame(), memory);
}

TEST(VoxelContact, PunchWithinTheBand) {
  const double depth = 0.5;
  const ContactMeasure m = measure(punch(-depth));
  const core::ContactRecord& c = m.record;
  // Overlap: the punched prism; the sides inside the rock add area but no volume.
  EXPECT_NEAR(c.overlap_volume_mm3, side * side * depth, 0.01 * side * side * depth);
  EXPECT_NEAR(c.max_penetration_mm, depth, 0.05 * h);
  // Area: the face (100 mm^2) and the strips of the sides inside the rock (4 x 10 x 0.5).
  EXPECT_GT(c.area_mm2, side * side);
  EXPECT_LT(c.area_mm2, side * side + 4 * side * depth * 1.5);
  EXPECT_EQ(c.patches, 1);
  EXPECT_GT(-c.normal.z(), 0.999);  // outward normal of the part over the patch: down, into the rock
  EXPECT_NEAR(c.centroid.x(), 0, 0.05 * h);  // the samples lie in rows: nearly, not exactly, symmetric
  EXPECT_FALSE(m.deeper_than_band);
}

TEST(VoxelContact, TheAirClearanceBoundAndTheLeafMapChangeNothing) {
  // A tall punch reaches far out of the band, where the bound clears its blocks and the map
  // answers for the tree: the answer is the one measured with neither, to the last bit.
  const PartSurface tall = make_part_surface(test::box_mesh({-side / 2, -side / 2, -0.5}, {side / 2, side / 2, 40}),
                                             1.5 * h, 8 * h / 3, 3);
  const ContactMeasure with = measure(tall);
  ClearanceMemory memory;
  const AirClearance no_bound;
  const LeafMap no_map;
  const ContactMeasure without = measure_contact({rock(), no_bound, no_map}, tall, core::Pose{}, frame(), memory);
  EXPECT_GT(with.record.area_mm2, side * side);
  EXPECT_EQ(with.record.area_mm2, without.record.area_mm2);
  EXPECT_EQ(with.record.overlap_volume_mm3, without.record.overlap_volume_mm3);
  EXPECT_EQ(with.record.max_penetration_mm, without.record.max_penetration_mm);
  EXPECT_EQ(with.samples_evaluated, without.samples_evaluated);
}

// The flat rock with a wall rising from it at x > 20: the rock's box reaches above its floor,
// which is no longer on the outermost cells of the box, where the rock could be cut off.
const Grid& walled_rock() {
  static const Grid::Ptr grid = [] {
    Grid::Ptr floor = flat_rock();
    const auto transform = openvdb::math::Transform::createLinearTransform(h);
    openvdb::tools::csgUnion(*floor, *openvdb::tools::createLevelSetBox<Grid>(
                                         openvdb::BBoxd({20, -30, -20}, {30, 30, 20}), *transform, 3.0));
    return floor;
  }();
  return *grid;
}

// What a measure answers, whatever helps it: all of it but its work counts.
void expect_same_answer(const ContactMeasure& a, const ContactMeasure& b, const std::string& where) {
  EXPECT_EQ(a.record.area_mm2, b.record.area_mm2) << where;
  EXPECT_EQ(a.record.overlap_volume_mm3, b.record.overlap_volume_mm3) << where;
  EXPECT_EQ(a.record.max_penetration_mm, b.record.max_penetration_mm) << where;
  EXPECT_EQ(a.deeper_than_band, b.deeper_than_band) << where;
  EXPECT_EQ(a.contact_possible, b.contact_possible) << where;
  EXPECT_EQ(a.gap_mm, b.gap_mm) << where;
  EXPECT_EQ(a.near_box.min, b.near_box.min) << where;
  EXPECT_EQ(a.near_box.max, b.near_box.max) << where;
}

TEST(VoxelContact, APartJustBeyondTheBandIsClearedByTheBandsVoxels) {
  // A plate hovering 1.2 mm over the rock's floor (the band reaches 0.75 mm), level and tilted:
  // its blocks reach cells that hold leaves of the band, so a look for leaves (the measure
  // without a map) cannot clear them, while the band's voxels, none of them within a voxel of
  // the plate, clear most without a sub-block being read. The answer is the one measured
  // without the map, to the last bit, there and lower (in the band, in the rock), at any turn.
  // Over the flat rock alone, whose floor is its box's top, the map changes nothing.
  const PartSurface plate = make_part_surface(test::box_mesh({-side / 2, -side / 2, 0}, {side / 2, side / 2, 1}),
                                              1.5 * h, 8 * h / 3, 3);
  const AirClearance no_bound;
  const LeafMap no_map, walled_map(walled_rock());
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  std::vector<core::Mat3> turns = {core::Mat3::Identity(),
                                   Eigen::AngleAxisd(20 * core::deg, core::Vec3(1, 1, 0).normalized()).toRotationMatrix()};
  for (int n = 0; n < 6; ++n)
    turns.push_back(Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random))
                        .normalized()
                        .toRotationMatrix());
  for (std::size_t t = 0; t < turns.size(); ++t) {
    double lowest = 1e300;
    for (const SurfaceSample& s : plate.samples) lowest = std::min(lowest, (turns[t] * s.point).z());
    for (const double height : {1.2, 0.4, -0.3}) {
      const core::Pose pose = core::Pose::from(turns[t], core::Vec3(0, 0, height - lowest));
      ClearanceMemory memory, no_memory;
      const ContactMeasure with = measure_contact({walled_rock(), no_bound, walled_map}, plate, pose, frame(), memory);
      const ContactMeasure without = measure_contact({walled_rock(), no_bound, no_map}, plate, pose, frame(), no_memory);
      expect_same_answer(with, without, "turn " + std::to_string(t) + ", " + std::to_string(height) + " mm");
      if (height > 1 && t < 2) {
        EXPECT_EQ(with.record.area_mm2, 0.0) << t;
        EXPECT_FALSE(with.contact_possible) << t;
        EXPECT_GT(without.sub_blocks_tested, 0u) << t;
        EXPECT_LT(with.sub_blocks_tested, without.sub_blocks_tested / 2) << t;
        ClearanceMemory flat_memory;
        const ContactMeasure flat = measure_contact({rock(), no_bound, leaves()}, plate, pose, frame(), flat_memory);
        EXPECT_EQ(flat.sub_blocks_tested, without.sub_blocks_tested) << t;
      }
    }
  }
}

TEST(VoxelContact, WhereTheRockIsCutOffAnyLeafKeepsABlock) {
  // The flat rock cut off at x = 10.5 mm: rock meets air there without a band, its voxels
  // beyond the band's reach below the top inactive. A slab lying beside the cut, 3 mm down:
  // the block by the cut reads air at its centre and has no active voxel about it, yet its
  // sub-blocks by the cut read the rock. The measure keeps it, as without the map.
  Grid::Ptr cut = flat_rock();
  cut->tree().fill(openvdb::CoordBBox(Coord(43, -200, -200), Coord(200, 200, 200)), frame().background, false);
  openvdb::tools::prune(cut->tree());  // as the engine's rock is built: nothing beyond the cut
  const LeafMap map(*cut);
  const AirClearance no_bound;
  const LeafMap no_map;
  const PartSurface slab = make_part_surface(test::box_mesh({10.55, -side / 2, -3.5}, {14, side / 2, -2.5}),
                                             1.5 * h, 8 * h / 3, 3);
  ClearanceMemory memory, no_memory;
  const ContactMeasure with = measure_contact({*cut, no_bound, map}, slab, core::Pose{}, frame(), memory);
  const ContactMeasure without = measure_contact({*cut, no_bound, no_map}, slab, core::Pose{}, frame(), no_memory);
  EXPECT_GT(without.record.area_mm2, 0.0);
  expect_same_answer(with, without, "by the cut");
}

TEST(VoxelContact, RememberedClearanceDoesNotHideAContactOnceThePartHasMoved) {
  // Held 20 mm clear, the part's blocks are remembered as clear; pressed 0.5 mm into the rock
  // with the same memory, it measures what a fresh measure does.
  const double depth = 0.5;
  const PartSurface p = punch(-depth);
  ClearanceMemory memory;
  const core::Pose lifted = core::Pose::from(core::Mat3::Identity(), core::Vec3(0, 0, 20 + depth));
  EXPECT_EQ(measure_contact(indexed_rock(), p, lifted, frame(), memory).record.area_mm2, 0.0);
  EXPECT_GT(*std::max_element(memory.clearance_mm.begin(), memory.clearance_mm.end()), 10.0f);
  const ContactMeasure pressed = measure_contact(indexed_rock(), p, core::Pose{}, frame(), memory);
  const ContactMeasure fresh = measure(p);
  EXPECT_NEAR(pressed.record.overlap_volume_mm3, side * side * depth, 0.01 * side * side * depth);
  EXPECT_EQ(pressed.record.overlap_volume_mm3, fresh.record.overlap_volume_mm3);
  EXPECT_EQ(pressed.record.area_mm2, fresh.record.area_mm2);
}

TEST(VoxelContact, PunchDeeperThanTheBand) {
  const double depth = 2.0;  // band: 0.75 mm
  const ContactMeasure m = measure(punch(-depth));
  EXPECT_TRUE(m.deeper_than_band);
  EXPECT_NEAR(m.record.max_penetration_mm, depth, 0.05 * h);
  EXPECT_NEAR(m.record.overlap_volume_mm3, side * side * depth, 0.01 * side * side * depth);
}

// One part of two surfaces: the second's triangles, samples, sub-blocks and blocks appended.
PartSurface joined(PartSurface first, const PartSurface& second) {
  const auto triangles = static_cast<std::uint32_t>(first.triangles.size());
  const auto samples = static_cast<std::uint32_t>(first.samples.size());
  const auto subs = static_cast<std::uint32_t>(first.sub_blocks.size());
  first.triangles.insert(first.triangles.end(), second.triangles.begin(), second.triangles.end());
  for (SurfaceSample sample : second.samples) {
    sample.facet += triangles;
    first.samples.push_back(sample);
  }
  for (SampleBlock sub : second.sub_blocks) {
    sub.begin += samples;
    sub.end += samples;
    first.sub_blocks.push_back(sub);
  }
  for (SampleBlock block : second.blocks) {
    block.begin += subs;
    block.end += subs;
    first.blocks.push_back(block);
  }
  return first;
}

TEST(VoxelContact, TwoPunchesInOnePartAreTwoPatches) {
  const ContactMeasure m = measure(joined(punch(-0.3, -8), punch(-0.3, 8)));
  EXPECT_EQ(m.record.patches, 2);
  EXPECT_NEAR(m.record.overlap_volume_mm3, 2 * side * side * 0.3, 0.02 * side * side * 0.3);
}

TEST(VoxelContact, PunchHeldClearOfPlaneRockIsNoContactAndNoNearMiss) {
  // Within the band, but over rock that is plane on the scale of the voxels, where the
  // interpolation reads the distance exactly: 1.2 voxels clear and a fifth of a voxel clear alike.
  for (const double gap : {0.3, 0.2 * h}) {
    const ContactMeasure m = measure(punch(gap));
    EXPECT_EQ(m.record.area_mm2, 0) << gap;
    EXPECT_EQ(m.record.overlap_volume_mm3, 0) << gap;
    EXPECT_NEAR(m.gap_mm, gap, 0.05 * h) << gap;
    EXPECT_FALSE(m.contact_possible) << gap;
  }
}

TEST(VoxelContact, PunchTooNearToTellIsANearMiss) {
  // A fiftieth of a voxel into the rock (below what the voxels measure as contact), and a fifth
  // of a voxel above the rock's sharp edge (x = 30), which the interpolation rounds off: neither
  // is a contact, and neither can be ruled one out.
  for (const auto& [bottom, offset_x] : {std::pair{-0.02 * h, 0.0}, std::pair{0.2 * h, 30.0}}) {
    const ContactMeasure m = measure(punch(bottom, offset_x));
    EXPECT_EQ(m.record.area_mm2, 0) << bottom;
    EXPECT_TRUE(m.contact_possible) << bottom;
    EXPECT_LE(m.gap_mm, std::max(0.0, bottom) + 0.05 * h) << bottom;
  }
}

TEST(VoxelContact, ANearMissDoesNotDependOnTheOrderOfThePartsBlocks) {
  // The near groups are read as the block tests find them or at the end (contact.cpp): either
  // way the near miss, its value and its box are the part's, not those of the order its blocks
  // come in. Over plane rock (clear: every near group read as found); and a part of a punch a
  // fifth of a voxel above the rock's sharp edge (x = 30: a sample in doubt) and a thin plate
  // 0.7 mm above plane rock, all of whose samples lie in near groups, read as found where its
  // blocks come first: read so, they must count for nothing (the near miss's box has their
  // groups' centres, not their samples).
  const PartSurface clear = punch(0.2 * h);
  const PartSurface plate = make_part_surface(test::box_mesh({-side / 2, -side / 2, 0.7}, {side / 2, side / 2, 0.75}),
                                              1.5 * h, 8 * h / 3, 3);
  const PartSurface doubted = joined(plate, punch(0.2 * h, 30));
  for (const PartSurface* part : {&clear, &doubted}) {
    PartSurface reversed = *part;
    std::reverse(reversed.blocks.begin(), reversed.blocks.end());
    const ContactMeasure m = measure(*part), r = measure(reversed);
    EXPECT_EQ(m.record.area_mm2, 0);
    EXPECT_EQ(m.contact_possible, part == &doubted);
    EXPECT_EQ(r.contact_possible, m.contact_possible);
    EXPECT_EQ(r.gap_mm, m.gap_mm);
    EXPECT_EQ(r.near_box.min, m.near_box.min);
    EXPECT_EQ(r.near_box.max, m.near_box.max);
  }
}

TEST(VoxelContact, PadSideFacesNearTheRockOnlyAsFarAsTheirEdge) {
  // A punch tilted 30 deg about y, its lowest edge a tenth of a voxel above plane rock: its
  // bottom face nears the rock along itself at sin 30 deg per mm and its side face at cos 30
  // deg, each only up to that edge. Read so, it is clear; read as nearing the rock over a whole
  // sample spacing, the side face would not be.
  const PartSurface tilted = make_part_surface(test::box_mesh({0, -side / 2, 0}, {side, side / 2, 4}), 1.5 * h, 8 * h / 3, 3);
  const double lowest = 0.1 * h;
  const core::Mat3 turn = Eigen::AngleAxisd(-30 * core::deg, core::Vec3::UnitY()).toRotationMatrix();
  ClearanceMemory memory;
  const ContactMeasure m =
      measure_contact(indexed_rock(), tilted, core::Pose::from(turn, core::Vec3(-2, 0, lowest)), frame(), memory);
  EXPECT_EQ(m.record.area_mm2, 0);
  EXPECT_GT(m.gap_mm, lowest - 0.05 * h);  // at the samples, a little above the edge
  EXPECT_LT(m.gap_mm, lowest + 0.5 * h);
  EXPECT_FALSE(m.contact_possible);
}

TEST(VoxelContact, RockSamplerGradientIsTheInterpolationsOwn) {
  // Against central differences of the interpolation itself, inside cells (off their faces).
  const Grid::Ptr rock = flat_rock();
  RockSampler sampler(*rock, frame());
  const double step = 1e-5;
  for (double x = 29.51; x < 30.9; x += 0.0931) {
    const core::Vec3 p(x, 0.37 * x - 0.2, 0.21 * x - 6.1);
    core::Vec3 gradient;
    const double value = sampler(p, gradient);
    EXPECT_DOUBLE_EQ(value, sampler(p));
    for (int axis = 0; axis < 3; ++axis) {
      const core::Vec3 e = core::Vec3::Unit(axis) * step;
      EXPECT_NEAR(gradient[axis], (sampler(p + e) - sampler(p - e)) / (2 * step), 1e-4) << p.transpose();
    }
  }
}

TEST(VoxelContact, SurfaceSamplesCarryTheMeshArea) {
  const core::TriangleMesh box = test::box_mesh({0, 0, 0}, {10, 3, 0.4});  // slivers on its long faces
  const PartSurface surface = make_part_surface(box, 0.375, 1.0, 2);
  double area = 0;
  for (const SurfaceSample& s : surface.samples) area += s.area_mm2;
  EXPECT_NEAR(area, core::surface_area(box), 1e-9 * area);
  // About one sample per spacing squared, not thousands of needles.
  EXPECT_LT(surface.samples.size(), 2.0 * area / (0.375 * 0.375));
  // Every sample in exactly one sub-block, every sub-block in one block, each inside its bounds.
  std::uint32_t next_sample = 0, next_sub = 0;
  for (const SampleBlock& block : surface.blocks) {
    ASSERT_EQ(block.begin, next_sub);
    for (std::uint32_t b = block.begin; b < block.end; ++b) {
      const SampleBlock& sub = surface.sub_blocks[b];
      ASSERT_EQ(sub.begin, next_sample);
      for (std::uint32_t i = sub.begin; i < sub.end; ++i) {
        EXPECT_LE((surface.samples[i].point - sub.centre).norm(), sub.radius_mm + 1e-12);
        EXPECT_LE((surface.samples[i].point - block.centre).norm(), block.radius_mm + 1e-12);
      }
      next_sample = sub.end;
    }
    next_sub = block.end;
  }
  EXPECT_EQ(next_sample, surface.samples.size());
  EXPECT_EQ(next_sub, surface.sub_blocks.size());
}

TEST(VoxelContact, RockSamplerMatchesTheTreeInterpolation) {
  const Grid::Ptr rock = flat_rock();
  RockSampler sampler(*rock, frame());
  auto acc = rock->getConstAccessor();
  int n = 0;
  for (double x = -1.3; x < 1.3; x += 0.0731)
    for (double z = -1.1; z < 1.1; z += 0.0577, ++n) {
      const core::Vec3 p(x, 0.37 * x - 0.2, z);
      const double expected =
          openvdb::tools::BoxSampler::sample(acc, openvdb::Vec3R(p.x() / h, p.y() / h, p.z() / h));
      ASSERT_NEAR(sampler(p), expected, 1e-6) << "at " << p.transpose();
    }
  EXPECT_GT(n, 1000);
}

// Rock that is a wedge, the intersection of two half-spaces n . x < d (unit n), its voxels
// holding what carving leaves them: the larger of the two planes' signed distances, exact in the
// rock and short of the distance in air beside the edge.
struct Wedge {
  core::Vec3 n1, n2;
  double d1, d2;
  double carved(const core::Vec3& x) const { return std::max(n1.dot(x) - d1, n2.dot(x) - d2); }
  // The exact distance from x (in air) to the wedge: to a face where x projects onto it, else to
  // the edge.
  double distance(const core::Vec3& x) const {
    const core::Vec3 onto1 = x - (n1.dot(x) - d1) * n1, onto2 = x - (n2.dot(x) - d2) * n2;
    double best = std::numeric_limits<double>::infinity();
    if (n2.dot(onto1) <= d2 + 1e-12) best = std::min(best, std::abs(n1.dot(x) - d1));
    if (n1.dot(onto2) <= d1 + 1e-12) best = std::min(best, std::abs(n2.dot(x) - d2));
    // The edge: the line where both planes hold.
    const core::Vec3 axis = n1.cross(n2).normalized();
    const double c = n1.dot(n2);
    const core::Vec3 on_edge = ((d1 - c * d2) * n1 + (d2 - c * d1) * n2) / (1 - c * c);
    const core::Vec3 off = x - on_edge;
    return std::min(best, (off - off.dot(axis) * axis).norm());
  }
  Grid::Ptr grid(int half_width) const {
    Grid::Ptr g = Grid::create(static_cast<float>(3 * h));
    auto acc = g->getAccessor();
    for (int i = -half_width; i <= half_width; ++i)
      for (int j = -half_width; j <= half_width; ++j)
        for (int k = -half_width; k <= half_width; ++k) {
          const double value = std::clamp(carved(core::Vec3(i, j, k) * h), -3 * h, 3 * h);
          acc.setValue(Coord(i, j, k), static_cast<float>(value));
        }
    return g;
  }
};

TEST(VoxelContact, TheProvenDistanceNeverExceedsTheDistanceToASharpEdge) {
  // Random wedges, interior angles 20 - 175 deg, any orientation, the edge anywhere near the
  // origin: at points in air within two voxels of the edge, where the interpolation reads over,
  // the proven distance stays at or below the true one.
  std::mt19937 random(20261224);
  std::uniform_real_distribution<double> unit(-1, 1), angle(20, 175);
  const auto direction = [&] {
    core::Vec3 v;
    do v = core::Vec3(unit(random), unit(random), unit(random));
    while (v.norm() < 0.1 || v.norm() > 1);
    return core::Vec3(v.normalized());
  };
  int over_read = 0, tested = 0;
  for (int w = 0; w < 200; ++w) {
    const core::Vec3 n1 = direction();
    core::Vec3 across = direction();
    across = (across - across.dot(n1) * n1).normalized();
    // Normals (180 deg - interior angle) apart.
    const double turn = (180 - angle(random)) * core::deg;
    const core::Vec3 n2 = std::cos(turn) * n1 + std::sin(turn) * across;
    const core::Vec3 apex = 0.5 * h * core::Vec3(unit(random), unit(random), unit(random));
    const Wedge wedge{n1, n2, n1.dot(apex), n2.dot(apex)};
    const Grid::Ptr rock = wedge.grid(10);
    RockSampler sampler(*rock, frame());
    for (int p = 0; p < 50; ++p) {
      const core::Vec3 x = apex + 2 * h * core::Vec3(unit(random), unit(random), unit(random));
      const double truth = wedge.distance(x);
      if (wedge.carved(x) <= 0 || truth > 2 * h) continue;  // in the rock, or far from the edge
      ++tested;
      const RockSampler::Block voxels = sampler.block(x);
      const double proven = voxels.proven_distance();
      EXPECT_LE(proven, truth + 1e-6) << "wedge " << w << " at " << x.transpose();
      // The test the near-miss reading uses, without square roots, says the same.
      for (const double margin : {proven - 1e-3, proven + 1e-3, 0.5 * proven, 0.0})
        EXPECT_EQ(voxels.proves_more_than(margin), proven > margin) << margin;
      over_read += sampler(x) > truth + 0.05 * h;
    }
  }
  EXPECT_GT(tested, 3000);
  EXPECT_GT(over_read, 50);  // the interpolation alone does read over there
}

TEST(VoxelContact, TheProvenDistanceNearPlaneRockIsWithinHalfAVoxelOfIt) {
  // Above plane rock the interpolation is exact; what the voxels prove is less by the distance
  // to the voxel of the 4 x 4 x 4 about the point that lines up best with the normal.
  RockSampler sampler(rock(), frame());
  for (double x = -1.3; x < 1.3; x += 0.0731)
    for (double z = 0.01; z < 0.5; z += 0.0577) {
      const core::Vec3 p(x, 0.37 * x - 0.2, z);
      EXPECT_LE(sampler.block(p).proven_distance(), z + 1e-6);
      EXPECT_GE(sampler.block(p).proven_distance(), z - 0.5 * h);
    }
}

TEST(VoxelContact, EveryPointOfATriangleLiesInTheNearestRegionOfItsNearestSample) {
  // A regular triangle, a long sliver, a needle and a symmetric one: what the near-miss test
  // takes a sample to stand for covers every point of its triangle that no other sample there is
  // nearer.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  const std::vector<std::array<core::Vec3, 3>> triangles = {
      {core::Vec3(0, 0, 0), core::Vec3(3, 0, 0), core::Vec3(1.2, 2.5, 0.3)},
      {core::Vec3(0, 0, 0), core::Vec3(10, 0, 0), core::Vec3(9.7, 0.4, 0)},
      {core::Vec3(0, 0, 0), core::Vec3(0.2, 8, 1), core::Vec3(0.1, 0, 0.05)},
      // Symmetric: corners on the bisectors of samples.
      {core::Vec3(0, 0, 0), core::Vec3(1.5, 0, 0), core::Vec3(0.75, 0.75, 0)}};
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& [a, b, c] = triangles[t];
    core::TriangleMesh mesh;
    mesh.vertices = {a, b, c};
    mesh.triangles = {{0, 1, 2}};
    const PartSurface surface = make_part_surface(mesh, 0.375, 1.0, 2);
    ASSERT_GT(surface.samples.size(), 3u);
    const core::Vec3 normal = (b - a).cross(c - a).normalized();
    for (int p = 0; p < 2000; ++p) {
      double u = unit(random), v = unit(random);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const core::Vec3 y = a + u * (b - a) + v * (c - a);
      const SurfaceSample* nearest = &surface.samples[0];
      for (const SurfaceSample& s : surface.samples)
        if ((s.point - y).squaredNorm() < (nearest->point - y).squaredNorm()) nearest = &s;
      Outline corners;
      const int count = nearest_region(surface, *nearest, corners);
      ASSERT_GE(count, 3);
      // Inside the convex polygon: on the inner side of each of its edges.
      double orientation = 0;
      for (int k = 0; k < count; ++k)
        orientation += (corners[k] - nearest->point).cross(corners[(k + 1) % count] - nearest->point).dot(normal);
      for (int k = 0; k < count; ++k) {
        const double side = (corners[(k + 1) % count] - corners[k]).cross(y - corners[k]).dot(normal);
        EXPECT_GE(side * (orientation > 0 ? 1 : -1), -1e-9) << "triangle " << t << " at " << y.transpose();
      }
    }
  }
}

TEST(VoxelContact, PatchesAreTheConnectedComponentsOfTheContactCells) {
  // Diagonal neighbours join; a repeated cell counts once; a gap of one cell separates.
  EXPECT_EQ(count_patches({}), 0);
  EXPECT_EQ(count_patches({Coord(0, 0, 0), Coord(1, 1, 1), Coord(1, 1, 1), Coord(2, 2, 0)}), 1);
  EXPECT_EQ(count_patches({Coord(0, 0, 0), Coord(2, 0, 0)}), 2);
  // Far apart (the sorted-cell path, not the dense index of the box): still two, and a line of
  // cells between them makes one.
  std::vector<Coord> far = {Coord(-5000, 0, 0), Coord(-4999, 1, 0), Coord(5000, 0, 1)};
  EXPECT_EQ(count_patches(far), 2);
  for (int x = -4998; x < 5000; ++x) far.emplace_back(x, 0, 0);
  EXPECT_EQ(count_patches(far), 1);
}

}  // namespace
}  // namespace bitsim::voxel
