#pragma once
// NumberText: the one way a double is written into a message for a user (an error or a
// failure: "must be in [0.1, 10]", "lae_max = 1.2: ..."): printf's %g, six significant digits,
// no trailing zeros ("0.1", "1e+06", "inf"). Machine output (JSON, generated headers) uses the
// shortest round-trip text instead (io::FormatDouble in json.h, codegen/cpp_literal.h).
// Header-only, so that every layer from synth/airframe up (and sim/) can use it.

#include <cstdio>
#include <string>

namespace ftc::io {

inline std::string NumberText(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace ftc::io
