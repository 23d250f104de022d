#include "synth/goals/evaluation_memo.h"

#include <fmt/format.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace ftc::goals {
namespace {

constexpr char kMagic[8] = {'F', 'T', 'C', 'M', 'E', 'M', 'O', '1'};
constexpr std::size_t kHeaderBytes = sizeof(kMagic) + sizeof(std::uint64_t);

template <typename T>
void Put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// Reads a T at `at` of `in`, advancing `at`; false when fewer than sizeof(T) bytes are left.
template <typename T>
bool Get(const std::string& in, std::size_t& at, T& v) {
  if (in.size() - at < sizeof(T)) return false;
  std::memcpy(&v, in.data() + at, sizeof(T));
  at += sizeof(T);
  return true;
}

std::string Serialise(const std::string& key, const std::vector<GoalValue>& values) {
  std::string r;
  Put(r, static_cast<std::uint32_t>(key.size()));
  r += key;
  Put(r, static_cast<std::uint32_t>(values.size()));
  for (const GoalValue& v : values) {
    Put(r, v.value);
    Put(r, v.frequency);
    Put(r, static_cast<std::int64_t>(v.dK.rows()));
    Put(r, static_cast<std::int64_t>(v.dK.cols()));
    if (v.dK.size() > 0) {
      r.append(reinterpret_cast<const char*>(v.dK.data()), sizeof(double) * v.dK.size());
    }
  }
  Put(r, Fnv1a(r.data(), r.size()));
  return r;
}

// One record of `in` from `at`; false (and `at` unchanged) when it is cut short, malformed or
// fails its checksum.
bool Parse(const std::string& in, std::size_t& at, std::string& key,
           std::vector<GoalValue>& values) {
  std::size_t p = at;
  std::uint32_t n = 0, m = 0;
  if (!Get(in, p, n) || in.size() - p < n) return false;
  key.assign(in, p, n);
  p += n;
  if (!Get(in, p, m)) return false;
  values.assign(m, GoalValue{});
  for (GoalValue& v : values) {
    std::int64_t rows = 0, cols = 0;
    if (!Get(in, p, v.value) || !Get(in, p, v.frequency) || !Get(in, p, rows) ||
        !Get(in, p, cols)) {
      return false;
    }
    if (rows < 0 || cols < 0 || (rows > 0 && cols > (1 << 30) / rows)) return false;
    const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(rows * cols);
    if (in.size() - p < bytes) return false;
    v.dK.resize(rows, cols);
    if (bytes > 0) std::memcpy(v.dK.data(), in.data() + p, bytes);
    p += bytes;
  }
  const std::uint64_t expected = Fnv1a(in.data() + at, p - at);
  std::uint64_t checksum = 0;
  if (!Get(in, p, checksum) || checksum != expected) return false;
  at = p;
  return true;
}

// The kind of a key (MemoKey's first byte; 0 for an empty key).
std::size_t Kind(const std::string& key) {
  return key.empty() ? 0 : static_cast<unsigned char>(key[0]);
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool SameBits(const std::vector<GoalValue>& a, const std::vector<GoalValue>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!SameBits(a[i].value, b[i].value) || !SameBits(a[i].frequency, b[i].frequency) ||
        a[i].dK.rows() != b[i].dK.rows() || a[i].dK.cols() != b[i].dK.cols() ||
        (a[i].dK.size() > 0 &&
         std::memcmp(a[i].dK.data(), b[i].dK.data(), sizeof(double) * a[i].dK.size()) != 0)) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::uint64_t Fnv1a(const void* data, std::size_t bytes, std::uint64_t hash) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    hash ^= p[i];
    hash *= 1099511628211ull;
  }
  return hash;
}

std::uint64_t PlantFingerprint(const GoalPlant& plant, std::uint64_t hash) {
  const lti::StateSpace& P = plant.P;
  const std::int64_t sizes[5] = {P.nx(), P.nu(), P.ny(), plant.nw, plant.nz};
  hash = Fnv1a(sizes, sizeof(sizes), hash);
  for (const Eigen::MatrixXd* M : {&P.A, &P.B, &P.C, &P.D}) {
    if (M->size() > 0) hash = Fnv1a(M->data(), sizeof(double) * M->size(), hash);
  }
  return hash;
}

std::string MemoKey(char kind, const std::string& context, const Eigen::MatrixXd& K) {
  std::string key(1, kind);
  Put(key, static_cast<std::uint32_t>(context.size()));
  key += context;
  Put(key, static_cast<std::int64_t>(K.rows()));
  Put(key, static_cast<std::int64_t>(K.cols()));
  if (K.size() > 0) key.append(reinterpret_cast<const char*>(K.data()), sizeof(double) * K.size());
  return key;
}

