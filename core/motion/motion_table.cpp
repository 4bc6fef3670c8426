/// @file motion_table.cpp
/// @brief The `table` motion (interpolated pose samples) and its CSV reader.

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/base/error.hpp"
#include "core/base/text.hpp"
#include "core/motion/motion_types.hpp"

namespace bitsim::core {

// ---- table motion --------------------------------------------------------------------------

TableMotion::TableMotion(std::vector<PoseSample> samples) : samples_(std::move(samples)) {
  assert(!samples_.empty());
  // Unit to the last bit: slerp and the twist assume it, and samples built in code (or edited
  // after reading) may be off by rounding.
  for (PoseSample& s : samples_) s.pose.rotation.normalize();
  for (std::size_t i = 0; i + 1 < samples_.size(); ++i) {
    const PoseSample& a = samples_[i];
    const PoseSample& b = samples_[i + 1];
    const double dt = b.t_s - a.t_s;
    assert(dt > 0);
    // The rotation from a to b expressed in W; q and -q are the same rotation, and the one with
    // w >= 0 is the short way round, which is what slerp interpolates.
    Eigen::Quaterniond delta = b.pose.rotation * a.pose.rotation.conjugate();
    if (delta.w() < 0) delta.coeffs() *= -1.0;
    const double sine_half = delta.vec().norm();
    Segment segment;
    segment.linear_mm_s = (b.pose.translation - a.pose.translation) / dt;
    segment.rotation_rad = 2.0 * std::atan2(sine_half, delta.w());
    segment.rotation_axis = sine_half > 0 ? Vec3(delta.vec() / sine_half) : Vec3(Vec3::UnitZ());
    segments_.push_back(segment);
  }

  const double span_s = samples_.back().t_s - samples_.front().t_s;
  if (span_s > 0) {
    // Spin = rotation about the bit's own axis (taken at each segment's middle), summed with
    // its sign so that wobble of the axis cancels instead of accumulating. Assumes the table
    // samples the rotation finely enough that no segment turns by more than half a turn.
    double spin_rad = 0;
    for (std::size_t i = 0; i < segments_.size(); ++i) {
      const double mid_s = 0.5 * (samples_[i].t_s + samples_[i + 1].t_s);
      const Vec3 bit_axis = pose(mid_s).rotate(Vec3::UnitZ());
      spin_rad += segments_[i].rotation_rad * segments_[i].rotation_axis.dot(bit_axis);
    }
    spin_rad_s_ = std::abs(spin_rad) / span_s;
    rop_mm_s_ = (samples_.front().pose.translation.z() - samples_.back().pose.translation.z()) / span_s;
  }
}

std::size_t TableMotion::segment_at(double t_s) const {
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t_s,
                                      [](double t, const PoseSample& s) { return t < s.t_s; });
  assert(after != samples_.begin() && after != samples_.end());
  return static_cast<std::size_t>(after - samples_.begin()) - 1;
}

Pose TableMotion::pose(double t_s) const {
  if (t_s <= samples_.front().t_s) return samples_.front().pose;
  if (t_s >= samples_.back().t_s) return samples_.back().pose;
  const std::size_t i = segment_at(t_s);
  const PoseSample& a = samples_[i];
  const PoseSample& b = samples_[i + 1];
  const double fraction = (t_s - a.t_s) / (b.t_s - a.t_s);
  const Segment& segment = segments_[i];
  const Eigen::Quaterniond turned =
      axis_angle(segment.rotation_axis, fraction * segment.rotation_rad) * a.pose.rotation;
  return make_pose(turned.normalized(),
                   a.pose.translation + fraction * (b.pose.translation - a.pose.translation));
}

Twist TableMotion::twist(double t_s) const {
  Twist v;
  if (t_s < samples_.front().t_s || t_s >= samples_.back().t_s) return v;  // held end poses
  const std::size_t i = segment_at(t_s);
  const Segment& segment = segments_[i];
  const double dt = samples_[i + 1].t_s - samples_[i].t_s;
  v.linear_mm_s = segment.linear_mm_s;
  v.angular_rad_s = segment.rotation_axis * (segment.rotation_rad / dt);
  return v;
}

// ---- CSV reader ----------------------------------------------------------------------------

namespace {

constexpr const char* table_columns[] = {"t", "x", "y", "z", "qw", "qx", "qy", "qz"};
constexpr std::size_t table_column_count = 8;

std::string trimmed(const std::string& text) {
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trimmed(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();  // getline drops a last empty field
  return fields;
}

std::string expected_header() {
  std::string header;
  for (const char* name : table_columns) header += (header.empty() ? "" : ",") + std::string(name);
  return header;
}

constexpr double quaternion_length_tolerance = 1e-3;

/// Where in the file a message is about: "path:line".
std::string location(const std::string& path, int line) { return path + ":" + std::to_string(line); }

double parse_field(const std::string& field, const std::string& where, std::size_t column) {
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size() || !std::isfinite(value)) {
    throw InputError(where + ": column '" + table_columns[column] + "' is not a finite number ('" +
                     field + "')");
  }
  return value;
}

PoseSample parse_row(const std::vector<std::string>& fields, const std::string& where) {
  if (fields.size() != table_column_count) {
    throw InputError(where + ": expected " + std::to_string(table_column_count) + " values (" +
                     expected_header() + "), got " + std::to_string(fields.size()));
  }
  double v[table_column_count];
  for (std::size_t c = 0; c < table_column_count; ++c) v[c] = parse_field(fields[c], where, c);
  Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
  // Rounding in the file is normalised away; a length well off 1 is no rotation's quaternion
  // (a column out of place, a scaled export) and is refused rather than guessed at.
  if (std::abs(q.norm() - 1) > quaternion_length_tolerance)
    throw InputError(where + ": the quaternion (qw,qx,qy,qz) has length " + format_number(q.norm()) +
                     ", not 1 (a rotation's quaternion is of unit length)");
  PoseSample sample;
  sample.t_s = v[0];
  sample.pose = make_pose(q.normalized(), Vec3(v[1], v[2], v[3]));
  return sample;
}

}  // namespace

std::vector<PoseSample> read_pose_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the pose table");

  std::vector<PoseSample> samples;
  bool header_seen = false;
  int line_number = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trimmed(line);  // also drops a Windows '\r'
    if (content.empty() || content.front() == '#') continue;
    const std::string where = location(path, line_number);
    const std::vector<std::string> fields = split_fields(content);

    if (!header_seen) {
      std::string header;
      for (const std::string& f : fields) header += (header.empty() ? "" : ",") + lower_case(f);
      if (header != expected_header()) {
        throw InputError(where + ": expected the header '" + expected_header() + "', got '" + content + "'");
      }
      header_seen = true;
      continue;
    }

    PoseSample sample = parse_row(fields, where);
    if (samples.empty() && sample.t_s != 0)
      throw InputError(where + ": the first row's time must be 0 s, where the run starts (got " +
                       format_number(sample.t_s) + " s)");
    if (!samples.empty() && !(sample.t_s > samples.back().t_s)) {
      throw InputError(where + ": time " + format_number(sample.t_s) + " s is not after the previous row's " +
                       format_number(samples.back().t_s) + " s");
    }
    samples.push_back(sample);
  }
  if (!header_seen) throw InputError(path + ": empty pose table (expected the header '" + expected_header() + "')");
  if (samples.empty()) throw InputError(path + ": the pose table has a header but no rows");
  return samples;
}

}  // namespace bitsim::core
