// The sample rig's bind-time chain after one line edit (skipped without samples/assets): the
// region, remesh and merge nodes recompute only the edited line's group (their rebuiltGroups), an
// h0 edit recomputes none, and the merged mesh is bit-identical (every field, merged_digest.h) to
// the one a freshly loaded rig with the edited lines builds.
#include <furrow/graph/furrow_graph.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>

#include "furrow_test_support.h"
#include "merged_digest.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace furrow::nodes {
namespace {

using graph::Json;
using Groups = std::vector<graph::Int>;

std::filesystem::path rigFile() {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  return std::filesystem::path(src ? src : ".") / "samples" / "hand_rig.json";
}

std::uint64_t mergedDigest(graph::Graph& g) {
  return merge::test::digestOf(g.getObject<MergedMeshObject>("merge.merged")->merged);
}

// The digest a freshly loaded rig with these lines gives.
std::uint64_t freshDigest(const Json& lines) {
  auto g = graph::loadRig(rigFile(), builtinRegistry());
  g->setValue("lines.lines", lines);
  return mergedDigest(*g);
}

int lineIndex(const Json& lines, const std::string& name) {
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i]["name"] == name) return static_cast<int>(i);
  return -1;
}

void expectRebuilt(graph::Graph& g, const Groups& groups, const std::string& what) {
  for (const char* node : {"region", "remesh", "merge"})
    EXPECT_EQ(g.get<Groups>(std::string(node) + ".rebuiltGroups"), groups) << node << " after " << what;
}

TEST(MergeReuseNode, OneLineEditRebuildsItsGroupOnlyAndMatchesAFreshRig) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = graph::loadRig(rigFile(), builtinRegistry());
  const auto before = mergedDigest(*g);
  EXPECT_EQ(g->get<Groups>("merge.rebuiltGroups").size(), static_cast<size_t>(g->get<graph::Int>("region.groupCount")));
  Json lines = std::get<Json>(g->authoredValue("lines.lines"));
  const auto set = g->getObject<LineSetObject>("lines.lineSet");

  // A redrawn stroke: every point of one finger crease moved by 1e-3 in UV.
  const int moved = lineIndex(lines, "middle-pip");
  ASSERT_GE(moved, 0);
  for (auto& p : lines[static_cast<size_t>(moved)]["points"]) p[0] = p[0].get<double>() + 1e-3;
  g->setValue("lines.lines", lines);
  const auto afterMove = mergedDigest(*g);
  expectRebuilt(*g, {set->set.group_of_line[static_cast<size_t>(moved)]}, "moving middle-pip");
  EXPECT_NE(afterMove, before);
  EXPECT_EQ(afterMove, freshDigest(lines));

  // a0 of a palm crease (by 10 %: 20 % would join its group with a neighbour's, the next test).
  const int widened = lineIndex(lines, "palm-distal");
  lines[static_cast<size_t>(widened)]["a0"] = 1.1 * lines[static_cast<size_t>(widened)]["a0"].get<double>();
  g->setValue("lines.lines", lines);
  const auto afterA0 = mergedDigest(*g);
  ASSERT_EQ(g->get<graph::Int>("region.groupCount"), static_cast<graph::Int>(set->set.groups.size()));
  expectRebuilt(*g, {set->set.group_of_line[static_cast<size_t>(widened)]}, "widening palm-distal");
  EXPECT_EQ(afterA0, freshDigest(lines));

  // h0 reaches no region: nothing is rebuilt and the merged mesh stays the same, bit for bit.
  lines[static_cast<size_t>(widened)]["h0"] = 2.0 * lines[static_cast<size_t>(widened)]["h0"].get<double>();
  g->setValue("lines.lines", lines);
  EXPECT_EQ(mergedDigest(*g), afterA0);
  expectRebuilt(*g, {}, "deepening palm-distal");
}

