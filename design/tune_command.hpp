#pragma once
// `stance-design tune` (issue 12 §3): search the CoP controller's gains for one subject on a
// problem file's evaluation set, in simulation, with a pagmo algorithm whose batches go
// through a bfe (threads by default, MPI when design/mpi/ installs its factory), and write
// the tuned subject as a complete profile with [provenance].
// Exit codes: 0 tuned; 2 bad input (problem file, options, a subject that cannot stand at
// baseline on the set, a checkpoint of another tune), nothing written; 130 interrupted
// (SIGINT), the last checkpoint left, no result; 1 anything else (e.g. nothing feasible).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/problem.hpp>

#include "design/command_context.hpp"
#include "design/tune_problem.hpp"
#include "sim/subject.hpp"

namespace stance::design {

struct TuneCommandOptions {
  std::string subject;
  std::string problem_file;
  std::string out;
  std::string objective;  // "" = the problem file's
  std::optional<std::size_t> budget;
  std::uint64_t seed = 1;
  std::string checkpoint;
  std::string convergence;
  std::size_t threads = 0;  // 0 = every hardware thread
  std::string bfe = "auto";  // auto: mpi under mpirun with more than one rank, else thread
  std::string limits_file;
  // The subject's arm model during the tune: "profile" (as the profile has it), or the
  // "stiffest" / "compliant" corner config/model_bounds.toml allows (issue 12 §3: how much
  // the benefit of CoP feedback depends on how the person uses the walker). Written into the
  // tuned profile's [upper_extremity] when not "profile".
  std::string arms = "profile";
  // --model: the simulated subject every evaluation runs on; part of the checkpoint's
  // identity and written into the tuned profile's [provenance].
  sim::SubjectModel model = sim::SubjectModel::two_plane;
};

// Everything a tune evaluates with, built from the options alone, so every MPI rank can build
// the identical problem (the baseline is deterministic: each rank measures the same numbers).
struct PreparedTune {
  std::shared_ptr<const CopTuningContext> context;
  pagmo::problem problem;
  std::string problem_sha256;
  std::string identity;  // checkpoint identity: problem digest, subject, seed, algorithm
};

// Throws config::ConfigError (problem file), std::invalid_argument (an option) or
// std::runtime_error (the subject cannot stand at baseline on the set).
PreparedTune prepare_tune(const TuneCommandOptions& options);

// How an MPI run plugs in (main.cpp sets these when design/mpi/ is built): every rank parses
// the same command line and builds the same problem with prepare_tune; rank 0 evolves with
// rank0_bfe (design/mpi's MpiBfe), every other rank calls serve(problem) (MpiBfe::serve)
// until rank 0 releases it, and writes nothing.
struct MpiHooks {
  std::function<int()> ranks;                       // processes in the run (1 without mpirun)
  std::function<bool()> is_worker;                  // this process is a rank > 0
  std::function<pagmo::bfe()> rank0_bfe;            // the batch evaluator over the ranks
  std::function<void(const pagmo::problem&)> serve; // a worker's evaluation loop
};
void set_mpi_hooks(MpiHooks hooks);

int run_tune_command(const TuneCommandOptions& options, const std::string& command_line);

void register_tune_command(CLI::App& app, CommandContext& context);

}  // namespace stance::design
