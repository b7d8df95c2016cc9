// The designs of a study: which cases to run (docs/studies.md §Designs).
//
// Every design places its cases in the unit cube, one coordinate u in [0, 1] per parameter (or no
// coordinate: the parameter keeps its base value); Parameter values follow from u by valueAt().
//   grid         every combination of the levels: a continuous parameter at L equally spaced
//                points of [min, max] (u = k / (L - 1)), a discrete one at each of its values;
//                the first parameter varies slowest.
//   oat          one at a time around the base case: the base, then per parameter its low and high
//                end (u = 0, 1) -- a discrete parameter each of its values but the base -- with the
//                others at base (a tornado chart).
//   morris       r trajectories of k + 1 points on a p-level grid (Morris 1991): a random start,
//                then each parameter in a random order moved by Delta = p / (2 (p - 1)), up from a
//                level below p / 2 and down otherwise, so that every point stays in [0, 1].
//   lhs          Latin hypercube of N samples: per parameter a random permutation pi of 0..N-1 and
//                u_j = (pi_j + U_j) / N, exactly one sample in each of the N strata.
//   monte-carlo  N independent uniform samples u_j = U_j.
// Random numbers come from SplitMix64(seed) (app/study/random.h), drawn in the order written in
// design.cpp, so a seed gives the same cases everywhere.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/study/study.h"

namespace spine::study {

struct DesignPoint {
  std::vector<std::optional<double>> u;   // per parameter; nullopt = the parameter's base value
  int block = -1;                          // oat: 0; morris: the trajectory; otherwise -1
  int changed = -1;                        // oat, morris: the parameter moved from the previous point of the block
};

// The unit-cube points of a design for the parameters (their number of values, levels).
std::vector<DesignPoint> gridPoints(const std::vector<Parameter>& params, int defaultLevels);
std::vector<DesignPoint> oneAtATimePoints(const std::vector<Parameter>& params,
                                          const std::vector<std::string>& baseValues);
std::vector<DesignPoint> morrisPoints(int k, int trajectories, int levels, std::uint64_t seed);
std::vector<DesignPoint> latinHypercubePoints(int k, int samples, std::uint64_t seed);
std::vector<DesignPoint> monteCarloPoints(int k, int samples, std::uint64_t seed);

// Morris step Delta = p / (2 (p - 1)).
double morrisDelta(int levels);

// The value of parameter p at coordinate u (the number written into the scenario). Continuous:
// grid, oat and morris take [min, max] linearly; lhs and monte-carlo sample the distribution
// (uniform on [min, max], or normal(mean, sd) truncated to [min, max] where given, by inversion).
// Discrete: values[floor(u n)]. Numbers are written with 12 significant digits.
std::string valueAt(const Parameter& p, double u, DesignType design);

// The number as written into a scenario: 12 significant digits, no trailing zeros.
std::string formatNumber(double v);

}  // namespace spine::study
