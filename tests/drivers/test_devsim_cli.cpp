// stance-devsim's command line as a user runs it: `--model` takes the same words as `stance
// run --model` (app/model_option.hpp) and anything else is refused before any bus is opened.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/run_command.hpp"

namespace {

using stance::test::run_command;

TEST(DevsimCli, AnUnknownModelIsRefusedNamingTheOptionAndTheChoices) {
  // The interface does not exist: had --model been accepted, opening it would fail instead.
  const stance::test::CommandResult r =
      run_command(std::string(STANCE_DEVSIM_EXE) + " --can-if nosuchcan9 --model bogus");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--model"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'bogus' is not a simulated subject model"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("two-plane"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3d"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("nosuchcan9"), std::string::npos) << "no bus may be opened: " << r.output;
}

TEST(DevsimCli, HelpListsTheModelOption) {
  const stance::test::CommandResult r = run_command(std::string(STANCE_DEVSIM_EXE) + " --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--model"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("two-plane|3d"), std::string::npos) << r.output;
}

}  // namespace
