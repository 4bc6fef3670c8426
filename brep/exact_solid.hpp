#pragma once
/// @file exact_solid.hpp
/// @brief bitsim::brep: a closed solid for the exact engine (DESIGN.md, "Brep engine"). Exact
/// within each operation (CGAL, exact constructions); between operations its coordinates are
/// rounded to double so that the size of its numbers stays bounded over long runs — each
/// rounding checked to leave the solid closed and free of self-intersections, and not taken
/// where it would not (the solid then keeps its exact coordinates).
///
/// Chained booleans with inexact coordinates are known to fail (CGAL's corefinement trips on
/// the self-intersections rounding can create); kept exact without rounding, the numbers grow
/// with every operation. Rounding checked and refused where unsafe avoids both.

#include <cstddef>
#include <memory>
#include <string>

#include "core/mesh.hpp"

namespace bitsim::brep {

class ExactSolid {
public:
  /// The solid `mesh` bounds. `what` names it in errors.
  /// @throw core::InputError "<what>: ..." unless `mesh` is closed, bounds a volume and does not
  /// intersect itself.
  static ExactSolid from_mesh(const core::TriangleMesh& mesh, const std::string& what);

  ExactSolid(ExactSolid&&) noexcept;
  ExactSolid& operator=(ExactSolid&&) noexcept;
  ExactSolid(const ExactSolid&);
  ~ExactSolid();

  /// Removes `tool` from this solid; returns the volume removed (exact, then rounded). `what`
  /// names the operation in errors.
  /// @throw core::RunError "<what>: ..." when the boolean fails or its result is not a closed
  /// solid free of self-intersections; the solid is then unchanged.
  double subtract(const ExactSolid& tool, const std::string& what);

  /// The common part of this solid and `other` (both unchanged), with exact coordinates.
  /// @throw core::RunError "<what>: ..." as subtract().
  ExactSolid intersection(const ExactSolid& other, const std::string& what) const;

  /// Enclosed volume, exact then rounded, mm^3.
  double volume() const;
  std::size_t face_count() const;
  /// Whether the solid has exact coordinates: the last difference's result because rounding
  /// them to double would have broken it, or an intersection's (never rounded).
  bool kept_exact() const;
  /// The surface with coordinates rounded to double.
  core::TriangleMesh mesh() const;

  struct Impl;  ///< exact_mesh.hpp
  /// For brep's own translation units, which build solids from exact meshes (exact_mesh.hpp).
  explicit ExactSolid(std::unique_ptr<Impl> impl);

private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace bitsim::brep
