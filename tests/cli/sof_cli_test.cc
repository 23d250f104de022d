// `ftcsynth sof` as a user runs it: progress lines by default and --quiet to silence them (the
// conventions of `ftcsynth --config`), and a JSON whose norm is the exact H-infinity norm of
// the returned closed loop with the frequency where it is attained (checked here from the plant
// file and the returned K, outside the tool).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "synth/benchmark/lft_plant.h"
#include "synth/goals/evaluation_memo.h"
#include "synth/io/yaml_node.h"
#include "synth/lti/frequency_response.h"
#include "synth/lti/hinf_norm.h"
#include "tests/benchmark/heat_plant.h"
#include "tests/cli/run_command.h"

namespace {

const std::string kExe = FTCSYNTH_EXE;
const std::string kPlants = std::string(FTC_SOURCE_DIR) + "/bench/compleib/data/plants.json";

// The second line of the table (the plant's row) with its fifth column (seconds) removed.
std::string RowWithoutSeconds(const std::string& table) {
  std::istringstream in(table);
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  std::istringstream fields(line);
  std::string f, out;
  for (int i = 0; fields >> f; ++i) {
    if (i != 4) out += f + " ";
  }
  return out;
}

TEST(SofCli, ProgressByDefaultQuietSilences) {
  const auto loud = ftc::testing::RunCommand(kExe + " sof --plants " + kPlants + " --plant NN2");
  EXPECT_EQ(loud.status, 0) << loud.err;
  EXPECT_NE(loud.err.find("round 0"), std::string::npos) << loud.err;
  const auto quiet =
      ftc::testing::RunCommand(kExe + " sof --plants " + kPlants + " --plant NN2 --quiet");
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "");
  // The same (seeded) result: the plant's row agrees but for its seconds column.
  EXPECT_EQ(RowWithoutSeconds(quiet.out), RowWithoutSeconds(loud.out));
  EXPECT_NE(RowWithoutSeconds(loud.out).find("NN2"), std::string::npos) << loud.out;
}

// --reference: a Markdown table of ours beside the reference file's results, with the totals;
// the same norms as the plain run, and the reference columns copied from the file.
TEST(SofCli, ReferenceTableBesideTheReferenceResults) {
  const std::string ref = ::testing::TempDir() + "sof_reference.txt";
  std::ofstream(ref) << "# plant nx norm recheck seconds\nNN2 2 2.2215833 2.2215833 0.05\n"
                        "HE1 4 0.1 0.1 1.5\n";
  const auto r = ftc::testing::RunCommand(kExe + " sof --plants " + kPlants +
                                          " --plant NN2 --quiet --reference " + ref);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto plain =
      ftc::testing::RunCommand(kExe + " sof --plants " + kPlants + " --plant NN2 --quiet --json");
  ASSERT_EQ(plain.status, 0) << plain.err;
  const double norm = ftc::io::Node::LoadString(plain.out, "sof.json").At(0)["norm"].AsDouble();
  std::istringstream in(r.out);
  std::string header, rule, row, total;
  std::getline(in, header);
  std::getline(in, rule);
  std::getline(in, row);
  std::getline(in, total);
  EXPECT_EQ(header, "| plant | nx | reference norm | ours | ratio | reference s | ours s |");
  // | NN2 | 2 | 2.2215833 | <ours> | <ratio> | 0.05 | <seconds> |
  std::vector<std::string> cells;
  std::istringstream cut(row);
  for (std::string c; std::getline(cut, c, '|');) {
    const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
    if (b != std::string::npos) cells.push_back(c.substr(b, e - b + 1));
  }
  ASSERT_EQ(cells.size(), 7u) << row;
  EXPECT_EQ(cells[0], "NN2");
  EXPECT_EQ(cells[1], "2");
  EXPECT_EQ(cells[2], "2.2215833");
  EXPECT_NEAR(std::stod(cells[3]), norm, 1e-7 * norm);  // printed to 8 digits
  EXPECT_NEAR(std::stod(cells[4]), norm / 2.2215833, 1e-4);
  EXPECT_EQ(cells[5], "0.05");
  const bool within = norm / 2.2215833 <= 1.01;
  EXPECT_EQ(
      total.rfind(
          std::string("| total | | | | ") + (within ? "1" : "0") + " of 1 within 1% | 0.05 |", 0),
      0u)
      << total;
  EXPECT_NE(r.out.find("speed-up (reference total / ours): "), std::string::npos) << r.out;
  // A bad reference file is exit 2 with its file and line.
  std::ofstream(ref) << "NN2 2 x 1 1\n";
  const auto bad = ftc::testing::RunCommand(kExe + " sof --plants " + kPlants +
                                            " --plant NN2 --quiet --reference " + ref);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(ref + ":1: NN2:"), std::string::npos) << bad.err;
}

