#pragma once
// A planted pagmo problem for the MPI batch evaluator's tests: a weighted, shifted quadratic
// with a Rosenbrock-style coupling whose minimum (f = 0) is at x = centre, so a test knows the
// optimum; its fitness is a pure function of x (what MpiBfe's determinism relies on). It can be
// told to throw on one MPI rank, to test that a worker's failure reaches rank 0.
#include <pagmo/types.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace stance::design::testing {

class PlantedProblem {
 public:
  PlantedProblem() = default;
  // `this_rank` is the evaluating process's rank; fitness throws when it equals `fail_on_rank`
  // (-1: never) and x[0] > 0 (roughly half the population, so every share meets one).
  PlantedProblem(std::size_t dimension, int this_rank, int fail_on_rank)
      : dimension_(dimension), this_rank_(this_rank), fail_on_rank_(fail_on_rank) {}

  [[nodiscard]] static double centre(std::size_t i) { return 0.5 - 0.3 * static_cast<double>(i); }

  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (this_rank_ == fail_on_rank_ && x[0] > 0.0) {
      throw std::runtime_error("planted failure on rank " + std::to_string(this_rank_));
    }
    double f = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double d = x[i] - centre(i);
      f += (1.0 + static_cast<double>(i)) * d * d;
      if (i + 1 < x.size()) {
        const double coupling = (x[i + 1] - centre(i + 1)) - d * d;
        f += 10.0 * coupling * coupling;
      }
    }
    return {f};
  }

  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension_, -2.0), pagmo::vector_double(dimension_, 2.0)};
  }

  [[nodiscard]] std::string get_name() const { return "planted shifted quadratic"; }

 private:
  std::size_t dimension_ = 4;
  int this_rank_ = 0;
  int fail_on_rank_ = -1;
};

}  // namespace stance::design::testing
