#pragma once
// Seeded generator of line sets a user would draw (issue 11): single strokes, crossings,
// T-junctions, stars, branches sharing an end point, close parallels, nearly collinear points,
// tiny segments, near-coincident ends of different lines. Every set lies inside [0, 1]^2 with
// valid a0 / h0; the same seed gives the same set on every machine (std::mt19937_64 and our own
// uniform mapping, not std::uniform_real_distribution, whose output is implementation-defined).
#include "furrow/region/wrinkle_lines.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace furrow::region::test {

enum class SetKind {
  Stroke,
  Crossing,
  TJunction,
  Star,
  SharedEndBranch,
  CloseParallel,
  NearCollinear,
  TinySegments,
  NearCoincidentEnds
};
inline constexpr int kSetKinds = 9;
inline const char* kindName(SetKind k) {
  static const std::array<const char*, kSetKinds> names{"stroke",         "crossing",          "t-junction",
                                                        "star",           "shared-end-branch", "close-parallel",
                                                        "near-collinear", "tiny-segments",     "near-coincident-ends"};
  return names[static_cast<size_t>(k)];
}

struct GeneratedSet {
  SetKind kind;
  std::uint64_t seed;
  std::vector<WrinkleLine> lines;
};

class LineSetGenerator {
 public:
  explicit LineSetGenerator(std::uint64_t seed) : rng_(seed), seed_(seed) {}

  // Sets whose lines leave a shared point (or cross) within kMinArmAngleDeg of each other are
  // drawn again: they are one crease drawn twice, which validateLines refuses as an overlap by
  // design (tested in lines_test.cpp), not a set of distinct creases.
  static constexpr double kMinArmAngleDeg = 3.0;

  // Arms that leave a shared point at distinct angles can still wander into each other later
  // (a star's walks); a set that validateLines refuses as an overlap is drawn again too, and
  // counted (overlapRedraws), so a test can bound how often that happens.
  GeneratedSet next() {
    for (;;) {
      GeneratedSet set = draw();
      if (!distinctArms(set)) continue;
      if (refusedAsOverlap(set)) {
        ++overlap_redraws_;
        continue;
      }
      return set;
    }
  }
  long overlapRedraws() const { return overlap_redraws_; }

 private:
  using V = Eigen::Vector2d;

  GeneratedSet draw() {
    GeneratedSet set{static_cast<SetKind>(rng_() % kSetKinds), seed_, {}};
    sigma_ = uniform(0.3, 2.0);
    centre_ = {uniform(0.3, 0.7), uniform(0.3, 0.7)};
    switch (set.kind) {
      case SetKind::Stroke:
        set.lines.push_back(make(walk(centre_, 2 + rng_() % 10, 0.0)));
        break;
      case SetKind::Crossing:
        crossing(set);
        break;
      case SetKind::TJunction:
        tJunction(set);
        break;
      case SetKind::Star:
        star(set, 3 + rng_() % 4, false);
        break;
      case SetKind::SharedEndBranch:
        star(set, 2 + rng_() % 2, true);
        break;
      case SetKind::CloseParallel:
        parallels(set);
        break;
      case SetKind::NearCollinear:
        set.lines.push_back(make(nearCollinear()));
        break;
      case SetKind::TinySegments:
        set.lines.push_back(make(tinySegments()));
        break;
      case SetKind::NearCoincidentEnds:
        nearCoincidentEnds(set);
        break;
    }
    fitIntoChart(set);
    for (size_t i = 0; i < set.lines.size(); ++i) set.lines[i].name = "l" + std::to_string(i);
    return set;
  }

  static bool refusedAsOverlap(const GeneratedSet& set) {
    try {
      validateLines(set.lines);
    } catch (const LineError& e) { return std::string(e.what()).find("overlap") != std::string::npos; }
    return false;
  }