struct EvaluationMemo::Impl {
  std::string path;
  std::FILE* file = nullptr;  // append-only; null in memory
  std::mutex mutex;           // guards records, file and verified
  std::unordered_map<std::string, std::vector<GoalValue>> records;
  // Per kind (a key's first byte): its first replayed value was recomputed and matched.
  std::array<bool, 256> verified{};
  long loaded = 0, dropped_bytes = 0;
  std::atomic<long> replayed{0}, computed{0};

  ~Impl() {
    if (file != nullptr) std::fclose(file);
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw EvaluationMemoError(fmt::format("evaluation memo {}: {}", path, what));
  }
};

EvaluationMemo::EvaluationMemo() : impl_(std::make_unique<Impl>()) {}
EvaluationMemo::~EvaluationMemo() = default;

std::shared_ptr<EvaluationMemo> EvaluationMemo::Open(const std::string& path,
                                                     std::uint64_t fingerprint) {
  auto memo = std::make_shared<EvaluationMemo>();
  Impl& m = *memo->impl_;
  m.path = path;
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (!exists) {
    m.file = std::fopen(path.c_str(), "wb");
    if (m.file == nullptr) m.Fail(fmt::format("cannot create: {}", std::strerror(errno)));
    std::string header(kMagic, sizeof(kMagic));
    Put(header, fingerprint);
    if (std::fwrite(header.data(), 1, header.size(), m.file) != header.size() ||
        std::fflush(m.file) != 0) {
      m.Fail(fmt::format("cannot write: {}", std::strerror(errno)));
    }
    return memo;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) m.Fail(fmt::format("cannot read: {}", std::strerror(errno)));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    m.Fail("not an evaluation memo (no FTCMEMO1 header)");
  }
  std::uint64_t recorded = 0;
  std::memcpy(&recorded, bytes.data() + sizeof(kMagic), sizeof(recorded));
  if (recorded != fingerprint) {
    m.Fail(
        fmt::format("recorded for another problem or build (fingerprint {:016x}, this run {:016x})",
                    recorded, fingerprint));
  }
  std::size_t at = kHeaderBytes;
  std::string key;
  std::vector<GoalValue> values;
  while (at < bytes.size() && Parse(bytes, at, key, values)) {
    m.records.emplace(std::move(key), std::move(values));
    ++m.loaded;
  }
  if (at < bytes.size()) {
    m.dropped_bytes = static_cast<long>(bytes.size() - at);
    std::filesystem::resize_file(path, at, ec);
    if (ec) m.Fail(fmt::format("cannot truncate its cut-short tail: {}", ec.message()));
  }
  m.file = std::fopen(path.c_str(), "ab");
  if (m.file == nullptr) m.Fail(fmt::format("cannot append: {}", std::strerror(errno)));
  return memo;
}

std::vector<GoalValue> EvaluationMemo::Lookup(
    const std::string& key, const std::function<std::vector<GoalValue>()>& compute) {
  Impl& m = *impl_;
  bool verify = false;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    const auto it = m.records.find(key);
    if (it != m.records.end()) {
      if (m.verified[Kind(key)]) {
        ++m.replayed;
        return it->second;
      }
      verify = true;
    }
  }
  std::vector<GoalValue> values = compute();
  std::lock_guard<std::mutex> lock(m.mutex);
  if (verify) {
    if (!SameBits(values, m.records.at(key))) {
      m.Fail(
          "a recorded evaluation differs from this build's (written by another build, "
          "compiler or machine, or for another plant): delete the file to start afresh");
    }
    m.verified[Kind(key)] = true;
    ++m.replayed;
    return values;
  }
  ++m.computed;
  if (!m.records.emplace(key, values).second) return values;  // another thread recorded it
  if (m.file != nullptr) {
    const std::string record = Serialise(key, values);
    if (std::fwrite(record.data(), 1, record.size(), m.file) != record.size() ||
        std::fflush(m.file) != 0) {
      m.Fail(fmt::format("cannot append: {}", std::strerror(errno)));
    }
  }
  return values;
}

const std::string& EvaluationMemo::path() const { return impl_->path; }
long EvaluationMemo::loaded() const { return impl_->loaded; }
long EvaluationMemo::dropped_bytes() const { return impl_->dropped_bytes; }
long EvaluationMemo::replayed() const { return impl_->replayed.load(); }
long EvaluationMemo::computed() const { return impl_->computed.load(); }

}  // namespace ftc::goals
