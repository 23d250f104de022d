#include "synth/io/input_error.h"

namespace ftc::io {
namespace {

// Keeps the message on one line and of readable length.
std::string OneLine(std::string s, std::size_t max_length = 80) {
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  if (s.size() > max_length) s = s.substr(0, max_length - 3) + "...";
  return s;
}

}  // namespace

std::string FormatInputError(const std::string& file, int line, const std::string& key,
                             const std::string& value, const std::string& reason) {
  std::string out = file;
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
  }
  out += ": ";
  if (!key.empty()) out += key + ": ";
  out += OneLine(reason, 200);
  if (!value.empty()) out += " (value: '" + OneLine(value) + "')";
  return out;
}

InputError::InputError(std::string file, int line, std::string key, std::string value,
                       std::string reason)
    : std::runtime_error(FormatInputError(file, line, key, value, reason)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      value_(std::move(value)),
      reason_(std::move(reason)) {}

}  // namespace ftc::io
