// The sparse plant loader (synth/benchmark/coo_matrix.h, sparse_lft_plant.h) and the sparse
// frequency response and norm on medium COMPleib HF2D plants against the dense path.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "synth/benchmark/lft_plant.h"
#include "synth/benchmark/sparse_lft_plant.h"
#include "synth/io/input_error.h"
#include "synth/lti/frequency_response.h"
#include "synth/lti/hinf_norm.h"
#include "synth/lti/interconnect.h"
#include "synth/lti/sparse_frequency_response.h"
#include "synth/lti/sparse_hinf_norm.h"
#include "tests/testing/central_difference.h"
#include "tests/testing/random_matrix.h"

namespace ftc::benchmark {
namespace {

const std::string kDensePlants = FTC_SOURCE_DIR "/bench/compleib/data/plants.json";
const std::string kMedium = FTC_SOURCE_DIR "/bench/compleib/data/hf2d_medium.json";

// A 2-state plant in triplet form; tests below break one field at a time.
const char* kCoo = R"({"name": "Q", "format": "coo, 0-based",
  "nx": 2, "nw": 1, "nu": 1, "nz": 1, "ny": 1,
  "A": {"rows": 2, "cols": 2, "i": [0, 1, 0], "j": [0, 1, 1], "v": [-1, -2, 0.5]},
  "B1": {"rows": 2, "cols": 1, "i": [0], "j": [0], "v": [1]},
  "B2": {"rows": 2, "cols": 1, "i": [1], "j": [0], "v": [1]},
  "C1": {"rows": 1, "cols": 2, "i": [0, 0], "j": [0, 1], "v": [1, 3]},
  "C2": {"rows": 1, "cols": 2, "i": [0], "j": [1], "v": [1]},
  "D11": {"rows": 1, "cols": 1, "i": [], "j": [], "v": []},
  "D12": {"rows": 1, "cols": 1, "i": [0], "j": [0], "v": [0.25]},
  "D21": {"rows": 1, "cols": 1, "i": [], "j": [], "v": []}})";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

struct Caught {
  std::string key, reason;
  int line = -1;
};

Caught ErrorOf(const std::string& plant) {
  try {
    LoadSparsePlantsString("[\n" + plant + "]", "p.json");
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.file(), "p.json");
    return {e.key(), e.reason(), e.line()};
  }
  return {"no error", "", -1};
}

TEST(SparseLftPlant, ReadsTriplets) {
  const auto plants = LoadSparsePlantsString(std::string("[") + kCoo + "]", "p.json");
  ASSERT_EQ(plants.size(), 1u);
  const SparseLftPlant& p = plants[0];
  EXPECT_EQ(p.nx(), 2);
  EXPECT_EQ(p.A.nonZeros(), 3);
  EXPECT_EQ(p.A.coeff(0, 1), 0.5);
  EXPECT_EQ(p.C1.coeff(0, 1), 3.0);
  EXPECT_EQ(p.D11.nonZeros(), 0);
  EXPECT_EQ(p.nonzeros(), 3 + 1 + 1 + 2 + 1 + 0 + 1 + 0);
  // The dense loader reads the same file to the same numbers.
  const auto dense = LoadPlantsString(std::string("[") + kCoo + "]", "p.json");
  EXPECT_EQ(dense[0].A, Eigen::MatrixXd(p.A));
  EXPECT_EQ(dense[0].D12, Eigen::MatrixXd(p.D12));
}

TEST(SparseLftPlant, ReadsListsOfRowsLikeTheDenseLoader) {
  const auto dense = LoadPlantsFile(kDensePlants);
  const auto sparse = LoadSparsePlantsFile(kDensePlants);
  ASSERT_EQ(dense.size(), sparse.size());
  for (std::size_t k = 0; k < dense.size(); ++k) {
    const LftPlant back = sparse[k].ToDense();
    EXPECT_EQ(back.A, dense[k].A) << dense[k].name;
    EXPECT_EQ(back.B1, dense[k].B1) << dense[k].name;
    EXPECT_EQ(back.C2, dense[k].C2) << dense[k].name;
    EXPECT_EQ(back.D21, dense[k].D21) << dense[k].name;
  }
}

