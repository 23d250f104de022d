#!/usr/bin/env python3
"""New plants of the COMPleib HF2D kind, for checking the sparse SOF path on plants it was not
developed on (bench/compleib/README.md, "Plants of the same family that COMPleib does not
have"). Python 3 standard library only; writes a plants file in the triplet format of
bench/compleib/data/README.md.

The model: a 2-D convection-diffusion-reaction equation on the unit square, temperature 0 on
the boundary, m x m interior cells of width h = 1 / (m + 1) (nx = m^2, cell (i, j) is state
i m + j, i the row y = (i + 1) h, j the column x = (j + 1) h):

  T_t = div(k grad T) - v . grad T + r T + B2 u + B1 w,   k(x, y) = k0 (1 + kx x + ky y),

the diffusion by the conservative 5-point stencil (k at the cell faces), the convection by
central differences, as the HF2D plants (A with 5 nonzeros per row; HF2D_CD* asymmetric).
u: two actuators, each heating a square patch of (2 s + 1)^2 cells with one gain; y: ny = 2, 3
or 4 sensors, each the mean temperature of a square patch; w: a random subset of the cells
(a fraction of nx), one weight; z = [c1 x; d u] (nz = nx + 2), D11 = D21 = 0.

The reaction r sets how many eigenvalues of A are unstable: with the mean diffusion kbar and
the convection shift |v|^2 / (4 kbar) of the constant-coefficient operator, the modes of the
Laplacian on the square are -kbar pi^2 (p^2 + q^2), so r between the q-th and the next of these
levels (plus the shift) leaves about q of them unstable (about: k varies, and the grid is
finite; 0 gives a stable open loop). The script does not check the count; the sparse path
reports it (open-loop unstable).

  heat2d_plants.py SEED OUT.json SIZES UNSTABLE
    SIZES: m of each plant, comma-separated; UNSTABLE: the target count q of each

Every random draw comes from one random.Random(SEED) in a fixed order, so the same arguments
give the same file, byte for byte (Python's Mersenne Twister and its uniform, randrange and
choice are stable across versions; floats are written by repr, shortest round trip). Plant k
is named H2D_S<SEED>_<k>_M<nx>.
"""
import json
import math
import random
import sys


def make_plant(name, m, k0, kx, ky, vx, vy, r, actuators, sensors, w_cells, w_gain, c1, d):
    n = m * m
    h = 1.0 / (m + 1)

    def k(x, y):
        return k0 * (1.0 + kx * x + ky * y)

    ai, aj, av = [], [], []
    for i in range(m):
        for j in range(m):
            x, y = (j + 1) * h, (i + 1) * h
            east, west = k(x + h / 2, y), k(x - h / 2, y)
            north, south = k(x, y + h / 2), k(x, y - h / 2)
            ai.append(i * m + j)
            aj.append(i * m + j)
            av.append(-(east + west + north + south) / h ** 2 + r)
            for di, dj, face, velocity in ((0, 1, east, -vx), (0, -1, west, vx),
                                           (1, 0, north, -vy), (-1, 0, south, vy)):
                ii, jj = i + di, j + dj
                if 0 <= ii < m and 0 <= jj < m:
                    ai.append(i * m + j)
                    aj.append(ii * m + jj)
                    av.append(face / h ** 2 + velocity / (2 * h))

    def patch(ci, cj, s):
        return [i * m + j for i in range(max(0, ci - s), min(m, ci + s + 1))
                for j in range(max(0, cj - s), min(m, cj + s + 1))]

    b2 = {"i": [], "j": [], "v": []}
    for col, (ci, cj, s, gain) in enumerate(actuators):
        for c in patch(ci, cj, s):
            b2["i"].append(c)
            b2["j"].append(col)
            b2["v"].append(gain)
    c2 = {"i": [], "j": [], "v": []}
    for row, (ci, cj, s) in enumerate(sensors):
        cells = patch(ci, cj, s)
        for c in cells:
            c2["i"].append(row)
            c2["j"].append(c)
            c2["v"].append(1.0 / len(cells))
    ny = len(sensors)

    def mat(rows, cols, t=None):
        t = t or {"i": [], "j": [], "v": []}
        return {"rows": rows, "cols": cols, "i": t["i"], "j": t["j"], "v": t["v"]}

    return {"name": name, "nx": n, "nw": n, "nu": 2, "nz": n + 2, "ny": ny,
            "format": "coo, 0-based",
            "A": mat(n, n, {"i": ai, "j": aj, "v": av}),
            "B1": mat(n, n, {"i": w_cells, "j": w_cells, "v": [w_gain] * len(w_cells)}),
            "B2": mat(n, 2, b2),
            "C1": mat(n + 2, n, {"i": list(range(n)), "j": list(range(n)), "v": [c1] * n}),
            "C2": mat(ny, n, c2),
            "D11": mat(n + 2, n),
            "D12": mat(n + 2, 2, {"i": [n, n + 1], "j": [0, 1], "v": [d, d]}),
            "D21": mat(ny, n)}