  // Directions of the lines' segments leaving each point within 1e-3 of another line's point
  // (shared ends, stars), and of crossing lines, pairwise at least kMinArmAngleDeg apart.
  static bool distinctArms(const GeneratedSet& set) {
    const double min_angle = kMinArmAngleDeg * std::numbers::pi / 180.0;
    auto apart = [&](const V& u, const V& v, bool undirected) {
      double angle = std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0));
      if (undirected) angle = std::min(angle, std::numbers::pi - angle);
      return angle >= min_angle;
    };
    const auto& ls = set.lines;
    for (size_t i = 0; i < ls.size(); ++i)
      for (size_t j = i + 1; j < ls.size(); ++j) {
        if (set.kind == SetKind::Crossing &&
            !apart(ls[i].points.back() - ls[i].points.front(), ls[j].points.back() - ls[j].points.front(), true))
          return false;
        for (const bool fi : {true, false})
          for (const bool fj : {true, false}) {
            const auto& pi = ls[i].points;
            const auto& pj = ls[j].points;
            const V& a = fi ? pi.front() : pi.back();
            const V& b = fj ? pj.front() : pj.back();
            if ((a - b).norm() > 1e-3) continue;
            const V da = (fi ? pi[1] : pi[pi.size() - 2]) - a, db = (fj ? pj[1] : pj[pj.size() - 2]) - b;
            if (!apart(da, db, false)) return false;
          }
      }
    return true;
  }

  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng_() >> 11) * 0x1.0p-53); }
  V direction() {
    const double t = uniform(0.0, 2.0 * std::numbers::pi);
    return {std::cos(t), std::sin(t)};
  }

  // A line with a random half-width of 0.003-0.02 UV; sometimes a user reach or taper.
  WrinkleLine make(std::vector<V> pts, double a_uv = 0.0) {
    WrinkleLine l;
    l.points = std::move(pts);
    l.sigma = sigma_;
    l.a0 = (a_uv > 0.0 ? a_uv : uniform(0.003, 0.02)) * sigma_;
    l.h0 = uniform(0.1, 0.6) * l.a0;
    if (rng_() % 4 == 0) l.reach = uniform(2.5, 10.0) * l.a0;
    if (rng_() % 4 == 0) l.taper = uniform(0.0, 4.0) * l.a0;
    return l;
  }

  // A smooth random walk from `start` of n points, steps 0.01-0.05 UV, turning up to 60 degrees.
  std::vector<V> walk(const V& start, int n, double heading) {
    std::vector<V> pts{start};
    double h = heading == 0.0 ? uniform(0.0, 2.0 * std::numbers::pi) : heading;
    for (int k = 1; k < n; ++k) {
      h += uniform(-1.0, 1.0);
      pts.push_back(pts.back() + uniform(0.01, 0.05) * V(std::cos(h), std::sin(h)));
    }
    return pts;
  }

  void crossing(GeneratedSet& s) {
    const V d1 = direction(), d2 = direction();
    const double l1 = uniform(0.05, 0.15), l2 = uniform(0.05, 0.15);
    s.lines.push_back(make({centre_ - l1 * d1, centre_ + l1 * d1}));
    s.lines.push_back(make({centre_ - l2 * d2 + V(uniform(-0.01, 0.01), 0), centre_ + l2 * d2}));
  }

  void tJunction(GeneratedSet& s) {
    const V d = direction(), n(-d.y(), d.x());
    const double half = uniform(0.05, 0.15), at = uniform(-0.8, 0.8) * half;
    s.lines.push_back(make({centre_ - half * d, centre_ + half * d}));
    const V foot = centre_ + at * d;
    const double tilt = uniform(-0.8, 0.8);
    s.lines.push_back(make({foot + uniform(0.03, 0.12) * (n + tilt * d).normalized(), foot}));
  }

  void star(GeneratedSet& s, int arms, bool different_widths) {
    const double a = uniform(0.003, 0.02);
    for (int k = 0; k < arms; ++k) {
      std::vector<V> pts = walk(centre_, 2 + rng_() % 3, 2.0 * std::numbers::pi * (k + uniform(0.1, 0.9)) / arms);
      s.lines.push_back(make(std::move(pts), different_widths ? 0.0 : a));
    }
  }

  void parallels(GeneratedSet& s) {
    const V d = direction(), n(-d.y(), d.x());
    const double a = uniform(0.003, 0.02), half = uniform(0.04, 0.15);
    const int count = 2 + rng_() % 2;
    double offset = 0.0;
    for (int k = 0; k < count; ++k) {
      const V c = centre_ + offset * n;
      s.lines.push_back(make({c - half * d, c + uniform(-0.2, 0.2) * half * n * 0.05 + half * d}, a));
      offset += uniform(0.5, 3.0) * a;
    }
  }

  // Points along a straight or gently curved line, each off it by 1e-9 to 1e-3 of the step.
  std::vector<V> nearCollinear() {
    const V d = direction(), n(-d.y(), d.x());
    const int count = 3 + rng_() % 8;
    const double step = uniform(0.005, 0.03);
    std::vector<V> pts;
    for (int k = 0; k < count; ++k) {
      const double off = (rng_() % 3 == 0 ? 0.0 : std::pow(10.0, uniform(-9.0, -3.0))) * step * (rng_() % 2 ? 1 : -1);
      pts.push_back(centre_ + (k - count / 2) * step * d + off * n);
    }
    return pts;
  }

  // A stroke with some segments 1e-6 to 1e-2 of the half-width long.
  std::vector<V> tinySegments() {
    std::vector<V> pts = walk(centre_, 3 + rng_() % 6, 0.0);
    std::vector<V> out{pts[0]};
    for (size_t k = 1; k < pts.size(); ++k) {
      if (rng_() % 2 == 0) out.push_back(out.back() + std::pow(10.0, uniform(-6.0, -2.0)) * 0.01 * direction());
      out.push_back(pts[k]);
    }
    return out;
  }

  // Two or three lines whose ends lie 1e-6 to 3e-4 UV apart (some within the snap tolerance).
  void nearCoincidentEnds(GeneratedSet& s) {
    const int count = 2 + rng_() % 2;
    for (int k = 0; k < count; ++k) {
      const V start = centre_ + std::pow(10.0, uniform(-6.0, -3.5)) * direction();
      s.lines.push_back(make(walk(start, 2 + rng_() % 3, 2.0 * std::numbers::pi * (k + uniform(0.2, 0.8)) / count)));
    }
  }

  // Scales a set that strayed out of [0.05, 0.95]^2 about its centre (shapes are kept).
  void fitIntoChart(GeneratedSet& s) const {
    double scale = 1.0;
    for (const auto& l : s.lines)
      for (const V& p : l.points)
        for (int c = 0; c < 2; ++c) {
          const double d = p[c] - centre_[c];
          if (d > 0.0 && centre_[c] + d > 0.95) scale = std::min(scale, (0.95 - centre_[c]) / d);
          if (d < 0.0 && centre_[c] + d < 0.05) scale = std::min(scale, (centre_[c] - 0.05) / -d);
        }
    if (scale == 1.0) return;
    for (auto& l : s.lines)
      for (V& p : l.points) p = centre_ + scale * (p - centre_);
  }

  std::mt19937_64 rng_;
  std::uint64_t seed_;
  long overlap_redraws_ = 0;
  double sigma_ = 1.0;
  V centre_{0.5, 0.5};
};

}  // namespace furrow::region::test