TEST(SparseLftPlant, RejectsBadTriplets) {
  const std::string good = kCoo;
  // Out-of-range row index: the key path names the entry; the line is that of the entry.
  Caught e = ErrorOf(Replace(good, R"("i": [0, 1, 0])", R"("i": [0, 2, 0])"));
  EXPECT_EQ(e.key, "[0].A.i[1]");
  EXPECT_EQ(e.line, 4);
  EXPECT_NE(e.reason.find("out of range"), std::string::npos);
  e = ErrorOf(Replace(good, R"("j": [0, 1, 1])", R"("j": [0, 1, -1])"));
  EXPECT_EQ(e.key, "[0].A.j[2]");
  // A duplicate (i, j) pair.
  e = ErrorOf(Replace(good, R"("j": [0, 1, 1])", R"("j": [0, 1, 0])"));
  EXPECT_EQ(e.key, "[0].A.i[2]");
  EXPECT_NE(e.reason.find("duplicate entry (0, 0)"), std::string::npos);
  // Lists of different lengths.
  e = ErrorOf(Replace(good, R"("v": [-1, -2, 0.5])", R"("v": [-1, -2])"));
  EXPECT_EQ(e.key, "[0].A");
  EXPECT_NE(e.reason.find("same length"), std::string::npos);
  // Sizes that disagree with nx..ny.
  e = ErrorOf(Replace(good, R"("B1": {"rows": 2)", R"("B1": {"rows": 3)"));
  EXPECT_EQ(e.key, "[0].B1.rows");
  EXPECT_EQ(e.line, 5);
  // A non-integer index, a non-finite value, an unknown key, an unknown format.
  EXPECT_EQ(ErrorOf(Replace(good, R"("i": [0], "j": [0], "v": [1]},
  "B2")",
                            R"("i": [0.5], "j": [0], "v": [1]},
  "B2")"))
                .key,
            "[0].B1.i[0]");
  EXPECT_EQ(ErrorOf(Replace(good, "[0.25]", "[.inf]")).key, "[0].D12.v[0]");
  EXPECT_EQ(ErrorOf(Replace(good, R"("rows": 1, "cols": 1, "i": [], )",
                            R"("rows": 1, "cols": 1, "k": 0, "i": [], )"))
                .key,
            "[0].D11.k");
  EXPECT_EQ(ErrorOf(Replace(good, "coo, 0-based", "coo, 1-based")).key, "[0].format");
  // Dense rows where the format promises triplets.
  EXPECT_EQ(ErrorOf(Replace(good, R"({"rows": 2, "cols": 1, "i": [0], "j": [0], "v": [1]})",
                            "[[1], [0]]"))
                .key,
            "[0].B1");
}

// Medium plants: loaded once for the tests below (518 kB, 9 plants).
const std::vector<SparseLftPlant>& Medium() {
  static const std::vector<SparseLftPlant> plants = LoadSparsePlantsFile(kMedium);
  return plants;
}

const SparseLftPlant& MediumPlant(const std::string& name) {
  for (const auto& p : Medium()) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no plant " + name);
}

TEST(SparseLftPlant, LoadsTheNineMediumHf2dPlants) {
  ASSERT_EQ(Medium().size(), 9u);
  EXPECT_EQ(MediumPlant("HF2D1_M541").nx(), 541);
  EXPECT_EQ(MediumPlant("HF2D9_M256").A.nonZeros(), 1216);
  EXPECT_EQ(MediumPlant("HF2D9_M256").nz(), 258);
}

// The closed loop of HF2D9_M256 under a gain K: frequency response and norm, sparse vs dense.
// Tolerances: the response to 1e-9 relative (sparse LU vs Hessenberg solves of a system with
// |A|_1 about 1e3); the norm, to the 1e-6 relative that the sparse path promises
// (bench/compleib/README.md).
constexpr double kResponseRel = 1e-9;
constexpr double kNormRel = 1e-6;

TEST(SparseLftPlant, ClosedLoopResponseMatchesDense) {
  const SparseLftPlant& p = MediumPlant("HF2D9_M256");
  Eigen::MatrixXd K(p.nu(), p.ny());
  K << -0.5, 0.2, 0.1, -0.3;
  const lti::SparseLowRankSystem loop = p.CloseLoop(K);
  const lti::StateSpace dense =
      lti::LowerLft(p.ToDense().ToStateSpace(), lti::StateSpace::Gain(K), p.ny(), p.nu());
  EXPECT_EQ((loop.ToDense().A - dense.A).norm(), 0.0);
  lti::SparseFrequencyResponse fr(loop);
  const lti::FrequencyResponse fd(dense);
  for (double w : {0.0, 1.0, 30.0}) {
    fr.Factor(w);
    const Eigen::MatrixXcd G = fr.Matrix(), Gd = fd.AtFrequency(w);
    EXPECT_LE((G - Gd).norm(), kResponseRel * Gd.norm()) << "w = " << w;
    const double s = fr.MaxSingularValue(w), sd = lti::MaxSingularValue(Gd);
    EXPECT_NEAR(s, sd, kResponseRel * sd) << "w = " << w;
  }
}

