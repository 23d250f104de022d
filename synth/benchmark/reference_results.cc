#include "synth/benchmark/reference_results.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "synth/io/input_error.h"

namespace ftc::benchmark {

namespace {

// A finite number read to its last character, or where `inf_ok` also "Inf", "inf" or "+Inf".
bool ParseNumber(const std::string& token, bool inf_ok, double& x) {
  if (inf_ok && (token == "Inf" || token == "inf" || token == "+Inf")) {
    x = std::numeric_limits<double>::infinity();
    return true;
  }
  char* end = nullptr;
  x = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0' && std::isfinite(x);
}

}  // namespace

std::vector<ReferenceResult> LoadReferenceResults(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw io::InputError(path, 0, "", path, "cannot open the reference file");
  std::vector<ReferenceResult> out;
  int number = 0;
  for (std::string line; std::getline(f, line);) {
    ++number;
    std::istringstream in(line);
    std::vector<std::string> fields;
    for (std::string t; in >> t;) fields.push_back(t);
    if (fields.empty() || fields[0][0] == '#') continue;
    ReferenceResult r;
    r.name = fields[0];
    if (fields.size() != 5) {
      throw io::InputError(path, number, r.name, line,
                           "expected 5 fields: name nx norm recheck_norm seconds");
    }
    double nx = 0.0;
    if (!ParseNumber(fields[1], false, nx) || nx < 0.0 || nx != std::floor(nx))
      throw io::InputError(path, number, r.name, fields[1], "nx must be an integer >= 0");
    r.nx = static_cast<int>(nx);
    if (!ParseNumber(fields[2], true, r.norm) || r.norm < 0.0)
      throw io::InputError(path, number, r.name, fields[2], "norm must be a number >= 0 or Inf");
    if (!ParseNumber(fields[3], true, r.recheck_norm) || r.recheck_norm < 0.0) {
      throw io::InputError(path, number, r.name, fields[3],
                           "recheck_norm must be a number >= 0 or Inf");
    }
    if (!ParseNumber(fields[4], false, r.seconds) || r.seconds < 0.0)
      throw io::InputError(path, number, r.name, fields[4], "seconds must be a number >= 0");
    if (FindReference(out, r.name) != nullptr)
      throw io::InputError(path, number, r.name, r.name, "a second line for this plant");
    out.push_back(std::move(r));
  }
  return out;
}

const ReferenceResult* FindReference(const std::vector<ReferenceResult>& results,
                                     const std::string& name) {
  for (const ReferenceResult& r : results)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace ftc::benchmark
