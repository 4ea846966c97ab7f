// Incremental merging (merge::mergeRegionsReusing): after an edit of one line, the groups whose
// regions and meshes are unchanged keep their parts and the result is bit-identical (every field
// of the MergedMesh, merged_digest.h) to a merge from scratch of the edited line set.
#include "merge_test_support.h"
#include "merged_digest.h"

#include <gtest/gtest.h>

#include <random>

namespace furrow::merge::test {
namespace {

// A line set with its regions and meshes, each group's pair held by shared pointers so that an
// edited set can share the unchanged groups' objects, as the graph's nodes do.
struct Stage {
  std::shared_ptr<const region::LineSet> set;
  const region::LineSet& lines() const { return *set; }
  std::vector<std::shared_ptr<const region::LineSet>> built_from;  // per group: what its region points at
  std::vector<std::shared_ptr<const region::Region>> regions;
  std::vector<std::shared_ptr<const region::RegionMesh>> meshes;
  std::vector<MergeGroup> groups() const {
    std::vector<MergeGroup> g;
    for (size_t i = 0; i < regions.size(); ++i) g.push_back({regions[i].get(), meshes[i].get()});
    return g;
  }
};

// The stage of `raw`; a group whose lines are the same (region::sameRegionInputs, same ids) as
// in `previous` shares previous's region and mesh, like VoronoiRegion and Remesh.
std::unique_ptr<Stage> stageOf(const mesh::TriangleMesh& base, const std::vector<region::WrinkleLine>& raw, const Stage* previous,
                               std::vector<int>* changed) {
  auto s = std::make_unique<Stage>();
  s->set = std::make_shared<const region::LineSet>(region::validateLines(withMeshScale(base, raw)));
  const region::LineSet& lines = *s->set;
  for (int g = 0; g < static_cast<int>(lines.groups.size()); ++g) {
    const size_t k = static_cast<size_t>(g);
    bool same = previous && k < previous->lines().groups.size() && previous->lines().groups[k] == lines.groups[k];
    for (int l : lines.groups[k])
      same =
          same && region::sameRegionInputs(lines.lines[static_cast<size_t>(l)], previous->lines().lines[static_cast<size_t>(l)]);
    if (same) {
      s->built_from.push_back(previous->built_from[k]);
      s->regions.push_back(previous->regions[k]);
      s->meshes.push_back(previous->meshes[k]);
      continue;
    }
    if (changed) changed->push_back(g);
    s->built_from.push_back(s->set);
    s->regions.push_back(std::make_shared<const region::Region>(region::buildRegion(lines, g)));
    s->meshes.push_back(std::make_shared<const region::RegionMesh>(region::remeshRegion(*s->regions.back())));
  }
  return s;
}

// Seeded edits of one line each (move by up to 3e-3 in UV, or scale a0 by 0.8-1.25), each
// merged incrementally after the previous one and compared with a fresh merge.
void expectEditsMatchFreshMerges(const mesh::TriangleMesh& base, std::vector<region::WrinkleLine> raw, int edits, unsigned seed) {
  std::mt19937 random(seed);
  auto stage = stageOf(base, raw, nullptr, nullptr);
  IncrementalMerge last = mergeRegionsReusing(base, stage->groups(), {}, nullptr);
  EXPECT_EQ(last.merged_groups.size(), stage->regions.size());
  EXPECT_EQ(digestOf(last.merged), digestOf(mergeRegions(base, stage->groups())));
  int tested = 0;
  for (int e = 0; e < edits; ++e) {
    auto edited = raw;
    region::WrinkleLine& line = edited[std::uniform_int_distribution<size_t>(0, raw.size() - 1)(random)];
    if (std::uniform_int_distribution<int>(0, 1)(random)) {
      const Vector2d shift(std::uniform_real_distribution<double>(-3e-3, 3e-3)(random),
                           std::uniform_real_distribution<double>(-3e-3, 3e-3)(random));
      for (Vector2d& p : line.points) p += shift;
    } else {
      line.a0 *= std::uniform_real_distribution<double>(0.8, 1.25)(random);
    }
    std::vector<int> changed;
    auto next = stageOf(base, edited, stage.get(), &changed);
    if (next->lines().groups != stage->lines().groups) continue;  // the edit joined or split groups: no reuse to test
    ++tested;
    MergeOptions options;
    options.line_set = next->set.get();
    IncrementalMerge now = mergeRegionsReusing(base, next->groups(), options, &last.reuse);
    EXPECT_EQ(now.merged_groups, changed) << "edit " << e << " of line '" << line.name << "'";
    const auto fresh = stageOf(base, edited, nullptr, nullptr);
    EXPECT_EQ(digestOf(now.merged), digestOf(mergeRegions(base, fresh->groups())))
        << "edit " << e << " of line '" << line.name << "'";
    raw = std::move(edited), stage = std::move(next), last = std::move(now);
  }
  EXPECT_GE(tested, edits / 2) << "most edits should keep the groups";
}

// Two groups on the finger: the crease at joint 1 with the seam crease (clipped at the seam), and
// a crease at joint 2.
std::vector<region::WrinkleLine> fingerLines() {
  auto lines = fingerCrease();
  lines.push_back(fingerSeamCrease()[0]);
  const double v = kFingerJointV - 1.0 / 6.0;
  lines.push_back(makeLine("joint2_crease", {{0.55, v}, {0.65, v + 0.004}, {0.75, v}}, 0.0015));
  return lines;
}

TEST(MergeReuse, FingerEditsMatchFreshMerges) { expectEditsMatchFreshMerges(finger(), fingerLines(), 8, 7); }

TEST(MergeReuse, HandEditsMatchFreshMerges) {
  const auto path = sampleHandPath();
  if (path.empty()) GTEST_SKIP() << "samples/assets/left.glb missing: run samples/fetch_sample.sh";
  expectEditsMatchFreshMerges(mesh::readGltf(path).mesh, handLines(), 5, 11);
}

// Nothing is reused across another base object or other options; the result is the same.
TEST(MergeReuse, OtherBaseOrOptionsRecomputeEveryGroup) {
  const mesh::TriangleMesh f = finger();
  const auto stage = stageOf(f, fingerLines(), nullptr, nullptr);
  ASSERT_EQ(stage->regions.size(), 2u);
  const IncrementalMerge first = mergeRegionsReusing(f, stage->groups(), {}, nullptr);
  EXPECT_EQ(first.merged.stats.group_clipped, (std::vector<char>{1, 0}));
  const std::vector<int> all{0, 1};
  const IncrementalMerge same = mergeRegionsReusing(f, stage->groups(), {}, &first.reuse);
  EXPECT_TRUE(same.merged_groups.empty());
  EXPECT_EQ(digestOf(same.merged), digestOf(first.merged));
  const mesh::TriangleMesh copy = f;
  EXPECT_EQ(mergeRegionsReusing(copy, stage->groups(), {}, &first.reuse).merged_groups, all);
  MergeOptions flat;
  flat.lift = LiftMode::Flat;
  const IncrementalMerge other = mergeRegionsReusing(f, stage->groups(), flat, &first.reuse);
  EXPECT_EQ(other.merged_groups, all);
  EXPECT_EQ(digestOf(other.merged), digestOf(mergeRegions(f, stage->groups(), flat)));
  EXPECT_NE(digestOf(other.merged), digestOf(first.merged));
}

}  // namespace
}  // namespace furrow::merge::test
