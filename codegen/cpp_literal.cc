#include "codegen/cpp_literal.h"

#include <cmath>
#include <stdexcept>

#include "synth/io/json.h"

namespace ftc::codegen {

std::string CppDoubleLiteral(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("codegen: non-finite number in the header");
  std::string s = io::FormatDouble(x + 0.0);  // + 0.0 turns -0 into +0
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string CppStringLiteral(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c < 0x20 || c > 0x7e) {
      throw std::invalid_argument("codegen: non-printable character in a string literal");
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

}  // namespace ftc::codegen
