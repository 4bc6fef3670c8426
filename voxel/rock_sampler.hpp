#pragma once
/// @file rock_sampler.hpp
/// @brief Internal to bitsim::voxel: trilinear interpolation of the rock's distance at world
/// points, the inner loop of the contact measures.
///
/// Same values as openvdb::tools::BoxSampler through an accessor, but the eight corners are
/// read straight from the buffers of the leaves they lie in (one leaf 7 times in 8 along each
/// axis), or are the one value of the tile that covers a leaf-sized cell, instead of coming
/// from eight tree lookups. Leaves keep a meaningful value (+-background) in their inactive
/// voxels, so the buffer is read whole.

#include <array>
#include <cmath>
#include <limits>

#include "voxel/level_set.hpp"

namespace bitsim::voxel {

class RockSampler {
public:
  RockSampler(const Grid& rock, const VoxelFrame& frame)
      : accessor_(rock.getConstAccessor()), h_(frame.h), inverse_h_(1.0 / frame.h) {}

  double operator()(const core::Vec3& world) {
    Corners c;
    read(world, c);
    return interpolate(c.value, c.u, c.v, c.w);
  }

  /// The value at `world` and its gradient there (per mm), of the same trilinear interpolation.
  double operator()(const core::Vec3& world, core::Vec3& gradient) {
    Corners c;
    read(world, c);
    const double value = interpolate(c.value, c.u, c.v, c.w, &gradient);
    gradient *= inverse_h_;
    return value;
  }

  /// How far the 4 x 4 x 4 voxels about `world` (the cell holding it and one more each way)
  /// stray from the plane that fits them best by least squares: the largest |value - plane|,
  /// mm. Zero where the rock's distance is linear over them (plane rock); at least what
  /// interpolation over-reads the distance to a sharp edge of the rock through the cell by
  /// (docs/voxel-engine.md, "Flags").
  double misfit_from_plane(const core::Vec3& world) {
    const int i = static_cast<int>(std::floor(world.x() * inverse_h_)) - 1;
    const int j = static_cast<int>(std::floor(world.y() * inverse_h_)) - 1;
    const int k = static_cast<int>(std::floor(world.z() * inverse_h_)) - 1;
    std::array<double, 64> value;
    double mean = 0;
    core::Vec3 slope = core::Vec3::Zero();
    for (int n = 0; n < 64; ++n) {
      const int a = n >> 4, b = (n >> 2) & 3, c = n & 3;
      value[n] = voxel(i + a, j + b, k + c);
      mean += value[n];
      slope += value[n] * core::Vec3(a - 1.5, b - 1.5, c - 1.5);
    }
    // Offsets -1.5 .. 1.5 each way: the normal equations are diagonal, each sum of squares 80.
    mean /= 64;
    slope /= 80;
    double misfit = 0;
    for (int n = 0; n < 64; ++n) {
      const core::Vec3 offset((n >> 4) - 1.5, ((n >> 2) & 3) - 1.5, (n & 3) - 1.5);
      misfit = std::max(misfit, std::abs(value[n] - mean - slope.dot(offset)));
    }
    return misfit;
  }

