// A small tune through MpiBfe, for the ctests that run it under mpirun with 1, 2 and 3 ranks
// and without mpirun, and compare (issue 12 §3: same seed, same result, whatever the ranks).
//
//   mpi_bfe_probe --out FILE [--seed N] [--islands N] [--fail-on-rank R]
//                 [--worker-dimension N] [--worker-quits]
//
// Rank 0 evolves pso_gen (a batch-evaluating pagmo algorithm) on the planted problem with
// batch_evaluator_for(session), as stance-design tune does: MpiBfe with more than one rank,
// pagmo's thread_bfe in one process (the reference the ctests compare with). It writes the
// champion, its fitness and the fitness evaluations as exact hexadecimal floats to FILE
// (through a temporary file, renamed), and first checks one batch of 37 random decision vectors
// (not a multiple of 2 or 3 ranks) through MpiBfe against a serial evaluation, bit for bit.
// With --islands N it evolves N islands of a pagmo archipelago at once instead, each calling
// the evaluator from its own thread (no migration: each island's result is determined), and
// writes every island's champion. Workers serve and print how many decision vectors they
// evaluated.
// Test-only options: --fail-on-rank makes the problem throw on that rank; --worker-dimension
// gives the workers a problem of another dimension; --worker-quits makes them end without
// serving. Exit codes: 0 done, 1 the batch check failed, 3 an error (printed with the rank).
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/archipelago.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/rng.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "design/mpi/mpi_bfe.hpp"
#include "design/mpi/mpi_session.hpp"
#include "tests/design_mpi/planted_problem.hpp"

namespace {

using stance::design::MpiBfe;
using stance::design::MpiSession;
using stance::design::testing::PlantedProblem;

struct Options {
  std::string out;
  unsigned seed = 12;
  std::size_t islands = 0;
  int fail_on_rank = -1;
  std::size_t worker_dimension = 4;
  bool worker_quits = false;
};

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        throw std::invalid_argument(arg + " needs a value");
      }
      return argv[++i];
    };
    if (arg == "--out") {
      options.out = value();
    } else if (arg == "--seed") {
      options.seed = static_cast<unsigned>(std::stoul(value()));
    } else if (arg == "--islands") {
      options.islands = std::stoul(value());
    } else if (arg == "--fail-on-rank") {
      options.fail_on_rank = std::stoi(value());
    } else if (arg == "--worker-dimension") {
      options.worker_dimension = std::stoul(value());
    } else if (arg == "--worker-quits") {
      options.worker_quits = true;
    } else {
      throw std::invalid_argument("unknown option " + arg);
    }
  }
  if (options.out.empty()) {
    throw std::invalid_argument("--out FILE is required");
  }
  return options;
}

// Rank 0's batch check: MpiBfe's fitnesses equal one-by-one evaluation, bit for bit.
bool batch_matches_serial(const pagmo::problem& problem, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> in_bounds(-2.0, 2.0);
  const std::size_t count = 37;
  pagmo::vector_double dvs(count * problem.get_nx());
  for (double& v : dvs) {
    v = in_bounds(random);
  }
  const pagmo::vector_double batch = pagmo::bfe{MpiBfe{}}(problem, dvs);
  for (std::size_t i = 0; i < count; ++i) {
    const auto begin = dvs.begin() + static_cast<std::ptrdiff_t>(i * problem.get_nx());
    const pagmo::vector_double x(begin, begin + static_cast<std::ptrdiff_t>(problem.get_nx()));
    if (problem.fitness(x)[0] != batch[i]) {
      std::fprintf(stderr, "decision vector %zu: batch %a, serial %a\n", i, batch[i],
                   problem.fitness(x)[0]);
      return false;
    }
  }
  return true;
}

void write_champions(const std::string& path, const std::vector<pagmo::population>& populations) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    char text[64];
    for (const pagmo::population& population : populations) {
      for (const double x : population.champion_x()) {
        std::snprintf(text, sizeof text, "%a", x);
        out << "x " << text << '\n';
      }
      std::snprintf(text, sizeof text, "%a", population.champion_f()[0]);
      out << "f " << text << '\n';
      out << "fevals " << population.get_problem().get_fevals() << '\n';
    }
    if (!out) {
      throw std::runtime_error("cannot write " + temporary);
    }
  }
  std::filesystem::rename(temporary, path);
}

int run(const MpiSession& mpi, const Options& options) {
  if (!mpi.is_root()) {
    if (options.worker_quits) {
      return 0;
    }
    const pagmo::problem problem{
        PlantedProblem{options.worker_dimension, mpi.rank(), options.fail_on_rank}};
    const std::size_t evaluated = MpiBfe::serve(problem);
    std::printf("rank %d evaluated %zu decision vectors\n", mpi.rank(), evaluated);
    return 0;
  }
  const pagmo::problem problem{PlantedProblem{4, 0, options.fail_on_rank}};
  if (!batch_matches_serial(problem, options.seed)) {
    return 1;
  }
  const pagmo::bfe evaluator = stance::design::batch_evaluator_for(mpi);
  if (mpi.size() > 1 && !evaluator.is<MpiBfe>()) {
    throw std::logic_error("batch_evaluator_for gave " + evaluator.get_name() + " with " +
                           std::to_string(mpi.size()) + " ranks");
  }
  const auto algorithm = [&](unsigned seed) {
    pagmo::pso_gen pso(60, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed);
    pso.set_bfe(evaluator);
    return pso;
  };
  std::vector<pagmo::population> results;
  if (options.islands == 0) {
    const pagmo::population start{problem, evaluator, 24, options.seed};
    results.push_back(algorithm(options.seed).evolve(start));
  } else {
    pagmo::archipelago archipelago;
    for (unsigned i = 0; i < options.islands; ++i) {
      const pagmo::population start{problem, evaluator, 24, options.seed + i};
      archipelago.push_back(pagmo::island{algorithm(options.seed + i), start});
    }
    archipelago.evolve();
    archipelago.wait_check();  // rethrows an island's MpiEvaluationError
    for (const pagmo::island& island : archipelago) {
      results.push_back(island.get_population());
    }
  }
  write_champions(options.out, results);
  std::printf("rank 0 of %d: first champion f = %a\n", mpi.size(), results[0].champion_f()[0]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  try {
    return run(mpi, parse(argc, argv));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "mpi_bfe_probe (rank %d): %s\n", mpi.rank(), error.what());
    return 3;
  }
}
