// Tests for core/bit/cutter_edits.hpp (bit.cutters): an edited cutter is placed as the layout
// places one, with the values it is given, read back from its placement by the definitions of
// cutter_orientation.hpp; it keeps its id, row and part names; an edit that cannot be built is
// refused naming the edit and the cutters.
#include "core/bit/cutter_edits.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "core/bit/bit_generator.hpp"
#include "core/bit/bit_templates.hpp"
#include "core/bit/cutter_orientation.hpp"

namespace bitsim::core {
namespace {

BitDesign edited(std::vector<CutterEdit> edits) {
  BitDesign d = template_design("pdc-8.5in-6blade");
  for (std::size_t i = 0; i < edits.size(); ++i) edits[i].key = "bit.cutters." + std::to_string(i);
  d.cutter_edits = std::move(edits);
  return d;
}

CutterEdit by_id(int id) {
  CutterEdit e;
  e.id = id;
  return e;
}

std::string refusal(const BitDesign& d) {
  try {
    generate_bit(d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const Bit& plain() {
  static const Bit bit = generate_bit(template_design("pdc-8.5in-6blade"));
  return bit;
}

TEST(CutterEdits, ACutterGivenTheValuesItHasIsUnchanged) {
  const Cutter& c = plain().cutters[11];
  CutterEdit e = by_id(c.id);
  e.radius_mm = c.radius_mm;
  e.exposure_mm = c.design.exposure_mm;
  e.back_rake_rad = c.design.back_rake_rad;
  e.diameter_mm = c.design.diameter_mm;
  const Bit bit = generate_bit(edited({e}));
  const Cutter& a = bit.cutters[11];
  EXPECT_LT((a.face_centre - c.face_centre).norm(), 1e-8);
  EXPECT_LT((a.axis - c.axis).norm(), 1e-9);
  EXPECT_EQ(a.id, c.id);
  EXPECT_EQ(a.row, c.row);
}

TEST(CutterEdits, TheEditedValuesAreWhatThePlacementReadsBack) {
  CutterEdit e = by_id(12);
  e.back_rake_rad = 30 * deg;
  e.side_rake_rad = 10 * deg;
  e.profile_angle_rad = 5 * deg;
  e.diameter_mm = 13;
  e.chamfer_size_mm = 0.3;
  e.exposure_mm = 2.5;
  const Bit bit = generate_bit(edited({e}));
  const Cutter& c = bit.cutters[11];
  const CutterOrientation o = orientation_on(c.face_centre, c.axis, c.profile_angle_rad);
  EXPECT_NEAR(c.profile_angle_rad, 5 * deg, 1e-12);
  EXPECT_NEAR(o.back_rake_rad, 30 * deg, 1e-9);
  EXPECT_NEAR(o.side_rake_rad, 10 * deg, 1e-9);
  EXPECT_DOUBLE_EQ(c.design.diameter_mm, 13);
  EXPECT_DOUBLE_EQ(c.design.chamfer_size_mm, 0.3);
  EXPECT_DOUBLE_EQ(c.design.exposure_mm, 2.5);
  // The exposure read off the blade the generator built, to its sampling.
  const Part& table = bit.parts[bit.cutter_part(11)];
  for (const Part& blade : bit.parts)
    if (blade.role == PartRole::blade && blade.blade == c.blade) {
      const auto read = exposure_above_blade(table.mesh, c.face_centre,
                                             profile_normal_at(c.face_centre, c.profile_angle_rad), blade.mesh);
      ASSERT_TRUE(read);
      EXPECT_NEAR(*read, 2.5, 0.05);
    }
  // The others stay where they were.
  for (std::size_t i = 0; i < bit.cutters.size(); ++i) {
    if (i == 11) continue;
    EXPECT_LT((bit.cutters[i].face_centre - plain().cutters[i].face_centre).norm(), 1e-12) << i;
  }
}

TEST(CutterEdits, LessExposureSinksTheCutterAlongItsNormal) {
  const Cutter& c = plain().cutters[20];
  CutterEdit e = by_id(c.id);
  e.exposure_mm = c.design.exposure_mm - 1.5;
  const Bit bit = generate_bit(edited({e}));
  const Cutter& a = bit.cutters[20];
  const Vec3 normal = profile_normal_at(c.face_centre, c.profile_angle_rad);
  EXPECT_LT((a.face_centre - (c.face_centre - 1.5 * normal)).norm(), 1e-9);
  EXPECT_LT((a.axis - c.axis).norm(), 1e-12);
}

TEST(CutterEdits, ARadiusOrHeightMovesTheFaceCentreThereKeepingItsIdAndNames) {
  CutterEdit e = by_id(12);
  e.radius_mm = 50;
  const Bit bit = generate_bit(edited({e}));
  EXPECT_NEAR(bit.cutters[11].radius_mm, 50, 1e-6);
  EXPECT_EQ(bit.cutters[11].id, 12);
  for (std::size_t p = 0; p < bit.parts.size(); ++p) EXPECT_EQ(bit.parts[p].name, plain().parts[p].name);
  // Up the gauge, where the radius no longer changes.
  const Cutter& gauge = plain().cutters.back();
  CutterEdit h;
  h.blade = gauge.blade;
  h.row = gauge.row;
  h.height_mm = gauge.height_mm + 1;
  const Bit raised = generate_bit(edited({h}));
  const Cutter& higher = raised.cutters.back();
  EXPECT_NEAR(higher.height_mm, gauge.height_mm + 1, 1e-6);
  EXPECT_NEAR(higher.radius_mm, gauge.radius_mm, 1e-9);
}

// Edits of one cutter apply in turn: a later one starts from what the earlier left, and a cutter
// turned to a profile angle keeps it where a later edit moves it.
TEST(CutterEdits, TwoEditsOfOneCutterCompose) {
  CutterEdit turn = by_id(12);
  turn.profile_angle_rad = 5 * deg;
  turn.exposure_mm = 3;
  CutterEdit move = by_id(12);
  move.radius_mm = 50;
  const Bit twice = generate_bit(edited({turn, move}));
  const Cutter& c = twice.cutters[11];
  EXPECT_NEAR(c.radius_mm, 50, 1e-6);
  EXPECT_DOUBLE_EQ(c.profile_angle_rad, 5 * deg);
  EXPECT_DOUBLE_EQ(c.design.exposure_mm, 3);
  // In one edit the same.
  CutterEdit both = turn;
  both.radius_mm = 50;
  const Bit in_one = generate_bit(edited({both}));
  const Cutter& once = in_one.cutters[11];
  EXPECT_LT((once.face_centre - c.face_centre).norm(), 1e-9);
}

TEST(CutterEdits, AnEditThatCannotBeBuiltIsRefusedNamingTheCutters) {
  EXPECT_EQ(refusal(edited({by_id(99)})), "bit.cutters.0.id = 99: the bit has cutters 1 to 38");
  CutterEdit both = by_id(1);
  both.blade = 1;
  both.row = 1;
  EXPECT_EQ(refusal(edited({both})), "bit.cutters.0: choose the cutter by id, or by blade and row, not both");
  CutterEdit none;
  none.blade = 9;
  none.row = 1;
  EXPECT_EQ(refusal(edited({none})), "bit.cutters.0.blade = 9: the bit has blades 1 to 6");
  none.blade = 2;
  none.row = 9;
  EXPECT_EQ(refusal(edited({none})), "bit.cutters.0.row = 9: blade 2 has rows 1 to 5");
  // Moved onto its neighbour on the same blade.
  const Cutter& c = plain().cutters[11];
  const Cutter* next = nullptr;
  for (const Cutter& o : plain().cutters)
    if (o.blade == c.blade && o.row == c.row + 1) next = &o;
  ASSERT_NE(next, nullptr);
  CutterEdit onto = by_id(c.id);
  onto.radius_mm = next->radius_mm;
  EXPECT_NE(refusal(edited({onto})).find("bit.cutters.0 (cutter 12, blade " + std::to_string(c.blade) + " row " +
                                         std::to_string(c.row) + "): clashes with cutter " + std::to_string(next->id)),
            std::string::npos)
      << refusal(edited({onto}));
  CutterEdit out = by_id(1);
  out.exposure_mm = 16;
  EXPECT_NE(refusal(edited({out})).find("leaves the table out of its blade"), std::string::npos);
  // More exposure on the outermost cutter takes its table over gauge.
  CutterEdit over = by_id(plain().cutters.back().id);
  over.exposure_mm = 5;
  EXPECT_NE(refusal(edited({over})).find("beyond the gauge radius 107.95 mm: the bit would drill over gauge"),
            std::string::npos)
      << refusal(edited({over}));
  CutterEdit chamfer = by_id(1);
  chamfer.chamfer_size_mm = 3;
  EXPECT_EQ(refusal(edited({chamfer})).rfind("bit.cutters.0 (cutter 1, blade 1 row 1): chamfer = 3 mm: must be", 0), 0u);
}

}  // namespace
}  // namespace bitsim::core
