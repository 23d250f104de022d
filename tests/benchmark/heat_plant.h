#pragma once
// HeatPlantJson: a plant of synth/benchmark/heat_plant.h as one entry of a plants file, for the
// command-line tests.

#include <cstdio>
#include <string>

#include "synth/benchmark/heat_plant.h"

namespace ftc::testing {

// The plant as one entry of a plants file in triplet form ("format": "coo, 0-based").
inline std::string HeatPlantJson(int n) {
  const benchmark::SparseLftPlant p = benchmark::HeatPlant(n);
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
