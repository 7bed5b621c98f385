// MpiBfe and MpiSession in one process (no mpirun): the serial path a plain `stance-design
// tune` takes, the share arithmetic every MPI run relies on, and pagmo's requirements on a
// UDBFE. The multi-rank behaviour is tested by the ctests that run mpi_bfe_probe under mpirun
// (tests/design_mpi/CMakeLists.txt).
#include <gtest/gtest.h>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/batch_evaluators/thread_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "design/mpi/mpi_bfe.hpp"
#include "design/mpi/mpi_session.hpp"
#include "design/mpi/mpi_wire.hpp"
#include "tests/design_mpi/planted_problem.hpp"

namespace {

using stance::design::launched_by_mpirun;
using stance::design::MpiBfe;
using stance::design::MpiEvaluationError;
using stance::design::MpiSession;
using stance::design::mpi_wire::share_of;
using stance::design::testing::PlantedProblem;

static_assert(pagmo::is_udbfe<MpiBfe>::value, "pagmo 2.18 must accept MpiBfe as a UDBFE");

TEST(MpiShare, SharesCoverTheBatchInOrderWithSizesWithinOne) {
  for (int size = 1; size <= 5; ++size) {
    for (std::size_t count = 0; count <= 13; ++count) {
      std::size_t next = 0;
      std::size_t smallest = count;
      std::size_t largest = 0;
      for (int rank = 0; rank < size; ++rank) {
        const auto share = share_of(count, size, rank);
        ASSERT_EQ(share.begin, next) << "count " << count << " size " << size;
        ASSERT_LE(share.begin, share.end);
        smallest = std::min(smallest, share.end - share.begin);
        largest = std::max(largest, share.end - share.begin);
        next = share.end;
      }
      EXPECT_EQ(next, count) << "size " << size;
      EXPECT_LE(largest - smallest, 1U) << "count " << count << " size " << size;
      // Rank 0 always holds the first and a largest share.
      EXPECT_EQ(share_of(count, size, 0).end - share_of(count, size, 0).begin, largest);
    }
  }
  EXPECT_THROW((void)share_of(4, 3, 3), std::invalid_argument);
  EXPECT_THROW((void)share_of(4, 0, 0), std::invalid_argument);
}

TEST(MpiSession, LaunchIsRecognisedFromOpenMpiAndPmixVariables) {
  const auto env = [](std::map<std::string, std::string> vars) {
    return [vars](const char* name) -> const char* {
      const auto found = vars.find(name);
      return found == vars.end() ? nullptr : found->second.c_str();
    };
  };
  EXPECT_FALSE(launched_by_mpirun(env({})));
  EXPECT_FALSE(launched_by_mpirun(env({{"OMPI_COMM_WORLD_SIZE", ""}})));
  EXPECT_TRUE(launched_by_mpirun(env({{"OMPI_COMM_WORLD_SIZE", "3"}})));
  EXPECT_TRUE(launched_by_mpirun(env({{"PMIX_RANK", "0"}})));
  EXPECT_FALSE(launched_by_mpirun(env({{"OMPI_MCA_btl_vader_single_copy_mechanism", "none"}})));
}

TEST(MpiSession, WithoutALauncherMpiIsLeftAloneAndTheProcessIsRankZeroOfOne) {
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  ::unsetenv("PMIX_RANK");
  int argc = 1;
  char name[] = "mpi_bfe_test";
  char* args[] = {name, nullptr};
  char** argv = args;
  MpiSession session(argc, argv);
  EXPECT_FALSE(session.active());
  EXPECT_EQ(session.rank(), 0);
  EXPECT_EQ(session.size(), 1);
  EXPECT_TRUE(session.is_root());
  EXPECT_EQ(MpiSession::current(), &session);
  EXPECT_THROW(MpiSession(argc, argv), std::runtime_error);  // one per process
  const pagmo::problem problem{PlantedProblem{4, 0, -1}};
  EXPECT_THROW(MpiBfe::serve(problem), std::logic_error);  // no workers to be
  session.stop_workers();                                  // none to stop: a no-op
  EXPECT_NE(MpiBfe{}.get_extra_info().find("Ranks: 1"), std::string::npos);
  // One process: the thread bfe on every core, issue 12 §3's default.
  EXPECT_TRUE(stance::design::batch_evaluator_for(session).is<pagmo::thread_bfe>());
}

TEST(MpiBfe, SerialBatchEqualsOneByOneEvaluationBitForBitAndKeepsTheCallersCounter) {
  const pagmo::problem problem{PlantedProblem{3, 0, -1}};
  pagmo::vector_double dvs;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 3; ++j) {
      dvs.push_back(std::sin(1.7 * i + 0.3 * j) * 1.9);
    }
  }
  // MpiBfe evaluates copies, as pagmo::thread_bfe does; pagmo::bfe counts the batch once.
  EXPECT_EQ(MpiBfe{}(problem, dvs).size(), 7U);
  EXPECT_EQ(problem.get_fevals(), 0U);
  const pagmo::vector_double fitnesses = pagmo::bfe{MpiBfe{}}(problem, dvs);
  ASSERT_EQ(fitnesses.size(), 7U);
  EXPECT_EQ(problem.get_fevals(), 7U);
  for (std::size_t i = 0; i < 7; ++i) {
    const pagmo::vector_double x(dvs.begin() + static_cast<std::ptrdiff_t>(3 * i),
                                 dvs.begin() + static_cast<std::ptrdiff_t>(3 * i + 3));
    EXPECT_EQ(fitnesses[i], problem.fitness(x)[0]) << "decision vector " << i;
  }
  EXPECT_TRUE(MpiBfe{}(problem, {}).empty());
  EXPECT_THROW((void)MpiBfe{}(problem, {1.0, 2.0}), std::invalid_argument);
}

