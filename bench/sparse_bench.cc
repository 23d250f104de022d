// Benchmarks of the sparse path for large LFT plants (synth/lti/sparse_*.h) against the dense
// one, on the COMPleib HF2D plants:
//
//   BM_SparsePoint/<plant>   one frequency point of the open loop (K = 0): sparse LU of
//                            jwI - A at w = 1 plus Golub-Kahan-Lanczos for sigma_max (the
//                            symbolic analysis not timed: it is done once per plant)
//   BM_DensePoint/<plant>    the same value by lti::FrequencyResponse (Hessenberg set-up not
//                            timed), O(nx^2 nw) = O(nx^3) per point since nw = nx
//   BM_SparseNorm/<plant>    lti::SparseHinfNorm without the dense certificate, of the closed
//                            loop under the plant's stabilising gain of
//                            bench/compleib/data/hf2d_medium_gains.txt (K = 0 for a plant it
//                            does not name: a sampled L-infinity value if the open loop is
//                            unstable); counter "gain" says which
//   BM_DenseNorm/<plant>     lti::HinfNorm of the same closed loop formed densely (the exact
//                            norm of the certificate; +inf at once for an unstable loop)
//   BM_SofHeat/sparse:S/n:N  static-output-feedback synthesis on the synthetic heat plant of N
//                            states (synth/benchmark/heat_plant.h), by the sparse solver
//                            (SolveSparseSof, S = 1) or the dense one (SolveSof, S = 0),
//                            one random start besides K = 0 and one thread in both; counters:
//                            the norm of the returned gain, its stability and whether the norm
//                            is certified (by the dense Hamiltonian: always below 600 states), so
//                            that the two paths compare in norm and in time on a family where
//                            both finish (the HF2D medium plants take the dense path hours)
//
// The nine medium plants (256-541 states) come from bench/compleib/data/hf2d_medium.json. The
// eleven large ones (2,025-4,489 states) are not in the repository (bench/compleib/data/
// README.md): pass their file as FTC_HF2D_LARGE=path/to/large.json to register them too; the
// dense benchmarks are then registered only up to 2,025 states (BM_DenseNorm at 2,025 takes
// minutes; beyond, hours and 64 nx^2 bytes).
//
//   build/bench/bench_sparse --benchmark_filter=Sparse
//   build/bench/bench_sparse --benchmark_filter=SofHeat
//   FTC_HF2D_LARGE=large.json build/bench/bench_sparse
//       --benchmark_filter='SparseNorm/HF2D(_CD1|_CD2|_IS3|[0-9])/'     (one command line)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <deque>
#include <string>
#include <vector>

#include "synth/benchmark/gain_file.h"
#include "synth/benchmark/heat_plant.h"
#include "synth/benchmark/sof.h"
#include "synth/benchmark/sparse_lft_plant.h"
#include "synth/benchmark/sparse_sof.h"
#include "synth/lti/frequency_response.h"
#include "synth/lti/hinf_norm.h"
#include "synth/lti/sparse_frequency_response.h"
#include "synth/lti/sparse_hinf_norm.h"

