#pragma once
// sim/fault_set.h - the verification fault set: a fixed, deterministic list of fault scenarios
// for one airframe, flown to compare two gain headers of that airframe (e.g. the tuned one and
// the paper's). Every scenario: hover at (0, 0, 1) m, 20 s at 1 kHz, FTC with the runtime's
// FDD and the header's motor lag; faults at 5 s unless said. For n rotors (rotors 1-based):
//   levels     each rotor alone at LAE 0.3, 0.5, 0.7 and 0.9                       (4 n)
//   pairs      rotor 1 at 0.2 with each other rotor at 0.6                           (n - 1)
//              rotor 1 at 0.2 with rotor 2 at 0.8 and 0.95 (the paper's case 1 family)  (2)
//   yawed      yaw 0.8 rad with rotor 1 at 0.6; yaw -1.5 rad with rotor 2 at 0.7      (2)
//   offset     from (0.5, -0.5, 1) and (-0.4, 0.3, 1.5) m, rotor 1 at 0.6 at 0.5 s;
//              from (0.3, 0.6, 0.7) m, rotor 2 at 0.5 at 0.5 s                      (3)
//   sequential rotor 1 at 0.5 at 4 s then rotor 1 + n/2 at 0.5 at 9 s;
//              rotor 2 at 0.4 at 3 s then rotor 3 at 0.4 at 8 s                       (2)
//   ramps      rotor 1 to 0.8 over 2 s; rotor 2 to 0.9 over 1 s                        (2)
// i.e. 5 n + 10 scenarios (30 for a quadrotor, 40 for a hexarotor, 50 for an octorotor).
#include <string>
#include <vector>

#include "sim/airframe_values.h"
#include "sim/run.h"
#include "sim/scenario.h"

namespace ftc::sim {

/// The fault set for `airframe` (a registry name) with `num_rotors` rotors; names are
/// "single_r<k>_<lae>", "pair_r1_r<k>", "case1_<lae>", "yawed_<i>", "offset_<i>",
/// "sequential_<i>", "ramp_<i>". Throws std::invalid_argument for fewer than 4 rotors.
std::vector<Scenario> VerificationFaultSet(const std::string& airframe, int num_rotors);

struct FaultSetRun {
  std::string name;
  Metrics metrics;
};

/// Flies every scenario in order (about 7 ms of CPU each); results in the order of `scenarios`.
std::vector<FaultSetRun> FlyFaultSet(const std::vector<Scenario>& scenarios);
/// The same with the airframe values `values` instead of the scenarios' registry airframe.
std::vector<FaultSetRun> FlyFaultSet(const std::vector<Scenario>& scenarios,
                                     const AirframeValues& values);

/// A design's fault-set flights beside a reference design's (the same scenarios, in order).
/// The means are over the faults the reference survives; ratio = design / reference mean (NaN
/// when the reference survives none).
struct FaultSetComparison {
  int faults = 0;
  int design_survived = 0;
  int reference_survived = 0;
  int lost = 0;  ///< faults the reference survives and the design does not
  double design_mean_max_error_m = 0.0;
  double reference_mean_max_error_m = 0.0;
  double ratio = 0.0;
};

/// Throws std::invalid_argument when the two lists do not name the same scenarios in order.
FaultSetComparison CompareFaultSets(const std::vector<FaultSetRun>& design,
                                    const std::vector<FaultSetRun>& reference);

}  // namespace ftc::sim
