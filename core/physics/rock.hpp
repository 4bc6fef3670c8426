#pragma once
/// @file rock.hpp
/// @brief The rock a run drills: its initial shape and its layers (docs/motions.md, "The initial rock").

#include <string>
#include <vector>

#include "core/base/pose.hpp"
#include "core/mesh/mesh.hpp"
#include "core/physics/forces.hpp"

namespace bitsim::core {

enum class InitialRock {
  steady,  ///< the hole the motion leaves in steady state, every cutter just touching it (core/run/steady_hole.hpp)
  flat,    ///< half-space below the plane through the bit's lowest cutting point at t = 0 (Z = 0 for linear)
  mesh,    ///< a closed mesh read from a file
};
const char* to_string(InitialRock initial);

/// How a rock is cut and rubbed.
struct RockModels {
  CuttingModel cutting;
  HertzOptions contact;
};

/// One layer: the rock below its top plane (down to the next layer's top), with its own models.
struct RockLayer : RockModels {
  std::string name;
  double top_mm = 0;          ///< depth of the top plane below Z = 0, measured on the hole axis
  double dip_rad = 0;         ///< dip of the top plane from the horizontal
  double azimuth_rad = 0;     ///< dip direction (azimuth in W from +X toward +Y) the plane descends toward
};

struct RockOptions {
  InitialRock initial = InitialRock::steady;
  std::string mesh_file;              ///< for InitialRock::mesh
  TriangleMesh mesh;                  ///< for InitialRock::mesh: the surfaces of mesh_file, read by Case
  std::vector<RockLayer> layers;      ///< at least one; ordered by top, the first covers everything above the second
};

/// Signed height (mm) of point `p` (W) above the top plane of `layer`: positive above.
double height_above_top(const RockLayer& layer, const Vec3& p);

/// The layer containing point `p` (W): the last layer (in order) whose top plane lies above p,
/// or the first layer when p is above every top.
const RockLayer& layer_at(const RockOptions& rock, const Vec3& p);

}  // namespace bitsim::core
