// Tests for core/bit/bit_layout.hpp: the blades of a design in rotation order and the cutters
// laid out on them, checked against the layout's rules on the placed records.
#include "core/bit/bit_layout.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "core/bit/bit_templates.hpp"

namespace bitsim::core {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BitLayout, BladesAreEvenlySpacedInRotationOrderWithThePrimariesSpreadOut) {
  BladeDesign d;
  d.count = 6;
  d.primary_count = 3;
  const std::vector<BladeInfo> blades = blade_arrangement(d);
  ASSERT_EQ(blades.size(), 6u);
  EXPECT_EQ(blades.front().number, 1);
  for (std::size_t k = 0; k < blades.size(); ++k) {
    EXPECT_NEAR(blades[k].azimuth_rad, k * pi / 3, 1e-12) << k;
    EXPECT_EQ(blades[k].primary, k % 2 == 0) << k;  // every other blade reaches the centre
  }
  EXPECT_NEAR(smallest_blade_gap(blades), pi / 3, 1e-12);
  d.count = 1;
  d.primary_count = 1;
  EXPECT_NEAR(smallest_blade_gap(blade_arrangement(d)), 2 * pi, 1e-12);
}

TEST(BitLayout, BladesAtGivenAzimuthsAreOrderedByRotation) {
  BladeDesign d;
  d.count = 3;
  d.primary_count = 3;
  d.angular_positions_rad = {0, 250 * deg, 100 * deg};
  const std::vector<BladeInfo> blades = blade_arrangement(d);
  ASSERT_EQ(blades.size(), 3u);
  EXPECT_EQ(blades[0].number, 1);
  EXPECT_EQ(blades[1].number, 3);  // the next larger azimuth passes a point next
  EXPECT_EQ(blades[2].number, 2);
  EXPECT_NEAR(smallest_blade_gap(blades), 100 * deg, 1e-12);
}

TEST(BitLayout, ImpossibleBladeCountsNameTheirKey) {
  BladeDesign d;
  d.count = 0;
  EXPECT_NE(error_of([&] { blade_arrangement(d); }).find("bit.blades"), std::string::npos);
  d.count = 4;
  d.primary_count = 5;
  EXPECT_NE(error_of([&] { blade_arrangement(d); }).find("bit.blades"), std::string::npos);
}

// Every position taken, no clash, secondary blades outside their start, and the outermost
// table reaching the gauge radius exactly: on each template.
TEST(BitLayout, TheAutomaticLayoutCoversTheProfileToTheGauge) {
  for (const char* name : {"pdc-8.5in-6blade", "pdc-8.75in-7blade-deep-cone", "pdc-8.75in-7blade-shallow-cone"}) {
    const BitDesign design = template_design(name);
    const Profile profile(design.profile, design.diameter_mm);
    const std::vector<BladeInfo> blades = blade_arrangement(design.blades);
    const std::vector<PlacedCutter> cutters = lay_out_cutters(design, profile, blades);
    ASSERT_GT(cutters.size(), 10u) << name;
    double outermost = 0;
    for (std::size_t i = 0; i < cutters.size(); ++i) {
      const Cutter& c = cutters[i].record;
      outermost = std::max(outermost, c.reach_max_mm);
      if (i > 0) {
        EXPECT_GE(cutters[i].arc_mm, cutters[i - 1].arc_mm) << name << ": sorted by profile position";
      }
      const auto blade = std::find_if(blades.begin(), blades.end(), [&](const BladeInfo& b) { return b.number == c.blade; });
      ASSERT_NE(blade, blades.end());
      if (!blade->primary) {
        EXPECT_GE(profile.point(cutters[i].arc_mm).x(), design.blades.secondary_start_mm) << name;
      }
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_FALSE(cutters_clash(cutters[j].record, c, cutter_clearance_mm)) << name << ": " << j << " and " << i;
      }
    }
    EXPECT_NEAR(outermost, design.diameter_mm / 2, 1e-9) << name;
    EXPECT_NEAR(profile.point(cutters.front().arc_mm).x(), design.layout.innermost_radius_mm, 1e-9) << name;
  }
}

TEST(BitLayout, ExplicitPositionsAreTakenAsGivenOrRefusedNamingTheEntry) {
  BitDesign design = template_design("pdc-8.5in-6blade");
  design.layout.radial_positions = {{10, 60}, {}, {30}, {}, {80}, {}};
  design.layout.gauge_cutters_per_blade = 0;
  const Profile profile(design.profile, design.diameter_mm);
  const std::vector<BladeInfo> blades = blade_arrangement(design.blades);
  const std::vector<PlacedCutter> cutters = lay_out_cutters(design, profile, blades);
  ASSERT_EQ(cutters.size(), 4u);
  const double radii[] = {10, 30, 60, 80};
  const int on_blade[] = {1, 3, 1, 5};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(profile.point(cutters[i].arc_mm).x(), radii[i], 1e-9);
    EXPECT_EQ(cutters[i].record.blade, on_blade[i]);
  }
  design.layout.radial_positions = {{10, 11}, {}, {}, {}, {}, {}};  // closer than a cutter
  EXPECT_NE(error_of([&] { lay_out_cutters(design, profile, blades); }).find("bit.layout.radial_positions"),
            std::string::npos);
  design.layout.radial_positions = {{10}};
  EXPECT_NE(error_of([&] { lay_out_cutters(design, profile, blades); }).find("lists 1 blades, the bit has 6"),
            std::string::npos);
}

TEST(BitLayout, TheOutermostArcIsWhereTheTableReachesTheGauge) {
  const BitDesign design = template_design("pdc-8.5in-6blade");
  const Profile profile(design.profile, design.diameter_mm);
  const CutterMeshes local = local_cutter_meshes(design.cutter);
  const double arc = outermost_cutter_arc(profile, design.cutter, 50);
  const auto reach = [&](double s) { return place_cutter(profile, design.cutter, local, 1, 0, s).record.reach_max_mm; };
  EXPECT_NEAR(reach(arc), design.diameter_mm / 2, 1e-9);
  EXPECT_LT(reach(arc - 0.5), design.diameter_mm / 2);
}

}  // namespace
}  // namespace bitsim::core
