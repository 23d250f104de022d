#pragma once
// The one check of a name that becomes a C++ identifier in generated code (a design's `name:`,
// ftccodegen's --name, each part of a --namespace). Used where the name is read, so a user sees
// the file:line: key: value error before any synthesis, and again by the header emitter.
//
// A valid name: [A-Za-z_][A-Za-z0-9_]*, not a C++20 keyword or alternative token (`int`,
// `and`, ...), and not reserved to the implementation ([lex.name]: no "__" anywhere, no "_"
// followed by an upper-case letter at the start).

#include <string>
#include <string_view>

namespace ftc::io {

// Empty when `name` is a valid identifier; else why not, e.g. "reserved (starts with '_' and an
// upper-case letter)", for the user's error message.
std::string CppIdentifierProblem(std::string_view name);

inline bool IsCppIdentifier(std::string_view name) { return CppIdentifierProblem(name).empty(); }

// The same for a namespace name "a::b::c": empty when every part is a valid identifier; else
// the first bad part and why, e.g. "'2hexa' starts with a digit".
std::string CppNamespaceProblem(std::string_view name);

}  // namespace ftc::io
