// The per-step CSV files of a results folder (results.hpp).
#include <cmath>
#include <cassert>
#include <ostream>
#include <string>

#include "core/base/csv.hpp"
#include "core/results/results.hpp"
#include "core/base/units.hpp"

namespace bitsim::core {
namespace {

constexpr double Nm_per_Nmm = 1e-3;

long long as_count(std::size_t n) { return static_cast<long long>(n); }

}  // namespace

void write_steps_csv(std::ostream& out, const Case& c, const RunResult& run) {
  const Bit& bit = c.bit();
  std::vector<std::string> columns{"step", "t_s", "measured", "bit_angle_deg", "x_mm", "y_mm", "z_mm", "qw", "qx",
                                   "qy", "qz", "wob_N", "tob_Nm", "side_force_x_N", "side_force_y_N",
                                   "side_force_N", "moment_x_Nm", "moment_y_Nm", "moment_z_Nm", "mse_MPa",
                                   "removed_volume_mm3", "contact_volume_mm3", "contact_area_mm2", "imbalance_pct",
                                   "aggressiveness", "walk_angle_deg", "bending_moment_Nm"};
  for (const char* share : reported_share_names())
    for (const char* load : {"_wob_N", "_tob_Nm", "_side_force_N"}) columns.push_back(share + std::string(load));
  CsvWriter csv(out, columns);
  for (const StepResult& step : run.steps) {
    assert(step.interactions.parts.size() == bit.parts.size());
    double contact_volume = 0, contact_area = 0;
    for (std::size_t p = 0; p < bit.parts.size(); ++p) {
      if (removes_rock(bit.parts[p].role)) continue;
      contact_volume += step.interactions.parts[p].contact.overlap_volume_mm3;
      contact_area += step.interactions.parts[p].contact.area_mm2;
    }
    const StepLoads& l = step.loads;
    const Eigen::Quaterniond& q = step.pose.rotation;
    csv.count(as_count(step.index)).number(step.t1_s).count(step.measured ? 1 : 0).number(step.bit_angle_rad / deg);
    csv.number(step.pose.translation.x()).number(step.pose.translation.y()).number(step.pose.translation.z());
    csv.number(q.w()).number(q.x()).number(q.y()).number(q.z());
    if (!step.interactions.recorded) {
      csv.end_row_blank();  // what the engine did not measure
      continue;
    }
    csv.number(l.wob_N).number(l.tob_Nmm * Nm_per_Nmm);
    csv.number(l.force_bit_N.x()).number(l.force_bit_N.y()).number(l.side_force_N);
    for (int i = 0; i < 3; ++i) csv.number(l.moment_bit_Nmm[i] * Nm_per_Nmm);
    csv.number(l.mse_MPa).number(removed_volume_mm3(bit, step)).number(contact_volume).number(contact_area);
    csv.number(100 * l.imbalance).number(l.aggressiveness).number(l.walk_angle_rad / deg);
    csv.number(l.bending_moment_Nmm * Nm_per_Nmm);
    for (const LoadShare& s : reported_shares(l))
      csv.number(s.wob_N).number(s.tob_Nmm * Nm_per_Nmm).number(s.side_force_N);
    csv.end_row();
  }
}

void write_cutters_csv(std::ostream& out, const Case& c, const RunResult& run) {
  const Bit& bit = c.bit();
  CsvWriter csv(out, {"step", "t_s", "cutter", "blade", "volume_mm3", "volume_face_mm3", "volume_chamfer_mm3",
                      "volume_side_mm3", "section_mm2", "depth_mm", "ft_N", "fn_N", "fx_N", "fy_N", "fz_N"});
  std::vector<int> parts;  // diamond-table part of each cutter, -1 when it has none
  for (std::size_t c = 0; c < bit.cutters.size(); ++c) parts.push_back(bit.cutter_part(static_cast<int>(c)));
  const CutRecord no_cut;
  const PartForce no_force;
  for (const StepResult& step : run.steps) {
    for (std::size_t c = 0; c < bit.cutters.size(); ++c) {
      const auto p = static_cast<std::size_t>(parts[c]);
      const CutRecord& cut = parts[c] >= 0 ? step.interactions.parts.at(p).cut : no_cut;
      const PartForce& force = parts[c] >= 0 ? step.forces.at(p) : no_force;
      csv.count(as_count(step.index)).number(step.t1_s).count(bit.cutters[c].id).count(bit.cutters[c].blade);
      if (!step.interactions.recorded) {
        csv.end_row_blank();
        continue;
      }
      csv.number(cut.removed_volume_mm3);
      for (const CutterRegion region : {CutterRegion::face, CutterRegion::chamfer, CutterRegion::side})
        csv.number(cut.region_volume_mm3[static_cast<std::size_t>(region)]);
      csv.number(cut.section_mm2).number(cut.depth_mm).number(force.tangential_N).number(force.normal_N);
      csv.number(force.force_N.x()).number(force.force_N.y()).number(force.force_N.z());
      csv.end_row();
    }
  }
}

void write_contacts_csv(std::ostream& out, const Case& c, const RunResult& run) {
  const Bit& bit = c.bit();
  CsvWriter csv(out, {"step", "t_s", "part", "role", "volume_mm3", "area_mm2", "max_penetration_mm",
                      "mean_penetration_mm", "patches", "fn_N", "ft_N", "fx_N", "fy_N", "fz_N", "nx", "ny", "nz",
                      "x_mm", "y_mm", "z_mm", "radius_mm", "height_mm"});
  for (const StepResult& step : run.steps) {
    if (!step.interactions.recorded) continue;
    for (std::size_t p = 0; p < bit.parts.size(); ++p) {
      const Part& part = bit.parts[p];
      const ContactRecord& c = step.interactions.parts.at(p).contact;
      if (removes_rock(part.role) || !(c.area_mm2 > 0)) continue;
      const PartForce& force = step.forces.at(p);
      csv.count(as_count(step.index)).number(step.t1_s).text(part.name).text(to_string(part.role));
      csv.number(c.overlap_volume_mm3).number(c.area_mm2).number(c.max_penetration_mm).number(c.mean_penetration_mm);
      csv.count(c.patches).number(force.normal_N).number(force.tangential_N);
      csv.number(force.force_N.x()).number(force.force_N.y()).number(force.force_N.z());
      csv.number(c.normal.x()).number(c.normal.y()).number(c.normal.z());
      // Where on the bit it rubs: the patch's centroid in B, as a radius and a height.
      const Vec3 on_bit = step.pose.inverse().apply(c.centroid);
      csv.number(c.centroid.x()).number(c.centroid.y()).number(c.centroid.z());
      csv.number(std::hypot(on_bit.x(), on_bit.y())).number(on_bit.z());
      csv.end_row();
    }
  }
}

}  // namespace bitsim::core
