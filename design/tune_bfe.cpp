#include "design/tune_bfe.hpp"

#include <exception>
#include <string>
#include <thread>

namespace stance::design {

ThreadPoolBfe::ThreadPoolBfe(std::size_t threads, const std::atomic<bool>* stop)
    : threads_(threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads),
      stop_(stop) {}

pagmo::vector_double ThreadPoolBfe::operator()(const pagmo::problem& p,
                                               const pagmo::vector_double& dvs) const {
  const std::size_t nx = p.get_nx();
  const std::size_t nf = p.get_nf();
  const std::size_t n = nx == 0 ? 0 : dvs.size() / nx;
  pagmo::vector_double out(n * nf, 0.0);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    pagmo::problem local(p);  // a copy per thread: UDPs need only basic thread safety
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      if (stop_ != nullptr && stop_->load()) {
        errors[i] = std::make_exception_ptr(TuneInterrupted{});
        continue;
      }
      try {
        const pagmo::vector_double x(dvs.begin() + static_cast<std::ptrdiff_t>(i * nx),
                                     dvs.begin() + static_cast<std::ptrdiff_t>((i + 1) * nx));
        const pagmo::vector_double f = local.fitness(x);
        std::copy(f.begin(), f.end(), out.begin() + static_cast<std::ptrdiff_t>(i * nf));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t workers = std::min(threads_, n);
  if (workers <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t k = 0; k < workers; ++k) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);  // the first failure by index: deterministic
  }
  return out;
}

pagmo::vector_double LoggingBfe::operator()(const pagmo::problem& p,
                                            const pagmo::vector_double& dvs) const {
  const std::size_t nx = p.get_nx();
  const std::size_t nf = p.get_nf();
  const std::size_t n = nx == 0 ? 0 : dvs.size() / nx;
  const std::size_t at = log_->f.size();
  if (replay_ && at < replay_->f.size()) {
    if (nf != 1 || at + n > replay_->f.size()) {
      throw std::runtime_error("checkpoint does not replay: its log ends inside a batch");
    }
    pagmo::vector_double f(n);
    for (std::size_t i = 0; i < n; ++i) {
      const pagmo::vector_double x(dvs.begin() + static_cast<std::ptrdiff_t>(i * nx),
                                   dvs.begin() + static_cast<std::ptrdiff_t>((i + 1) * nx));
      if (x != replay_->x[at + i]) {
        throw std::runtime_error("checkpoint does not replay: evaluation " + std::to_string(at + i + 1) +
                                 " asks for other parameters than the checkpoint logged "
                                 "(made by another stance-design?)");
      }
      f[i] = replay_->f[at + i];
      log_->x.push_back(x);
      log_->f.push_back(f[i]);
    }
    return f;
  }
  pagmo::vector_double f = (*inner_)(p, dvs);
  for (std::size_t i = 0; nx > 0 && i < dvs.size() / nx; ++i) {
    log_->x.emplace_back(dvs.begin() + static_cast<std::ptrdiff_t>(i * nx),
                         dvs.begin() + static_cast<std::ptrdiff_t>((i + 1) * nx));
    log_->f.push_back(f[i * nf]);
  }
  return f;
}

}  // namespace stance::design
