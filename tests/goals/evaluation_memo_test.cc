// goals::EvaluationMemo (synth/goals/evaluation_memo.h): records round-trip bit for bit, a
// cut-short or corrupt tail ends the file and is truncated, files of another fingerprint or
// build are refused, concurrent lookups record each key once, and a goal on a plant with a memo
// gives the bytes it gives without one.
#include "synth/goals/evaluation_memo.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "synth/goals/goal.h"
#include "synth/goals/pole_goal.h"

namespace ftc::goals {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string TempPath(const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::remove(path.c_str());
  return path;
}

// Values of key i: i + 1 values with awkward bits (NaN frequency, +inf value, -0.0, empty and
// non-square dK).
std::vector<GoalValue> ValuesOf(int i) {
  std::vector<GoalValue> v;
  for (int j = 0; j <= i; ++j) {
    GoalValue g;
    g.value = j == 1 ? kInf : 0.1 * i + 1e-17 * j;
    g.frequency = j == 0 ? std::nan("") : -0.0;
    if (j % 2 == 0) g.dK = Eigen::MatrixXd::Constant(2, 3, 1.0 / (i + j + 3));
    v.push_back(g);
  }
  return v;
}

bool SameBits(const std::vector<GoalValue>& a, const std::vector<GoalValue>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(&a[i].value, &b[i].value, sizeof(double)) != 0 ||
        std::memcmp(&a[i].frequency, &b[i].frequency, sizeof(double)) != 0 ||
        a[i].dK.rows() != b[i].dK.rows() || a[i].dK.cols() != b[i].dK.cols() ||
        (a[i].dK.size() > 0 &&
         std::memcmp(a[i].dK.data(), b[i].dK.data(), sizeof(double) * a[i].dK.size()) != 0)) {
      return false;
    }
  }
  return true;
}

std::string KeyOf(int i) {
  return MemoKey('g', "grid", Eigen::MatrixXd::Constant(1, 2, static_cast<double>(i)));
}

// Records keys 0..count-1 in a new file at `path`.
void Record(const std::string& path, int count) {
  auto memo = EvaluationMemo::Open(path, 42);
  for (int i = 0; i < count; ++i) memo->Lookup(KeyOf(i), [i] { return ValuesOf(i); });
  EXPECT_EQ(memo->computed(), count);
  EXPECT_EQ(memo->replayed(), 0);
}

TEST(EvaluationMemo, ReplaysRecordsBitForBitAndRecomputesOnlyTheFirst) {
  const std::string path = TempPath("memo_roundtrip.bin");
  Record(path, 4);
  auto memo = EvaluationMemo::Open(path, 42);
  EXPECT_EQ(memo->loaded(), 4);
  EXPECT_EQ(memo->dropped_bytes(), 0);
  int calls = 0;
  for (int i = 0; i < 4; ++i) {
    const std::vector<GoalValue> v = memo->Lookup(KeyOf(i), [&calls, i] {
      ++calls;
      return ValuesOf(i);
    });
    EXPECT_TRUE(SameBits(v, ValuesOf(i))) << i;
  }
  EXPECT_EQ(calls, 1);  // the first replayed value is checked against this build's, once
  EXPECT_EQ(memo->replayed(), 4);
  EXPECT_EQ(memo->computed(), 0);
  // A new key is computed and appended.
  memo->Lookup(KeyOf(4), [] { return ValuesOf(4); });
  EXPECT_EQ(memo->computed(), 1);
  memo.reset();
  EXPECT_EQ(EvaluationMemo::Open(path, 42)->loaded(), 5);
  std::remove(path.c_str());
}

