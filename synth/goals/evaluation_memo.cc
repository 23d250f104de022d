#include "synth/goals/evaluation_memo.h"

#include <fmt/format.h>
#include <sys/file.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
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

enum class ParseResult { kRecord, kShort, kCorrupt };

// One record of `in` from `at` (advancing `at` past it): kShort where the bytes end before the
// record does (a write cut short), kCorrupt where a complete record fails its checksum or its
// sizes make no sense (`at` unchanged for both).
ParseResult Parse(const std::string& in, std::size_t& at, std::string& key,
                  std::vector<GoalValue>& values) {
  std::size_t p = at;
  std::uint32_t n = 0, m = 0;
  if (!Get(in, p, n) || in.size() - p < n) return ParseResult::kShort;
  key.assign(in, p, n);
  p += n;
  if (!Get(in, p, m)) return ParseResult::kShort;
  constexpr std::size_t kMinValueBytes = 4 * 8;  // value, frequency, rows, cols
  if (m > (in.size() - p) / kMinValueBytes) return ParseResult::kShort;
  values.assign(m, GoalValue{});
  for (GoalValue& v : values) {
    std::int64_t rows = 0, cols = 0;
    if (!Get(in, p, v.value) || !Get(in, p, v.frequency) || !Get(in, p, rows) ||
        !Get(in, p, cols)) {
      return ParseResult::kShort;
    }
    if (rows < 0 || cols < 0 ||
        (rows > 0 && cols > std::numeric_limits<std::int64_t>::max() / rows)) {
      return ParseResult::kCorrupt;
    }
    const std::uint64_t entries =
        static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols);
    if (entries > (in.size() - p) / sizeof(double)) return ParseResult::kShort;
    const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(entries);
    v.dK.resize(rows, cols);
    if (bytes > 0) std::memcpy(v.dK.data(), in.data() + p, bytes);
    p += bytes;
  }
  const std::uint64_t expected = Fnv1a(in.data() + at, p - at);
  std::uint64_t checksum = 0;
  if (!Get(in, p, checksum)) return ParseResult::kShort;
  if (checksum != expected) return ParseResult::kCorrupt;
  at = p;
  return ParseResult::kRecord;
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
  // Per kind: the key of the file's first record of that kind (a key in `records`, whose nodes
  // do not move), until its replay has been recomputed and matched; null after, or when the
  // file holds none of that kind.
  std::array<const std::string*, 256> first_of_file{};
  long loaded = 0, dropped_bytes = 0;
  std::atomic<long> replayed{0}, computed{0};
  // The first failure, rethrown by every later Lookup and by ThrowIfFailed: a failure inside
  // an inner solver's callback (NLopt, Ipopt) is caught there, and the run must not go on.
  std::exception_ptr failure;

  ~Impl() {
    if (file != nullptr) std::fclose(file);  // also releases the lock
  }
  [[noreturn]] void Fail(const std::string& what) const { throw EvaluationMemoError(path, what); }
  // Fail, remembering the failure (call with `mutex` held).
  [[noreturn]] void FailSticky(const std::string& what) {
    try {
      Fail(what);
    } catch (...) {
      failure = std::current_exception();
      throw;
    }
  }
};

EvaluationMemo::EvaluationMemo() : impl_(std::make_unique<Impl>()) {}
EvaluationMemo::~EvaluationMemo() = default;

