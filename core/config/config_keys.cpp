/// @file config_keys.cpp
/// @brief Every config key, once: one table per options struct (the key, its unit, range and
/// one-line meaning, and the member it fills; the default is the member's inline value), put
/// together under the sections of a config. The parser, the validation and the reference all
/// read this (config_fields.hpp says how).

#include "core/config/config_keys.hpp"

#include <cmath>

#include "core/bit/bit_templates.hpp"
#include "core/motion/motion.hpp"

namespace bitsim::core::config_fields {
namespace {

using Q = Quantity;
using nlohmann::json;

// ---- bit ------------------------------------------------------------------------------------

// The rakes a cutter may have, all cutters' (bit.cutter.*) or one's (bit.cutters[].*).
const Range back_rake_range = Range::closed(-45, 60);
const Range side_rake_range = Range::closed(-45, 45);

Table<CutterDesign> cutter_table() {
  using T = CutterDesign;
  return {
      quantity<T>("diameter", &T::diameter_mm, Q::length, Range::positive(), "cutter diameter, all cutters"),
      quantity<T>("back_rake", &T::back_rake_rad, Q::angle, back_rake_range, "back rake, all cutters"),
      quantity<T>("side_rake", &T::side_rake_rad, Q::angle, side_rake_range, "side rake, all cutters"),
      quantity<T>("chamfer", &T::chamfer_size_mm, Q::length, Range::non_negative(),
                  "edge chamfer size (axial leg); 0 = sharp"),
      quantity<T>("chamfer_angle", &T::chamfer_angle_rad, Q::angle, {0, 90, true, true},
                  "edge chamfer angle from the cutter axis"),
      quantity<T>("exposure", &T::exposure_mm, Q::length, Range::non_negative(), "cutting edge above the blade top"),
      quantity<T>("table_thickness", &T::table_thickness_mm, Q::length, Range::positive(), "diamond table thickness"),
      quantity<T>("substrate_length", &T::substrate_length_mm, Q::length, Range::positive(),
                  "carbide substrate length"),
  };
}

Table<ProfileDesign> profile_table() {
  using T = ProfileDesign;
  return {
      quantity<T>("cone_angle", &T::cone_angle_rad, Q::angle, {0, 60, false, true},
                  "cone line angle below the horizontal"),
      quantity<T>("nose_radius", &T::nose_radius_mm, Q::length, Range::positive(), "nose arc radius"),
      quantity<T>("nose_position", &T::nose_position_mm, Q::length, Range::positive(), "radial position of the nose"),
      quantity<T>("shoulder_radius", &T::shoulder_radius_mm, Q::length, Range::positive(), "shoulder arc radius"),
      quantity<T>("gauge_length", &T::gauge_length_mm, Q::length, Range::positive(), "axial length of the gauge"),
  };
}

Table<GaugeDesign> gauge_table() {
  using T = GaugeDesign;
  return {
      quantity<T>("relief", &T::relief_mm, Q::length, Range::non_negative(), "gauge pads' radial relief under the gauge radius"),
      quantity<T>("angular_width", &T::angular_width_rad, Q::angle, {0, 90, true, true}, "gauge pad width about the axis"),
      quantity<T>("thickness", &T::thickness_mm, Q::length, Range::positive(), "gauge pad radial thickness"),
  };
}

// The keys of a template's design (bit.cutter.*, bit.profile.*, bit.gauge.*): unset, one keeps the
// template's value and echoes it (to 9 decimals, so that it reads back the same); set, it
// replaces it. A bit file has no design to override.
template <class S, class Part>
Table<BitSource> template_keys(const std::string& prefix, Part part, const Table<S>& keys) {
  Table<BitSource> out = defaulted_elsewhere(nested<BitSource, S>(prefix, part, keys), "template");
  for (Field<BitSource>& f : out) {
    f.fill = [fill = f.fill, read = f.read](BitSource& bit, json& value, const std::string& key,
                                            const ConfigSource& source) {
      if (bit.template_name.empty()) {
        if (!value.is_null()) source.fail(key, "overrides a template's design and cannot be used with bit.file");
      } else if (value.is_null()) {
        value = std::round(read(bit).get<double>() * 1e9) / 1e9;
      } else {
        fill(bit, value, key, source);
      }
    };
  }
  return out;
}

// One entry of bit.cutters: which cutter, and what it takes instead of the layout's values.
Table<CutterEdit> cutter_edit_table() {
  using T = CutterEdit;
  Table<T> choose = defaulted_elsewhere(
      Table<T>{
          number<T>("id", &T::id, Range::positive(), "the cutter's id (as `bitsim bit` prints it)"),
          number<T>("blade", &T::blade, Range::positive(), "or its blade ..."),
          number<T>("row", &T::row, Range::positive(), "... and row, its rank on the blade from the centre"),
      },
      "none");
  Table<T> values = defaulted_elsewhere(
      Table<T>{
          quantity<T>("radius", &T::radius_mm, Q::length, Range::non_negative(),
                      "radius of its face centre: the cutter moved along the profile to it"),
          quantity<T>("height", &T::height_mm, Q::length, {},
                      "or height (Z) of its face centre, up the nose, shoulder and gauge"),
          quantity<T>("exposure", &T::exposure_mm, Q::length, Range::non_negative(),
                      "its cutting edge above the blade top"),
          quantity<T>("profile_angle", &T::profile_angle_rad, Q::angle, Range::closed(-90, 90),
                      "the normal it stands on, from -Z toward +r, instead of the profile's"),
          quantity<T>("back_rake", &T::back_rake_rad, Q::angle, back_rake_range, "its back rake"),
          quantity<T>("side_rake", &T::side_rake_rad, Q::angle, side_rake_range, "its side rake"),
          quantity<T>("diameter", &T::diameter_mm, Q::length, Range::positive(), "its diameter"),
          quantity<T>("chamfer", &T::chamfer_size_mm, Q::length, Range::non_negative(), "its chamfer size"),
      },
      "the layout's");
  append(choose, values);
  return choose;
}

Field<BitSource> cutter_edits() {
  Field<BitSource> list;
  list.spec = spec_of("cutters", ValueKind::list, json::array(), {},
                      "edits of single cutters of the template's layout, applied in order; an edited cutter "
                      "keeps its id and row");
  const Table<CutterEdit> entry = cutter_edit_table();
  for (const Field<CutterEdit>& f : entry) list.entries.push_back(f.spec);
  list.fill = [entry](BitSource& bit, json& value, const std::string& key, const ConfigSource& source) {
    if (value.empty()) return;
    if (bit.template_name.empty()) source.fail(key, "edits a template's cutters and cannot be used with bit.file");
    for (std::size_t i = 0; i < value.size(); ++i) {
      CutterEdit edit;
      edit.key = source.name + ": " + key + "." + std::to_string(i);
      for (const Field<CutterEdit>& f : entry)
        if (value[i].contains(f.spec.path))
          f.fill(edit, value[i][f.spec.path], key + "." + std::to_string(i) + "." + f.spec.path, source);
      bit.design.cutter_edits.push_back(edit);
    }
  };
  return list;
}

Table<BitSource> bit_table() {
  Table<BitSource> t;
  Field<BitSource> name = text<BitSource>(
      "template", "built-in parametric bit", [](BitSource& bit, json& value, const std::string&, const ConfigSource&) {
        if (value.is_null()) return;  // bit.file given
        bit.template_name = value.get<std::string>();
        bit.design = template_design(bit.template_name);
      });
  name.spec.kind = ValueKind::choice;
  name.spec.choices = template_names();
  name.spec.default_value = name.spec.choices.front();
  t.push_back(name);
  t.push_back(text<BitSource>("file", "bit file (JSON naming parts, roles and meshes) used instead of the template",
                              [](BitSource& bit, json& value, const std::string&, const ConfigSource& source) {
                                bit.file = source.file(value.get<std::string>());
                              }));
  append(t, template_keys<CutterDesign>("cutter.", [](auto& b) -> auto& { return b.design.cutter; }, cutter_table()));
  append(t, template_keys<ProfileDesign>("profile.", [](auto& b) -> auto& { return b.design.profile; },
                                         profile_table()));
  append(t, template_keys<GaugeDesign>("gauge.", [](auto& b) -> auto& { return b.design.gauge; }, gauge_table()));
  t.push_back(cutter_edits());  // after bit.template, which resets the design
  return t;
}

// ---- motion ---------------------------------------------------------------------------------

Table<MotionOptions> motion_table() {
  using T = MotionOptions;
  return {
      alternative<T>("type", "prescribed bit motion"),
      // Bounded where no drilling goes (fast turbines turn at some 1,500 rpm; 300 m/h is a very
      // fast rate), so that a value off by orders of magnitude is refused, not run.
      quantity<T>("rop", &Penetration::rop_mm_s, Q::rop, Range::closed(0, 1000), "rate of penetration along the hole"),
      quantity<T>("rpm", &BitSpeed::rotation_rate_rad_s, Q::rotation_rate, {0, 10000, true, false}, "bit speed"),
      quantity<T>("tilt", &BuildOptions::tilt_rad, Q::angle, Range::closed(0, 10),
                  "bit tilt from the hole axis toward the build direction"),
      quantity<T>("build_rate", &BuildOptions::build_rate_rad_per_mm, Q::curvature, Range::non_negative(),
                  "build rate of the hole path"),
      quantity<T>("build_direction", &BuildOptions::build_direction_rad, Q::angle, Range::closed(-360, 360),
                  "azimuth of the build, from +X toward +Y, that walk angles are measured from"),
      quantity<T>("straight_length", &KickoffOptions::straight_length_mm, Q::length, Range::non_negative(),
                  "straight hole before the curve"),
      quantity<T>("string_rpm", &MotorOptions::string_rate_rad_s, Q::rotation_rate, Range::non_negative(),
                  "string speed about the hole axis"),
      quantity<T>("motor_rpm", &MotorOptions::motor_rate_rad_s, Q::rotation_rate, Range::non_negative(),
                  "rotor speed of the bit relative to the housing"),
      quantity<T>("bend_angle", &MotorOptions::bend_angle_rad, Q::angle, Range::closed(0, 5), "housing bend"),
      quantity<T>("bend_distance", &MotorOptions::bend_distance_mm, Q::length, Range::positive(),
                  "bend to bit face centre"),
      quantity<T>("whirl_radius", &WhirlOptions::whirl_radius_mm, Q::length, Range::non_negative(),
                  "orbit radius of the bit centre"),
      quantity<T>("whirl_rate", &WhirlOptions::whirl_rate_rad_s, Q::rotation_rate, {},
                  "orbit rate, negative = backward whirl"),
      quantity<T>("depth", &LinearOptions::depth_mm, Q::length, Range::positive(),
                  "depth of cut below the rock surface"),
      quantity<T>("speed", &LinearOptions::speed_mm_s, Q::speed, Range::positive(), "cutting speed"),
      quantity<T>("length", &LinearOptions::length_mm, Q::length, Range::positive(), "length of rock crossed"),
      quantity<T>("radius", &VtlOptions::radius_mm, Q::length, Range::positive(), "radius of the cut on the rock disk"),
      quantity<T>("depth_per_rev", &VtlOptions::depth_per_rev_mm, Q::length, Range::non_negative(),
                  "depth advanced per disk revolution"),
      text<T>("file", "CSV of t,x,y,z,qw,qx,qy,qz (table)",
              [](T& motion, json& value, const std::string& key, const ConfigSource& source) {
                auto* table = std::get_if<TableOptions>(&motion);
                if (!table) return;
                const std::string file = value.get<std::string>();
                if (file.empty()) source.fail(key, "required when motion.type is 'table'");
                table->samples = read_pose_table(source.file(file));
              }),
  };
}

// ---- rock -----------------------------------------------------------------------------------

Table<CuttingModel> cutting_table() {
  using T = CuttingModel;
  return {
      alternative<T>("type", "cutting model"),
      quantity<T>("epsilon", &CuttingCommon::epsilon_MPa, Q::stress, Range::positive(),
                  "intrinsic specific energy of the rock (about its UCS for sharp cutters)"),
      number<T>("zeta", &DetournayOptions::zeta, Range::non_negative(),
                "ratio of normal to tangential cutting force, tan(theta + psi)"),
      quantity<T>("wear_flat_area", &CuttingCommon::wear_flat_area_mm2, Q::area, Range::non_negative(),
                  "wear flat area per cutter; 0 = sharp"),
      quantity<T>("contact_stress", &CuttingCommon::contact_stress_MPa, Q::stress, Range::non_negative(),
                  "normal stress sigma on the wear flat"),
      number<T>("flat_friction", &CuttingCommon::flat_friction, Range::non_negative(),
                "friction coefficient mu on the wear flat"),
      number<T>("interface_friction", &GerbaudOptions::interface_friction, Range::non_negative(),
                "cutter/rock friction coefficient on the cutter face"),
      number<T>("chamfer_factor", &GerbaudOptions::chamfer_factor, Range::non_negative(),
                "scale of the chamfer term"),
  };
}

Table<HertzOptions> contact_table() {
  using T = HertzOptions;
  return {
      fixed_choice<T>("type", "hertz", "contact model"),
      quantity<T>("young", &T::young_MPa, Q::stress, Range::positive(), "Young's modulus E of the rock"),
      number<T>("poisson", &T::poisson, {0.0, 0.5, false, true}, "Poisson ratio of the rock"),
      number<T>("friction", &T::friction, Range::non_negative(), "bit/rock sliding friction coefficient"),
  };
}

Table<RockModels> models_table() {
  Table<RockModels> t = nested<RockModels, CuttingModel>("cutting.", [](auto& m) -> auto& { return m.cutting; },
                                                        cutting_table());
  append(t, nested<RockModels, HertzOptions>("contact.", [](auto& m) -> auto& { return m.contact; }, contact_table()));
  return t;
}

Table<RockLayer> layer_table() {
  using T = RockLayer;
  Table<T> t{
      text<T>("name", "layer name",
              [](T& layer, json& value, const std::string&, const ConfigSource&) { layer.name = value.get<std::string>(); }),
      quantity<T>("top", &T::top_mm, Q::length, {}, "depth of the layer's top plane below Z = 0, on the hole axis"),
      quantity<T>("dip", &T::dip_rad, Q::angle, {0, 90, false, true}, "dip of the top plane"),
      quantity<T>("azimuth", &T::azimuth_rad, Q::angle, Range::closed(-360, 360), "dip direction, from +X toward +Y"),
  };
  // A layer's models default to the models.* values (config.cpp merges them in).
  append(t, defaulted_elsewhere(nested<T, RockModels>("", [](auto& layer) -> auto& { return layer; }, models_table()),
                                "models.*"));
  return t;
}

Table<RockOptions> rock_table() {
  using T = RockOptions;
  Field<T> layers;
  layers.spec = spec_of("layers", ValueKind::list, json::array(), {},
                        "rock layers, shallowest first; empty = homogeneous rock with the models.* values");
  const Table<RockLayer> entry = layer_table();
  for (const Field<RockLayer>& f : entry) layers.entries.push_back(f.spec);
  layers.fill = [entry](T& rock, json& value, const std::string& key, const ConfigSource& source) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      RockLayer layer;
      fill_from(layer, entry, value[i], key + "." + std::to_string(i) + ".", source);
      rock.layers.push_back(layer);
    }
  };
  // The motion's, resolved where the config is read (config.cpp).
  Table<T> initial = defaulted_elsewhere(
      Table<T>{choice<T>("initial", &T::initial,
                         {{"steady", InitialRock::steady}, {"flat", InitialRock::flat}, {"mesh", InitialRock::mesh}},
                         "initial rock: the hole the motion leaves in steady state (motions that drill a hole), a "
                         "flat top the bit just touches at t = 0 (for linear, Z = 0, which motion.depth is measured "
                         "from), or a mesh")},
      "`steady`; `flat` for linear, vtl, table");
  return {
      initial.front(),
      text<T>("mesh", "closed rock mesh (STL/OBJ/PLY) for rock.initial = mesh",
              [](T& rock, json& value, const std::string&, const ConfigSource& source) {
                rock.mesh_file = source.file(value.get<std::string>());
              }),
      layers,
  };
}

