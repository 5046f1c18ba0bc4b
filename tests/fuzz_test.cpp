// A bounded, deterministic mutation fuzzer for the four text parsers (issue 13, "Keep it
// checked"): scenes (world::parse_scene), topological maps (nav::TopoMap::from_json_text),
// salience CSVs (bg::parse_schedule) and scripts (sim::parse_script + check_script). Every file
// of tests/fuzz/corpus/ (its name's prefix says which parser: scene_, map_, salience_,
// script_) is mutated by a fixed xorshift stream: byte flips, deletions, duplications,
// insertions of JSON/CSV tokens (1e400, -1, nan, quotes, control bytes, brackets), so a
// failure replays exactly. Each input must either parse or throw InputError; anything else
// (another exception, a crash, a sanitizer report under the ASan build) fails. Bounded by
// kPerFile mutations per corpus file and a wall-clock budget, so it runs in a few seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bg/schedule.hpp"
#include "core/errors.hpp"
#include "nav/map.hpp"
#include "sim/script.hpp"
#include "test_util.hpp"
#include "world/scene.hpp"

namespace fs = std::filesystem;
using namespace animat;

namespace {

constexpr int kPerFile = 2000;
constexpr double kBudgetS = 6.0;

struct XorShift {
  std::uint64_t s;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  std::size_t below(std::size_t n) { return n ? next() % n : 0; }
};

const std::vector<std::string> kTokens = {"1e400", "-1", "0", "nan", "inf", "\"", "\\", "\n", "\x1b[31m", "{", "}", "[", "]",
                                          ",", ":", "null", "true", "9223372036854775808", "-0", "1e-400", "\t", "#",
                                          "at ", "99999999999999999999", "\xff\xfe"};

std::string mutate(std::string text, XorShift& rng) {
  const int edits = 1 + static_cast<int>(rng.below(4));
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = rng.below(text.size() + 1);
    switch (rng.below(5)) {
      case 0:
        if (!text.empty()) text[rng.below(text.size())] ^= static_cast<char>(1u << rng.below(8));
        break;
      case 1: text.erase(at, rng.below(16)); break;
      case 2: text.insert(at, text.substr(rng.below(text.size() + 1), rng.below(32))); break;
      case 3: text.insert(at, kTokens[rng.below(kTokens.size())]); break;
      default: {  // replace a number-looking run by a token
        const std::size_t d = text.find_first_of("0123456789", at);
        if (d != std::string::npos) text.replace(d, 1 + rng.below(3), kTokens[rng.below(kTokens.size())]);
      }
    }
  }
  return text;
}

// Parses `text` with the parser the corpus file name selects; InputError is the only accepted failure.
void parse(const std::string& kind, const std::string& text, const world::Scene& scene) {
  if (kind == "scene") {
    (void)world::parse_scene(text, "fuzz.json");
  } else if (kind == "map") {
    (void)nav::TopoMap::from_json_text(text, "fuzz.map.json");
  } else if (kind == "salience") {
    (void)bg::parse_schedule(text, "fuzz.csv");
  } else {
    const sim::Script s = sim::parse_script(text, "fuzz.txt", [](const std::string&, const std::string&) {});
    sim::check_script(s, scene, 0.05, 50, /*headless=*/true);
  }
}

}  // namespace

TEST(Fuzz, ParsersAcceptOrRefuseEveryMutatedCorpusFileCleanly) {
  const fs::path corpus = fs::path(ANIMAT_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
  const world::Scene scene = world::load_scene(std::string(ANIMAT_SOURCE_DIR) + "/scenes/exp1.json");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(corpus)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 4u);
  const auto t0 = std::chrono::steady_clock::now();
  long inputs = 0, refused = 0;
  for (const auto& f : files) {
    const std::string name = f.filename().string(), kind = name.substr(0, name.find('_'));
    ASSERT_TRUE(kind == "scene" || kind == "map" || kind == "salience" || kind == "script") << name;
    const std::string original = animat::test::read_file(f);
    EXPECT_NO_THROW(parse(kind, original, scene)) << name << " (the corpus file itself must parse)";
    XorShift rng{0x9e3779b97f4a7c15ull ^ std::hash<std::string>{}(name)};
    for (int k = 0; k < kPerFile; ++k) {
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > kBudgetS) break;
      const std::string text = mutate(original, rng);
      ++inputs;
      try {
        parse(kind, text, scene);
      } catch (const InputError& e) {
        ++refused;
        const std::string what = animat::one_line(e.what());
        EXPECT_EQ(what.find('\n'), std::string::npos);
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << " mutation " << k << ": not an InputError: " << e.what();
      }
    }
  }
  EXPECT_GT(inputs, 100);
  EXPECT_GT(refused, 0);  // the mutations do reach the error paths
  std::printf("fuzz: %ld inputs, %ld refused\n", inputs, refused);
}
