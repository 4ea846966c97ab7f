#include "furrow/region/clean_strokes.h"

#include "furrow/region/nearest_site.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace furrow::region {
namespace {

using Eigen::Vector2d;

constexpr double kDuplicate = 1e-12;

// Step 1: indices of the drawn points without consecutive duplicates. In a run of coincident
// points an end of the line, else the first fixed one, else the first one stands for the run.
// The result keeps index 0 and n - 1.
std::vector<int> withoutDuplicates(const std::vector<Vector2d>& p, const std::vector<char>& fixed) {
  const int n = static_cast<int>(p.size());
  std::vector<int> out;
  std::vector<char> out_fixed;
  for (int i = 0; i < n; ++i) {
    const bool f = i == 0 || i == n - 1 || fixed[static_cast<size_t>(i)];
    if (!out.empty() && (p[static_cast<size_t>(i)] - p[static_cast<size_t>(out.back())]).norm() <= kDuplicate) {
      if ((f && !out_fixed.back()) || (i == n - 1 && out.size() > 1)) {  // the line's last point wins
        out.back() = i;
        out_fixed.back() = 1;
      }
      continue;
    }
    out.push_back(i);
    out_fixed.push_back(f ? 1 : 0);
  }
  if (out.size() == 1 && n > 1) out.push_back(n - 1);  // every point coincides: keep both ends
  return out;
}

// Step 1b: jitter removal. Each free point moves to the mean of the drawn points within
// kSmoothingArc tolerances of it along the drawn stroke (a moving average over arc length: the
// windows slide monotonically, so the smoothed points keep their order), by at most half the
// tolerance: hand jitter averages out, while a drawn corner or a sparse polyline (no neighbour
// that close along it) stays where it is. The later steps then work on the smoothed points with
// the tolerance the smoothing left, so every drawn point stays within the tolerance.
constexpr double kSmoothingArc = 4.0;

std::vector<Vector2d> smoothJitter(const std::vector<Vector2d>& p, const std::vector<int>& idx, const std::vector<char>& fixed,
                                   double tolerance) {
  std::vector<Vector2d> out(p);
  const size_t m = idx.size();
  auto at = [&](size_t k) -> const Vector2d& { return p[static_cast<size_t>(idx[k])]; };
  std::vector<double> arc(m, 0.0);
  std::vector<Vector2d> prefix(m + 1, Vector2d::Zero());  // prefix[k] = sum of the first k points
  for (size_t k = 0; k < m; ++k) {
    if (k > 0) arc[k] = arc[k - 1] + (at(k) - at(k - 1)).norm();
    prefix[k + 1] = prefix[k] + at(k);
  }
  const double window = kSmoothingArc * tolerance, max_move = 0.5 * tolerance;
  size_t lo = 0, hi = 0;  // the window of point k is [lo, hi)
  for (size_t k = 0; k < m; ++k) {
    while (arc[lo] < arc[k] - window) ++lo;
    if (hi < k + 1) hi = k + 1;
    while (hi < m && arc[hi] <= arc[k] + window) ++hi;
    const int i = idx[k];
    if (k == 0 || k + 1 == m || fixed[static_cast<size_t>(i)]) continue;
    Vector2d move = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo) - at(k);
    if (move.norm() > max_move) move *= max_move / move.norm();
    out[static_cast<size_t>(i)] = at(k) + move;
  }
  return out;
}

// Step 2: Douglas-Peucker over idx[from..to] (positions into idx), marking kept positions.
void douglasPeucker(const std::vector<Vector2d>& p, const std::vector<int>& idx, int from, int to, double tolerance,
                    std::vector<char>& keep) {
  std::vector<std::pair<int, int>> stack{{from, to}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2) continue;
    const Vector2d& a = p[static_cast<size_t>(idx[static_cast<size_t>(i)])];
    const Vector2d& b = p[static_cast<size_t>(idx[static_cast<size_t>(j)])];
    double worst = -1.0;
    int at = -1;
    for (int k = i + 1; k < j; ++k) {
      const double d = pointSegmentDistance(p[static_cast<size_t>(idx[static_cast<size_t>(k)])], a, b);
      if (d > worst) worst = d, at = k;
    }
    if (worst <= tolerance) continue;
    keep[static_cast<size_t>(at)] = 1;
    stack.push_back({i, at});
    stack.push_back({at, j});
  }
}

