// ContactParts: the contact parts' overlaps with the rock at every step's end, each boolean on
// the rock cut down around the part (contact_parts.hpp).
#include "brep/contact_parts.hpp"

#include <limits>
#include <map>
#include <optional>
#include <utility>

#include <Eigen/Geometry>

#include "brep/face_labels.hpp"
#include "brep/indexed_solid.hpp"
#include "brep/measures.hpp"
#include "brep/scaled_mesh.hpp"
#include "brep/step_name.hpp"
#include "core/base/error.hpp"
#include "core/base/units.hpp"
#include "core/base/wall_clock.hpp"

namespace bitsim::brep {
namespace {

// A contact part that only touches the rock — a substrate sliding in the groove its own table
// cut, face to face with the groove's walls — would meet it in faces, not a volume, and the
// overlap would not be a solid. Measured shrunk by this fraction about its centre (about 1e-9
// mm), a touch is no contact, as its penetration (zero) says.
constexpr double contact_part_shrink = 1e-10;

// How far the boxes the rock is cut down with keep clear of the parts in them: their walls are
// not the rock's surface, and an overlap must not reach them.
constexpr double box_margin_mm = 1.0;

// The part's box's corners, `to_world` applied.
std::vector<core::Vec3> placed_corners(const core::Box& box, const core::Pose& to_world) {
  std::vector<core::Vec3> out;
  for (int corner = 0; corner < 8; ++corner)
    out.push_back(to_world.apply({corner & 1 ? box.max.x() : box.min.x(), corner & 2 ? box.max.y() : box.min.y(),
                                  corner & 4 ? box.max.z() : box.min.z()}));
  return out;
}

core::Box box_of(const std::vector<core::Vec3>& points) {
  core::Box box;
  for (const core::Vec3& p : points) box.extend(p);
  return box;
}

// The turn about B's z under which `mesh` has the box of least cross-section across z, and that
// box: blades and gauge pads stand along radii at every azimuth, and B's own axes would box a
// blade at 45 degrees in a square, holding several times the rock it can touch. To 1 degree.
std::pair<core::Pose, core::Box> turned_box(const core::TriangleMesh& mesh) {
  std::pair<core::Pose, core::Box> best{core::Pose::identity(), core::bounding_box(mesh)};
  const auto area = [](const core::Box& b) { return (b.max.x() - b.min.x()) * (b.max.y() - b.min.y()); };
  for (int degrees = 1; degrees < 90; ++degrees) {
    core::Pose turn;
    turn.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(degrees * core::deg, core::Vec3::UnitZ()));
    const Eigen::Quaterniond back = turn.rotation.conjugate();
    core::Box box;
    for (const core::Vec3& v : mesh.vertices) box.extend(back * v);
    if (area(box) < area(best.second)) best = {turn, box};
  }
  return best;
}

// The rock is cut down with this box grown by box_margin_mm.
ExactSolid box_solid(const core::Box& box) {
  const core::Box outer = box.grown(box_margin_mm);
  return ExactSolid::from_mesh(core::box_mesh(outer.min, outer.max), "contact box",
                               std::vector<int>(12, face_label::clip));
}

// A part that overlaps the rock often does so in a small corner of its box (the blades that
// reach the bit's axis rub the rock's nub there, 1 mm across, with a box 100 mm long): the
// booleans on the rock over the part's whole box would carry tens of thousands of faces for an
// overlap of a few hundred. So the part keeps, in B, a box about where it last overlapped, and
// the part outside that box; at a step where the outside is apart from the rock (no boolean:
// IndexedSolid::relation), the overlap lies in the box, and the boolean is on the rock there.
constexpr double focus_margin_mm = 1.0;  // about an overlap's box, for the overlaps of later steps
// A focus this large a share of the part's box saves too little to pay its own tests.
constexpr double focus_share = 0.5;
// The outside is cut by the focus box shrunk by this much: the test at its walls then keeps
// clear of the rounding (an ulp) by which the outside is moved to a step's pose.
constexpr double focus_inset_mm = 1e-6;

// The volume boxes `a` and `b` have in common.
double common_volume(const core::Box& a, const core::Box& b) {
  if (a.empty() || b.empty()) return 0;
  return (a.max.cwiseMin(b.max) - a.min.cwiseMax(b.min)).cwiseMax(0.0).prod();
}

// Each face of the part labelled with its triangle (face_label::part_facet).
std::vector<int> facet_labels(const core::TriangleMesh& mesh) {
  if (mesh.triangles.size() >= static_cast<std::size_t>(std::numeric_limits<int>::max() - face_label::part_facet))
    throw core::InputError("brep engine: a contact part of " + std::to_string(mesh.triangles.size()) +
                           " triangles has more than the exact engine can label");
  std::vector<int> labels(mesh.triangles.size());
  for (std::size_t t = 0; t < labels.size(); ++t) labels[t] = face_label::part_facet + static_cast<int>(t);
  return labels;
}

}  // namespace