namespace {

using ftc::benchmark::SparseLftPlant;

// Dense benchmarks only up to this many states (see above).
constexpr int kDenseMaxStates = 2025;

ftc::lti::SparseLowRankSystem OpenLoop(const SparseLftPlant& p) {
  return p.CloseLoop(Eigen::MatrixXd::Zero(p.nu(), p.ny()));
}

void Counters(benchmark::State& state, const SparseLftPlant& p) {
  state.counters["states"] = p.nx();
  state.counters["nonzeros"] = static_cast<double>(p.nonzeros());
}

void BM_SparsePoint(benchmark::State& state, const SparseLftPlant* p) {
  ftc::lti::SparseFrequencyResponse fr(OpenLoop(*p));
  double sigma = 0.0;
  for (auto _ : state) {
    sigma = fr.MaxSingularTriple(1.0).sigma;
    benchmark::DoNotOptimize(sigma);
  }
  Counters(state, *p);
  state.counters["sigma_max"] = sigma;
  state.counters["lu_nonzeros"] = static_cast<double>(fr.factor_nonzeros());
}

void BM_DensePoint(benchmark::State& state, const SparseLftPlant* p) {
  const ftc::lti::FrequencyResponse fr(OpenLoop(*p).ToDense());
  ftc::lti::FrequencyResponse::Workspace ws;
  double sigma = 0.0;
  for (auto _ : state) {
    sigma = fr.MaxSingularValue(1.0, ws);
    benchmark::DoNotOptimize(sigma);
  }
  Counters(state, *p);
  state.counters["sigma_max"] = sigma;
}

void BM_SparseNorm(benchmark::State& state, const SparseLftPlant* p, const Eigen::MatrixXd* K) {
  const ftc::lti::SparseLowRankSystem loop = p->CloseLoop(*K);
  ftc::lti::SparseHinfNormOptions o;
  o.certify_max_states = 0;
  ftc::lti::SparseHinfNormResult r;
  for (auto _ : state) {
    r = ftc::lti::SparseHinfNorm(loop, o);  // an opaque library call: nothing to keep alive
  }
  Counters(state, *p);
  state.counters["gain"] = K->isZero(0.0) ? 0 : 1;
  state.counters["sampled_sup"] = r.sampled_norm;
  state.counters["peak_w"] = r.sampled_peak_frequency;
  state.counters["evaluations"] = r.evaluations;
}

void BM_DenseNorm(benchmark::State& state, const SparseLftPlant* p, const Eigen::MatrixXd* K) {
  const ftc::lti::StateSpace loop = p->CloseLoop(*K).ToDense();
  ftc::lti::HinfNormResult r{};
  for (auto _ : state) {
    r = ftc::lti::HinfNorm(loop);
  }
  Counters(state, *p);
  state.counters["gain"] = K->isZero(0.0) ? 0 : 1;
  state.counters["norm"] = r.norm;  // +inf for an unstable loop
  state.counters["stable"] = r.stable ? 1 : 0;
}

void BM_SofHeat(benchmark::State& state) {
  const bool sparse = state.range(0) == 1;
  const SparseLftPlant p = ftc::benchmark::HeatPlant(static_cast<int>(state.range(1)));
  double norm = 0.0;
  bool stable = false, certified = false;
  for (auto _ : state) {
    if (sparse) {
      ftc::benchmark::SparseSofOptions o;
      o.random_starts = 1;
      o.threads = 1;
      const ftc::benchmark::SparseSofResult r = ftc::benchmark::SolveSparseSof(p, o);
      norm = r.norm;
      stable = r.stable;
      certified = r.certified;
    } else {
      ftc::benchmark::SofOptions o;
      o.random_starts = 1;
      o.threads = 1;
      const ftc::benchmark::SofResult r = ftc::benchmark::SolveSof(p.ToDense(), o);
      norm = r.norm;
      stable = r.stable;
      certified = true;  // SolveSof's norms are exact (lti::HinfNorm)
    }
  }
  Counters(state, p);
  state.counters["norm"] = norm;
  state.counters["stable"] = stable ? 1 : 0;
  state.counters["certified"] = certified ? 1 : 0;
}

// The gain of each registered plant (kept alive for the benchmarks' whole run; a deque, so
// that the pointers handed to the benchmarks stay valid as gains are added).
std::deque<Eigen::MatrixXd>& Gains() {
  static std::deque<Eigen::MatrixXd> gains;
  return gains;
}

void Register(const std::vector<SparseLftPlant>& plants,
              const std::vector<ftc::benchmark::NamedGain>& gains) {
  for (const SparseLftPlant& p : plants) {
    const SparseLftPlant* q = &p;
    const auto* g = ftc::benchmark::FindGain(gains, p.name);
    Gains().push_back(g != nullptr ? g->K : Eigen::MatrixXd::Zero(p.nu(), p.ny()));
    const Eigen::MatrixXd* K = &Gains().back();
    benchmark::RegisterBenchmark(("BM_SparsePoint/" + p.name).c_str(), BM_SparsePoint, q)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_SparseNorm/" + p.name).c_str(), BM_SparseNorm, q, K)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
    if (p.nx() <= kDenseMaxStates) {
      benchmark::RegisterBenchmark(("BM_DensePoint/" + p.name).c_str(), BM_DensePoint, q)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_DenseNorm/" + p.name).c_str(), BM_DenseNorm, q, K)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  static std::vector<SparseLftPlant> medium =
      ftc::benchmark::LoadSparsePlantsFile(FTC_SOURCE_DIR "/bench/compleib/data/hf2d_medium.json");
  static std::vector<SparseLftPlant> large;
  if (const char* path = std::getenv("FTC_HF2D_LARGE")) {
    for (auto& p : ftc::benchmark::LoadSparsePlantsFile(path)) {
      if (p.nx() > 1000) large.push_back(std::move(p));  // the medium ones are registered already
    }
  }
  const auto gains =
      ftc::benchmark::LoadGainsFile(FTC_SOURCE_DIR "/bench/compleib/data/hf2d_medium_gains.txt");
  Register(medium, gains);
  Register(large, gains);
  benchmark::RegisterBenchmark("BM_SofHeat", BM_SofHeat)
      ->ArgsProduct({{1, 0}, {30, 60, 120, 240}})
      ->ArgNames({"sparse", "n"})
      ->Unit(benchmark::kSecond)
      ->Iterations(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
