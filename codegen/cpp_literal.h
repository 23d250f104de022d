#pragma once
// Numbers as C++ literals that read back to exactly the same double (docs/style.md: OSQP's "%.20f"
// and std::to_string lose digits; a clock in the banner breaks golden diffs).
//
//   CppDoubleLiteral(30.0)    == "30.0"     (io::FormatDouble gives "30": not a double literal)
//   CppDoubleLiteral(1e-05)   == "1e-05"
//   CppDoubleLiteral(0.1075)  == "0.1075"
//   CppDoubleLiteral(-0.0)    == "0.0"      (negative zero is written as zero)
//
// The digits are the shortest round-trip form (std::to_chars via io::FormatDouble), so
// strtod(CppDoubleLiteral(x)) == x for every finite x. Non-finite values throw
// std::invalid_argument (a header has no literal for them).

#include <string>

namespace ftc::codegen {

std::string CppDoubleLiteral(double x);

// A C++ string literal body: printable ASCII only, with " and \ escaped; other bytes throw
// std::invalid_argument.
std::string CppStringLiteral(const std::string& s);

}  // namespace ftc::codegen
