#include "synth/benchmark/lft_plant.h"

#include <set>

#include "synth/lti/interconnect.h"

namespace ftc::benchmark {
namespace {

std::string Dims(Eigen::Index r, Eigen::Index c) {
  return std::to_string(r) + " x " + std::to_string(c);
}

// Reads `key` as a matrix of the given size. A 0 x 0 matrix stands for an empty block when
// one of the expected sizes is 0 (a list of no rows cannot say how many columns it has).
Eigen::MatrixXd ReadMatrix(const io::Node& node, const std::string& key, long rows, long cols) {
  const io::Node m = node[key];
  Eigen::MatrixXd M = m.AsMatrix();
  if ((rows == 0 || cols == 0) && M.size() == 0) return Eigen::MatrixXd::Zero(rows, cols);
  if (M.rows() != rows || M.cols() != cols) {
    m.Fail(key + " must be " + Dims(rows, cols) + ", got " + Dims(M.rows(), M.cols()));
  }
  return M;
}

long ReadSize(const io::Node& node, const std::string& key, long min) {
  const io::Node s = node[key];
  const long v = s.AsInt();
  if (v < min) s.Fail(key + " must be at least " + std::to_string(min));
  return v;
}

}  // namespace

lti::StateSpace LftPlant::ToStateSpace() const {
  const int n = nx(), w = nw(), u = nu(), z = nz(), y = ny();
  Eigen::MatrixXd B(n, w + u), C(z + y, n), D = Eigen::MatrixXd::Zero(z + y, w + u);
  B << B1, B2;
  C << C1, C2;
  D.topLeftCorner(z, w) = D11;
  D.topRightCorner(z, u) = D12;
  D.bottomLeftCorner(y, w) = D21;
  return lti::StateSpace::Make(A, std::move(B), std::move(C), std::move(D));
}

lti::StateSpace LftPlant::CloseLoop(const Eigen::MatrixXd& K) const {
  return lti::LowerLft(ToStateSpace(), lti::StateSpace::Gain(K), ny(), nu());
}

LftPlant ParsePlant(const io::Node& node) {
  if (!node.IsMap()) node.Fail("a plant must be an object");
  node.ExpectOnlyKeys(
      {"name", "nx", "nw", "nu", "nz", "ny", "A", "B1", "B2", "C1", "C2", "D11", "D12", "D21"});
  LftPlant p;
  const io::Node name = node["name"];
  p.name = name.AsString();
  if (p.name.empty()) name.Fail("name must not be empty");
  const long nx = ReadSize(node, "nx", 1), nw = ReadSize(node, "nw", 1),
             nu = ReadSize(node, "nu", 1), nz = ReadSize(node, "nz", 1),
             ny = ReadSize(node, "ny", 1);
  p.A = ReadMatrix(node, "A", nx, nx);
  p.B1 = ReadMatrix(node, "B1", nx, nw);
  p.B2 = ReadMatrix(node, "B2", nx, nu);
  p.C1 = ReadMatrix(node, "C1", nz, nx);
  p.C2 = ReadMatrix(node, "C2", ny, nx);
  p.D11 = ReadMatrix(node, "D11", nz, nw);
  p.D12 = ReadMatrix(node, "D12", nz, nu);
  p.D21 = ReadMatrix(node, "D21", ny, nw);
  return p;
}

std::vector<LftPlant> ParsePlants(const io::Node& root) {
  if (!root.IsSequence()) root.Fail("the plants file must be a list of plant objects");
  if (root.size() == 0) root.Fail("the plants file lists no plant");
  std::vector<LftPlant> plants;
  std::set<std::string> names;
  for (std::size_t i = 0; i < root.size(); ++i) {
    const io::Node node = root.At(i);
    LftPlant p = ParsePlant(node);
    if (!names.insert(p.name).second) node["name"].Fail("duplicate plant name");
    plants.push_back(std::move(p));
  }
  return plants;
}

std::vector<LftPlant> LoadPlantsFile(const std::string& path) {
  return ParsePlants(io::Node::LoadFile(path));
}

std::vector<LftPlant> LoadPlantsString(const std::string& text, const std::string& name) {
  return ParsePlants(io::Node::LoadString(text, name));
}

}  // namespace ftc::benchmark