TEST(MpiBfe, AnEvaluationErrorNamesTheRankTheIndexAndTheMessage) {
  const pagmo::problem problem{PlantedProblem{2, 0, 0}};  // throws on rank 0 where x[0] > 0
  const pagmo::vector_double dvs{-1.0, 0.0, -0.5, 0.0, 0.25, 0.0, 0.75, 0.0};
  try {
    (void)MpiBfe{}(problem, dvs);
    FAIL() << "the planted failure was not reported";
  } catch (const MpiEvaluationError& error) {
    EXPECT_STREQ(error.what(),
                 "MPI batch evaluation failed: rank 0, decision vector 2 of the batch: planted "
                 "failure on rank 0");
  }
}

TEST(MpiBfe, PsoGenThroughMpiBfeFindsThePlantedOptimumAndMatchesThreadBfe) {
  const pagmo::problem problem{PlantedProblem{4, 0, -1}};
  const auto tune = [&](const pagmo::bfe& evaluator) {
    pagmo::population population{problem, evaluator, 24, 12};
    pagmo::pso_gen algorithm(150, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, 12);
    algorithm.set_bfe(evaluator);
    return algorithm.evolve(population);
  };
  const pagmo::population mpi = tune(pagmo::bfe{MpiBfe{}});
  const pagmo::population threads = tune(pagmo::bfe{pagmo::thread_bfe{}});
  EXPECT_EQ(mpi.champion_x(), threads.champion_x());  // same fitnesses, so the same evolution
  EXPECT_EQ(mpi.champion_f(), threads.champion_f());
  EXPECT_LT(mpi.champion_f()[0], 1e-6);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(mpi.champion_x()[i], PlantedProblem::centre(i), 1e-2) << "x[" << i << "]";
  }
}

TEST(MpiBfe, SurvivesPagmoSerialisationSoAnAlgorithmHoldingItCanBeCheckpointed) {
  std::stringstream archive;
  {
    boost::archive::binary_oarchive out(archive);
    out << pagmo::bfe{MpiBfe{}};
  }
  pagmo::bfe restored{pagmo::thread_bfe{}};
  {
    boost::archive::binary_iarchive in(archive);
    in >> restored;
  }
  EXPECT_TRUE(restored.is<MpiBfe>());
  EXPECT_EQ(restored.get_name(), "MPI batch fitness evaluator");
}

}  // namespace