TEST(SofCli, JsonNormIsTheAttainedExactNormOfTheReturnedClosedLoop) {
  const auto r =
      ftc::testing::RunCommand(kExe + " sof --plants " + kPlants + " --plant HE1 --json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const ftc::io::Node root = ftc::io::Node::LoadString(r.out, "sof.json");
  ASSERT_TRUE(root.IsSequence());
  const ftc::io::Node item = root.At(0);
  const double norm = item["norm"].AsDouble();
  const double w = item["peak_frequency"].AsDouble();
  EXPECT_TRUE(item["stable"].AsBool());
  const ftc::io::Node k = item["K"];
  Eigen::MatrixXd K(k.size(), k.At(0).size());
  for (std::size_t i = 0; i < k.size(); ++i)
    for (std::size_t j = 0; j < k.At(i).size(); ++j) K(i, j) = k.At(i).At(j).AsDouble();
  ftc::benchmark::LftPlant plant;
  for (auto& p : ftc::benchmark::LoadPlantsFile(kPlants)) {
    if (p.name == "HE1") plant = p;
  }
  const ftc::lti::StateSpace cl = plant.CloseLoop(K);
  // Recomputed here: the same exact norm (1e-9 relative: JSON prints shortest round-trip
  // doubles, so K is the tool's K exactly) and sigma_max at the peak frequency equals it.
  const ftc::lti::HinfNormResult h = ftc::lti::HinfNorm(cl);
  EXPECT_NEAR(h.norm, norm, 1e-9 * norm);
  EXPECT_NEAR(ftc::lti::FrequencyResponse(cl).MaxSingularValue(w), norm, 1e-9 * norm);
  EXPECT_GE(item["tuner_norm"].AsDouble(), 0.0);
}

// A plant in triplet form goes to the sparse solver (sparse_sof.h) under the default --path
// auto: the JSON says so, with a stabilising K and, at 30 states, a certified norm; progress
// lines by default.
TEST(SofCli, TripletPlantTakesTheSparsePath) {
  const std::string path = ::testing::TempDir() + "/heat30_coo.json";
  {
    std::ofstream f(path);
    f << "[" << ftc::testing::HeatPlantJson(30) << "]\n";
  }
  const auto r = ftc::testing::RunCommand(kExe + " sof --plants " + path + " --starts 0 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("HEAT30 start 0: round 0"), std::string::npos) << r.err;
  const ftc::io::Node item = ftc::io::Node::LoadString(r.out, "sof.json").At(0);
  EXPECT_EQ(item["path"].AsString(), "sparse");
  EXPECT_TRUE(item["stable"].AsBool());
  EXPECT_TRUE(item["certified"].AsBool());
  EXPECT_EQ(item["closed_loop_unstable"].AsDouble(), 0.0);
  EXPECT_EQ(item["open_loop_unstable"].AsDouble(), 1.0);
  EXPECT_GT(item["norm"].AsDouble(), 0.0);
  EXPECT_FALSE(item["time_limit_reached"].AsBool());
  const auto bad = ftc::testing::RunCommand(kExe + " sof --plants " + path + " --path nope");
  EXPECT_EQ(bad.status, 2);
  std::remove(path.c_str());
}

// --time-limit: a limit already past when phase 2 starts still returns the stabilising gain of
// phase 1, and says so in the JSON and in a progress line; a negative limit, and any limit on
// the dense path, are errors naming the option and its value (exit 2).
TEST(SofCli, TimeLimitStopsTheSparseSearchAndIsReported) {
  const std::string path = ::testing::TempDir() + "/heat30_coo_limit.json";
  {
    std::ofstream f(path);
    f << "[" << ftc::testing::HeatPlantJson(30) << "]\n";
  }
  const std::string run = kExe + " sof --plants " + path + " --starts 0 --json";
  const auto r = ftc::testing::RunCommand(run + " --time-limit 1e-9");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("time limit of 1e-09 s reached before round 0"), std::string::npos) << r.err;
  const ftc::io::Node item = ftc::io::Node::LoadString(r.out, "sof.json").At(0);
  EXPECT_TRUE(item["time_limit_reached"].AsBool());
  EXPECT_TRUE(item["stable"].AsBool());
  EXPECT_TRUE(item["certified"].AsBool());
  const auto none = ftc::testing::RunCommand(run + " --time-limit 0 --quiet");
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_FALSE(
      ftc::io::Node::LoadString(none.out, "sof.json").At(0)["time_limit_reached"].AsBool());
  const auto negative = ftc::testing::RunCommand(run + " --time-limit -5");
  EXPECT_EQ(negative.status, 2);
  EXPECT_NE(negative.err.find("--time-limit"), std::string::npos) << negative.err;
  EXPECT_NE(negative.err.find("-5"), std::string::npos) << negative.err;
  const auto dense = ftc::testing::RunCommand(run + " --path dense --time-limit 60");
  EXPECT_EQ(dense.status, 2);
  EXPECT_NE(dense.err.find("--path dense and --order > 0 have none"), std::string::npos)
      << dense.err;
  EXPECT_TRUE(dense.out.empty());
  const auto order = ftc::testing::RunCommand(run + " --order 1 --time-limit 60");
  EXPECT_EQ(order.status, 2);
  EXPECT_NE(order.err.find("--time-limit"), std::string::npos) << order.err;
  std::remove(path.c_str());
}

// --checkpoint: the second run on the file replays every evaluation (the JSON says so) and gives
// the first run's K and norm; a file of another plant, several plants or the sparse path are
// errors with the option and the value in one line (exit 2), and leave no file behind.
TEST(SofCli, CheckpointReplaysTheRunAndRefusesBadUse) {
  const std::string memo = ::testing::TempDir() + "/sof_cli_checkpoint.bin";
  std::remove(memo.c_str());
  // One thread: the first record is the first evaluation replayed (its kind's check).
  const std::string run =
      kExe + " sof --plants " + kPlants + " --json --quiet --threads 1 --checkpoint " + memo;
  const auto first = ftc::testing::RunCommand(run + " --plant HE1");
  ASSERT_EQ(first.status, 0) << first.err;
  const auto second = ftc::testing::RunCommand(run + " --plant HE1");
  ASSERT_EQ(second.status, 0) << second.err;
  const ftc::io::Node a = ftc::io::Node::LoadString(first.out, "first.json").At(0);
  const ftc::io::Node b = ftc::io::Node::LoadString(second.out, "second.json").At(0);
  EXPECT_GT(a["computed"].AsDouble(), 0.0);
  EXPECT_EQ(b["computed"].AsDouble(), 0.0);
  EXPECT_EQ(b["replayed"].AsDouble(), a["computed"].AsDouble() + a["replayed"].AsDouble());
  EXPECT_EQ(a["norm"].AsDouble(), b["norm"].AsDouble());
  EXPECT_EQ(a["K"].At(0).At(0).AsDouble(), b["K"].At(0).At(0).AsDouble());
  EXPECT_EQ(a["K"].At(1).At(0).AsDouble(), b["K"].At(1).At(0).AsDouble());

  // A file whose first record's value was changed (its checksum made to match): as if written
  // by a build whose arithmetic differs. Refused when the run replays it, exit 2.
  {
    std::fstream f(memo, std::ios::in | std::ios::out | std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    std::size_t at = 16;  // "FTCMEMO1" and the fingerprint
    auto u32 = [&](std::size_t i) {
      std::uint32_t v;
      std::memcpy(&v, bytes.data() + i, 4);
      return v;
    };
    const std::size_t value_at = at + 4 + u32(at) + 4;
    std::size_t end = value_at;
    for (std::uint32_t k = 0; k < u32(value_at - 4); ++k) {
      std::int64_t rows, cols;
      std::memcpy(&rows, bytes.data() + end + 16, 8);
      std::memcpy(&cols, bytes.data() + end + 24, 8);
      end += 32 + 8 * static_cast<std::size_t>(rows * cols);
    }
    double value;
    std::memcpy(&value, bytes.data() + value_at, 8);
    value = std::nextafter(value, 1e300);
    std::memcpy(bytes.data() + value_at, &value, 8);
    const std::uint64_t checksum = ftc::goals::Fnv1a(bytes.data() + at, end - at);
    std::memcpy(bytes.data() + end, &checksum, 8);
    f.seekp(0);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  const auto stale = ftc::testing::RunCommand(run + " --plant HE1");
  EXPECT_EQ(stale.status, 2) << stale.err;
  EXPECT_NE(stale.err.find("--checkpoint"), std::string::npos) << stale.err;
  EXPECT_NE(stale.err.find("differs from this build's"), std::string::npos) << stale.err;
  EXPECT_TRUE(stale.out.empty());

  const auto other = ftc::testing::RunCommand(run + " --plant AC2");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("--checkpoint"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("recorded for another problem"), std::string::npos) << other.err;
  EXPECT_TRUE(other.out.empty());
  std::remove(memo.c_str());
  const auto all = ftc::testing::RunCommand(run);
  EXPECT_EQ(all.status, 2);
  EXPECT_NE(all.err.find("a checkpoint is of one plant"), std::string::npos) << all.err;
  const std::string heat = ::testing::TempDir() + "/heat30_coo_checkpoint.json";
  std::ofstream(heat) << "[" << ftc::testing::HeatPlantJson(30) << "]\n";
  const auto sparse =
      ftc::testing::RunCommand(kExe + " sof --plants " + heat + " --quiet --checkpoint " + memo);
  EXPECT_EQ(sparse.status, 2);
  EXPECT_NE(sparse.err.find("the checkpoint is the dense path's"), std::string::npos) << sparse.err;
  EXPECT_FALSE(std::filesystem::exists(memo));
  std::remove(heat.c_str());
}

}  // namespace
