// io::CppIdentifierProblem: the one check of names that become C++ identifiers in generated
// code (a design's name, ftccodegen's --name and --namespace).
#include "synth/io/cpp_identifier.h"

#include <gtest/gtest.h>

namespace ftc::io {
namespace {

TEST(CppIdentifier, AcceptsOrdinaryNames) {
  for (const char* ok : {"hexa", "paper_hexa", "quad_x2", "_x", "x_", "X", "a_b_c", "ftc_generated",
                         "final", "override", "main"}) {
    EXPECT_EQ(CppIdentifierProblem(ok), "") << ok;
    EXPECT_TRUE(IsCppIdentifier(ok)) << ok;
  }
}

TEST(CppIdentifier, Empty) { EXPECT_EQ(CppIdentifierProblem(""), "empty"); }

TEST(CppIdentifier, DigitFirst) {
  EXPECT_EQ(CppIdentifierProblem("2hexa"), "starts with a digit");
  EXPECT_EQ(CppIdentifierProblem("0"), "starts with a digit");
}

TEST(CppIdentifier, OtherCharacters) {
  EXPECT_EQ(CppIdentifierProblem("a b"), "' ' is not a letter, a digit or '_'");
  EXPECT_EQ(CppIdentifierProblem("bad-input"), "'-' is not a letter, a digit or '_'");
  EXPECT_EQ(CppIdentifierProblem("a::b"), "':' is not a letter, a digit or '_'");
  EXPECT_EQ(CppIdentifierProblem("hexa.hpp"), "'.' is not a letter, a digit or '_'");
}

TEST(CppIdentifier, ReservedNames) {
  EXPECT_EQ(CppIdentifierProblem("__x"), "reserved (contains \"__\")");
  EXPECT_EQ(CppIdentifierProblem("a__b"), "reserved (contains \"__\")");
  EXPECT_EQ(CppIdentifierProblem("x__"), "reserved (contains \"__\")");
  EXPECT_EQ(CppIdentifierProblem("_X"), "reserved (starts with '_' and an upper-case letter)");
  EXPECT_EQ(CppIdentifierProblem("_Hexa"), "reserved (starts with '_' and an upper-case letter)");
}

TEST(CppIdentifier, Keywords) {
  for (const char* kw : {"int", "namespace", "class", "and", "xor_eq", "co_await", "requires",
                         "char8_t", "constinit", "nullptr", "true"}) {
    EXPECT_EQ(CppIdentifierProblem(kw), "a C++ keyword") << kw;
  }
  EXPECT_EQ(CppIdentifierProblem("Int"), "");
  EXPECT_EQ(CppIdentifierProblem("int_"), "");
}

TEST(CppIdentifier, Namespaces) {
  EXPECT_EQ(CppNamespaceProblem("ftc_generated::hexa"), "");
  EXPECT_EQ(CppNamespaceProblem("a::b::c"), "");
  EXPECT_EQ(CppNamespaceProblem("hexa"), "");
  EXPECT_EQ(CppNamespaceProblem("ftc_generated::2hexa"), "'2hexa' starts with a digit");
  EXPECT_EQ(CppNamespaceProblem("ftc_generated::__x"), "'__x' reserved (contains \"__\")");
  EXPECT_EQ(CppNamespaceProblem("int::hexa"), "'int' a C++ keyword");
  EXPECT_EQ(CppNamespaceProblem("a::"), "'' empty");
  EXPECT_EQ(CppNamespaceProblem("::a"), "'' empty");
  EXPECT_EQ(CppNamespaceProblem(""), "'' empty");
}

}  // namespace
}  // namespace ftc::io