// ---- run and engines ------------------------------------------------------------------------

Table<RunOptions> run_table() {
  using T = RunOptions;
  return {
      number<T>("warmup_revolutions", &T::warmup_revolutions, Range::non_negative(),
                "revolutions simulated before measuring"),
      number<T>("revolutions", &T::revolutions, Range::positive(), "measured revolutions"),
      quantity<T>("step_deg", &T::step_rad, Q::angle, {0, 30, true, false}, "bit rotation per step"),
      quantity<T>("step_mm", &T::step_mm, Q::length, Range::positive(), "travel per step of a linear pass"),
      quantity<T>("max_memory", &T::max_memory_gb, Q::memory, Range::non_negative(),
                  "a run estimated to need more memory is refused before it starts; 0: the memory available "
                  "when it starts (free memory, or a lower cgroup or ulimit cap)"),
  };
}

// Both engines' warm-up key.
constexpr const char* warmup_meaning =
    "warm-up steps: only the rock they remove taken out (their rows left blank), or measured";

Table<VoxelOptions> voxel_table() {
  using T = VoxelOptions;
  return {
      quantity<T>("size", &T::size_mm, Q::length, Range::positive(), "voxel edge length"),
      number<T>("band", &T::band_voxels, Range::closed(2, 64), "narrow-band half-width, voxels"),
      choice<T>("warmup", &T::measure_warmup, {{"remove", false}, {"measure", true}}, warmup_meaning),
  };
}