// An edit that joins two groups renumbers every group after them; those keep their regions, meshes
// and merged parts (their lines are unchanged), only the joined group is built, and splitting it
// again builds only the two groups it splits into. Bit-identical to fresh rigs both times.
TEST(MergeReuseNode, AnEditThatJoinsTwoGroupsRebuildsOnlyTheJoinedGroup) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = graph::loadRig(rigFile(), builtinRegistry());
  Json lines = std::get<Json>(g->authoredValue("lines.lines"));
  const auto before = g->getObject<LineSetObject>("lines.lineSet");
  const graph::Int groups = g->get<graph::Int>("region.groupCount");
  mergedDigest(*g);

  // a0 of palm-distal by 20 %: its reach then meets palm-proximal's group.
  const int widened = lineIndex(lines, "palm-distal");
  const double a0 = lines[static_cast<size_t>(widened)]["a0"].get<double>();
  lines[static_cast<size_t>(widened)]["a0"] = 1.2 * a0;
  g->setValue("lines.lines", lines);
  const auto joinedDigest = mergedDigest(*g);
  const auto joined = g->getObject<LineSetObject>("lines.lineSet");
  ASSERT_EQ(g->get<graph::Int>("region.groupCount"), groups - 1) << "the wider line no longer joins two groups";
  const int group = joined->set.group_of_line[static_cast<size_t>(widened)];
  expectRebuilt(*g, {group}, "joining palm-distal's group with its neighbour's");
  EXPECT_EQ(joinedDigest, freshDigest(lines));

  lines[static_cast<size_t>(widened)]["a0"] = a0;
  g->setValue("lines.lines", lines);
  const auto splitDigest = mergedDigest(*g);
  ASSERT_EQ(g->get<graph::Int>("region.groupCount"), groups);
  Groups split;
  for (int l : joined->set.groups[static_cast<size_t>(group)]) split.push_back(before->set.group_of_line[static_cast<size_t>(l)]);
  std::sort(split.begin(), split.end());
  split.erase(std::unique(split.begin(), split.end()), split.end());
  EXPECT_EQ(split.size(), 2u);
  expectRebuilt(*g, split, "splitting them again");
  EXPECT_EQ(splitDigest, freshDigest(lines));
}

// Deleting a line renumbers every line after it. Their groups keep their regions, meshes and
// merged parts under the new ids (region/renumber_lines.h); only the groups the deleted line's
// group splits into are built. Bit-identical to a fresh rig. Then inserting it back where it was
// renumbers them again and builds only its group.
TEST(MergeReuseNode, DeletingALineRebuildsOnlyItsGroupNotTheRenumberedOnesAfterIt) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = graph::loadRig(rigFile(), builtinRegistry());
  Json lines = std::get<Json>(g->authoredValue("lines.lines"));
  const Json all = lines;
  const auto before = g->getObject<LineSetObject>("lines.lineSet");
  mergedDigest(*g);
  const int deleted = lineIndex(lines, "middle-mcp");
  ASSERT_LT(deleted + 3, static_cast<int>(lines.size())) << "the line should have lines after it";
  lines.erase(lines.begin() + deleted);
  g->setValue("lines.lines", lines);
  const auto deletedDigest = mergedDigest(*g);
  const auto now = g->getObject<LineSetObject>("lines.lineSet");
  Groups expected;  // the groups of the deleted line's group's other lines, now
  for (size_t l = 0; l < now->set.lines.size(); ++l) {
    const size_t old = l + (static_cast<int>(l) >= deleted ? 1 : 0);
    if (before->set.group_of_line[old] == before->set.group_of_line[static_cast<size_t>(deleted)])
      expected.push_back(now->set.group_of_line[l]);
  }
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  ASSERT_LT(expected.size() + 5, static_cast<size_t>(g->get<graph::Int>("region.groupCount")));
  expectRebuilt(*g, expected, "deleting middle-mcp");
  EXPECT_EQ(deletedDigest, freshDigest(lines));

  g->setValue("lines.lines", all);
  const auto restoredDigest = mergedDigest(*g);
  expectRebuilt(*g, {before->set.group_of_line[static_cast<size_t>(deleted)]}, "inserting it back");
  EXPECT_EQ(restoredDigest, freshDigest(all));
}

}  // namespace
}  // namespace furrow::nodes
