// The merge on the sample WebXR hand (skipped when samples/assets/left.glb is missing).
#include "merge_checks.h"

#include <cstdio>

namespace furrow::merge::test {
namespace {

class MergeHand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::filesystem::path path = sampleHandPath();
    if (path.empty()) return;
    hand_ = new mesh::TriangleMesh(mesh::readGltf(path).mesh);
    pipeline_ = buildPipeline(*hand_, handLines()).release();
    merged_ = new MergedMesh(mergeRegions(*hand_, pipeline_->groups()));
  }
  static void TearDownTestSuite() {
    delete merged_, delete pipeline_, delete hand_;
    merged_ = nullptr, pipeline_ = nullptr, hand_ = nullptr;
  }
  void SetUp() override {
    if (!hand_) GTEST_SKIP() << "samples/assets/left.glb missing: run samples/fetch_sample.sh";
  }
  static int lineId(const std::string& name) {
    for (size_t l = 0; l < pipeline_->lines.lines.size(); ++l)
      if (pipeline_->lines.lines[l].name == name) return static_cast<int>(l);
    return -1;
  }
  static int groupOf(const std::string& name) { return pipeline_->lines.group_of_line[static_cast<size_t>(lineId(name))]; }

  static mesh::TriangleMesh* hand_;
  static Pipeline* pipeline_;
  static MergedMesh* merged_;
};
mesh::TriangleMesh* MergeHand::hand_ = nullptr;
Pipeline* MergeHand::pipeline_ = nullptr;
MergedMesh* MergeHand::merged_ = nullptr;

TEST_F(MergeHand, PalmAndFingerCreasesMergeWatertight) {
  expectMergeInvariants(*hand_, *merged_, pipeline_->lines);
  std::printf("hand: %d groups, %d -> %d vertices (+%d, -%d), %d band triangles, %d region triangles clipped\n",
              static_cast<int>(pipeline_->regions.size()), hand_->vertexCount(), merged_->mesh.vertexCount(),
              merged_->stats.added_vertices, merged_->stats.removed_base_vertices, merged_->stats.band_triangles,
              merged_->stats.clipped_region_triangles);
  const CutAreas a = cutAreas(*hand_, *merged_);
  std::printf("hand, PN lift: relative 3-D area change of the cut %.3e (UV %.3e)\n",
              (a.area3_added - a.area3_removed) / a.area3_removed, (a.uv_added - a.uv_removed) / a.uv_removed);
  // Every line lies in the palm chart (chart 0, samples/README.md) and has vertices.
  for (int c : merged_->group_chart) EXPECT_EQ(c, 0);
  for (size_t l = 0; l < pipeline_->lines.lines.size(); ++l)
    EXPECT_FALSE(merged_->line_vertices[l].empty()) << pipeline_->lines.lines[l].name;
}

TEST_F(MergeHand, BifurcatingPalmCreasesFormOneGroup) {
  EXPECT_EQ(groupOf("palm_proximal"), groupOf("palm_thenar"));
  bool shared_end = false;
  for (const region::Junction& j : pipeline_->lines.junctions)
    shared_end |= j.kind == region::Junction::Kind::SharedEnd &&
                  ((j.line == lineId("palm_proximal") && j.other_line == lineId("palm_thenar")) ||
                   (j.line == lineId("palm_thenar") && j.other_line == lineId("palm_proximal")));
  EXPECT_TRUE(shared_end);
  EXPECT_EQ(merged_->stats.group_clipped[static_cast<size_t>(groupOf("palm_thenar"))], 0);
}

TEST_F(MergeHand, DistalCreaseIsClippedAtTheUlnarSeam) {
  const int g = groupOf("palm_distal");
  ASSERT_EQ(merged_->stats.group_clipped[static_cast<size_t>(g)], 1);
  int zero = 0;
  for (int v : merged_->line_vertices[static_cast<size_t>(lineId("palm_distal"))]) zero += merged_->wrinkle.clip_fade(v) == 0.0;
  EXPECT_GT(zero, 0);
}

TEST_F(MergeHand, FingerJointCreasesHaveVerticesOnTheirLines) {
  for (const char* name :
       {"index_pip", "index_dip", "middle_pip", "middle_dip", "ring_pip", "ring_dip", "pinky_pip", "pinky_dip", "thumb_ip"}) {
    const int l = lineId(name);
    ASSERT_GE(l, 0) << name;
    int on_line = 0;
    for (int v : merged_->line_vertices[static_cast<size_t>(l)]) on_line += merged_->wrinkle.distance(v) == 0.0;
    EXPECT_GE(on_line, 3) << name;
  }
}

}  // namespace
}  // namespace furrow::merge::test
