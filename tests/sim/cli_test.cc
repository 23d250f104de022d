// ftcsim: --json prints one object, --out writes the CSV, bad input is one line and exit 2.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct Out {
  int status;
  std::string out, err;
};

Out RunCli(const std::string& args) {
  // Per-process names: ctest runs the tests of this file in parallel processes.
  const std::string dir = testing::TempDir();
  const std::string tag = std::to_string(::getpid());
  const std::string o = dir + "/ftcsim_out_" + tag + ".txt", e = dir + "/ftcsim_err_" + tag + ".txt";
  const std::string cmd = std::string(FTCSIM_EXE) + " " + args + " >" + o + " 2>" + e;
  const int rc = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  Out r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(o), slurp(e)};
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return r;
}

const std::string kCase1 = std::string(FTC_SOURCE_DIR) + "/sim/scenarios/case1.yaml";

TEST(FtcsimCli, JsonAndCsv) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::TempDir()) / ("ftcsim_csv_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Out r = RunCli("--scenario " + kCase1 + " --controller ftc --json --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"crashed\": false, \"recovered\": true, \"recovery_time_s\": ", 0), 0u)
      << r.out;
  EXPECT_NE(r.out.find("\"rms_position_error_m\": "), std::string::npos);
  EXPECT_NE(r.out.find("\"max_tilt_deg\": "), std::string::npos);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  std::ifstream csv(dir / "case1_ftc.csv");
  ASSERT_TRUE(csv.good());
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,x,y,z,x_ref,y_ref,z_ref,phi,theta,psi,p,q,r,thrust_cmd_1", 0), 0u);
  long rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 20000);
}

TEST(FtcsimCli, BadInputIsOneLineExit2) {
  const std::string dir = testing::TempDir() + "/ftcsim_bad_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string bad = dir + "/bad.yaml";
  std::ofstream(bad) << "name: x\nairframe: hexa\nduration_s: 5\nreference: {type: hover}\n"
                        "faults:\n  - {rotor: 7, lae: 0.2, onset_s: 1}\n";
  const std::string arg_sets[] = 
       {"--scenario " + bad, "--scenario /nonexistent.yaml", "--scenario " + kCase1 + " --controller pid",
        std::string("--json"), "--scenario " + kCase1 + " --out /nonexistent/dir"};
  for (const std::string& args : arg_sets) {
    const Out r = RunCli(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
  }
  const Out r = RunCli("--scenario " + bad);
  EXPECT_NE(r.err.find("bad.yaml:6:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rotor"), std::string::npos) << r.err;
}

}  // namespace
