// The reference-results file (synth/benchmark/reference_results.h): the two committed HIFOO
// tables read completely and name the plants of their plant files, and each malformed line is
// an error at its file, line and plant.
#include "synth/benchmark/reference_results.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "synth/benchmark/lft_plant.h"
#include "synth/io/input_error.h"

namespace ftc::benchmark {
namespace {

const std::string kData = FTC_SOURCE_DIR "/bench/compleib/data/";

TEST(ReferenceResults, TheHifooTablesCoverTheirPlantFiles) {
  struct Pair {
    const char* plants;
    const char* reference;
    std::size_t count;
  };
  for (const Pair& f : {Pair{"plants.json", "hifoo_reference.txt", 16},
                        Pair{"plants_more.json", "hifoo_more.txt", 42}}) {
    const auto refs = LoadReferenceResults(kData + f.reference);
    const auto plants = LoadPlantsFile(kData + f.plants);
    EXPECT_EQ(refs.size(), f.count) << f.reference;
    ASSERT_EQ(plants.size(), f.count) << f.plants;
    for (const LftPlant& p : plants) {
      const ReferenceResult* r = FindReference(refs, p.name);
      ASSERT_NE(r, nullptr) << p.name;
      EXPECT_EQ(r->nx, p.nx()) << p.name;
      EXPECT_GE(r->seconds, 0.0) << p.name;
    }
  }
  // Exact values of one line each ("AC2 5 0.1114893 0.1114893 0.38"; "NN3 4 Inf 1.7141586 0.15").
  const auto first = LoadReferenceResults(kData + "hifoo_reference.txt");
  const ReferenceResult* ac2 = FindReference(first, "AC2");
  ASSERT_NE(ac2, nullptr);
  EXPECT_EQ(ac2->norm, 0.1114893);
  EXPECT_EQ(ac2->recheck_norm, 0.1114893);
  EXPECT_EQ(ac2->seconds, 0.38);
  const auto more = LoadReferenceResults(kData + "hifoo_more.txt");
  const ReferenceResult* nn3 = FindReference(more, "NN3");
  ASSERT_NE(nn3, nullptr);
  EXPECT_TRUE(std::isinf(nn3->norm));
  EXPECT_EQ(nn3->recheck_norm, 1.7141586);
  EXPECT_EQ(FindReference(more, "NOPE"), nullptr);
}

TEST(ReferenceResults, EachBadLineIsAnErrorAtItsLineAndPlant) {
  struct Case {
    const char* text;
    int line;
    const char* key;
    const char* value;
  };
  const Case cases[] = {
      {"# header\nP 4 1.0 1.0\n", 2, "P", "P 4 1.0 1.0"},
      {"P 4 1.0 1.0 2.0 extra\n", 1, "P", "P 4 1.0 1.0 2.0 extra"},
      {"P 4.5 1 1 1\n", 1, "P", "4.5"},
      {"P -1 1 1 1\n", 1, "P", "-1"},
      {"P 4 x 1 1\n", 1, "P", "x"},
      {"P 4 -2 1 1\n", 1, "P", "-2"},
      {"P 4 1 nan 1\n", 1, "P", "nan"},
      {"P 4 1 1 Inf\n", 1, "P", "Inf"},
      {"P 4 1 1 -3\n", 1, "P", "-3"},
      {"P 4 1 1 1\n\nP 4 2 2 2\n", 3, "P", "P"},
  };
  int tag = 0;
  for (const Case& c : cases) {
    const std::string path = ::testing::TempDir() + "reference_" + std::to_string(tag++) + ".txt";
    std::ofstream(path) << c.text;
    try {
      LoadReferenceResults(path);
      ADD_FAILURE() << "no error for " << c.text;
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), c.line) << c.text;
      EXPECT_EQ(e.key(), c.key) << c.text;
      EXPECT_EQ(e.value(), c.value) << c.text;
    }
  }
  EXPECT_THROW(LoadReferenceResults(::testing::TempDir() + "no_such_reference.txt"),
               io::InputError);
}

}  // namespace
}  // namespace ftc::benchmark