Table<BrepOptions> brep_table() {
  using T = BrepOptions;
  return {
      quantity<T>("tolerance", &T::tolerance_mm, Q::length, Range::positive(), "sagitta tolerance of rotating sweeps"),
      choice<T>("warmup", &T::measure_warmup, {{"remove", false}, {"measure", true}}, warmup_meaning),
  };
}

template <class S, class Part>
void add_section(Table<Config>& table, const std::string& section, Part part, const Table<S>& keys) {
  append(table, nested<Config, S>(section + ".", part, keys));
}

}  // namespace

const Table<Config>& config_table() {
  static const Table<Config> table = [] {
    Table<Config> t;
    add_section(t, "bit", [](auto& c) -> auto& { return c.bit; }, bit_table());
    add_section(t, "motion", [](auto& c) -> auto& { return c.motion; }, motion_table());
    add_section(t, "rock", [](auto& c) -> auto& { return c.rock; }, rock_table());
    add_section(t, "models", [](auto& c) -> auto& { return c.models; }, models_table());
    add_section(t, "run", [](auto& c) -> auto& { return c.run; }, run_table());
    add_section(t, "voxel", [](auto& c) -> auto& { return c.voxel; }, voxel_table());
    add_section(t, "brep", [](auto& c) -> auto& { return c.brep; }, brep_table());
    return t;
  }();
  return table;
}

}  // namespace bitsim::core::config_fields