struct ContactParts::Part {
  int index = -1;        ///< into Bit::parts
  std::string name;      ///< "part '<name>'", for errors
  ExactSolid solid;      ///< shrunk by contact_part_shrink, frame B
  core::Pose box_frame;  ///< from the frame the part's box is taken in to B (a turn about z)
  core::Box box;         ///< the part's box, in box_frame
  core::Box box_in_b;    ///< the part's box in B

  struct Focus {
    core::Box box;        ///< in B
    ExactSolid outside;   ///< the part less the box shrunk by focus_inset_mm, frame B
  };
  std::optional<Focus> focus;  ///< from the overlaps of the windows before; none once too large

  // `solid` at `pose`: moved in doubles and checked when `rounded` (transformed_to_doubles),
  // else moved exactly, also when the moved copy fails its check.
  static ExactSolid placed(const ExactSolid& solid, const core::Pose& pose, bool rounded) {
    if (rounded)
      if (std::optional<ExactSolid> moved = solid.transformed_to_doubles(pose)) return std::move(*moved);
    return solid.transformed(pose);
  }

  // The world box of `box` (in `frame`, placed in B by `frame`) at the end of steps
  // first.. of `window`.
  static core::Box window_box(const core::Box& box, const core::Pose& frame, const std::vector<core::StepSpan>& window,
                              std::size_t first = 0) {
    core::Box out;
    for (std::size_t k = first; k < window.size(); ++k)
      out.extend(box_of(placed_corners(box, window[k].poses.back() * frame)));
    return out;
  }

  // The world box of the part at the end of every step of `window`.
  core::Box window_box(const std::vector<core::StepSpan>& window) const { return window_box(box, box_frame, window); }

  // Widens the focus to hold `overlap` (found with the part at `pose`) with a margin, or drops
  // it when it grows too large a share of the part's box. Returns whether the focus changed.
  bool refocus(const ExactSolid& overlap, const core::Pose& pose, const std::string& what) {
    core::Box held = box_of(placed_corners(overlap.bounding_box(), pose.inverse())).grown(focus_margin_mm);
    if (focus) held.extend(focus->box);
    if (focus && held.min == focus->box.min && held.max == focus->box.max) return false;
    const bool had = focus.has_value();
    focus.reset();
    if (common_volume(held, box_in_b) > focus_share * common_volume(box_in_b, box_in_b)) return had;
    const core::Box inner = held.grown(-focus_inset_mm);
    ExactSolid outside = solid;
    try {
      outside.remove(ExactSolid::from_mesh(core::box_mesh(inner.min, inner.max), what + ": its focus box"),
                     what + ": the part outside its focus box");
    } catch (const core::RunError&) {
      return had;  // the part goes without a focus: its booleans are on the rock around it all
    }
    focus = Focus{held, std::move(outside)};
    return true;
  }