  /// A distance from `world` to the rock that the voxels prove: the most any of the 4 x 4 x 4
  /// voxels about it (the cell holding it and one more each way) leaves, its value less how far
  /// it is (the distance is 1-Lipschitz), mm. Sound wherever the voxels do not overstate the
  /// distance, as the rock's do not in air (docs/voxel-engine.md, "Flags"); unlike the
  /// interpolation it does not read over at a sharp edge of the rock.
  double proven_distance(const core::Vec3& world) {
    const double x = world.x() * inverse_h_, y = world.y() * inverse_h_, z = world.z() * inverse_h_;
    const int i = static_cast<int>(std::floor(x)) - 1, j = static_cast<int>(std::floor(y)) - 1,
              k = static_cast<int>(std::floor(z)) - 1;
    double proven = -std::numeric_limits<double>::infinity();
    for (int n = 0; n < 64; ++n) {
      const int a = n >> 4, b = (n >> 2) & 3, c = n & 3;
      const double dx = x - (i + a), dy = y - (j + b), dz = z - (k + c);
      proven = std::max(proven, voxel(i + a, j + b, k + c) - h_ * std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    return proven;
  }

  const Grid::ConstAccessor& accessor() const { return accessor_; }

private:
  // The eight voxels around a point: their values, ordered (x, y, z) = (n >> 2, (n >> 1) & 1,
  // n & 1), the first one's index and the point's place among them (each of u, v, w in [0, 1)).
  struct Corners {
    std::array<double, 8> value;
    int i, j, k;
    double u, v, w;
  };

  void read(const core::Vec3& world, Corners& out) {
    const double x = world.x() * inverse_h_, y = world.y() * inverse_h_, z = world.z() * inverse_h_;
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const int i = static_cast<int>(fx), j = static_cast<int>(fy), k = static_cast<int>(fz);
    out.i = i, out.j = j, out.k = k;
    out.u = x - fx, out.v = y - fy, out.w = z - fz;
    constexpr int last = static_cast<int>(Leaf::DIM) - 1;
    constexpr int log2 = static_cast<int>(Leaf::LOG2DIM);
    const int li = i & last, lj = j & last, lk = k & last;
    if (li != last && lj != last && lk != last) {
      // All eight corners in one leaf-sized cell (the common case, written out).
      const Cell& cell = cell_at(i, j, k);
      if (!cell.data) {  // within one tile: one value throughout
        out.value.fill(cell.tile);
        return;
      }
      constexpr int dy = 1 << log2, dx = 1 << (2 * log2);
      const float* d = cell.data + (li << (2 * log2)) + (lj << log2) + lk;
      out.value = {d[0], d[1], d[dy], d[dy + 1], d[dx], d[dx + 1], d[dx + dy], d[dx + dy + 1]};
      return;
    }
    // Otherwise, along an axis where the first corner is on the cell's last voxel, the second
    // lies in the next cell: up to 2 x 2 x 2 cells, each a leaf or one tile value.
    const int ni = li == last ? 2 : 1, nj = lj == last ? 2 : 1, nk = lk == last ? 2 : 1;
    const float* data[2][2][2] = {};
    float tile[2][2][2] = {};
    for (int a = 0; a < ni; ++a)
      for (int b = 0; b < nj; ++b)
        for (int c = 0; c < nk; ++c) {
          const Cell& cell = cell_at(i + a, j + b, k + c);
          data[a][b][c] = cell.data;
          tile[a][b][c] = cell.tile;
        }
    for (int n = 0; n < 8; ++n) {
      const int di = n >> 2, dj = (n >> 1) & 1, dk = n & 1;
      // Which cell the corner is in, and its place in that cell's buffer (x-major).
      const int a = di & (ni - 1), b = dj & (nj - 1), c = dk & (nk - 1);
      const int offset = (((li + di) & last) << (2 * log2)) + (((lj + dj) & last) << log2) + ((lk + dk) & last);
      out.value[n] = data[a][b][c] ? data[a][b][c][offset] : tile[a][b][c];
    }
  }

  // The value of voxel (i, j, k).
  double voxel(int i, int j, int k) {
    constexpr int last = static_cast<int>(Leaf::DIM) - 1;
    constexpr int log2 = static_cast<int>(Leaf::LOG2DIM);
    const Cell& cell = cell_at(i, j, k);
    return cell.data ? cell.data[((i & last) << (2 * log2)) + ((j & last) << log2) + (k & last)] : cell.tile;
  }

  // A leaf-sized cell: its leaf's values, or the value of the tile covering it.
  struct Cell {
    Coord origin = Coord::max();
    const float* data = nullptr;  ///< the leaf's buffer; null: a tile
    float tile = 0;
  };

  // The cell holding voxel (i, j, k), through a small direct-mapped cache of cells: the
  // points a contact part's samples read in turn come from a handful of leaves, which the
  // accessor's one-leaf cache keeps evicting.
  const Cell& cell_at(int i, int j, int k) {
    constexpr int mask = ~(static_cast<int>(Leaf::DIM) - 1);
    const Coord origin(i & mask, j & mask, k & mask);
    const unsigned slot = (static_cast<unsigned>(origin.x() >> Leaf::LOG2DIM) * 1u +
                           static_cast<unsigned>(origin.y() >> Leaf::LOG2DIM) * 3u +
                           static_cast<unsigned>(origin.z() >> Leaf::LOG2DIM) * 5u) % cache_size;
    Cell& cell = cache_[slot];
    if (cell.origin != origin) {
      cell.origin = origin;
      const Leaf* leaf = accessor_.probeConstLeaf(origin);
      cell.data = leaf ? leaf_values(*leaf) : nullptr;
      cell.tile = leaf ? 0.0f : accessor_.getValue(origin);
      if (cell.data) prefetch_values(cell.data);  // the next reads are mostly in this leaf
    }
    return cell;
  }

  static constexpr unsigned cache_size = 16;

  // Trilinear interpolation of corners ordered (x, y, z) = (n >> 2, (n >> 1) & 1, n & 1), and
  // where asked its gradient in (u, v, w), per cell.
  static double interpolate(const std::array<double, 8>& c, double u, double v, double w,
                            core::Vec3* gradient = nullptr) {
    const double c00 = c[0] + w * (c[1] - c[0]), c01 = c[2] + w * (c[3] - c[2]);
    const double c10 = c[4] + w * (c[5] - c[4]), c11 = c[6] + w * (c[7] - c[6]);
    const double c0 = c00 + v * (c01 - c00), c1 = c10 + v * (c11 - c10);
    if (gradient) {
      const double w0 = (c[1] - c[0]) + v * ((c[3] - c[2]) - (c[1] - c[0]));
      const double w1 = (c[5] - c[4]) + v * ((c[7] - c[6]) - (c[5] - c[4]));
      *gradient = core::Vec3(c1 - c0, (c01 - c00) + u * ((c11 - c10) - (c01 - c00)), w0 + u * (w1 - w0));
    }
    return c0 + u * (c1 - c0);
  }

  Grid::ConstAccessor accessor_;
  double h_, inverse_h_;
  std::array<Cell, cache_size> cache_{};
};

}  // namespace bitsim::voxel
