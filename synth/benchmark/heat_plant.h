#pragma once
// A synthetic family of sparse plants of the HF2D kind, for the sparse SOF tests and the
// sparse-against-dense benchmarks (bench/sparse_bench.cc): a 1-D heat (convection-diffusion-
// reaction) stencil on n cells, the same equation on finer grids as n grows:
//
//   A = c T - 0.19 I + 0.5 F,   c = 10 ((n + 1) / 31)^2,   T = tridiag(1, -2, 1),
//   F: ones on the superdiagonal,
//
// two actuators (B2: cells n/4 and 3n/4, half a unit on each neighbour), two sensors (C2: the
// mean of three cells around n/3 and 2n/3), and as in HF2D w of the size of the state and
// z = [x; u]: B1 = I, C1 = [I; 0], D12 = [0; I], D11 = 0, D21 = 0.
// The eigenvalues of A are real, -2c - 0.19 + 2 sqrt(c (c + 0.5)) cos(k pi / (n + 1)),
// k = 1..n. The diffusion c scales as 1 / h^2 so that the rightmost ones barely move with n:
// exactly one is unstable for every n (n = 30: +0.199, then -0.116; as n grows, about +0.207
// and -0.10; checked by the tests with dense eigenvalues).

#include "synth/benchmark/sparse_lft_plant.h"

namespace ftc::benchmark {

SparseLftPlant HeatPlant(int n);  // n >= 12 (std::invalid_argument otherwise)

// HeatPlant(n) with two more states, an oscillator x' = [re im; -im re] x of eigenvalues
// re +- j im, driven by actuator 0 (B2 entry `drive` on its first state) and read by sensor 0
// (C2 entry 1 on it), w and z again of the size of the state. With re > 0 and im large (say 0.5
// and 60) the pair is unstable and far from every eigenvalue of the stencil: Arnoldi near a
// real shift does not see it. Under u = K y the oscillator's block gains drive K_00 on its
// first diagonal entry, so its eigenvalues move to about re + drive K_00 / 2: with drive < 0 a
// stable pair (re < 0) becomes unstable under the negative K_00 that the stencil's unstable
// eigenvalue asks for.
SparseLftPlant HeatPlantWithOscillator(int n, double re, double im, double drive = 1.0);

}  // namespace ftc::benchmark
