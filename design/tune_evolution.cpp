#include "design/tune_evolution.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/population.hpp>

#include "design/tune_checkpoint.hpp"

namespace stance::design {

unsigned generation_seed(std::uint64_t seed, std::size_t g) {
  // splitmix64 of (seed, generation), folded to pagmo's 32-bit seed.
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(g) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<unsigned>(z ^ (z >> 32));
}

namespace {

// One generation of the named algorithm, memory off: its whole state is the population.
pagmo::algorithm one_generation(const std::string& name, std::size_t population, unsigned seed,
                                const pagmo::bfe& bfe) {
  if (name == "pso_gen") {
    pagmo::pso_gen a(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed);
    a.set_bfe(bfe);
    return pagmo::algorithm(a);
  }
  if (name == "gaco") {
    const unsigned ker = static_cast<unsigned>(std::min<std::size_t>(63, population));
    pagmo::gaco a(1u, ker, 1.0, 0.0, 0.01, 1u, 7u, 100000u, 100000u, 0.0, false, seed);
    a.set_bfe(bfe);
    return pagmo::algorithm(a);
  }
  throw std::invalid_argument("unknown algorithm '" + name + "' (known: pso_gen, gaco)");
}

pagmo::population rebuild(const pagmo::problem& problem, const Checkpoint& state, unsigned seed) {
  pagmo::population pop(problem, 0u, seed);
  for (std::size_t i = 0; i < state.population_x.size(); ++i) {
    pop.push_back(state.population_x[i], {state.population_f[i]});
  }
  return pop;
}

std::size_t best_of(const EvaluationLog& log) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < log.f.size(); ++i) {
    if (log.f[i] < log.f[best]) best = i;
  }
  return best;
}

}  // namespace

EvolutionResult evolve(const pagmo::problem& problem, const pagmo::bfe& bfe,
                       const EvolutionOptions& o) {
  if (problem.get_nf() != 1) throw std::invalid_argument("the tune is single-objective");
  if (o.population < 4) throw std::invalid_argument("population must be at least 4");
  if (o.budget < o.population) {
    throw std::invalid_argument("budget must be at least the population");
  }
  one_generation(o.algorithm, o.population, 0u, bfe);  // refuses an unknown name up front

  auto log = std::make_shared<EvaluationLog>();
  const pagmo::bfe logging{LoggingBfe(bfe, log)};
  EvolutionResult result;
  Checkpoint state;
  state.identity = o.identity;

  std::optional<Checkpoint> saved;
  if (!o.checkpoint.empty()) saved = read_checkpoint(o.checkpoint);
  if (saved) {
    if (saved->identity != o.identity) {
      throw std::runtime_error(o.checkpoint.string() +
                               ": checkpoint of another tune (problem, subject, seed or algorithm differ); "
                               "remove it or give another --checkpoint");
    }
    state = *saved;
    *log = saved->log;
    result.resumed = true;
  } else {
    try {
      const pagmo::population initial(problem, logging, o.population, generation_seed(o.seed, 0));
      state.population_x = initial.get_x();
      for (const pagmo::vector_double& f : initial.get_f()) state.population_f.push_back(f[0]);
    } catch (const TuneInterrupted&) {
      result.interrupted = true;
      return result;
    }
    state.log = *log;
    if (!o.checkpoint.empty()) write_checkpoint(o.checkpoint, state);
  }
  auto report = [&] {
    if (o.progress && !log->f.empty()) {
      o.progress({log->f.size(), o.budget, log->f[best_of(*log)], state.generation});
    }
  };
  report();

  while (log->f.size() + o.population <= o.budget) {
    if (o.stop != nullptr && o.stop->load()) {
      result.interrupted = true;
      break;
    }
    const std::size_t g = state.generation + 1;
    try {
      pagmo::algorithm algo = one_generation(o.algorithm, o.population, generation_seed(o.seed, g), logging);
      const pagmo::population evolved = algo.evolve(rebuild(problem, state, generation_seed(o.seed, g)));
      state.population_x = evolved.get_x();
      state.population_f.clear();
      for (const pagmo::vector_double& f : evolved.get_f()) state.population_f.push_back(f[0]);
    } catch (const TuneInterrupted&) {
      result.interrupted = true;  // the generation is abandoned; the last checkpoint stays
      break;
    }
    state.generation = g;
    state.log = *log;
    if (!o.checkpoint.empty()) write_checkpoint(o.checkpoint, state);
    report();
  }
  result.generations = state.generation;
  result.log = *log;
  if (!result.log.f.empty()) result.best_index = best_of(result.log);
  return result;
}

}  // namespace stance::design
