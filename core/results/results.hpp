#pragma once
/// @file results.hpp
/// @brief The results folder of a run (docs/results.md): summary.json, steps.csv,
/// cutters.csv and contacts.csv, written from a RunResult whichever engine produced it.
///
/// Units in every file are the output units: mm, mm^2, mm^3, s, N, N*m (moments and TOB, which
/// are N*mm inside), MPa, deg. Vectors marked "bit frame" are in B, all others in W.
///
/// Determinism: numbers are written as the shortest decimal that reads back to the same double
/// (locale-independent), rows in step / part order, JSON keys in a fixed order, so the same run
/// gives the same bytes. wall_time_s and phase_times_s (summary.json only) are the exceptions.
///
/// Which steps enter what (measured = Schedule::measured; for `linear` every step is measured):
/// - Sums and run statistics (removed volume, loads, contacts, substrate rubbing) cover the
///   measured steps. Per-cutter statistics include the measured steps where the cutter cuts
///   nothing (a cutter graph is over the run, not over the cutter's engaged time).
/// - `linear` pass, per-cutter statistics only: the steps where the cutter is fully engaged,
///   decided geometrically, not from the measured volumes (which are noisy on the voxel
///   engine): over the whole step, i.e. at the poses of t0 and t1, every vertex of the
///   cutter's diamond table lies within the rock's span 0 <= X <= motion.length (W). Entry and
///   exit steps, where part of the table is outside the rock, are thus excluded. When no step
///   qualifies (a pass shorter than the table), the steps where the cutter removes rock are
///   used instead. The cutter's removed_volume_mm3 still sums the whole pass.
/// - walk_angle_deg statistics cover the measured steps with a side force > 0 (the angle of a
///   zero side force is undefined). The angle is in (-180, 180]; the statistics are plain, not
///   circular, which suits walk angles that stay away from +-180.
/// - measured_revolutions = measured time x Motion::spin_rate_rad_s() / 2 pi: 0 for a motion
///   that does not rotate (`linear`), and removed_volume_per_rev_mm3 is then null.
///
/// summary.json (keys in this order): bitsim_version, engine, config (Config::resolved),
/// steps, measured_steps, simulated_time_s, wall_time_s, phase_times_s {name: s},
/// measured_revolutions, removed_volume_mm3, removed_volume_per_rev_mm3,
/// bit {name, diameter_mm, cutters, blades, reach_radius_mm},
/// loads {wob_N, tob_Nm, side_force_N, imbalance_pct, bending_moment_Nm, mse_MPa,
///        aggressiveness, walk_angle_deg (statistics objects), doc_per_rev_mm (mean, a number),
///        shares {<share>: {wob_N, tob_Nm, side_force_N}} (reported_share_names()),
///        rubbing_wob_pct},
/// cutters [{id, blade, row, radius_mm, height_mm, diameter_mm, profile_angle_deg, reach_mm [min, max],
///           removed_volume_mm3, section_mm2,
///           depth_mm, ft_N, fn_N (statistics objects), out_of_rock_pct (the share of the
///           statistics steps in which it removed nothing), substrate_rubbing_mm3}],
/// contacts [{part, role, max_volume_mm3, max_area_mm2, max_penetration_mm, max_fn_N,
///            mean_fn_N (normal force, mean over the measured steps), steps_in_contact,
///            rubbing_work_J (friction work over the measured steps, rubbing_map.hpp)}], one
///            per contact part (every role but cutter), zeros when never in contact,
/// flags [{part (name, null when the flag names no part), reason, t0_s, t1_s,
///         box_mm [xmin, ymin, zmin, xmax, ymax, zmax], value}] of the measured steps
///        (merged_flags).
/// A statistics object is {mean, median, min, max, p2p, std, cv} (cv null for a zero mean).
/// substrate_rubbing_mm3 sums, over the measured steps, the overlap volume of the cutter's
/// substrate parts (mm^3 x steps: a rubbing measure, not a volume of rock).

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/results/rubbing_map.hpp"
#include "core/run/case.hpp"
#include "core/run/simulation.hpp"

