#pragma once
// sim/run_plots.h - the figures of one simulation run (`ftcsim --out DIR`), after the paper's
// Figs. 7-12, built from the run's log (run.h) and written as PNG and SVG by the plot writer
// (synth/plot/plot_writer.h: atomic, deterministic bytes):
//
//   STEM_position  x, y, z against the reference (m), one panel each (Figs. 10-12)
//   STEM_attitude  roll, pitch, yaw (deg); yaw with its reference
//   STEM_motors    commanded thrust per rotor (N) and true rotor speeds (rad/s) (Fig. 9)
//   STEM_lve       gamma_T, gamma_L, gamma_M, gamma_N used by the controller, and per rotor the
//                  LAE used by the controller (solid) against the true LAE (dashed) (Fig. 7)
//   STEM_gains     scheduled K_z, K_phi, K_theta, K_psi (1/s^2), one panel each (Fig. 8)
//   STEM_path      circle references only: the x-y path against the reference circle, equal
//                  axis scales, start, first fault onset and end marked (Fig. 12)
//
// STEM is RunStem(): "<scenario>_<controller>" with '+' written '_' (case1_ftc_mrac). Every
// time panel spans [0, duration_s] of the scenario, so a crashed run ends where it crashed;
// vertical dashed lines mark each fault onset (long dashes: the end of a ramp), green ones the
// start and end of a wind gust, a red one the crash.
//
// Decimation: the log holds one row per plant step (20,000 rows for 20 s at 1 kHz). Each series
// is reduced to at most max_points points by min-max decimation: the samples are cut into
// max_points / 2 buckets of consecutive rows and each bucket keeps its smallest and largest
// value, in time order, plus the first and last sample of the log. The drawn envelope is the
// full log's at the plot's resolution (a 2,000-point series over a 750-pixel-wide panel), so a
// short spike (a thrust transient at a fault) is not lost, as it would be by keeping every k-th
// row. Then a run of equal values keeps only its two ends (the line is the same). Non-finite
// samples are dropped (a non-finite state ends the run, so they can only come last).
// max_points = 0 keeps every row (no decimation, no run collapse).
#include <string>
#include <vector>

#include "sim/run.h"
#include "sim/scenario.h"
#include "synth/plot/plot_writer.h"

namespace ftc::sim {

struct RunPlotOptions {
  int max_points = 2000;  ///< per series, after min-max decimation (>= 4; 0: every row)
};

struct RunFigure {
  std::string name;  ///< "position", "attitude", "motors", "lve", "gains", "path"
  plot::Figure figure;
};

/// "<scenario>_<controller>", '+' written '_': the stem of the CSV log and of the plots.
std::string RunStem(const RunResult& r);

/// Indices of the rows kept by min-max decimation of y (size n) to at most max_points points,
/// increasing, then with the inside of runs of equal values removed (see above). When
/// n <= max_points only the run collapse applies; max_points = 0 returns every index.
std::vector<std::size_t> MinMaxDecimate(const std::vector<double>& y, int max_points);

/// The figures above, in that order ("path" only for a circle reference). The scenario gives
/// the fault onsets, the duration and the reference circle; the run its log and rotor count.
std::vector<RunFigure> BuildRunFigures(const Scenario& sc, const RunResult& r,
                                       const RunPlotOptions& opt = RunPlotOptions());

/// Writes every figure as DIR/STEM_NAME.png and .svg; returns the stems written
/// ("case1_ftc_position", ...). Throws io::InputError when DIR cannot be written.
std::vector<std::string> WriteRunPlots(const Scenario& sc, const RunResult& r,
                                       const std::string& dir,
                                       const RunPlotOptions& opt = RunPlotOptions());

}  // namespace ftc::sim
