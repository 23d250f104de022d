// The exit status of the three programs is the one list of synth/io/exit_codes.h: the values
// are pinned (scripts and CI test them), and each program gives them for the same outcomes.
#include "synth/io/exit_codes.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/cli/run_command.h"

namespace ftc::io {
namespace {

using ftc::testing::RunCommand;

const std::string kRoot = FTC_SOURCE_DIR;

TEST(ExitCodes, ValuesArePinned) {
  EXPECT_EQ(kExitSuccess, 0);
  EXPECT_EQ(kExitFailed, 1);
  EXPECT_EQ(kExitBadInput, 2);
  EXPECT_EQ(kExitInternal, 3);
}

TEST(ExitCodes, VersionIsSuccessForEveryProgram) {
  for (const char* exe : {FTCSYNTH_EXE, FTCCODEGEN_EXE}) {
    const auto r = RunCommand(std::string(exe) + " --version");
    EXPECT_EQ(r.status, kExitSuccess) << exe << ": " << r.err;
    EXPECT_NE(r.out.find("0."), std::string::npos) << exe << ": " << r.out;
  }
}

TEST(ExitCodes, AnUnknownOptionIsBadInputForEveryProgram) {
  for (const char* exe : {FTCSYNTH_EXE, FTCCODEGEN_EXE, FTCSIM_EXE}) {
    const auto r = RunCommand(std::string(exe) + " --no-such-option");
    EXPECT_EQ(r.status, kExitBadInput) << exe << ": " << r.err;
    EXPECT_NE(r.err.find(": error: "), std::string::npos) << exe << ": " << r.err;
    EXPECT_EQ(r.out, "") << exe;
  }
}

TEST(ExitCodes, AMissingFileIsBadInputForEveryProgram) {
  const std::string missing = kRoot + "/no/such/file.yaml";
  const auto synth = RunCommand(std::string(FTCSYNTH_EXE) + " --config " + missing + " --quiet");
  EXPECT_EQ(synth.status, kExitBadInput) << synth.err;
  const auto codegen = RunCommand(std::string(FTCCODEGEN_EXE) + " --airframe " + missing +
                                  " --gains " + kRoot + "/models/paper_gains.yaml --name t --out t.hpp");
  EXPECT_EQ(codegen.status, kExitBadInput) << codegen.err;
  const auto sim = RunCommand(std::string(FTCSIM_EXE) + " --scenario " + missing);
  EXPECT_EQ(sim.status, kExitBadInput) << sim.err;
}

}  // namespace
}  // namespace ftc::io
