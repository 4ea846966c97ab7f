#pragma once
// Input checks of mergeRegions and the chart of each group. Private to furrow_merge.
#include "furrow/merge/merge_regions.h"

#include "furrow/mesh/uv_charts.h"
#include "furrow/mesh/uv_locator.h"

#include <cmath>
#include <string>

namespace furrow::merge::detail {

std::string formatUv(const Eigen::Vector2d& p);
void validateOptions(const MergeOptions& options);
void validateBase(const mesh::TriangleMesh& base);
// Returns the groups' common LineSet (an empty one when there are no groups).
const region::LineSet& validateGroups(const std::vector<MergeGroup>& groups);
// The chart holding every point of every line of the region; MergeError naming the line and
// point if one lies outside every chart or the group spans two charts.
int chartOfGroup(const region::Region& region, int group, const mesh::UvLocator& locator, const mesh::UvCharts& charts);

}  // namespace furrow::merge::detail
