#pragma once
/// @file rubbing_map.hpp
/// @brief Where the bit rubbed the hole: per facet of every contact part's mesh (bit frame B),
/// over the measured steps, the time the facet was in contact with the rock and the friction work
/// done on it; written as bit_rubbing.vtp (ParaView) and bit_rubbing.ply (coloured), which the
/// report shows in 3D (docs/results.md, docs/report.md).
///
/// From the engines' ContactRecord::facets (the area of each facet inside the rock at a step's
/// end) and the forces layer's friction on the part: a facet is in contact over a step when any
/// of it is at the step's end (as a part is in contact, contacts.csv), and takes the part's
/// friction force in proportion to its area in the rock, times its own sliding speed there (the
/// bit's velocity at the centre of that area, less its part along the facet's normal) over the
/// step. Its work summed over the part's
/// facets is the part's friction force times its sliding distance where the sliding speed is
/// the same over the patch.

#include <string>
#include <vector>

#include "core/mesh/mesh_io.hpp"
#include "core/run/case.hpp"
#include "core/run/simulation.hpp"

namespace bitsim::core {

struct RubbingMap {
  double measured_s = 0;  ///< the measured time of the steps the engine recorded
  /// Indexed like Bit::parts, then like the part's mesh.triangles; empty for cutting parts.
  std::vector<std::vector<double>> contact_s;  ///< time in contact, s
  std::vector<std::vector<double>> work_J;     ///< friction work, J

  /// The share of the measured time facet `t` of part `p` was in contact, %.
  double contact_share_pct(std::size_t p, std::size_t t) const {
    return measured_s > 0 ? 100 * contact_s[p][t] / measured_s : 0;
  }
};

/// The rubbing map of `run`, a run of `c`, over its measured, recorded steps.
RubbingMap rubbing_map(const Case& c, const RunResult& run);

/// The colours of the map, from no contact to contact at every step: (share of time in contact
/// %, colour) stops, interpolated linearly between them (the PLY's faces and the report's 3D view
/// both use them). Facets never in contact, and cutting parts, are grey (never_in_contact_rgb).
struct ColourStop {
  double share_pct;
  Rgb rgb;
};
const std::vector<ColourStop>& rubbing_colour_scale();
constexpr Rgb never_in_contact_rgb{176, 180, 186};
Rgb rubbing_colour(double share_pct);

/// The file names, in a results folder.
constexpr const char* rubbing_vtp_name = "bit_rubbing.vtp";
constexpr const char* rubbing_ply_name = "bit_rubbing.ply";

/// The cell arrays of bit_rubbing.vtp, besides `part`: contact_part (1 for a contact part's
/// facets, 0 for a cutting part's), contact_s, contact_share_pct, rubbing_work_J.
std::vector<CellArray> rubbing_cell_arrays(const Bit& bit, const RubbingMap& map);

/// Writes bit_rubbing.vtp and bit_rubbing.ply of `map` (a map of `bit`'s run) into `dir`, each
/// atomically (mesh_io.hpp).
void write_rubbing_files(const std::string& dir, const Bit& bit, const RubbingMap& map);

}  // namespace bitsim::core
