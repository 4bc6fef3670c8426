#pragma once
/// @file bit_file.hpp
/// @brief CAD import: a JSON bit file naming each part's mesh and role (docs/bits.md, "Your
/// own bit").
///
/// Bit file format (lengths in mm unless "units" says otherwise; mesh paths relative to the
/// bit file):
/// ```
/// {
///   "name": "my-8.5in",                 // optional, default: the file stem
///   "diameter": 215.9,                  // nominal gauge diameter, number (mm) or "8.5 in"
///   "units": "mm",                      // unit of the mesh coordinates: mm, cm, m, in
///   "mesh": "bit.obj",                  // optional: one file whose named groups hold the parts
///   "parts": [
///     { "name": "c1", "role": "cutter", "blade": 1,
///       "mesh": "c1.stl",                // or "group": "c1" inside the top-level mesh
///       "face_centre": [50, -2, -3],     // cutters only: centre of the cutting face, mm
///       "axis": [0, -0.94, -0.34],       // cutters only: axis out of the face
///       "profile_angle": -20,            // cutters only, optional: the profile normal's angle, deg
///       "row": 1 },                      // cutters only, optional: rank on its blade from the centre
///     { "name": "c1_substrate", "role": "substrate", "cutter": "c1", "mesh": "c1s.stl" },
///     { "name": "gauge_1", "role": "gauge", "blade": 1, "mesh": "gauge1.ply" }
///   ]
/// }
/// ```
/// Every mesh must be closed and outward oriented; errors name the bit file, the part and the
/// defect. A cutter's back and side rake are read about the profile normal `profile_angle` gives,
/// or, without it, about the normal its axis gives when free of side rake (side rake 0); its
/// exposure off the blade part of its blade number (none without one; cutter_orientation.hpp).

#include <string>

#include "core/bit/bit.hpp"

namespace bitsim::core {

/// Reads a bit file and its meshes.
/// @throw InputError naming the file, the part and what is wrong.
Bit read_bit_file(const std::string& path);

/// Writes a bit file for `bit` whose parts are the groups of `mesh_path` (a file written by
/// write_mesh_file from the same bit, with part names as group names). `mesh_path` is stored
/// relative to the bit file's folder when it lies in the same folder. read_bit_file of the
/// result gives back the bit's parts, roles, blades and cutter placements.
/// @throw RunError when the file cannot be written.
void write_bit_file(const std::string& path, const Bit& bit, const std::string& mesh_path);

}  // namespace bitsim::core