// A stabilising static gain of HF2D_CD1_M256 (the open loop has one unstable pole, +1.09),
// found by a random search on the spectral abscissa of A + B2 K C2 (it is -0.165 with this K).
Eigen::MatrixXd StabilisingGainCd1() {
  Eigen::MatrixXd K(2, 2);
  K << -2.2842995662370198, -0.10030328118265819, -1.7520768676616827, -0.84040335012791612;
  return K;
}

TEST(SparseLftPlant, NormOfAMediumPlantMatchesTheDenseNorm) {
  // One dense reference only (lti::HinfNorm, the certificate inside SparseHinfNorm; about 8 s
  // of CPU at 256 states with nw = 256, most of this test): the certificate's bracket
  // [exact, (1 + 2 tol) exact] is that independent reference.
  const SparseLftPlant& p = MediumPlant("HF2D_CD1_M256");
  const lti::SparseHinfNormResult r = lti::SparseHinfNorm(p.CloseLoop(StabilisingGainCd1()));
  ASSERT_TRUE(r.certified);
  EXPECT_TRUE(r.stability_checked && r.stable);
  EXPECT_FALSE(r.sampling_missed_peak);
  const double exact = r.upper_bound / (1.0 + 2.0 * lti::SparseHinfNormOptions{}.certify_tolerance);
  // The sampled value alone (grid + golden section): 1e-6 relative as well, and a lower bound.
  EXPECT_NEAR(r.sampled_norm, exact, kNormRel * exact);
  EXPECT_LE(r.sampled_norm, exact * (1.0 + 1e-9));
  EXPECT_LE(r.norm, r.upper_bound);
}

TEST(SparseLftPlant, UnstableOpenLoopIsReportedByTheCertificate) {
  const SparseLftPlant& p = MediumPlant("HF2D_CD1_M256");
  const lti::SparseHinfNormResult r = lti::SparseHinfNorm(p.CloseLoop(Eigen::MatrixXd::Zero(2, 2)));
  EXPECT_TRUE(r.stability_checked);
  EXPECT_FALSE(r.stable);
  EXPECT_TRUE(std::isinf(r.norm));
  EXPECT_TRUE(std::isfinite(r.sampled_norm));  // the sampled L-infinity value stays finite
}

// d sigma_max / dK by two sparse solves against central differences, on a random sparse plant
// (40 states, nw = nz = 30 so that the Lanczos path is used, nu = 2, ny = 3). Tolerance: the
// central difference with h = 1e-6 is exact to O(h^2) times the third derivative plus rounding
// eps sigma / h, about 1e-9 relative; asked 1e-6 of the gradient's norm.
TEST(SparseLftPlant, SigmaGradientMatchesFiniteDifferences) {
  std::mt19937 rng(21u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto sparse = [&](int rows, int cols, double density) {
    Eigen::MatrixXd M = testing::RandomNormal(rng, rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        if (uniform(rng) > density) M(i, j) = 0.0;
    return Eigen::SparseMatrix<double>(M.sparseView(0.0, 0.0));
  };
  SparseLftPlant p;
  p.name = "random";
  const Eigen::MatrixXd A =
      Eigen::MatrixXd(sparse(40, 40, 0.1)) - 4.0 * Eigen::MatrixXd::Identity(40, 40);
  p.A = A.sparseView(0.0, 0.0);
  p.B1 = sparse(40, 30, 0.2);
  p.B2 = sparse(40, 2, 0.5);
  p.C1 = sparse(30, 40, 0.2);
  p.C2 = sparse(3, 40, 0.5);
  p.D11 = sparse(30, 30, 0.05);
  p.D12 = sparse(30, 2, 0.3);
  p.D21 = sparse(3, 30, 0.3);
  Eigen::MatrixXd K(2, 3);
  K << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1;
  const double w = 0.8;
  lti::SparseFrequencyResponse fr(p.CloseLoop(K));
  const lti::SingularTriple t = fr.MaxSingularTriple(w);
  ASSERT_GT(t.iterations, 0);
  const Eigen::MatrixXd grad = p.SigmaGradient(fr, t.u, t.v);
  constexpr double h = 1e-6;
  // The differences by the dense SVD of G (exact to rounding, not the Lanczos residual).
  lti::SparseResponseOptions dense;
  dense.dense_max_dim = 100;
  const Eigen::MatrixXd fd = testing::CentralDifference(
      [&](const Eigen::MatrixXd& k) {
        return lti::SparseFrequencyResponse(p.CloseLoop(k), dense).MaxSingularValue(w);
      },
      K, h);
  EXPECT_LE((grad - fd).norm(), 1e-6 * fd.norm()) << "gradient\n" << grad << "\nfd\n" << fd;
}

}  // namespace
}  // namespace ftc::benchmark