namespace bitsim::core {

/// How long the command that made a run took, and where the time went: what summary.json
/// reports besides the run itself.
struct RunTiming {
  double wall_time_s = 0;  ///< the whole command up to the results, s
  /// Named phases (e.g. "setup", then run_phases(), "export") and their wall time, s; names unique.
  std::vector<std::pair<std::string, double>> phases_s;
};

/// Writes summary.json, steps.csv, cutters.csv and contacts.csv of `run` (a run of `c`: one
/// record and one force per part per step), and, `with_rubbing_map`, bit_rubbing.vtp and
/// bit_rubbing.ply (rubbing_map.hpp; an older result's are removed either way), into `out_dir`
/// (created with its parents when missing), so that an interrupted write never leaves a complete-looking
/// folder: an older summary.json in `out_dir` is deleted first, every file is written into
/// `out_dir/.partial/` and then renamed into place, summary.json last (its presence marks a
/// complete result), and `.partial/` is removed. Other files in `out_dir` are left alone.
/// @throw RunError naming the path when a folder cannot be created or a file cannot be
///        written, renamed or removed. `out_dir` then holds no summary.json (unless the older
///        one could not be removed, which is that error) and no `.partial/`; CSV files already
///        moved into place may remain, marked incomplete by the missing summary.
/// @return the summary written.
nlohmann::ordered_json write_results(const std::string& out_dir, const Case& c, const RunResult& run,
                                     const RunTiming& timing, bool with_rubbing_map = true);

/// The content of summary.json (see the file comment).
nlohmann::ordered_json summary_json(const Case& c, const RunResult& run, const RunTiming& timing);
/// The same, with the run's rubbing map made already (rubbing_map(c, run)).
nlohmann::ordered_json summary_json(const Case& c, const RunResult& run, const RunTiming& timing, const RubbingMap& map);

/// steps.csv, one row per step: step, t_s (end of the step, where pose and bit angle are
/// taken), measured (0/1), bit_angle_deg, x_mm, y_mm, z_mm, qw, qx, qy, qz (bit pose B -> W),
/// wob_N, tob_Nm, side_force_x_N, side_force_y_N (bit frame), side_force_N, moment_x_Nm,
/// moment_y_Nm, moment_z_Nm (about the face centre, bit frame), mse_MPa, removed_volume_mm3
/// (all cutters), contact_volume_mm3, contact_area_mm2 (all contact parts), imbalance_pct,
/// aggressiveness, walk_angle_deg, bending_moment_Nm, then <share>_wob_N, <share>_tob_Nm,
/// <share>_side_force_N for each of reported_share_names(). A step the engine did not measure
/// (StepInteractions::recorded) has the columns from wob_N on blank.
void write_steps_csv(std::ostream& out, const Case& c, const RunResult& run);

/// cutters.csv, one row per cutter per step, zeros included: step, t_s, cutter (id), blade,
/// volume_mm3, volume_face_mm3, volume_chamfer_mm3, volume_side_mm3, section_mm2, depth_mm,
/// ft_N, fn_N, fx_N, fy_N, fz_N (force of the rock on the cutter, W); from volume_mm3 on blank
/// for a step the engine did not measure.
void write_cutters_csv(std::ostream& out, const Case& c, const RunResult& run);

/// contacts.csv, one row per contact part per step in which it touches (area > 0; none for a
/// step the engine did not measure): step, t_s, part (name), role, volume_mm3, area_mm2,
/// max_penetration_mm, mean_penetration_mm, patches, fn_N, ft_N, fx_N, fy_N, fz_N (force of
/// the rock on the part, W), nx, ny, nz (mean outward normal of the part over the patch, W),
/// x_mm, y_mm, z_mm (the patch's centroid, W), radius_mm, height_mm (that centroid in B: from the
/// axis, and z).
void write_contacts_csv(std::ostream& out, const Case& c, const RunResult& run);

/// Indices (into RunResult::steps, increasing) of the steps cutter `cutter_index` (into
/// Bit::cutters) contributes to per-cutter statistics (rule in the file comment).
std::vector<std::size_t> cutter_statistics_steps(const Case& c, const RunResult& run, int cutter_index);

/// Rock removed by all cutting parts of `bit` over `step`, mm^3.
double removed_volume_mm3(const Bit& bit, const StepResult& step);

}  // namespace bitsim::core