// Step 4 on a doubly linked list of kept drawn indices: drop free ends of tiny segments. Vertex
// k sits at positions[kept[k]]; a drop must keep the points `checked` it covers within the
// tolerance (the smoothed points at the tolerance the smoothing left, then the drawn points at
// the full tolerance).
class TinyMerger {
 public:
  TinyMerger(const std::vector<Vector2d>& checked, const std::vector<Vector2d>& positions, std::vector<int> kept,
             const std::vector<char>& fixed, double tolerance)
      : p_(checked), pos_(positions), kept_(std::move(kept)), tol_(tolerance) {
    const int m = static_cast<int>(kept_.size());
    next_.resize(static_cast<size_t>(m));
    prev_.resize(static_cast<size_t>(m));
    free_.resize(static_cast<size_t>(m));
    for (int k = 0; k < m; ++k) {
      next_[static_cast<size_t>(k)] = k + 1 < m ? k + 1 : -1;
      prev_[static_cast<size_t>(k)] = k - 1;
      const int d = kept_[static_cast<size_t>(k)];
      free_[static_cast<size_t>(k)] = k > 0 && k + 1 < m && !(fixed.empty() ? false : fixed[static_cast<size_t>(d)]);
    }
  }

  std::vector<int> run() {
    int cur = 0;
    while (cur >= 0 && next_[static_cast<size_t>(cur)] >= 0) {
      const int nxt = next_[static_cast<size_t>(cur)];
      if (length(cur, nxt) >= tol_) {
        cur = nxt;
        continue;
      }
      // Candidates: drop nxt (segment cur -> next(nxt)) or drop cur (segment prev(cur) -> nxt).
      const double drop_next = free_[static_cast<size_t>(nxt)] ? deviation(cur, next_[static_cast<size_t>(nxt)]) : INFINITY;
      const double drop_cur = free_[static_cast<size_t>(cur)] ? deviation(prev_[static_cast<size_t>(cur)], nxt) : INFINITY;
      if (drop_next <= tol_ && drop_next <= drop_cur) {
        unlink(nxt);
        // cur has a new successor: dropping cur from the segment before it may now fit.
        if (prev_[static_cast<size_t>(cur)] >= 0) cur = prev_[static_cast<size_t>(cur)];
      } else if (drop_cur <= tol_) {
        const int back = prev_[static_cast<size_t>(cur)];
        unlink(cur);
        // back has a new successor: re-examine the segment before it too.
        cur = prev_[static_cast<size_t>(back)] >= 0 ? prev_[static_cast<size_t>(back)] : back;
      } else {
        cur = nxt;
      }
    }
    std::vector<int> out;
    for (int k = 0; k >= 0; k = next_[static_cast<size_t>(k)]) out.push_back(kept_[static_cast<size_t>(k)]);
    return out;
  }

 private:
  double length(int a, int b) const { return (pt(b) - pt(a)).norm(); }
  const Vector2d& pt(int k) const { return pos_[static_cast<size_t>(kept_[static_cast<size_t>(k)])]; }
  double deviation(int a, int b) const {
    return rangeDeviation(p_, kept_[static_cast<size_t>(a)], kept_[static_cast<size_t>(b)], pt(a), pt(b));
  }
  void unlink(int k) {
    const int a = prev_[static_cast<size_t>(k)], b = next_[static_cast<size_t>(k)];
    next_[static_cast<size_t>(a)] = b;
    prev_[static_cast<size_t>(b)] = a;
  }

  const std::vector<Vector2d>& p_;
  const std::vector<Vector2d>& pos_;
  std::vector<int> kept_;
  double tol_;
  std::vector<int> next_, prev_;
  std::vector<char> free_;
};

