#include "synth/benchmark/gain_file.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "synth/io/input_error.h"

namespace ftc::benchmark {

namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

Eigen::MatrixXd ParseGainRows(const std::string& text, const std::string& file, int line,
                              const std::string& key) {
  std::vector<std::vector<double>> rows;
  std::stringstream in(text);
  for (std::string row; std::getline(in, row, ';');) {
    std::stringstream entries(row);
    rows.emplace_back();
    for (std::string token; entries >> token;) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(x))
        throw io::InputError(file, line, key, token, "a gain entry must be a finite number");
      rows.back().push_back(x);
    }
    if (rows.back().empty())
      throw io::InputError(file, line, key, Trim(text), "a gain row is empty");
    if (rows.back().size() != rows.front().size())
      throw io::InputError(file, line, key, Trim(text), "the rows of a gain differ in length");
  }
  if (rows.empty()) throw io::InputError(file, line, key, Trim(text), "the gain has no rows");
  Eigen::MatrixXd K(static_cast<Eigen::Index>(rows.size()),
                    static_cast<Eigen::Index>(rows.front().size()));
  for (Eigen::Index r = 0; r < K.rows(); ++r)
    for (Eigen::Index c = 0; c < K.cols(); ++c)
      K(r, c) = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return K;
}

std::vector<NamedGain> LoadGainsFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw io::InputError(path, 0, "", path, "cannot open the gains file");
  std::vector<NamedGain> gains;
  int number = 0;
  for (std::string line; std::getline(f, line);) {
    ++number;
    const std::string text = Trim(line.substr(0, line.find('#')));
    if (text.empty()) continue;
    const auto blank = text.find_first_of(" \t");
    if (blank == std::string::npos)
      throw io::InputError(path, number, text, "", "a name without a gain");
    NamedGain g{text.substr(0, blank), {}};
    if (FindGain(gains, g.name) != nullptr)
      throw io::InputError(path, number, g.name, g.name, "a second gain of this name");
    g.K = ParseGainRows(text.substr(blank), path, number, g.name);
    gains.push_back(std::move(g));
  }
  return gains;
}

const NamedGain* FindGain(const std::vector<NamedGain>& gains, const std::string& name) {
  for (const NamedGain& g : gains)
    if (g.name == name) return &g;
  return nullptr;
}

}  // namespace ftc::benchmark
