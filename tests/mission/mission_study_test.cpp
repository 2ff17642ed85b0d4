// A study's shards (bench mission --shard K/N) and their merge (bench merge): the slices
// cover every seed once, the JSON reads back what was written, and the merge refuses parts
// of another study, a shard twice and a missing shard, each naming the file.
#include "airground/mission/mission_study.h"

#include <gtest/gtest.h>

#include <set>

namespace airground::mission {
namespace {

Study shardOf(int worlds, Shard shard) {
  Study s;
  s.worlds = worlds;
  s.first_seed = 100;
  s.planner = "gd-dwa", s.allocator = "greedy", s.detector = "robust", s.bus = "in-process";
  s.shard = shard;
  s.wall_s = 10.0 * shard.index;
  const auto [begin, end] = shardRange(worlds, shard);
  for (int k = begin; k < end; ++k) {
    const std::uint64_t seed = s.first_seed + static_cast<std::uint64_t>(k);
    s.runs.push_back({seed, seed % 3 != 0, seed % 3 ? "all targets reached" : "time limit 600 s; detected 2/4", 100.0 + k,
                      3.0, 2.5});
  }
  return s;
}

TEST(Shard, ParsesKOverN) {
  auto s = parseShard("3/8");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->index, 3);
  EXPECT_EQ(s->count, 8);
}

TEST(Shard, RefusesWhatIsNotKOverNNamingTheArgument) {
  for (const char* bad : {"", "3", "/8", "3/", "0/2", "3/2", "-1/2", "1/0", "a/b", "1/2/3", "1.5/2", "99999999999/2"}) {
    auto s = parseShard(bad);
    ASSERT_FALSE(s) << bad;
    EXPECT_EQ(s.error().message.rfind(std::string("--shard ") + bad + ": ", 0), 0u) << s.error().message;
  }
}

TEST(Shard, SlicesCoverEverySeedOnceAndDifferByOneAtMost) {
  for (int worlds : {1, 2, 7, 200, 1001})
    for (int count : {1, 2, 3, 8, 16}) {
      std::set<int> seen;
      int smallest = worlds, largest = 0;
      for (int index = 1; index <= count; ++index) {
        const auto [begin, end] = shardRange(worlds, {index, count});
        ASSERT_LE(begin, end);
        smallest = std::min(smallest, end - begin), largest = std::max(largest, end - begin);
        for (int k = begin; k < end; ++k) EXPECT_TRUE(seen.insert(k).second) << worlds << " " << count;
      }
      EXPECT_EQ(seen.size(), static_cast<std::size_t>(worlds));
      EXPECT_LE(largest - smallest, 1);
    }
}

TEST(Study, JsonReadsBackWhatWasWritten) {
  const Study s = shardOf(10, {2, 3});
  auto back = parseStudyJson(studyJson(s), "part.json");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(studyJson(*back), studyJson(s));
  EXPECT_EQ(back->runs.size(), 3u);
  EXPECT_EQ(back->succeeded(), s.succeeded());
}

TEST(Study, ShardsMergeIntoTheWholeStudy) {
  const Study whole = shardOf(11, {1, 1});
  std::vector<Study> parts{shardOf(11, {3, 3}), shardOf(11, {1, 3}), shardOf(11, {2, 3})};  // any order
  auto merged = mergeStudies(parts, {"c.json", "a.json", "b.json"});
  ASSERT_TRUE(merged) << merged.error().message;
  ASSERT_EQ(merged->runs.size(), whole.runs.size());
  for (std::size_t k = 0; k < whole.runs.size(); ++k) {
    EXPECT_EQ(merged->runs[k].seed, whole.runs[k].seed);
    EXPECT_EQ(merged->runs[k].success, whole.runs[k].success);
    EXPECT_EQ(merged->runs[k].reason, whole.runs[k].reason);
  }
  EXPECT_EQ(merged->shard.count, 1);
  EXPECT_EQ(merged->succeeded(), whole.succeeded());
  EXPECT_DOUBLE_EQ(merged->wall_s, 60.0);  // the parts' sum
}

TEST(Study, MergeRefusesAMissingShardNamingItsSeeds) {
  auto merged = mergeStudies({shardOf(10, {1, 3}), shardOf(10, {3, 3})}, {"a.json", "c.json"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message, "shard 2/3 is missing (seeds 103..105)");
}

TEST(Study, MergeRefusesTheSameShardTwice) {
  auto merged = mergeStudies({shardOf(10, {1, 2}), shardOf(10, {2, 2}), shardOf(10, {1, 2})}, {"a", "b", "c"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message, "c: shard 1/2 again (also in a)");
}

TEST(Study, MergeRefusesAnotherStudyNamingWhatDiffers) {
  Study other = shardOf(10, {2, 2});
  other.planner = "dwa";
  auto merged = mergeStudies({shardOf(10, {1, 2}), other}, {"a.json", "b.json"});
  ASSERT_FALSE(merged);
  EXPECT_EQ(merged.error().message, "b.json: another study than a.json (planner dwa, not gd-dwa)");
  auto bigger = mergeStudies({shardOf(10, {1, 2}), shardOf(12, {2, 2})}, {"a.json", "b.json"});
  ASSERT_FALSE(bigger);
  EXPECT_EQ(bigger.error().message, "b.json: another study than a.json (worlds 12, not 10)");
}

/// The error of a text that must not parse ("parsed" when it did).
std::string refusal(const std::string& text) {
  auto s = parseStudyJson(text, "p.json");
  return s ? "parsed" : s.error().message;
}

TEST(Study, ReadingRefusesFieldsOfTheWrongKindOrOutsideTheShard) {
  std::string text = studyJson(shardOf(10, {1, 2}));
  EXPECT_EQ(refusal("[1, 2]"),
            "p.json: not a JSON object (bench mission --json writes one)");
  EXPECT_EQ(refusal(R"({"bench":"planners"})"), "p.json: field bench: not \"mission\"");
  std::string wrong = text;
  wrong.replace(wrong.find("\"planner\":\"gd-dwa\""), 18, "\"planner\":7");
  EXPECT_EQ(refusal(wrong), "p.json: field planner: missing or of the wrong kind");
  std::string seed = text;
  seed.replace(seed.find("\"seed\":101", seed.find("\"runs\"")), 10, "\"seed\":107");  // shard 2/2's
  EXPECT_EQ(refusal(seed), "p.json: field runs[1].seed: 107 is not in shard 1/2's seeds");
  std::string reason = text;
  reason.replace(reason.find("\"reason\":", reason.find("\"runs\"")), 9, "\"cause\":");  // not the failures' list
  EXPECT_EQ(refusal(reason), "p.json: field runs[0].reason: missing or of the wrong kind");
  std::string shard = text;
  shard.replace(shard.find("\"index\":1"), 9, "\"index\":5");
  EXPECT_EQ(refusal(shard), "p.json: fields worlds, shard: out of range");
}

}  // namespace
}  // namespace airground::mission
