#pragma once
// The search loop of `stance-design tune`, for any single-objective pagmo problem (the CoP
// tune, or a planted test problem through the very same path): a library algorithm
// (pagmo 2.18's batch-evaluating pso_gen or gaco, memory on) evolves the population one
// generation at a time, every batch going through the given bfe. The algorithm and the
// initial population are seeded from --seed; after each generation the checkpoint (population
// and every evaluation so far) is written, and a resumed run replays it. Stops before a
// generation would exceed the evaluation budget.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include <pagmo/bfe.hpp>
#include <pagmo/problem.hpp>

#include "design/tune_bfe.hpp"

namespace stance::design {

struct EvolutionProgress {
  std::size_t evaluations = 0;
  std::size_t budget = 0;
  double best = 0.0;
  std::size_t generation = 0;
};

struct EvolutionOptions {
  std::string algorithm = "pso_gen";  // design::algorithm_names()
  std::size_t population = 16;
  std::size_t budget = 0;  // evaluations including the initial population; >= population
  std::uint64_t seed = 0;
  std::filesystem::path checkpoint;  // empty: none
  std::string identity;              // stored in the checkpoint; resume refuses another one
  const std::atomic<bool>* stop = nullptr;
  std::function<void(const EvolutionProgress&)> progress;
};

struct EvolutionResult {
  bool interrupted = false;
  bool resumed = false;
  std::size_t generations = 0;
  EvaluationLog log;
  std::size_t best_index = 0;  // into log: lowest fitness, the earliest on ties
};

// The pagmo seed of generation `g` (0 = the initial population) of a tune seeded `seed`.
unsigned generation_seed(std::uint64_t seed, std::size_t g);

// Throws std::invalid_argument for an unknown algorithm or a budget below the population,
// std::runtime_error for a checkpoint of another tune. A stop request returns with
// interrupted = true and the checkpoint of the last complete generation left in place.
EvolutionResult evolve(const pagmo::problem& problem, const pagmo::bfe& bfe,
                       const EvolutionOptions& options);

}  // namespace stance::design
