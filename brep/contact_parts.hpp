#pragma once
/// @file contact_parts.hpp
/// @brief The exact engine's contact parts (blades, gauge pads, substrates, body), measured at
/// the end of every step of a window against the rock the window leaves: overlap (part ∩ rock),
/// contact area, penetration, normal, patches (measures.hpp). No CGAL type appears here.
///
/// Each boolean is kept small: the rock is cut down once a window around each blade's parts
/// (those of one blade keep to one region), and again around a part once it crosses the rock;
/// a part that rubs the rock in one corner of its box, step after step, has the boolean on the
/// rock around that corner only, at the steps where the rest of it is told clear of the rock.

#include <functional>
#include <string>
#include <vector>

#include <tbb/task_group.h>

#include "brep/exact_solid.hpp"
#include "core/bit/bit.hpp"
#include "core/run/engine.hpp"
#include "core/physics/interaction.hpp"
#include "core/mesh/mesh.hpp"

namespace bitsim::brep {

class ContactParts {
public:
  /// The parts of `bit` that do not remove rock. @throw core::InputError naming a part that is
  /// not a closed surface free of self-intersections.
  explicit ContactParts(const core::Bit& bit);
  ContactParts();
  ContactParts(ContactParts&&) noexcept;
  ContactParts& operator=(ContactParts&&) noexcept;
  ~ContactParts();

  /// Runs in `tasks` the measures of every step of `window` against `rock`, into
  /// out[k].parts[part].contact; `rock` must stay as it is until the tasks are done. Parts
  /// that `matters` rejects (given the part's index in the bit and its box over the window)
  /// are left out. Each task adds its seconds through `spent` (the tasks keep copies of
  /// `steps`, `matters` and `spent`; `rock`, `window` and `out` they read where they are). `steps` names the window in errors (core::RunError,
  /// from the tasks). Each part keeps where it last overlapped the rock for the windows after.
  void measure(const ExactSolid& rock, const std::vector<core::StepSpan>& window, const std::string& steps,
               const std::function<bool(int, const core::Box&)>& matters, std::vector<core::StepInteractions>& out,
               tbb::task_group& tasks, const std::function<void(double)>& spent);

private:
  struct Part;
  struct Region {
    std::string name;                ///< for errors
    std::vector<std::size_t> parts;  ///< indices into parts_
  };
  std::vector<Part> parts_;
  std::vector<Region> regions_;  ///< the parts of one blade, or one part of none
};

}  // namespace bitsim::brep
