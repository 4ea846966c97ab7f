#pragma once
// A group's region and region mesh under new line ids.
//
// Deleting a line (or inserting one before others) renumbers every line after it, though their
// points and widths are what they were: their groups' regions and meshes name lines by id, so
// without this they are built again (on the sample hand, deleting a line a third of the way down
// rebuilt 14 of 19 groups). These copy them under the new ids instead, at the cost of a copy.
//
// renumberRegion
//   Inputs:  built, a region (buildRegion) whose line set is still alive; now, the current line
//            set; group, an index into now.groups.
//   Output:  when now.groups[group] holds as many lines as built.lines, each sameRegionInputs as the
//            line at the same position of built.lines in built's line set (both ascend, so the
//            renumbering keeps their order and every tie the region breaks by line id breaks
//            alike): a copy of built that refers to `now` (its site index rebuilt on now), with the
//            new ids in lines and Voronoi edge sites, group = group. Field for field what
//            buildRegion(now, group) gives with built's options (tests/region/renumber_lines_test.cpp).
//            nullopt otherwise (other lines, another count, the same ids: nothing to renumber).
//   Complexity: O(n) for n segments of the group, plus the copy.
//
// renumberedLine
//   Inputs:  from and to, a group's line ids before and after the renumbering (as many, ascending);
//            line, an id of `from`.
//   Output:  the id `to` holds at line's position in `from`; -1 if line is not one of from's or
//            the two differ in size. O(size).
//
// renumberRegionMesh
//   Inputs:  mesh, the mesh of region `from` (remeshRegion); to = renumberRegion(from, ...).
//   Output:  mesh with every site's line id replaced by the id `to` gives the line at the same
//            position: what remeshRegion(to) gives with the same options.
//   Errors:  std::invalid_argument if from and to have different line counts or a site names a
//            line that is not one of from's.
#include "furrow/region/remesh_region.h"
#include "furrow/region/voronoi_region.h"

#include <optional>
#include <vector>

namespace furrow::region {

std::optional<Region> renumberRegion(const Region& built, const LineSet& now, int group);

int renumberedLine(const std::vector<int>& from, const std::vector<int>& to, int line);

RegionMesh renumberRegionMesh(const RegionMesh& mesh, const Region& from, const Region& to);

}  // namespace furrow::region
