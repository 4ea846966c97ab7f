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
// Returns the LineSet the attributes refer to: `current` if given (a group built from another
// set must have the same lines there), else the groups' common one (empty without groups).
const region::LineSet& validateGroups(const std::vector<MergeGroup>& groups, const region::LineSet* current);
// The chart holding every point of every line of the region; MergeError naming the line and
// point if one lies outside every chart or the group spans two charts.
int chartOfGroup(const region::Region& region, int group, const mesh::UvLocator& locator, const mesh::UvCharts& charts);

}  // namespace furrow::merge::detail
