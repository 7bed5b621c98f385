#include "design/tune_problem.hpp"

#include <stdexcept>

namespace stance::design {

Evaluation CopTuningProblem::evaluate(const pagmo::vector_double& x) const {
  if (!context_) throw std::logic_error("CopTuningProblem used without a context");
  const config::Profile candidate = with_parameters(context_->profile, context_->problem.parameters, x);
  return evaluate_candidate(candidate, context_->problem.set, context_->problem.objective,
                            context_->baseline);
}

pagmo::vector_double CopTuningProblem::fitness(const pagmo::vector_double& x) const {
  return {evaluate(x).fitness};
}

std::pair<pagmo::vector_double, pagmo::vector_double> CopTuningProblem::get_bounds() const {
  pagmo::vector_double lo, hi;
  if (context_) {
    for (const SearchedParameter& p : context_->problem.parameters) {
      lo.push_back(p.lower);
      hi.push_back(p.upper);
    }
  } else {
    lo.push_back(0.0);  // pagmo default-constructs a UDP once to check it; never evaluated
    hi.push_back(1.0);
  }
  return {lo, hi};
}

}  // namespace stance::design