// The check is per kind of evaluation: the first replay of each kind recomputes, later ones
// of that kind do not.
TEST(EvaluationMemo, EachKindIsRecomputedOnItsFirstReplay) {
  const std::string path = TempPath("memo_kinds.bin");
  const Eigen::MatrixXd K1 = Eigen::MatrixXd::Constant(1, 1, 1.0);
  const Eigen::MatrixXd K2 = Eigen::MatrixXd::Constant(1, 1, 2.0);
  {
    auto memo = EvaluationMemo::Open(path, 5);
    for (char kind : {'c', 'a'}) {
      for (const Eigen::MatrixXd* K : {&K1, &K2}) {
        memo->Lookup(MemoKey(kind, "", *K), [] { return ValuesOf(1); });
      }
    }
  }
  auto memo = EvaluationMemo::Open(path, 5);
  int calls = 0;
  for (char kind : {'c', 'a'}) {
    for (const Eigen::MatrixXd* K : {&K1, &K2}) {
      memo->Lookup(MemoKey(kind, "", *K), [&calls] {
        ++calls;
        return ValuesOf(1);
      });
    }
  }
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(memo->replayed(), 4);
  std::remove(path.c_str());
}

TEST(EvaluationMemo, CutShortOrCorruptTailEndsTheFileAndIsTruncated) {
  const std::string path = TempPath("memo_tail.bin");
  Record(path, 2);
  const auto two = std::filesystem::file_size(path);
  Record(TempPath("memo_tail_ref.bin"), 3);
  const auto three = std::filesystem::file_size(::testing::TempDir() + "/memo_tail_ref.bin");
  ASSERT_GT(three, two);
  // A kill during the third record's write: every cut point inside it.
  for (auto cut = two + 1; cut < three; ++cut) {
    std::filesystem::copy_file(::testing::TempDir() + "/memo_tail_ref.bin", path,
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(path, cut);
    auto memo = EvaluationMemo::Open(path, 42);
    EXPECT_EQ(memo->loaded(), 2) << cut;
    EXPECT_EQ(memo->dropped_bytes(), static_cast<long>(cut - two)) << cut;
    EXPECT_EQ(std::filesystem::file_size(path), two) << cut;
    memo->Lookup(KeyOf(2), [] { return ValuesOf(2); });  // recorded again after the good part
    memo.reset();
    EXPECT_EQ(EvaluationMemo::Open(path, 42)->loaded(), 3) << cut;
  }
  // A flipped byte inside the second record's key: a complete record that fails its checksum
  // is corruption, not a kill, and the file is refused and left as it is.
  std::filesystem::copy_file(::testing::TempDir() + "/memo_tail_ref.bin", path,
                             std::filesystem::copy_options::overwrite_existing);
  Record(TempPath("memo_tail_one.bin"), 1);
  const auto one = std::filesystem::file_size(::testing::TempDir() + "/memo_tail_one.bin");
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(one + 40));
    f.put('\x5a');
  }
  EXPECT_THROW(
      {
        try {
          EvaluationMemo::Open(path, 42);
        } catch (const EvaluationMemoError& e) {
          EXPECT_NE(std::string(e.what()).find(fmt::format("corrupt record at byte {}", one)),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      EvaluationMemoError);
  EXPECT_EQ(std::filesystem::file_size(path), three);
  // A value count far beyond the file's bytes (a record cut inside its values' count field is
  // read with garbage after it): a cut-short tail, dropped, not an allocation of 4e9 values.
  std::filesystem::copy_file(::testing::TempDir() + "/memo_tail_one.bin", path,
                             std::filesystem::copy_options::overwrite_existing);
  {
    std::ofstream f(path, std::ios::binary | std::ios::app);
    const std::uint32_t n = 3, m = 0xffffffffu;
    f.write(reinterpret_cast<const char*>(&n), 4).write("abc", 3);
    f.write(reinterpret_cast<const char*>(&m), 4).write("12345678", 8);
  }
  auto memo = EvaluationMemo::Open(path, 42);
  EXPECT_EQ(memo->loaded(), 1);
  EXPECT_EQ(memo->dropped_bytes(), 19);
  memo.reset();
  for (const char* f : {"memo_tail.bin", "memo_tail_ref.bin", "memo_tail_one.bin"}) {
    std::remove((::testing::TempDir() + "/" + f).c_str());
  }
}

void ExpectOpenFails(const std::string& path, std::uint64_t fingerprint, const std::string& what) {
  try {
    EvaluationMemo::Open(path, fingerprint);
    ADD_FAILURE() << "no error for " << path;
  } catch (const EvaluationMemoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

// The file's first record of each kind is checked too, whichever record a run replays first
// (threads interleave their lookups): replayed last, key 0 is recomputed, and a stale key 0 is
// refused there.
TEST(EvaluationMemo, TheFilesFirstRecordIsCheckedInAnyReplayOrder) {
  const std::string path = TempPath("memo_order.bin");
  Record(path, 4);
  {
    auto memo = EvaluationMemo::Open(path, 42);
    int calls = 0;
    for (int i = 3; i >= 0; --i) {
      memo->Lookup(KeyOf(i), [&calls, i] {
        ++calls;
        return ValuesOf(i);
      });
    }
    EXPECT_EQ(calls, 2);  // key 3 (the first replayed) and key 0 (the file's first)
    EXPECT_EQ(memo->replayed(), 4);
    EXPECT_EQ(memo->computed(), 0);
    // Checked once: a second replay of key 0 does not recompute.
    memo->Lookup(KeyOf(0), [&calls] {
      ++calls;
      return ValuesOf(0);
    });
    EXPECT_EQ(calls, 2);
  }
  auto memo = EvaluationMemo::Open(path, 42);
  for (int i = 3; i >= 1; --i) memo->Lookup(KeyOf(i), [i] { return ValuesOf(i); });
  EXPECT_THROW(memo->Lookup(KeyOf(0),
                            [] {
                              std::vector<GoalValue> v = ValuesOf(0);
                              v[0].value = std::nextafter(v[0].value, 1.0);  // one ulp
                              return v;
                            }),
               EvaluationMemoError);
  memo.reset();
  std::remove(path.c_str());
}

TEST(EvaluationMemo, RefusesAnotherFingerprintAForeignFileAndAStaleRecord) {
  const std::string path = TempPath("memo_refuse.bin");
  Record(path, 2);
  ExpectOpenFails(path, 43, "fingerprint 000000000000002a, this run 000000000000002b");
  const std::string other = TempPath("memo_foreign.bin");
  std::ofstream(other) << "plant: hexa\n";
  ExpectOpenFails(other, 42, "not an evaluation memo");
  ExpectOpenFails(::testing::TempDir() + "/no_such_dir/memo.bin", 42, "cannot open");
  // An empty file (a kill before the header was written) is a new memo.
  const std::string empty = TempPath("memo_empty.bin");
  std::ofstream(empty).close();
  EXPECT_EQ(EvaluationMemo::Open(empty, 42)->loaded(), 0);
  EXPECT_EQ(EvaluationMemo::Open(empty, 42)->loaded(), 0);  // and has its header now
  std::remove(empty.c_str());
  // In use: a second memo on the same file while the first is open.
  {
    auto first = EvaluationMemo::Open(path, 42);
    ExpectOpenFails(path, 42, "in use by another run");
  }
  // The file was written by a build whose value of key 0 differs: refused at the first replay,
  // before the recorded value is used.
  auto memo = EvaluationMemo::Open(path, 42);
  try {
    memo->Lookup(KeyOf(0), [] {
      std::vector<GoalValue> v = ValuesOf(0);
      v[0].value = std::nextafter(v[0].value, 1.0);  // one ulp
      return v;
    });
    ADD_FAILURE() << "a stale record was replayed";
  } catch (const EvaluationMemoError& e) {
    EXPECT_NE(std::string(e.what()).find("differs from this build's"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  // Sticky: an inner solver that caught the failure in its callback goes on evaluating; every
  // later lookup, of any key, and ThrowIfFailed rethrow it.
  EXPECT_THROW(memo->Lookup(KeyOf(1), [] { return ValuesOf(1); }), EvaluationMemoError);
  EXPECT_THROW(memo->Lookup(KeyOf(9), [] { return ValuesOf(1); }), EvaluationMemoError);
  EXPECT_THROW(memo->ThrowIfFailed(), EvaluationMemoError);
  memo.reset();
  std::remove(path.c_str());
  std::remove(other.c_str());
}

TEST(EvaluationMemo, ConcurrentLookupsRecordEachKeyOnce) {
  const std::string path = TempPath("memo_threads.bin");
  constexpr int kThreads = 4, kKeys = 60;
  {
    auto memo = EvaluationMemo::Open(path, 7);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&memo, t] {
        for (int k = 0; k < kKeys; ++k) {
          const int i = (k * (t + 1)) % kKeys;  // overlapping orders
          const std::vector<GoalValue> v = memo->Lookup(KeyOf(i), [i] { return ValuesOf(i % 5); });
          EXPECT_TRUE(SameBits(v, ValuesOf(i % 5)));
        }
      });
    }
    for (auto& th : threads) th.join();
    EXPECT_EQ(memo->computed() + memo->replayed(), kThreads * kKeys);
    EXPECT_GE(memo->computed(), kKeys);
  }
  EXPECT_EQ(EvaluationMemo::Open(path, 7)->loaded(), kKeys);
  std::remove(path.c_str());
}

// dx = A x + B1 w + B2 u, z = x, y = x: a two-state plant with a kGain goal.
GoalPlant TwoStatePlant() {
  Eigen::MatrixXd A(2, 2), B(2, 2), C(3, 2), D = Eigen::MatrixXd::Zero(3, 2);
  A << -1.0, 2.0, 0.0, -3.0;
  B << 1.0, 0.0, 0.5, 1.0;
  C << 1.0, 0.0, 0.0, 1.0, 1.0, 1.0;
  return GoalPlant(lti::StateSpace::Make(A, B, C, D), 1, 2);
}

TEST(EvaluationMemo, AGoalWithAMemoGivesTheBytesItGivesWithout) {
  Requirement r;
  r.id = "gain";
  r.type = GoalType::kGain;
  const GoalPlant bare = TwoStatePlant();
  GoalPlant memoised = bare;
  memoised.memo = std::make_shared<EvaluationMemo>();
  const std::vector<double> grid{0.0, 0.5, 2.0};
  const Goal plain(r, bare, grid);
  Goal with(r, memoised, grid);
  const Eigen::MatrixXd K = (Eigen::MatrixXd(1, 1) << -0.7).finished();
  for (int pass = 0; pass < 2; ++pass) {  // computed, then replayed
    EXPECT_TRUE(SameBits(with.OnGridPoints(K, true), plain.OnGridPoints(K, true)));
    EXPECT_TRUE(SameBits({with.OnGrid(K)}, {plain.OnGrid(K)}));
    EXPECT_TRUE(SameBits({with.Certified(K)}, {plain.Certified(K)}));
    EXPECT_TRUE(SameBits({with.CertifiedWithGradient(K)}, {plain.CertifiedWithGradient(K)}));
    const SpectralAbscissaValue a = ClosedLoopSpectralAbscissa(memoised, K, true);
    const SpectralAbscissaValue b = ClosedLoopSpectralAbscissa(bare, K, true);
    EXPECT_EQ(a.value, b.value);
    EXPECT_EQ(a.dK, b.dK);
  }
  EXPECT_EQ(memoised.memo->computed(), 5);
  EXPECT_EQ(memoised.memo->replayed(), 5);
  // A frequency added to the grid is another key: computed anew, with the value of a goal
  // without a memo on that grid.
  with.AddFrequency(1.0);
  Goal plain_more = plain;
  plain_more.AddFrequency(1.0);
  EXPECT_TRUE(SameBits(with.OnGridPoints(K, true), plain_more.OnGridPoints(K, true)));
  EXPECT_EQ(memoised.memo->computed(), 6);
}

}  // namespace
}  // namespace ftc::goals
