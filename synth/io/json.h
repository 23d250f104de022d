#pragma once
// A small JSON value for machine-readable output (--json) and reports.
//
// Objects keep insertion order, so output is deterministic. Numbers are printed in the
// shortest form that reads back to the same double (std::to_chars). JSON has no infinity:
// +inf is written as the string "inf" and -inf as "-inf" (the CLI contract, e.g.
// {"hinf_norm": "inf"}); NaN is written as null.

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace ftc::io {

class Json {
 public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() : value_(nullptr) {}
  Json(std::nullptr_t) : value_(nullptr) {}
  Json(bool b) : value_(b) {}
  Json(double d) : value_(d) {}
  Json(int i) : value_(static_cast<std::int64_t>(i)) {}
  Json(long i) : value_(static_cast<std::int64_t>(i)) {}
  Json(long long i) : value_(static_cast<std::int64_t>(i)) {}
  Json(std::size_t i) : value_(static_cast<std::int64_t>(i)) {}
  Json(const char* s) : value_(std::string(s)) {}
  Json(std::string s) : value_(std::move(s)) {}
  Json(Array a) : value_(std::move(a)) {}
  Json(Object o) : value_(std::move(o)) {}

  static Json MakeArray() { return Json(Array{}); }
  static Json MakeObject() { return Json(Object{}); }

  // Object access: adds the key (at the end) if absent. Asserts this is an object.
  Json& operator[](const std::string& key);
  // Array append. Asserts this is an array.
  void push_back(Json v);

  // indent < 0: one line; otherwise pretty-printed with that many spaces per level.
  std::string Dump(int indent = -1) const;

 private:
  void DumpTo(std::string& out, int indent, int level) const;
  std::variant<std::nullptr_t, bool, double, std::int64_t, std::string, Array, Object> value_;
};

// Shortest round-trip decimal text of a finite double ("inf"/"-inf"/"nan" otherwise).
std::string FormatDouble(double x);

}  // namespace ftc::io