double orient(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool properlyCross(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

// Step 3: small self-loops. Jitter larger than the tolerance leaves zigzags that cross
// themselves; where segment a crosses segment b (b at most kLoopWindow segments later) and the
// vertices between them are free, they are dropped if the shortcut stays within the tolerance.
constexpr int kLoopWindow = 16;

void cutSmallLoops(const std::vector<Vector2d>& p, std::vector<int>& kept, const std::vector<char>& fixed, double tolerance) {
  const auto at = [&](int k) -> const Vector2d& { return p[static_cast<size_t>(kept[static_cast<size_t>(k)])]; };
  // Deviation of the shortcut that drops kept positions [lo, hi] (all free), else infinity.
  const auto shortcut = [&](int lo, int hi) -> double {
    if (lo < 1 || hi > static_cast<int>(kept.size()) - 2) return INFINITY;
    for (int k = lo; k <= hi; ++k)
      if (fixed[static_cast<size_t>(kept[static_cast<size_t>(k)])]) return INFINITY;
    return rangeDeviation(p, kept[static_cast<size_t>(lo - 1)], kept[static_cast<size_t>(hi + 1)], at(lo - 1), at(hi + 1));
  };
  for (int a = 0; a + 3 < static_cast<int>(kept.size()); ++a) {
    const int last = std::min(a + kLoopWindow, static_cast<int>(kept.size()) - 2);
    for (int b = a + 2; b <= last; ++b) {
      if (!properlyCross(at(a), at(a + 1), at(b), at(b + 1))) continue;
      // Drop the loop's inner points, with one more point after or before it if that fits better.
      int lo = a + 1, hi = b;
      double best = shortcut(a + 1, b);
      for (auto [l, h] : {std::pair{a + 1, b + 1}, std::pair{a, b}}) {
        const double d = shortcut(l, h);
        if (d < best) best = d, lo = l, hi = h;
      }
      if (best > tolerance) continue;
      kept.erase(kept.begin() + lo, kept.begin() + hi + 1);
      a = std::max(lo - 2, -1);  // look again from before the cut
      break;
    }
  }
}

// Step 5: consecutive kept points at one place (two fixed copies of one point with a dropped
// spike between them) become one: the first, or the line's last point when it is one of them.
// A line that would keep fewer than two points keeps them all.
std::vector<int> mergeCoincident(const std::vector<Vector2d>& p, std::vector<int> kept) {
  std::vector<int> out;
  for (int k : kept) {
    if (!out.empty() && (p[static_cast<size_t>(k)] - p[static_cast<size_t>(out.back())]).norm() <= kDuplicate) {
      if (k == kept.back()) out.back() = k;
      continue;
    }
    out.push_back(k);
  }
  return out.size() >= 2 ? out : kept;
}

}  // namespace

double rangeDeviation(const std::vector<Vector2d>& drawn, int first, int last, const Vector2d& a, const Vector2d& b) {
  double worst = 0.0;
  for (int k = first; k <= last; ++k) worst = std::max(worst, pointSegmentDistance(drawn[static_cast<size_t>(k)], a, b));
  return worst;
}

CleanedStroke cleanStroke(const std::vector<Vector2d>& points, double tolerance, const std::vector<char>& fixed) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw std::invalid_argument("cleanStroke: tolerance must be finite and >= 0");
  if (!fixed.empty() && fixed.size() != points.size())
    throw std::invalid_argument("cleanStroke: " + std::to_string(fixed.size()) + " fixed flags for " +
                                std::to_string(points.size()) + " points");
  CleanedStroke out;
  if (points.size() < 2) {
    out.points = points;
    for (size_t i = 0; i < points.size(); ++i) out.kept.push_back(static_cast<int>(i));
    return out;
  }
  const std::vector<char> none(points.size(), 0);
  const std::vector<char>& is_fixed = fixed.empty() ? none : fixed;
  const std::vector<int> idx = withoutDuplicates(points, is_fixed);
  const int m = static_cast<int>(idx.size());
  // Steps 2-4 run on the smoothed points with the tolerance the smoothing left.
  const std::vector<Vector2d> smooth = smoothJitter(points, idx, is_fixed, tolerance);
  double moved = 0.0;
  for (int i : idx) moved = std::max(moved, (smooth[static_cast<size_t>(i)] - points[static_cast<size_t>(i)]).norm());
  const double half = tolerance - moved;  // what the smoothing left (at least half the tolerance)
  std::vector<char> keep(static_cast<size_t>(m), 0);
  keep.front() = keep.back() = 1;
  for (int k = 0; k < m; ++k) keep[static_cast<size_t>(k)] |= is_fixed[static_cast<size_t>(idx[static_cast<size_t>(k)])];
  for (int from = 0; from + 1 < m;) {
    int to = from + 1;
    while (!keep[static_cast<size_t>(to)]) ++to;
    douglasPeucker(smooth, idx, from, to, 0.5 * half, keep);
    from = to;
  }
  std::vector<int> kept;
  for (int k = 0; k < m; ++k)
    if (keep[static_cast<size_t>(k)]) kept.push_back(idx[static_cast<size_t>(k)]);
  cutSmallLoops(smooth, kept, is_fixed, half);
  kept = TinyMerger(smooth, smooth, std::move(kept), is_fixed, half).run();
  out.kept = mergeCoincident(smooth, TinyMerger(points, smooth, std::move(kept), is_fixed, tolerance).run());
  for (size_t k = 0; k < out.kept.size(); ++k) {
    out.points.push_back(smooth[static_cast<size_t>(out.kept[k])]);
    if (k > 0)
      out.max_deviation =
          std::max(out.max_deviation, rangeDeviation(points, out.kept[k - 1], out.kept[k], out.points[k - 1], out.points[k]));
  }
  out.dropped = static_cast<int>(points.size() - out.kept.size());
  return out;
}

}  // namespace furrow::region
