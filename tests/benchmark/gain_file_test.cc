// The gains file (synth/benchmark/gain_file.h): parsing, every input error with its file, line
// and key, and the committed bench/compleib/data/hf2d_medium_gains.txt (one stabilising gain
// of the right size per medium HF2D plant).
#include "synth/benchmark/gain_file.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <fstream>
#include <string>

#include "synth/benchmark/sparse_lft_plant.h"
#include "synth/io/input_error.h"

namespace ftc::benchmark {
namespace {

const std::string kMedium = FTC_SOURCE_DIR "/bench/compleib/data/hf2d_medium.json";
const std::string kMediumGains = FTC_SOURCE_DIR "/bench/compleib/data/hf2d_medium_gains.txt";

// Writes `text` to a file of its own and returns its path.
std::string WriteFile(const std::string& text, const std::string& tag) {
  const std::string path = testing::TempDir() + "gains_" + tag + ".txt";
  std::ofstream(path) << text;
  return path;
}

struct Caught {
  std::string file, key, value, reason;
  int line = -1;
};

Caught ErrorOfFile(const std::string& text, const std::string& tag) {
  const std::string path = WriteFile(text, tag);
  try {
    LoadGainsFile(path);
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), path);
    return {e.file(), e.key(), e.value(), e.reason(), e.line()};
  }
  return {"", "no error", "", "", -1};
}

TEST(GainFile, ParsesRowsExactly) {
  const Eigen::MatrixXd K = ParseGainRows(" 1.5 -2e-3 ; 0x1p-2  7 ", "f", 1, "k");
  ASSERT_EQ(K.rows(), 2);
  ASSERT_EQ(K.cols(), 2);
  // Exact: each entry is the double its text rounds to (strtod).
  EXPECT_EQ(K(0, 0), 1.5);
  EXPECT_EQ(K(0, 1), -2e-3);
  EXPECT_EQ(K(1, 0), 0.25);
  EXPECT_EQ(K(1, 1), 7.0);
  const Eigen::MatrixXd row = ParseGainRows("3 4 5", "f", 1, "k");
  EXPECT_EQ(row.rows(), 1);
  EXPECT_EQ(row.cols(), 3);
}

TEST(GainFile, ReadsNamedGainsInFileOrderSkippingComments) {
  const std::string path =
      WriteFile("# a comment\n\nB  1 2; 3 4   # trailing comment\n  A\t-0.5\n", "good");
  const auto gains = LoadGainsFile(path);
  ASSERT_EQ(gains.size(), 2u);
  EXPECT_EQ(gains[0].name, "B");
  EXPECT_EQ(gains[0].K, (Eigen::MatrixXd(2, 2) << 1, 2, 3, 4).finished());
  EXPECT_EQ(gains[1].name, "A");
  EXPECT_EQ(gains[1].K, Eigen::MatrixXd::Constant(1, 1, -0.5));
  ASSERT_NE(FindGain(gains, "A"), nullptr);
  EXPECT_EQ(FindGain(gains, "A")->name, "A");
  EXPECT_EQ(FindGain(gains, "C"), nullptr);
}

TEST(GainFile, EachBadLineIsAnErrorAtItsLineAndKey) {
  struct Case {
    const char* text;
    int line;
    const char* key;
    const char* value;
    const char* reason;
  };
  const Case cases[] = {
      {"P 1 2\nQ 1 x2\n", 2, "Q", "x2", "a gain entry must be a finite number"},
      {"P 1 2.5.1\n", 1, "P", "2.5.1", "a gain entry must be a finite number"},
      {"P 1 inf\n", 1, "P", "inf", "a gain entry must be a finite number"},
      {"P 1 nan\n", 1, "P", "nan", "a gain entry must be a finite number"},
      {"# c\nP 1 2; 3\n", 2, "P", "1 2; 3", "the rows of a gain differ in length"},
      {"P 1 2; ; 3 4\n", 1, "P", "1 2; ; 3 4", "a gain row is empty"},
      {"P 1\n\nP 2\n", 3, "P", "P", "a second gain of this name"},
      {"P\n", 1, "P", "", "a name without a gain"},
  };
  int tag = 0;
  for (const Case& c : cases) {
    const Caught e = ErrorOfFile(c.text, "bad" + std::to_string(tag++));
    EXPECT_EQ(e.line, c.line) << c.text;
    EXPECT_EQ(e.key, c.key) << c.text;
    EXPECT_EQ(e.value, c.value) << c.text;
    EXPECT_EQ(e.reason, c.reason) << c.text;
  }
  try {
    LoadGainsFile(testing::TempDir() + "no_such_gains_file.txt");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason(), "cannot open the gains file");
  }
}

// Every medium plant has one gain, of its size, and it stabilises A + B2 K C2 by dense
// eigenvalues. The rightmost are at -0.0058 (HF2D9_M256, by LAPACK through SciPy as well) to
// -0.49; the bound -1e-3 leaves room for their rounding, which is of order 1e-16 times the
// 1-norms of these matrices (73 to 1,170) times an eigenvalue condition number.
TEST(GainFile, TheMediumGainsStabiliseTheirPlants) {
  const auto plants = LoadSparsePlantsFile(kMedium);
  const auto gains = LoadGainsFile(kMediumGains);
  ASSERT_EQ(gains.size(), plants.size());
  for (const SparseLftPlant& p : plants) {
    const NamedGain* g = FindGain(gains, p.name);
    ASSERT_NE(g, nullptr) << p.name;
    ASSERT_EQ(g->K.rows(), p.nu()) << p.name;
    ASSERT_EQ(g->K.cols(), p.ny()) << p.name;
    const Eigen::MatrixXd Acl =
        Eigen::MatrixXd(p.A) + Eigen::MatrixXd(p.B2) * g->K * Eigen::MatrixXd(p.C2);
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(Acl, false).eigenvalues();
    EXPECT_LT(ev.real().maxCoeff(), -1e-3) << p.name;
  }
}

}  // namespace
}  // namespace ftc::benchmark
