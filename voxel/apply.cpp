// Writing a step's carvings into the rock (carve.hpp). Each carving's changes come leaf by leaf
// (the carver visits each leaf once, and lists the runs), so the step's changes split into runs
// of one carving in one leaf. The leaves are made first, serially (the only change to the
// tree's structure); then every leaf takes its runs in carving order, the leaves in parallel.
// What a later carving gives back where an earlier one got to a voxel first is rare: it is
// gathered per leaf and added to the carvings' records afterwards, in the order the one-by-one
// writing would add it, so the sums come out the same to the last bit.
#include <algorithm>

#include <tbb/parallel_for.h>

#include "voxel/carve.hpp"

namespace bitsim::voxel {
namespace {

struct Run {
  Leaf* leaf = nullptr;
  std::uint32_t carving = 0;
  std::uint32_t begin = 0, end = 0;  ///< [begin, end) of the carving's changes
};

// A volume handed back by carving `carving` at its change `change`.
struct Giveback {
  std::uint32_t carving = 0, change = 0;
  double volume_mm3 = 0;
  std::uint8_t region = 0;
};

std::vector<Run> leaf_runs(Grid& rock, const std::vector<Carving>& carvings) {
  std::vector<Run> runs;
  auto& tree = rock.tree();
  for (std::size_t i = 0; i < carvings.size(); ++i)
    for (const LeafRun& leaf : carvings[i].leaves)
      // touchLeaf keeps the values and states of a tile it splits.
      runs.push_back({tree.touchLeaf(leaf.origin), static_cast<std::uint32_t>(i), leaf.begin, leaf.end});
  // Leaf by leaf, each leaf's runs still in carving order.
  std::stable_sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.leaf < b.leaf; });
  return runs;
}

}  // namespace

void apply(Grid& rock, std::vector<Carving>& carvings, const VoxelFrame& frame) {
  const std::vector<Run> runs = leaf_runs(rock, carvings);
  std::vector<std::size_t> leaf_start;  // where each leaf's runs begin
  for (std::size_t r = 0; r < runs.size(); ++r)
    if (r == 0 || runs[r].leaf != runs[r - 1].leaf) leaf_start.push_back(r);
  leaf_start.push_back(runs.size());

  const double eps = frame.eps();
  const double voxel_volume = frame.h * frame.h * frame.h;
  const float bg = frame.background;
  std::vector<std::vector<Giveback>> givebacks(leaf_start.size() - 1);
  tbb::parallel_for(std::size_t(0), leaf_start.size() - 1, [&](std::size_t l) {
    for (std::size_t r = leaf_start[l]; r < leaf_start[l + 1]; ++r) {
      const Run& run = runs[r];
      // The leaf's values and active states, written straight (the leaf's setters check on
      // every call that the buffer is loaded).
      float* values = run.leaf->buffer().data();
      auto& active = run.leaf->getValueMask();
      const std::vector<VoxelChange>& changes = carvings[run.carving].changes;
      for (std::uint32_t k = run.begin; k < run.end; ++k) {
        const VoxelChange& c = changes[k];
        const openvdb::Index offset = Leaf::coordToOffset(c.ijk);
        const float current = values[offset];
        float phi = c.phi_new;
        if (current != c.phi_old) {
          // An earlier carving of this step already went through this voxel (neighbouring
          // kerfs overlap in the band): the rock is the larger value, and the volume that
          // carving removed first is not this one's.
          phi = std::max(current, c.phi_new);
          const double credited = inside_fraction(c.phi_old, eps) - inside_fraction(c.phi_new, eps);
          const double removed_here = inside_fraction(current, eps) - inside_fraction(phi, eps);
          const double volume = (std::max(0.0, removed_here) - std::max(0.0, credited)) * voxel_volume;
          givebacks[l].push_back({run.carving, k, volume, c.region});
        }
        const bool in_band = phi < bg;
        values[offset] = in_band ? phi : bg;
        active.set(offset, in_band);
      }
    }
  });

  std::vector<Giveback> all;
  for (const std::vector<Giveback>& g : givebacks) all.insert(all.end(), g.begin(), g.end());
  std::sort(all.begin(), all.end(), [](const Giveback& a, const Giveback& b) {
    return a.carving != b.carving ? a.carving < b.carving : a.change < b.change;
  });
  for (const Giveback& g : all) {
    Carving& carving = carvings[g.carving];
    carving.cut.removed_volume_mm3 += g.volume_mm3;
    carving.cut.region_volume_mm3[g.region] += g.volume_mm3;
    carving.giveback_moment += g.volume_mm3 * frame.centre(carving.changes[g.change].ijk);
  }
}

}  // namespace bitsim::voxel
