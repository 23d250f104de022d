#include "synth/benchmark/heat_plant.h"

#include <Eigen/SparseCore>
#include <stdexcept>
#include <string>
#include <vector>

namespace ftc::benchmark {

SparseLftPlant HeatPlant(int n) {
  if (n < 12) throw std::invalid_argument("HeatPlant: n must be at least 12");
  using Triplet = Eigen::Triplet<double>;
  auto make = [](int rows, int cols, const std::vector<Triplet>& t) {
    Eigen::SparseMatrix<double> M(rows, cols);
    M.setFromTriplets(t.begin(), t.end());
    M.makeCompressed();
    return M;
  };
  std::vector<Triplet> a, b2, c2, b1, c1, d12;
  const double h = (n + 1) / 31.0, c = 10.0 * h * h;  // c = 10 at n = 30
  for (int i = 0; i < n; ++i) {
    a.emplace_back(i, i, -2.0 * c - 0.19);
    if (i > 0) a.emplace_back(i, i - 1, c);
    if (i + 1 < n) a.emplace_back(i, i + 1, c + 0.5);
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
  SparseLftPlant p;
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

SparseLftPlant HeatPlantWithOscillator(int n, double re, double im, double drive) {
  const SparseLftPlant h = HeatPlant(n);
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
  SparseLftPlant p;
  p.name = "HEATOSC" + std::to_string(n);
  p.A = grow(h.A, m, m, {{n, n, re}, {n, n + 1, im}, {n + 1, n, -im}, {n + 1, n + 1, re}});
  p.B1 = grow(h.B1, m, m, {{n, n, 1.0}, {n + 1, n + 1, 1.0}});
  p.B2 = grow(h.B2, m, 2, {{n, 0, drive}});
  p.C1 = grow(Eigen::SparseMatrix<double>(h.C1.topRows(n)), m + 2, m,
              {{n, n, 1.0}, {n + 1, n + 1, 1.0}});
  p.C2 = grow(h.C2, 2, m, {{0, n, 1.0}});
  p.D11 = Eigen::SparseMatrix<double>(m + 2, m);
  p.D12 = grow(Eigen::SparseMatrix<double>(2, 2), m + 2, 2, {{m, 0, 1.0}, {m + 1, 1, 1.0}});
  p.D21 = Eigen::SparseMatrix<double>(2, m);
  return p;
}

}  // namespace ftc::benchmark
