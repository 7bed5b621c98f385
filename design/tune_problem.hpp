#pragma once
// The CoP-controller tune as a pagmo user-defined problem (UDP): decision vector = the
// problem file's searched parameters in canonical order, fitness = cop_objective's penalised
// objective. It holds only immutable data behind a shared pointer, so copies (one per worker
// thread, or one per MPI rank built from the same command line) evaluate identically.
#include <memory>
#include <string>
#include <utility>

#include <pagmo/types.hpp>

#include "config/profile.hpp"
#include "design/cop_objective.hpp"
#include "design/problem_file.hpp"

namespace stance::design {

struct CopTuningContext {
  config::Profile profile;  // the subject, gains not searched kept as the profile has them
  TuneProblem problem;
  QuietBaseline baseline;
};

class CopTuningProblem {
 public:
  CopTuningProblem() = default;  // pagmo requires a default-constructible UDP
  explicit CopTuningProblem(std::shared_ptr<const CopTuningContext> context)
      : context_(std::move(context)) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
  std::string get_name() const { return "stance CoP controller tune"; }

  // The full evaluation behind a fitness (for reports and tests).
  Evaluation evaluate(const pagmo::vector_double& x) const;
  const CopTuningContext& context() const { return *context_; }

 private:
  std::shared_ptr<const CopTuningContext> context_;
};

}  // namespace stance::design