def random_plant(rng, name, m, unstable):
    k0 = 10 ** rng.uniform(-2.0, -0.3)
    kx, ky = rng.uniform(0.0, 1.5), rng.uniform(0.0, 1.5)
    vx, vy = 4 * k0 * rng.uniform(-1.0, 1.0), 4 * k0 * rng.uniform(-1.0, 1.0)
    kbar = k0 * (1.0 + (kx + ky) / 2)
    levels = sorted(p * p + q * q for p in range(1, 5) for q in range(1, 5))
    shift = (vx * vx + vy * vy) / (4 * kbar)
    if unstable == 0:
        r = kbar * math.pi ** 2 * levels[0] * rng.uniform(0.3, 0.9) + shift
    else:
        lo, hi = levels[unstable - 1], levels[unstable]
        r = kbar * math.pi ** 2 * (lo + (hi - lo) * rng.uniform(0.2, 0.6)) + shift
    s = max(1, m // 10)
    actuators = [(rng.randrange(s, m - s), rng.randrange(s, m - s), s, 10 ** rng.uniform(0.0, 2.0))
                 for _ in range(2)]
    ny = rng.choice([2, 3, 4])
    sensors = [(rng.randrange(m), rng.randrange(m), s // 2) for _ in range(ny)]
    w_gain = 10 ** rng.uniform(-1.0, 3.0)
    c1 = rng.choice([0.5, 0.7071, 2.2361, 7.0711])
    d = rng.choice([0.7071, 2.2361, 5.0, 7.0711])
    fraction = rng.choice([0.25, 0.5, 1.0])
    w_cells = sorted(rng.sample(range(m * m), max(1, int(fraction * m * m))))
    return make_plant(name, m, k0, kx, ky, vx, vy, r, actuators, sensors, w_cells, w_gain, c1, d)


def main(argv):
    if len(argv) != 5:
        sys.exit(__doc__.split("\n\n")[-2])
    seed, out = int(argv[1]), argv[2]
    sizes = [int(s) for s in argv[3].split(",")]
    unstable = [int(s) for s in argv[4].split(",")]
    if len(sizes) != len(unstable) or min(sizes) < 4 or not all(0 <= q <= 8 for q in unstable):
        sys.exit("heat2d_plants.py: SIZES and UNSTABLE need one entry per plant, m >= 4, 0 <= q <= 8")
    rng = random.Random(seed)
    plants = [random_plant(rng, f"H2D_S{seed}_{k}_M{m * m}", m, q)
              for k, (m, q) in enumerate(zip(sizes, unstable))]
    with open(out, "w") as f:
        f.write("[\n" + ",\n".join(json.dumps(p) for p in plants) + "\n]\n")
    for p in plants:
        print(p["name"], p["nx"], "states, ny =", p["ny"])


if __name__ == "__main__":
    main(sys.argv)