  // Measures the part at the end of each step of `window` against `around` (the rock cut down
  // to a box that holds its region over the window), into `out`; `over_window` is its window_box().
  void measure(const IndexedSolid& around, const std::vector<core::StepSpan>& window, const core::Box& over_window,
               std::vector<core::StepInteractions>& out) {
    std::optional<ExactSolid> near;     // the rock around the part alone, from the first step it needs it
    std::optional<ExactSolid> focused;  // the rock around the focus box, from the first step it serves
    // A part that overlapped the rock at the last step most likely still does: straight to the
    // boolean, which the indexed rock would come to after finding a pair of faces that meet,
    // and there moved in doubles and checked, which costs less than the boolean spends on the
    // exact points of an exact move (bench/README.md, "Choices measured").
    bool overlapped = false, overlapped_once = false;
    for (std::size_t k = 0; k < window.size(); ++k) {
      const std::string what = step_name(window, k) + ", " + name;
      const core::Pose& pose = window[k].poses.back();
      const ExactSolid part = placed(solid, pose, overlapped);
      if (!overlapped) {
        // Most parts never cross the rock within a window (the default bit's substrates), and
        // are told apart from, or inside, the region's rock without a boolean.
        const IndexedSolid::Relation relation = around.relation(part);
        if (relation != IndexedSolid::Relation::crossing) {
          overlapped = relation == IndexedSolid::Relation::inside;
          if (overlapped) out[k].parts[index].contact = contact_record(part.labelled_mesh(), pose);
          overlapped_once = overlapped_once || overlapped;
          continue;
        }
      }
      const bool in_focus =
          focus && around.relation(placed(focus->outside, pose, true)) == IndexedSolid::Relation::apart;
      ExactSolid overlap = [&] {
        if (in_focus) {
          if (!focused)
            focused = around.solid().intersection(box_solid(window_box(focus->box, core::Pose::identity(), window, k)),
                                                  what + ": the rock around its focus");
          return focused->intersection(part, what + ": its overlap");
        }
        // The rock is cut down around the part only once it is needed.
        if (!near) near = around.solid().intersection(box_solid(over_window), what + ": the rock around it");
        return near->intersection(part, what + ": its overlap");
      }();
      overlapped = !overlap.empty();
      overlapped_once = overlapped_once || overlapped;
      if (!overlapped) continue;
      out[k].parts[index].contact = contact_record(overlap.labelled_mesh(), pose);
      if (!in_focus && refocus(overlap, pose, what)) focused.reset();
    }
    // A focus serves a part that rubs the rock in one place from window to window.
    if (!overlapped_once) focus.reset();
  }
};

ContactParts::ContactParts() = default;
ContactParts::ContactParts(ContactParts&&) noexcept = default;
ContactParts& ContactParts::operator=(ContactParts&&) noexcept = default;
ContactParts::~ContactParts() = default;

ContactParts::ContactParts(const core::Bit& bit) {
  std::map<int, std::size_t> blade_region;
  for (std::size_t p = 0; p < bit.parts.size(); ++p) {
    const core::Part& part = bit.parts[p];
    if (core::removes_rock(part.role)) continue;
    // Checked here so that a broken part is an input error at the start, not a run error later;
    // the shrunk one is checked too (Part::placed moves it).
    const std::string name = "brep engine: part '" + part.name + "'";
    ExactSolid::from_mesh(part.mesh, name);
    const auto [box_frame, box] = turned_box(part.mesh);
    Part s{static_cast<int>(p), "part '" + part.name + "'",
           ExactSolid::from_mesh(scaled(part.mesh, -contact_part_shrink), name + ", shrunk", facet_labels(part.mesh)),
           box_frame, box, core::bounding_box(part.mesh), std::nullopt};
    // The parts of one blade share its region; a part of no blade is a region of its own.
    if (part.blade > 0) {
      const auto [at, added] = blade_region.emplace(part.blade, regions_.size());
      if (added) regions_.push_back({"blade " + std::to_string(part.blade) + "'s parts", {}});
      regions_[at->second].parts.push_back(parts_.size());
    } else {
      regions_.push_back({s.name, {parts_.size()}});
    }
    parts_.push_back(std::move(s));
  }
}

void ContactParts::measure(const ExactSolid& rock, const std::vector<core::StepSpan>& window,
                           const std::string& steps, const std::function<bool(int, const core::Box&)>& matters,
                           std::vector<core::StepInteractions>& out, tbb::task_group& tasks,
                           const std::function<void(double)>& spent) {
  for (const Region& region : regions_)
    tasks.run([&rock, &window, steps, &out, matters, spent, this, region = &region] {
      const core::WallClock::time_point start = core::WallClock::now();
      std::vector<std::pair<Part*, core::Box>> members;  // with their boxes over the window
      core::Box box;
      for (const std::size_t p : region->parts) {
        const core::Box part_box = parts_[p].window_box(window);
        if (!matters(parts_[p].index, part_box)) continue;
        members.emplace_back(&parts_[p], part_box);
        box.extend(part_box);
      }
      if (members.empty() || !rock.surface_meets(box)) return spent(core::seconds_since(start));
      const IndexedSolid around(
          rock.intersection(box_solid(box), steps + ", " + region->name + ": the rock around them"));
      for (const auto& [part, part_box] : members) part->measure(around, window, part_box, out);
      spent(core::seconds_since(start));
    });
}

}  // namespace bitsim::brep
