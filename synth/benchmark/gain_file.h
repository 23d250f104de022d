#pragma once
// Static gains K (nu x ny) written as text: the rows of K separated by ';', the entries of a
// row by blanks, e.g. "-1.07 1.46; -0.32 -1.49" for a 2 x 2 gain. A gains file holds one
// named gain per line,
//
//   NAME  k11 k12 ...; k21 k22 ...
//
// with '#' starting a comment and blank lines skipped (bench/compleib/data/README.md). Each
// entry must be a finite number read to its last character, every row of one gain must have
// the same length, and a name may appear once; any violation is an io::InputError naming the
// file, the 1-based line, the key (the plant's name, or the caller's key) and the text.

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ftc::benchmark {

struct NamedGain {
  std::string name;
  Eigen::MatrixXd K;
};

// Parses "k11 k12; k21 k22" into K. `file`, `line` and `key` only label the error.
Eigen::MatrixXd ParseGainRows(const std::string& text, const std::string& file, int line,
                              const std::string& key);

// Reads every named gain of the file at `path`, in file order.
std::vector<NamedGain> LoadGainsFile(const std::string& path);

// The gain named `name` in `gains`, or nullptr.
const NamedGain* FindGain(const std::vector<NamedGain>& gains, const std::string& name);

}  // namespace ftc::benchmark