std::shared_ptr<EvaluationMemo> EvaluationMemo::Open(const std::string& path,
                                                     std::uint64_t fingerprint) {
  auto memo = std::make_shared<EvaluationMemo>();
  Impl& m = *memo->impl_;
  m.path = path;
  // Opened for reading and appending (created when missing), and locked: two runs on one file
  // would interleave their records.
  m.file = std::fopen(path.c_str(), "a+b");
  if (m.file == nullptr) m.Fail(fmt::format("cannot open: {}", std::strerror(errno)));
  if (flock(fileno(m.file), LOCK_EX | LOCK_NB) != 0) {
    m.Fail(errno == EWOULDBLOCK ? std::string("in use by another run")
                                : fmt::format("cannot lock: {}", std::strerror(errno)));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) m.Fail(fmt::format("cannot read: {}", std::strerror(errno)));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) m.Fail("cannot read: a read error");
  if (bytes.empty()) {  // new (or left empty by a kill before its header): write the header
    std::string header(kMagic, sizeof(kMagic));
    Put(header, fingerprint);
    if (std::fwrite(header.data(), 1, header.size(), m.file) != header.size() ||
        std::fflush(m.file) != 0) {
      m.Fail(fmt::format("cannot write: {}", std::strerror(errno)));
    }
    return memo;
  }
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
  ParseResult r = ParseResult::kRecord;
  while (at < bytes.size() && (r = Parse(bytes, at, key, values)) == ParseResult::kRecord) {
    const auto [it, added] = m.records.emplace(std::move(key), std::move(values));
    if (added && m.first_of_file[Kind(it->first)] == nullptr) {
      m.first_of_file[Kind(it->first)] = &it->first;
    }
    ++m.loaded;
  }
  if (r == ParseResult::kCorrupt) {  // not a cut-short write: keep the file as it is
    m.Fail(
        fmt::format("corrupt record at byte {} of {} (its checksum or sizes are wrong); move "
                    "the file aside to start afresh",
                    at, bytes.size()));
  }
  if (at < bytes.size()) {  // the last record was cut short: drop it, append after the rest
    m.dropped_bytes = static_cast<long>(bytes.size() - at);
    std::error_code ec;
    std::filesystem::resize_file(path, at, ec);
    if (ec) m.Fail(fmt::format("cannot truncate its cut-short tail: {}", ec.message()));
  }
  return memo;
}

std::vector<GoalValue> EvaluationMemo::Lookup(
    const std::string& key, const std::function<std::vector<GoalValue>()>& compute) {
  Impl& m = *impl_;
  bool verify = false;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    if (m.failure) std::rethrow_exception(m.failure);
    const auto it = m.records.find(key);
    if (it != m.records.end()) {
      if (m.verified[Kind(key)] && m.first_of_file[Kind(key)] != &it->first) {
        ++m.replayed;
        return it->second;
      }
      verify = true;
    }
  }
  std::vector<GoalValue> values = compute();
  std::lock_guard<std::mutex> lock(m.mutex);
  if (m.failure) std::rethrow_exception(m.failure);
  if (verify) {
    if (!SameBits(values, m.records.at(key))) {
      m.FailSticky(
          "a recorded evaluation differs from this build's (written by another build, "
          "compiler or machine, or for another plant): delete the file to start afresh");
    }
    m.verified[Kind(key)] = true;
    const auto it = m.records.find(key);
    if (m.first_of_file[Kind(key)] == &it->first) m.first_of_file[Kind(key)] = nullptr;
    ++m.replayed;
    return values;
  }
  ++m.computed;
  const auto [it, added] = m.records.emplace(key, std::move(values));
  if (added && m.file != nullptr) {
    const std::string record = Serialise(key, it->second);
    if (std::fwrite(record.data(), 1, record.size(), m.file) != record.size() ||
        std::fflush(m.file) != 0) {
      m.FailSticky(fmt::format("cannot append: {}", std::strerror(errno)));
    }
  }
  return it->second;  // another thread's values where it recorded the key first
}

void EvaluationMemo::ThrowIfFailed() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->failure) std::rethrow_exception(impl_->failure);
}

const std::string& EvaluationMemo::path() const { return impl_->path; }
long EvaluationMemo::loaded() const { return impl_->loaded; }
long EvaluationMemo::dropped_bytes() const { return impl_->dropped_bytes; }
long EvaluationMemo::replayed() const { return impl_->replayed.load(); }
long EvaluationMemo::computed() const { return impl_->computed.load(); }

}  // namespace ftc::goals
