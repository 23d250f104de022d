#pragma once
// A small sparse plant of the HF2D kind for the sparse SOF tests: a 1-D heat (convection-
// diffusion-reaction) stencil on n cells with one unstable eigenvalue,
//
//   A = 10 T - 0.19 I + 0.5 F,   T = tridiag(1, -2, 1),  F: ones on the superdiagonal,
//
// two actuators (B2: cells n/4 and 3n/4, half a unit on each neighbour), two sensors (C2: the
// mean of three cells around n/3 and 2n/3), and as in HF2D w of the size of the state and
// z = [x; u]: B1 = I, C1 = [I; 0], D12 = [0; I], D11 = 0, D21 = 0.
// For n = 30 the eigenvalues of A are real (-20.19 + 2 sqrt(105) cos(k pi / 31)), the rightmost
// +0.199 and the next -0.116 (checked by the tests with dense eigenvalues).

#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "synth/benchmark/sparse_lft_plant.h"

namespace ftc::testing {

inline benchmark::SparseLftPlant HeatPlant(int n) {
  using Triplet = Eigen::Triplet<double>;
  auto make = [](int rows, int cols, const std::vector<Triplet>& t) {
    Eigen::SparseMatrix<double> M(rows, cols);
    M.setFromTriplets(t.begin(), t.end());
    M.makeCompressed();
    return M;
  };
  std::vector<Triplet> a, b2, c2, b1, c1, d12;
  for (int i = 0; i < n; ++i) {
    a.emplace_back(i, i, -20.0 - 0.19);
    if (i > 0) a.emplace_back(i, i - 1, 10.0);
    if (i + 1 < n) a.emplace_back(i, i + 1, 10.0 + 0.5);
    b1.emplace_back(i, i, 1.0);
    c1.emplace_back(i, i, 1.0);
  }
  for (int k = 0; k < 2; ++k) {
    const int at = (k == 0 ? n / 4 : 3 * n / 4);
    b2.emplace_back(at, k, 1.0);
    b2.emplace_back(at - 1, k, 0.5);
    b2.emplace_back(at + 1, k, 0.5);
    const int s = (k == 0 ? n / 3 : 2 * n / 3);
    for (int d = -1; d <= 1; ++d) c2.emplace_back(k, s + d, 1.0 / 3.0);
    d12.emplace_back(n + k, k, 1.0);
  }
  benchmark::SparseLftPlant p;
  p.name = "HEAT" + std::to_string(n);
  p.A = make(n, n, a);
  p.B1 = make(n, n, b1);
  p.B2 = make(n, 2, b2);
  p.C1 = make(n + 2, n, c1);
  p.C2 = make(2, n, c2);
  p.D11 = make(n + 2, n, {});
  p.D12 = make(n + 2, 2, d12);
  p.D21 = make(2, n, {});
  return p;
}

// HeatPlant(n) with two more states, an oscillator x' = [re im; -im re] x of eigenvalues
// re +- j im, driven by actuator 0 (B2 entry 1 on its first state) and read by sensor 0 (C2 entry
// 1 on it), w and z again of the size of the state. With re > 0 and im large (say 0.5 and 60)
// the pair is unstable and far from every eigenvalue of the stencil: Arnoldi near a real shift
// does not see it.
inline benchmark::SparseLftPlant HeatPlantWithOscillator(int n, double re, double im) {
  const benchmark::SparseLftPlant h = HeatPlant(n);
  const int m = n + 2;
  auto grow = [](const Eigen::SparseMatrix<double>& M, int rows, int cols,
                 std::vector<Eigen::Triplet<double>> extra) {
    for (int c = 0; c < M.outerSize(); ++c) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(M, c); it; ++it) {
        extra.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
      }
    }
    Eigen::SparseMatrix<double> out(rows, cols);
    out.setFromTriplets(extra.begin(), extra.end());
    out.makeCompressed();
    return out;
  };
  benchmark::SparseLftPlant p;
  p.name = "HEATOSC" + std::to_string(n);
  p.A = grow(h.A, m, m, {{n, n, re}, {n, n + 1, im}, {n + 1, n, -im}, {n + 1, n + 1, re}});
  p.B1 = grow(h.B1, m, m, {{n, n, 1.0}, {n + 1, n + 1, 1.0}});
  p.B2 = grow(h.B2, m, 2, {{n, 0, 1.0}});
  p.C1 = grow(Eigen::SparseMatrix<double>(h.C1.topRows(n)), m + 2, m,
              {{n, n, 1.0}, {n + 1, n + 1, 1.0}});
  p.C2 = grow(h.C2, 2, m, {{0, n, 1.0}});
  p.D11 = Eigen::SparseMatrix<double>(m + 2, m);
  p.D12 = grow(Eigen::SparseMatrix<double>(2, 2), m + 2, 2, {{m, 0, 1.0}, {m + 1, 1, 1.0}});
  p.D21 = Eigen::SparseMatrix<double>(2, m);
  return p;
}

// The plant as one entry of a plants file in triplet form ("format": "coo, 0-based").
inline std::string HeatPlantJson(int n) {
  const benchmark::SparseLftPlant p = HeatPlant(n);
  auto coo = [](const Eigen::SparseMatrix<double>& M) {
    std::string i, j, v;
    for (int c = 0; c < M.outerSize(); ++c) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(M, c); it; ++it) {
        const std::string sep = i.empty() ? "" : ", ";
        i += sep + std::to_string(it.row());
        j += sep + std::to_string(it.col());
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", it.value());
        v += sep + buf;
      }
    }
    return "{\"rows\": " + std::to_string(M.rows()) + ", \"cols\": " + std::to_string(M.cols()) +
           ", \"i\": [" + i + "], \"j\": [" + j + "], \"v\": [" + v + "]}";
  };
  return "{\"name\": \"" + p.name +
         "\", \"format\": \"coo, 0-based\", \"nx\": " + std::to_string(p.nx()) +
         ", \"nw\": " + std::to_string(p.nw()) + ", \"nu\": 2, \"nz\": " + std::to_string(p.nz()) +
         ", \"ny\": 2, \"A\": " + coo(p.A) + ", \"B1\": " + coo(p.B1) + ", \"B2\": " + coo(p.B2) +
         ", \"C1\": " + coo(p.C1) + ", \"C2\": " + coo(p.C2) + ", \"D11\": " + coo(p.D11) +
         ", \"D12\": " + coo(p.D12) + ", \"D21\": " + coo(p.D21) + "}";
}

}  // namespace ftc::testing
