#pragma once
// CGAL triangulation element bases whose handles compare by creation order, not by address.
//
// CGAL's triangulations, constraint hierarchy and mesher keep std::map / std::set of handles;
// ordered by address, their results depend on the state of the heap (a second rig evaluated in
// the same process got one region vertex more than the first). With the Has_timestamp tag,
// Compact_container orders handles by a time stamp (as Mesh_3 does for determinism).
#include <CGAL/tags.h>

#include <cstddef>

namespace furrow::region::detail {

template <class Base>
struct TimeStamped : Base {
  template <class Tds2>
  struct Rebind_TDS {
    using Other = TimeStamped<typename Base::template Rebind_TDS<Tds2>::Other>;
  };
  using Base::Base;
  using Has_timestamp = CGAL::Tag_true;
  std::size_t time_stamp() const { return time_stamp_; }
  void set_time_stamp(const std::size_t& ts) { time_stamp_ = ts; }

 private:
  std::size_t time_stamp_ = std::size_t(-1);
};

}  // namespace furrow::region::detail
