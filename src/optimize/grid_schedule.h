// The grid schedule of the optimisation (Lee & Kwon 2017 §4.2, §5; docs/design.md §8): which grid
// points, in which order, from which start, and where a failed point is retried.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "params/param_table.h"

namespace kw {

// The paper's 45 points: P_x ∈ {0, 0.1, 0.2} × P_y ∈ {−0.2, −0.1, 0} × P_z ∈ {−0.2, …, 0.2}, m.
GridDefinition paper_grid();
// Three points along P_z for tests: (0, 0, −0.1), (0, 0, 0), (0, 0, 0.1).
GridDefinition smoke_grid();

// Grid indices sorted by the distance of their point from the origin P⁰ = 0, nearest first; equal
// distances keep grid order, so the schedule is the same everywhere.
std::vector<int> schedule_order(const GridDefinition& grid);

// A CMA-ES seed for stage `stage` of the point at `position`, decorrelated from every other
// (position, stage) of a run with `seed` (splitmix64).
std::uint64_t stage_seed(std::uint64_t seed, int position, int stage);

// P scaled toward the origin for stage s of the retry search: P·scale^s.
ModulationParams stage_point(const ModulationParams& requested, double scale, int stage);

// The initial mean for a point at `p` (k-nearest-neighbour regression): the plain average θ* of
// the k1 successful `done` points nearest to `p` (by effective P, ties in table order);
// `fallback` (the run's start θ) when there is none.
std::array<double, Theta::kSize> knn_initial_mean(
    const std::vector<TablePoint>& done, const ModulationParams& p, int k1,
    const std::array<double, Theta::kSize>& fallback = baseline_theta().to_array());

}  // namespace kw
