#pragma once
/// @file chord_search.hpp
/// @brief Internal to bitsim::voxel: the batched cutting-plane search for the least distance of
/// a convex piece along many chords at once (carve.cpp), written once for every shape
/// (table_sdf.hpp), which supplies only the distance.
///
/// A chord runs from a point's position at one substep pose (a) to the next (b), in the piece's
/// frame; the piece's distance is convex along it. Two tangents, at the ends of the bracket that
/// holds the minimum, meet at a point whose value bounds the minimum from below, and the distance
/// there, the next point to try, bounds it from above (Kelley's cutting planes in one dimension).
/// Each chord ends `search_unchanged` (its minimum proven >= its stop), `search_found` (the
/// minimum below the stop, to within the tolerance, at parameter s: at an end, or inside with its
/// gradient and segment), or `search_unfinished` after the rounds (searched again one by one).

#include <algorithm>
#include <cstdint>
#include <vector>

namespace bitsim::voxel {

enum SearchState : int { search_unchanged = 0, search_found = 1, search_unfinished = 2 };
enum SearchBest : int { best_at_start = 0, best_at_end = 1, best_inside = 2 };

/// Rounds of the batched search; a chord not settled by then is searched again one by one.
constexpr int chord_search_rounds = 6;

/// The chords to search (lanes of a batch) and, after the search, what each found.
struct ChordSearch {
  std::vector<std::uint32_t> lanes;                                // points of the batch searched
  std::vector<float> ax, ay, az, dx, dy, dz, flo, glo, fhi, ghi, stop;  // chord: start, b - a, ends
  std::vector<float> phi, s, gx, gy, gz;                           // the least distance found
  std::vector<int> where, segment, state, evaluations;
  void resize(std::size_t n) {
    for (auto* v : {&ax, &ay, &az, &dx, &dy, &dz, &flo, &glo, &fhi, &ghi, &stop, &phi, &s, &gx, &gy, &gz}) v->resize(n);
    for (auto* v : {&where, &segment, &state, &evaluations}) v->resize(n);
  }
};

/// One chord's search: the bracket [lo, hi] holding the minimum (parameters, distances, slopes
/// along the chord), the least distance found and where, and the state. Written without
/// branches (selects only, masks as 32-bit ints, the width of the floats: GCC does not
/// vectorise mixed-width ones) so that a loop over chords vectorises.
struct ChordLane {
  float lo, flo, glo, hi, fhi, ghi;
  float best, best_s, best_gx, best_gy, best_gz;
  int where, segment, state, evaluated, active;
};

/// A chord with the distances `flo`, `fhi` and slopes `glo` < 0 < `ghi` at its ends.
inline ChordLane start_chord(float flo, float glo, float fhi, float ghi) {
  const int from_start = flo <= fhi;
  return {0.0f, flo, glo, 1.0f, fhi, ghi, from_start ? flo : fhi, from_start ? 0.0f : 1.0f, 0.0f, 0.0f, 0.0f,
          from_start ? best_at_start : best_at_end, 0, search_unfinished, 0, 1};
}

/// The next point to try, `s`; returns whether it is to be evaluated (0 once the lane is settled:
/// its lower bound proven >= stop, or the least value found within the tolerance of it, or at
/// the floor the caller clamps at).
inline int next_point(ChordLane& l, float stop, float floor, float tolerance, float& s) {
  s = std::min(l.hi, std::max(l.lo, (l.fhi - l.flo + l.glo * l.lo - l.ghi * l.hi) / (l.glo - l.ghi)));
  const float lower = l.flo + l.glo * (s - l.lo);
  const int proven = lower >= stop;
  // One comparison of one float: GCC does not vectorise a select between two comparisons.
  const int converged = std::min(l.best - lower - tolerance, l.best - floor) <= 0;
  // One two-way select per statement: GCC if-converts no more.
  const int settled = l.best < stop ? search_found : search_unchanged;
  l.state = l.active & proven ? search_unchanged : l.state;
  l.state = l.active & !proven & converged ? settled : l.state;
  return l.active & !proven & !converged;
}

/// The distance `phi`, gradient and segment at `s` (asked for when `go`), with `slope` the
/// gradient's component along the chord: the least value and the bracket updated.
inline void take_point(ChordLane& l, int go, float s, float phi, float gx, float gy, float gz, int segment,
                       float slope, float stop) {
  l.evaluated += go;
  const int better = go & (phi < l.best);
  l.best = better ? phi : l.best;
  l.best_s = better ? s : l.best_s;
  l.best_gx = better ? gx : l.best_gx;
  l.best_gy = better ? gy : l.best_gy;
  l.best_gz = better ? gz : l.best_gz;
  l.segment = better ? segment : l.segment;
  l.where = better ? best_inside : l.where;
  const int falling = go & (slope < 0), rising = go & (slope > 0);
  l.lo = falling ? s : l.lo;
  l.flo = falling ? phi : l.flo;
  l.glo = falling ? slope : l.glo;
  l.hi = rising ? s : l.hi;
  l.fhi = rising ? phi : l.fhi;
  l.ghi = rising ? slope : l.ghi;
  // Level: s is the minimum.
  const int level = l.best < stop ? search_found : search_unchanged;
  l.state = go & !falling & !rising ? level : l.state;
  l.active = go & (falling | rising);
}

}  // namespace bitsim::voxel
