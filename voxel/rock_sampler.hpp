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

  /// The 4 x 4 x 4 voxels about a point (the cell holding it and one more each way), and what
  /// they say of the interpolation there (docs/voxel-engine.md, "Flags"), mm.
  class Block {
  public:
    /// Whether the voxels stray from the plane that fits them best by least squares by less than
    /// `bound` everywhere (their misfit, the largest |value - plane|, is below it). The misfit is
    /// zero where the rock's distance is linear over them (plane rock), and at least what
    /// interpolation over-reads the distance to a sharp edge of the rock through the cell by.
    bool fits_plane_within(double bound) const { return bound > 0 && misfit() < bound; }

    /// The distance to the rock the voxels prove: the most any of them leaves, its value less how
    /// far it is from the point (the distance is 1-Lipschitz). Sound wherever the voxels do not
    /// overstate the distance, as the rock's do not in air; unlike the interpolation it does not
    /// read over at an edge.
    double proven_distance() const {
      double proven = -std::numeric_limits<double>::infinity();
      for (int n = 0; n < 64; ++n) proven = std::max(proven, value_[n] - std::sqrt(distance2(n)));
      return proven;
    }

    /// Whether proven_distance() > margin, without its square roots.
    bool proves_more_than(double margin) const {
      bool proven = false;
      for (int n = 0; n < 64; ++n) {
        const double left = value_[n] - margin;
        proven |= (left > 0) & (left * left > distance2(n));
      }
      return proven;
    }

  private:
    friend class RockSampler;
    // A voxel's offset from the block's centre along one axis, per voxel: index 0 - 3 -> -1.5 .. 1.5.
    static constexpr double axis_offset[4] = {-1.5, -0.5, 0.5, 1.5};
    // The largest |value - plane| over the voxels, the plane the least-squares one about the
    // block's centre. With offsets -1.5 .. 1.5 each way its normal equations are diagonal (each
    // sum of squares 80) and separate by axis: the mean, and each slope from the sums over the
    // voxels' planes across that axis. Written without branches so that it vectorises.
    double misfit() const {
      double across_x[4] = {}, across_y[4] = {}, across_z[4] = {};
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          for (int c = 0; c < 4; ++c) {
            const double v = value_[16 * a + 4 * b + c];
            across_x[a] += v;
            across_y[b] += v;
            across_z[c] += v;
          }
      double mean = 0, sx = 0, sy = 0, sz = 0;
      for (int a = 0; a < 4; ++a) {
        mean += across_x[a];
        sx += axis_offset[a] * across_x[a];
        sy += axis_offset[a] * across_y[a];
        sz += axis_offset[a] * across_z[a];
      }
      mean /= 64;
      double along_x[4], along_y[4], along_z[4];
      for (int a = 0; a < 4; ++a) {
        along_x[a] = mean + sx / 80 * axis_offset[a];
        along_y[a] = sy / 80 * axis_offset[a];
        along_z[a] = sz / 80 * axis_offset[a];
      }
      // The largest of the 64 in four running maxima (the order a maximum is taken in changes
      // nothing), not one chain of 64 each waiting on the one before.
      double largest[4] = {};
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          for (int c = 0; c < 4; ++c)
            largest[c] = std::max(largest[c], std::abs(value_[16 * a + 4 * b + c] - (along_x[a] + along_y[b] + along_z[c])));
      return std::max(std::max(largest[0], largest[1]), std::max(largest[2], largest[3]));
    }
    double distance2(int n) const {
      const double dx = du_[n >> 4], dy = dv_[(n >> 2) & 3], dz = dw_[n & 3];
      return dx + dy + dz;
    }
    std::array<double, 64> value_;  ///< voxel (i + a, j + b, k + c) at n = 16 a + 4 b + c
    std::array<double, 4> du_, dv_, dw_;  ///< squared distances (mm) along each axis to the voxels' planes
  };

  /// The 4 x 4 x 4 voxels about `world`.
  Block block(const core::Vec3& world) {
    const double x = world.x() * inverse_h_, y = world.y() * inverse_h_, z = world.z() * inverse_h_;
    const int i = static_cast<int>(std::floor(x)) - 1, j = static_cast<int>(std::floor(y)) - 1,
              k = static_cast<int>(std::floor(z)) - 1;
    Block out;
    for (int a = 0; a < 4; ++a) {
      out.du_[a] = (x - (i + a)) * (x - (i + a)) * h_ * h_;
      out.dv_[a] = (y - (j + a)) * (y - (j + a)) * h_ * h_;
      out.dw_[a] = (z - (k + a)) * (z - (k + a)) * h_ * h_;
    }
    // The 4 voxels along an axis lie in one leaf-sized cell or two: each cell (up to 2 x 2 x 2)
    // is looked up once, its buffer (or tile value) kept, and every voxel read from its own.
    constexpr int last = static_cast<int>(Leaf::DIM) - 1;
    int cell_of[3][4], offset_of[3][4];  // per axis and voxel: which cell (0, 1), its term of leaf_offset
    for (int a = 0; a < 4; ++a) {
      cell_of[0][a] = ((i + a) & ~last) != (i & ~last);
      cell_of[1][a] = ((j + a) & ~last) != (j & ~last);
      cell_of[2][a] = ((k + a) & ~last) != (k & ~last);
      offset_of[0][a] = leaf_offset(i + a, 0, 0);
      offset_of[1][a] = leaf_offset(0, j + a, 0);
      offset_of[2][a] = leaf_offset(0, 0, k + a);
    }
    const float* data[8];
    float tile[8];
    for (int a = 0; a <= cell_of[0][3]; ++a)
      for (int b = 0; b <= cell_of[1][3]; ++b)
        for (int c = 0; c <= cell_of[2][3]; ++c) {
          const Cell& cell = cell_at(i + 3 * a, j + 3 * b, k + 3 * c);
          data[4 * a + 2 * b + c] = cell.data;
          tile[4 * a + 2 * b + c] = cell.tile;
        }
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int c = 0; c < 4; ++c) {
          const int n = 4 * cell_of[0][a] + 2 * cell_of[1][b] + cell_of[2][c];
          out.value_[16 * a + 4 * b + c] =
              data[n] ? data[n][offset_of[0][a] + offset_of[1][b] + offset_of[2][c]] : tile[n];
        }
    return out;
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
      const float* d = cell.data + leaf_offset(i, j, k);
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
      out.value[n] = data[a][b][c] ? data[a][b][c][leaf_offset(i + di, j + dj, k + dk)] : tile[a][b][c];
    }
  }

  // Where voxel (i, j, k) lies in its leaf's buffer (x-major).
  static int leaf_offset(int i, int j, int k) {
    constexpr int last = static_cast<int>(Leaf::DIM) - 1;
    constexpr int log2 = static_cast<int>(Leaf::LOG2DIM);
    return ((i & last) << (2 * log2)) + ((j & last) << log2) + (k & last);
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
