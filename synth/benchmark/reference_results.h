#pragma once
// Reference results per plant, e.g. HIFOO's on the COMPleib plants
// (bench/compleib/data/hifoo_reference.txt, hifoo_more.txt): one plant per line,
//
//   NAME  nx  norm  recheck_norm  seconds
//
// blank lines and lines starting with '#' skipped. norm is the reference tool's H-infinity
// norm, "Inf" ("inf" and "+Inf" too) where it found no stabilising gain; recheck_norm an
// independent recomputation of it, which may be "Inf" as well; seconds its wall time. Any other line (a missing field, a field that is not a number, a
// negative time, a name given twice) is an io::InputError naming the file, the 1-based line,
// the plant and the text.

#include <string>
#include <vector>

namespace ftc::benchmark {

struct ReferenceResult {
  std::string name;
  int nx = 0;
  double norm = 0.0;  // +infinity: no stabilising gain found
  double recheck_norm = 0.0;
  double seconds = 0.0;
};

std::vector<ReferenceResult> LoadReferenceResults(const std::string& path);

// The result named `name` in `results`, or nullptr.
const ReferenceResult* FindReference(const std::vector<ReferenceResult>& results,
                                     const std::string& name);

}  // namespace ftc::benchmark
