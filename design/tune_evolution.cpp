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

// The named algorithm, one generation per evolve call, memory on: its state between calls
// (pso_gen's velocities, gaco's solution archive) stays in the object, so a run of G calls is
// the algorithm's own G-generation run.
pagmo::algorithm make_algorithm(const std::string& name, std::size_t population, unsigned seed,
                                const pagmo::bfe& bfe) {
  if (name == "pso_gen") {
    pagmo::pso_gen a(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, seed);
    a.set_bfe(bfe);
    return pagmo::algorithm(a);
  }
  if (name == "gaco") {
    const unsigned ker = static_cast<unsigned>(std::min<std::size_t>(63, population));
    pagmo::gaco a(1u, ker, 1.0, 0.0, 0.01, 1u, 7u, 100000u, 100000u, 0.0, true, seed);
    a.set_bfe(bfe);
    return pagmo::algorithm(a);
  }
  throw std::invalid_argument("unknown algorithm '" + name + "' (known: pso_gen, gaco)");
}

std::size_t best_of(const EvaluationLog& log) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < log.f.size(); ++i) {
    if (log.f[i] < log.f[best]) best = i;
  }
  return best;
}

Checkpoint snapshot(const std::string& identity, std::size_t generation,
                    const pagmo::population& pop, const EvaluationLog& log) {
  Checkpoint c;
  c.identity = identity;
  c.generation = generation;
  c.population_x = pop.get_x();
  for (const pagmo::vector_double& f : pop.get_f()) c.population_f.push_back(f[0]);
  c.log = log;
  return c;
}

}  // namespace

EvolutionResult evolve(const pagmo::problem& problem, const pagmo::bfe& bfe,
                       const EvolutionOptions& o) {
  if (problem.get_nf() != 1) throw std::invalid_argument("the tune is single-objective");
  if (o.population < 4) throw std::invalid_argument("population must be at least 4");
  if (o.budget < o.population) {
    throw std::invalid_argument("budget must be at least the population");
  }
  EvolutionResult result;
  std::shared_ptr<const EvaluationLog> replay;
  if (!o.checkpoint.empty()) {
    if (std::optional<Checkpoint> saved = read_checkpoint(o.checkpoint)) {
      if (saved->identity != o.identity) {
        throw std::runtime_error(o.checkpoint.string() +
                                 ": checkpoint of another tune (problem, subject, seed or algorithm differ); "
                                 "remove it or give another --checkpoint");
      }
      replay = std::make_shared<const EvaluationLog>(saved->log);
      result.resumed = true;
    }
  }
  auto log = std::make_shared<EvaluationLog>();
  const pagmo::bfe logging{LoggingBfe(bfe, log, replay)};
  const std::size_t replayed = replay ? replay->f.size() : 0;
  pagmo::algorithm algo = make_algorithm(o.algorithm, o.population, generation_seed(o.seed, 1), logging);

  auto save = [&](std::size_t generation, const pagmo::population& pop) {
    // Only what this run evaluated is new; a replayed generation is already in the file.
    if (!o.checkpoint.empty() && log->f.size() > replayed) {
      write_checkpoint(o.checkpoint, snapshot(o.identity, generation, pop, *log));
    }
  };
  auto report = [&](std::size_t generation) {
    if (o.progress && !log->f.empty() && log->f.size() >= replayed) {
      o.progress({log->f.size(), o.budget, log->f[best_of(*log)], generation});
    }
  };
  auto stopped = [&] { return o.stop != nullptr && o.stop->load(); };

  std::size_t generation = 0;
  try {
    pagmo::population pop(problem, logging, o.population, generation_seed(o.seed, 0));
    save(0, pop);
    report(0);
    while (log->f.size() + o.population <= o.budget) {
      if (stopped()) {
        result.interrupted = true;
        break;
      }
      pop = algo.evolve(pop);
      ++generation;
      save(generation, pop);
      report(generation);
    }
  } catch (const TuneInterrupted&) {
    result.interrupted = true;  // the generation is abandoned; the last checkpoint stays
  }
  result.generations = generation;
  result.log = *log;
  if (!result.log.f.empty()) result.best_index = best_of(result.log);
  return result;
}

}  // namespace stance::design
