// The posed crease as the user gets it (issue 13, item 3 "realised geometry"): samples/hand_rig.json
// (joint driver) and hand_rig_strain.json (strain driver) on the WebXR hand closing to the fist,
// frames 0, 12, 24, 36, 48, both wrinkle modes; skipped without the hand. Every a0 along every
// line, the posed wrinkled output is cut by the plane through the posed line point perpendicular
// to the posed line (tests/common/posed_sections.h) and compared with the bare skinned output
// (a second `skin` node without the deformation) cut by the same plane:
//  - the profile: the wrinkled section's offset from the bare one along the bare normals against
//    h phi(x / (S_mesh a0)), x the arc length along the bare section from the line, S_mesh the
//    bare section's own compression across the line (arc length between the material points at
//    rest distance -a0 and +a0, over 2 a0), h the depth the skin node applied there;
//  - the skin's length: the wrinkled section's arc length between the material points at -A0 and
//    +A0 (the posed [-A, A] of the skin that was [-A0, A0] at rest, A = S A0 with S measured over
//    the reach) against the rest wrinkled section's (the merged rest mesh with the rest depths),
//    and the arc length 2 S a0 Gamma(h / (S a0)) of the ideal profile at that S and depth.
// Sections are skipped (and counted) where bare skinning folds a triangle of the section, where
// the fold guard capped a depth the section's vertices interpolate, where the line's full-taper
// region does not reach 2 a0 on both sides (free-end taper, chart clip, another line's region),
// where the cut is not monotone in x0, where the line is flat (stretched, h = 0), or where too few
// bare normals meet the wrinkled section (the Skip enum below).
#include <furrow/graph/furrow_graph.h>
#include <furrow/mesh/uv_locator.h>
#include <furrow/nodes/builtin.h>
#include <furrow/nodes/objects.h>
#include <furrow/profile/arc_length.h>
#include <furrow/region/line_stations.h>

#include "furrow_test_support.h"
#include "posed_sections.h"
#include "random_hand_poses.h"
#include "sample_rigs.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <random>

namespace furrow::nodes {
namespace {

using test_support::distanceToPolyline;
using test_support::SectionCurve;

using test_support::loadWithBareSkin;

// Why a section is not measured: the plane crosses no full-taper triangle of its line near the
// point (free-end taper, chart clip); the cut does not reach 2 a0 on both sides (another line's
// region, a seam); x0 does not increase along it; the line is flat there (stretched, h = 0); bare
// skinning folds one of its triangles; the fold guard capped a depth its vertices interpolate;
// fewer than 16 bare normals meet the wrinkled section.
enum Skip { kMeasured, kNoCut, kTruncated, kNotMonotone, kFlat, kBareFold, kCapped, kMissed, kSkipCount };
const char* const kSkipName[kSkipCount] = {"measured", "no cut",    "truncated", "not monotone",
                                           "flat",     "bare fold", "capped",    "missed"};

// What does not change with the frame: the mesh, lines, binding, the section sites and their
// rest sections.
struct Rig {
  std::vector<std::shared_ptr<const graph::Object>> keep;  // what the pointers below point into
  const merge::MergedMesh* m = nullptr;
  const region::LineSet* lines = nullptr;
  const animation::WrinkleBinding* b = nullptr;
  std::vector<const region::Region*> region;  // per line
  std::vector<std::vector<int>> triangles;    // per line: its full-taper region triangles
  mesh::Positions restWrinkled;
  Eigen::VectorXd restDepths;  // per depth entry
  struct Site {
    int line;
    mesh::UvLocation here, ahead;
    double restArc = NAN;  // rest wrinkled arc length over x0 in [-A0, A0]; NaN if not covered
    double rho = NAN;      // rest bare arc length over [-A0, A0] / 2 A0 (the UV metric's scale)
    double restDepth = 0;  // rest depth at the line point
  };
  std::vector<Site> sites;
};

Eigen::Vector3d at(const mesh::Positions& x, const mesh::Triangles& t, const mesh::UvLocation& loc) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) p += loc.barycentric(k) * x.row(t(loc.triangle, k)).transpose();
  return p;
}

double reachOf(const region::WrinkleLine& line) { return region::reachModel(line); }

Eigen::Vector3d planeNormalAt(const Rig& r, const Rig::Site& s, const mesh::Positions& plane_mesh) {
  const mesh::Triangles& t = r.m->mesh.triangles;
  return (at(plane_mesh, t, s.ahead) - at(plane_mesh, t, s.here)).normalized();
}

SectionCurve cut(const Rig& r, const Rig::Site& s, const mesh::Positions& plane_mesh, const mesh::Positions& x,
                 int subdivisions) {
  const mesh::Triangles& t = r.m->mesh.triangles;
  const Eigen::Vector3d origin = at(plane_mesh, t, s.here);
  const Eigen::Vector3d normal = planeNormalAt(r, s, plane_mesh);
  const double reach = reachOf(r.lines->lines[static_cast<size_t>(s.line)]);
  const test_support::Chain chain =
      test_support::chainedCut(x, t, r.triangles[static_cast<size_t>(s.line)], origin, normal, 1.5 * reach);
  return test_support::sampleSection(chain, x, *r.m, *r.region[static_cast<size_t>(s.line)], *r.lines, s.line, subdivisions);
}

bool covers(const SectionCurve& c, double x) { return c.x0.size() > 1 && c.x0.front() <= -x && c.x0.back() >= x; }

double depthAt(const Rig& r, const SectionCurve& c, const Eigen::VectorXd& depths, size_t i) {
  return c.interpolate(i, [&](int v) { return r.b->line[v] >= 0 ? animation::vertexDepth(*r.b, depths.data(), v) : 0.0; });
}

size_t nearestZero(const SectionCurve& c) {
  size_t i0 = 0;
  for (size_t i = 0; i < c.x0.size(); ++i)
    if (std::abs(c.x0[i]) < std::abs(c.x0[i0])) i0 = i;
  return i0;
}

Rig bindRig(graph::Graph& g) {
  Rig r;
  const auto merged = g.getObject<MergedMeshObject>("merge.merged");
  const auto lineSet = g.getObject<LineSetObject>("lines.lineSet");
  const auto binding = g.getObject<WrinkleBindingObject>("deformer.binding");
  const auto regions = g.getObject<RegionsObject>("region.regions");
  r.keep = {merged, lineSet, binding, regions};
  r.m = &merged->merged, r.lines = &lineSet->set, r.b = &binding->binding;
  const mesh::Triangles& t = r.m->mesh.triangles;
  const size_t L = r.lines->lines.size();
  for (size_t l = 0; l < L; ++l) r.region.push_back(regions->groups[static_cast<size_t>(r.lines->group_of_line[l])].region.get());
  r.triangles.resize(L);
  const auto fullTaper = [&](int v) {
    const int l = r.m->wrinkle.line[static_cast<size_t>(v)];
    if (l < 0) return false;
    const region::WrinkleLine& line = r.lines->lines[static_cast<size_t>(l)];
    return std::abs(r.b->weight(v) - profile::normalizedShape(r.m->wrinkle.distance(v) / line.a0, reachOf(line) / line.a0)) <=
           1e-12;
  };
  for (int f = 0; f < r.m->mesh.triangleCount(); ++f) {
    if (r.m->triangle_origin[static_cast<size_t>(f)].kind != merge::TriangleOrigin::Kind::Region) continue;
    const int l = r.m->wrinkle.line[static_cast<size_t>(t(f, 0))];
    bool keep = l >= 0;
    for (int k = 0; k < 3 && keep; ++k) keep = fullTaper(t(f, k)) && r.m->wrinkle.line[static_cast<size_t>(t(f, k))] == l;
    if (keep) r.triangles[static_cast<size_t>(l)].push_back(f);
  }
  // The rest depths: h0 per line at every station, shared at the meetings (what the solver gives at S = 1).
  std::vector<double> h0;
  for (const auto& line : r.lines->lines) h0.push_back(line.h0);
  std::vector<double> rest = region::stationsFromLines(lineSet->stations, h0);
  region::blendAtMeetings(lineSet->stations, rest);
  EXPECT_EQ(static_cast<int>(rest.size()), r.b->depthCount());
  r.restDepths = Eigen::Map<const Eigen::VectorXd>(rest.data(), static_cast<Eigen::Index>(rest.size()));
  const Eigen::VectorXd& restDepths = r.restDepths;
  r.restWrinkled = r.m->mesh.positions;
  for (int v : r.b->vertices)
    r.restWrinkled.row(v) += animation::vertexDepth(*r.b, restDepths.data(), v) * r.b->unit_displacement.row(v);
  // Sites every a0 along every line, from a0 / 2.
  const mesh::UvLocator locator(r.m->mesh.uvs, t);
  for (size_t l = 0; l < L; ++l) {
    const region::WrinkleLine& line = r.lines->lines[l];
    const double step = region::halfWidthUv(line), A0 = reachOf(line);
    double carried = 0.5 * step;
    for (size_t i = 0; i + 1 < line.points.size(); ++i) {
      const Eigen::Vector2d a = line.points[i], d = line.points[i + 1] - a;
      const double len = d.norm();
      for (; carried < len; carried += step) {
        const Eigen::Vector2d p = a + carried / len * d;
        const auto here = locator.locate(p), ahead = locator.locate(p + 1e-3 * step * d / len);
        if (!here || !ahead) continue;
        Rig::Site s{static_cast<int>(l), *here, *ahead};
        const SectionCurve restWrinkled = cut(r, s, r.m->mesh.positions, r.restWrinkled, 8);
        const SectionCurve restBare = cut(r, s, r.m->mesh.positions, r.m->mesh.positions, 4);
        if (covers(restWrinkled, A0) && restWrinkled.monotone()) s.restArc = restWrinkled.arcAt(A0) - restWrinkled.arcAt(-A0);
        if (covers(restBare, A0) && restBare.monotone()) s.rho = (restBare.arcAt(A0) - restBare.arcAt(-A0)) / (2 * A0);
        if (!restWrinkled.x0.empty()) s.restDepth = depthAt(r, restWrinkled, restDepths, nearestZero(restWrinkled));
        r.sites.push_back(s);
      }
      carried -= len;
    }
  }
  return r;
}

// One frame's output: the wrinkled and bare posed meshes, the depths applied and requested.
struct Frame {
  const mesh::Positions* wrinkled;
  const mesh::Positions* bare;
  const mesh::Normals* bareNormals;
  Eigen::VectorXd applied, requested;
};

struct SectionResult {
  Skip skip = kMeasured;
  double deviation = 0;               // max over samples |offset - h phi(x / (S a0))| / h
  double uncompressedDeviation = 0;   // the same against h phi(x / a0) (the compression ignored)
  double shrink = NAN;                // S_mesh
  double arcError = NAN;              // posed / rest arc length - 1 over [-A0, A0] of material
  double modelArcError = NAN;         // the same for h phi(x / (S a0)) at the mesh's S over the reach
  double materialDeviation = 0;       // max |(W - B) . n - h phi(x0 / a0)| / h at the same material point
  double sideShrink[2] = {NAN, NAN};  // S over [-a0, 0] and [0, a0]
  double sidedDeviation = 0;          // the profile deviation with a = S_side a0 on each side
  int samples = 0;                    // bare samples whose normal meets the wrinkled section
  // Per sample, when measure() is asked to keep them: signed x / a0, offset / h, model / h.
  std::vector<std::array<double, 3>> profile;
};

// Triangles of the curves within |x0| <= window: a bare fold, or a capped depth entry.
Skip foldOrCap(const Rig& r, const Frame& fr, const SectionCurve& bare, const SectionCurve& wrinkled, double window) {
  const mesh::Triangles& t = r.m->mesh.triangles;
  for (const SectionCurve* c : {&bare, &wrinkled})
    for (size_t i = 0; i < c->x0.size(); ++i) {
      if (std::abs(c->x0[i]) > window || c->triangle[i] < 0) continue;
      const int f = c->triangle[i];
      const Eigen::Vector3d p = fr.bare->row(t(f, 0)), q = fr.bare->row(t(f, 1)), s = fr.bare->row(t(f, 2));
      const Eigen::Vector3d n =
          (fr.bareNormals->row(t(f, 0)) + fr.bareNormals->row(t(f, 1)) + fr.bareNormals->row(t(f, 2))).transpose();
      if ((q - p).cross(s - p).dot(n) < 0) return kBareFold;
    }
  for (size_t i = 0; i < wrinkled.x0.size(); ++i) {
    if (std::abs(wrinkled.x0[i]) > window) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = t(wrinkled.triangle[i], k);
      if (r.b->line[v] < 0) continue;
      for (const int e : {r.b->depth_first[v], r.b->depth_second[v]})
        if (fr.applied(e) < fr.requested(e)) return kCapped;
    }
  }
  return kMeasured;
}

// The realised profile: from each bare sample within the window, along the bare normal to the
// wrinkled section, against h phi(x / (S a0)) (and the variants of SectionResult).
void compareProfile(const Rig& r, const Rig::Site& s, const Frame& fr, const SectionCurve& bare, const SectionCurve& wrinkled,
                    double window, double h, bool keep, SectionResult& out) {
  const region::WrinkleLine& line = r.lines->lines[static_cast<size_t>(s.line)];
  const double a0 = line.a0, k = reachOf(line) / a0, s0 = bare.arcAt(0.0), S = out.shrink;
  const Eigen::Vector3d planeNormal = planeNormalAt(r, s, *fr.bare);
  const auto deviation = [&](double offset, double hi, double x, double a) {
    return std::abs(offset - hi * profile::normalizedShape(x / a, k)) / h;
  };
  for (size_t j = 0; j < bare.p.size(); ++j) {
    if (std::abs(bare.x0[j]) > window) continue;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (const auto& [v, w] : bare.weights[j]) n += w * fr.bareNormals->row(v).transpose();
    n = (n - n.dot(planeNormal) * planeNormal).normalized();
    const test_support::RayHit hit = test_support::rayHit(wrinkled, bare.p[j], n, planeNormal);
    if (hit.segment < 0) continue;
    const size_t i = static_cast<size_t>(hit.segment);
    const double hi = (1 - hit.u) * depthAt(r, wrinkled, fr.applied, i) + hit.u * depthAt(r, wrinkled, fr.applied, i + 1);
    const double x = std::abs(bare.arc[j] - s0), side = bare.arc[j] < s0 ? out.sideShrink[0] : out.sideShrink[1];
    out.deviation = std::max(out.deviation, deviation(hit.t, hi, x, S * a0));
    out.uncompressedDeviation = std::max(out.uncompressedDeviation, deviation(hit.t, hi, x, a0));
    out.sidedDeviation = std::max(out.sidedDeviation, deviation(hit.t, hi, x, side * a0));
    if (keep) out.profile.push_back({(bare.arc[j] - s0) / a0, hit.t / h, hi / h * profile::normalizedShape(x / (S * a0), k)});
    ++out.samples;
  }
  // What the deformer meant, per material point: (W - B) . n against h phi(x0 / a0).
  for (size_t i = 0; i < wrinkled.p.size(); ++i) {
    if (std::abs(wrinkled.x0[i]) > window) continue;
    Eigen::Vector3d B = Eigen::Vector3d::Zero(), nb = Eigen::Vector3d::Zero();
    for (const auto& [v, w] : wrinkled.weights[i])
      B += w * fr.bare->row(v).transpose(), nb += w * fr.bareNormals->row(v).transpose();
    out.materialDeviation = std::max(
        out.materialDeviation,
        deviation((wrinkled.p[i] - B).dot(nb.normalized()), depthAt(r, wrinkled, fr.applied, i), std::abs(wrinkled.x0[i]), a0));
  }
}

SectionResult measure(const Rig& r, const Rig::Site& s, const Frame& fr, bool keepProfile = false) {
  SectionResult out;
  const region::WrinkleLine& line = r.lines->lines[static_cast<size_t>(s.line)];
  const double a0 = line.a0, A0 = reachOf(line), k = A0 / a0;
  const SectionCurve bare = cut(r, s, *fr.bare, *fr.bare, 8);
  const SectionCurve wrinkled = cut(r, s, *fr.bare, *fr.wrinkled, 8);
  if (bare.x0.size() < 2 || wrinkled.x0.size() < 2) return out.skip = kNoCut, out;
  if (!covers(bare, 2 * a0) || !covers(wrinkled, 2 * a0)) return out.skip = kTruncated, out;
  if (!bare.monotone() || !wrinkled.monotone()) return out.skip = kNotMonotone, out;
  const double window = std::min({A0, -bare.x0.front(), bare.x0.back(), -wrinkled.x0.front(), wrinkled.x0.back()});
  if ((out.skip = foldOrCap(r, fr, bare, wrinkled, window)) != kMeasured) return out;
  const double h = depthAt(r, wrinkled, fr.applied, nearestZero(wrinkled));
  if (!(h > 1e-3 * line.h0)) return out.skip = kFlat, out;
  const double s0 = bare.arcAt(0.0);
  out.shrink = (bare.arcAt(a0) - bare.arcAt(-a0)) / (2 * a0);
  out.sideShrink[0] = (s0 - bare.arcAt(-a0)) / a0, out.sideShrink[1] = (bare.arcAt(a0) - s0) / a0;
  compareProfile(r, s, fr, bare, wrinkled, window, h, keepProfile, out);
  if (out.samples < 16) return out.skip = kMissed, out;
  if (covers(wrinkled, A0) && std::isfinite(s.restArc)) out.arcError = (wrinkled.arcAt(A0) - wrinkled.arcAt(-A0)) / s.restArc - 1;
  if (covers(bare, A0) && std::isfinite(s.rho)) {
    const double SA = (bare.arcAt(A0) - bare.arcAt(-A0)) / (2 * A0);
    out.modelArcError = SA * profile::normalizedArcLength(h / (SA * a0), k) /
                            (s.rho * profile::normalizedArcLength(s.restDepth / (s.rho * a0), k)) -
                        1;
  }
  return out;
}

struct Stats {
  std::vector<double> deviation, uncompressed, sided, material, shrink, arcError, modelArcError, realisedArc;
  int count[kSkipCount] = {};
  void add(const SectionResult& s) {
    ++count[s.skip];
    if (s.skip != kMeasured) return;
    deviation.push_back(s.deviation), uncompressed.push_back(s.uncompressedDeviation), sided.push_back(s.sidedDeviation);
    material.push_back(s.materialDeviation), shrink.push_back(s.shrink);
    if (std::isfinite(s.arcError)) arcError.push_back(std::abs(s.arcError));
    if (std::isfinite(s.modelArcError)) modelArcError.push_back(std::abs(s.modelArcError));
    if (std::isfinite(s.arcError) && std::isfinite(s.modelArcError))
      realisedArc.push_back(std::abs((1 + s.arcError) / (1 + s.modelArcError) - 1));
  }
};

// The q-quantile (nearest rank) of v; NaN when empty.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

std::string percentiles(const std::vector<double>& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.1f / %.1f / %.1f", 100 * quantile(v, 0.5), 100 * quantile(v, 0.95), 100 * quantile(v, 1));
  return buf;
}

std::string summary(const Stats& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, " | S_mesh median %.3f [%.3f, %.3f] | arc over %zu sections: ", quantile(s.shrink, 0.5),
                quantile(s.shrink, 0), quantile(s.shrink, 1), s.arcError.size());
  std::string out = "% of h, median / p95 / max: profile " + percentiles(s.deviation) +
                    " (a = a0: " + percentiles(s.uncompressed) + "; a per side: " + percentiles(s.sided) +
                    "; per material point: " + percentiles(s.material) + ")" + buf + "vs rest " + percentiles(s.arcError) +
                    " %, ideal profile vs rest " + percentiles(s.modelArcError) + " %, measured vs ideal " +
                    percentiles(s.realisedArc) + " % | sections: ";
  for (int k = 0; k < kSkipCount; ++k)
    out += std::string(kSkipName[k]) + " " + std::to_string(s.count[k]) + (k + 1 < kSkipCount ? ", " : "");
  return out;
}

Stats measureAll(const Rig& r, const Frame& fr) {
  Stats stats;
  for (const Rig::Site& s : r.sites) stats.add(measure(r, s, fr));
  return stats;
}

// The picture in README ("Wrinkle modes"): the section of the fist at frame 36 where the bare
// skin's compression differs most between the two sides of its line, each mode's offset against
// h phi(x / (S a0)), written as SVG to `path` (FURROW_SECTION_SVG; not written otherwise).
void writeSectionPicture(graph::Graph& g, const Rig& r, const std::string& path);

Stats measureFrame(graph::Graph& g, const Rig& r, const std::string& plug) {
  const auto wrinkled = g.getObject<PosedMeshObject>(plug), bare = g.getObject<PosedMeshObject>("bare.mesh");
  Frame fr{&wrinkled->positions, &bare->positions, &bare->normals, wrinkled->appliedDepths,
           g.getObject<WrinkleDeformationObject>("deformer.deformation")->depths};
  if (fr.applied.size() == 0) fr.applied = fr.requested;  // no deformation on `plug`: what it should have shown
  return measureAll(r, fr);
}

// measure() of one site in `mode` at the graph's current frame, its profile kept.
SectionResult measureSite(graph::Graph& g, const Rig& r, const Rig::Site& site, const std::string& mode) {
  g.setValue("deformer.mode", mode);
  const auto wrinkled = g.getObject<PosedMeshObject>("skin.mesh"), bare = g.getObject<PosedMeshObject>("bare.mesh");
  const Frame fr{&wrinkled->positions, &bare->positions, &bare->normals, wrinkled->appliedDepths,
                 g.getObject<WrinkleDeformationObject>("deformer.deformation")->depths};
  return measure(r, site, fr, true);
}

void writeSectionPicture(graph::Graph& g, const Rig& r, const std::string& path) {
  g.setContext(graph::EvaluationContext::atFrame(36));
  size_t best = 0;
  double asymmetry = -1;
  for (size_t i = 0; i < r.sites.size(); ++i) {
    const SectionResult q = measureSite(g, r, r.sites[i], "skinnedNormal");
    if (q.skip == kMeasured && std::abs(q.sideShrink[0] - q.sideShrink[1]) > asymmetry)
      asymmetry = std::abs(q.sideShrink[0] - q.sideShrink[1]), best = i;
  }
  const char* const modes[] = {"restSpace", "skinnedNormal", "posedDistance"};
  const char* const colours[] = {"#9a9a9a", "#e07b00", "#1f5fbf"};
  std::vector<SectionResult> results;
  for (const char* mode : modes) results.push_back(measureSite(g, r, r.sites[best], mode));
  const auto px = [](double x) { return 60 + (x + 3.0) / 6.0 * 560; };
  const auto py = [](double y) { return 30 + (0.35 - y) / 1.5 * 300; };
  std::ofstream svg(path);
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='760' height='400' font-family='sans-serif' font-size='13'>\n"
      << "<rect width='760' height='400' fill='white'/>\n";
  for (const double y : {-1.0, -0.5, 0.0})
    svg << "<line x1='60' x2='620' y1='" << py(y) << "' y2='" << py(y) << "' stroke='#ddd'/><text x='52' y='" << py(y) + 4
        << "' text-anchor='end'>" << y << " h</text>\n";
  for (const double x : {-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0})
    svg << "<line y1='30' y2='330' x1='" << px(x) << "' x2='" << px(x) << "' stroke='#eee'/><text y='348' x='" << px(x)
        << "' text-anchor='middle'>" << x << "</text>\n";
  svg << "<text x='340' y='368' text-anchor='middle'>posed distance from the line / a0 (arc length along the bare "
         "section)</text>\n";
  const auto polyline = [&](const SectionResult& q, int column, const char* colour, const char* dash) {
    svg << "<polyline fill='none' stroke='" << colour << "' stroke-width='2' " << dash << " points='";
    for (const auto& p : q.profile)
      if (std::abs(p[0]) <= 3) svg << px(p[0]) << "," << py(p[column]) << " ";
    svg << "'/>\n";
  };
  for (size_t m = 0; m < results.size(); ++m) polyline(results[m], 1, colours[m], m == 0 ? "stroke-dasharray='2,3'" : "");
  polyline(results.back(), 2, "black", "stroke-dasharray='5,4'");
  const SectionResult& q = results.back();
  char title[256], subtitle[256];
  std::snprintf(title, sizeof title, "%s at frame 36 of the fist: one plane section of the output mesh, each wrinkle mode",
                r.lines->lines[static_cast<size_t>(r.sites[best].line)].name.c_str());
  std::snprintf(subtitle, sizeof subtitle,
                "the bare skin compressed by S = %.3f across the line: %.3f on one side, %.3f on the other", q.shrink,
                q.sideShrink[0], q.sideShrink[1]);
  svg << "<text x='380' y='14' text-anchor='middle'>" << title << "</text>\n";
  svg << "<text x='380' y='28' text-anchor='middle' fill='#555'>" << subtitle << "</text>\n";
  const std::string legend[] = {"restSpace", "skinnedNormal", "posedDistance", "h phi(x / (S a0)), the model"};
  for (int m = 0; m < 4; ++m) {
    const std::string worst =
        m < 3 ? " (" + std::to_string(std::lround(100 * results[static_cast<size_t>(m)].deviation)) + " % of h at worst)" : "";
    svg << "<line x1='430' x2='460' y1='" << 250 + 18 * m << "' y2='" << 250 + 18 * m << "' stroke='"
        << (m < 3 ? colours[m] : "black") << "' stroke-width='2'"
        << (m == 3   ? " stroke-dasharray='5,4'"
            : m == 0 ? " stroke-dasharray='2,3'"
                     : "")
        << "/><text x='466' y='" << 254 + 18 * m << "'>" << legend[m] << worst << "</text>\n";
  }
  svg << "</svg>\n";
  std::printf("wrote %s (%s; %s)\n", path.c_str(), title, subtitle);
}

// The rig's graph at `frame`, measured in each wrinkle mode; `check` sees each mode's stats.
template <class Check>
void eachMode(graph::Graph& g, const Rig& r, const char* rig, int frame, Check&& check) {
  g.setContext(graph::EvaluationContext::atFrame(frame));
  for (const std::string mode : {"restSpace", "skinnedNormal", "posedDistance"}) {
    g.setValue("deformer.mode", mode);
    const Stats s = measureFrame(g, r, "skin.mesh");
    std::printf("%s %s frame %d: %s\n", rig, mode.c_str(), frame, summary(s).c_str());
    check(mode, s);
  }
}

class PosedCrease : public ::testing::TestWithParam<std::string> {};

// The 5 % / 2 % targets of issue 13 item 3, and where the sample does not meet them, the numbers.
TEST_P(PosedCrease, SectionsOfTheFistFollowTheCompressedProfile) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = loadWithBareSkin(GetParam());
  const Rig r = bindRig(*g);
  const char* rig = GetParam().c_str();
  std::printf("%s: %zu section sites on %zu lines\n", rig, r.sites.size(), r.lines->lines.size());
  // The measure itself, on the rest mesh with the rest depths. x0 is the model's distance (on the
  // skin: merge.distance = skin), so the 3-D arc across a line per unit of it is 1 (S_mesh at rest
  // 0.986 - 1.015 over the sections; 0.88 - 1.20 with x0 = UV * sigma), and against one S per
  // section the rest crease deviates by up to 2.7 % of h (median 0.8 %; 4.0 % with UV * sigma);
  // per material point by 0.8 %, the mesh's linear interpolation of phi (rest_crease_test.cpp).
  const Stats rest = measureAll(r, {&r.restWrinkled, &r.m->mesh.positions, &r.m->mesh.normals, r.restDepths, r.restDepths});
  std::printf("%s at rest: %s\n", rig, summary(rest).c_str());
  EXPECT_GE(rest.count[kMeasured], 300);
  EXPECT_LE(quantile(rest.deviation, 1), 0.04);
  EXPECT_LE(quantile(rest.material, 1), 0.01);
  double skinnedNormalP95 = 0;  // this frame's, for posedDistance's comparison (modes run in order)
  for (int frame = 0; frame <= 48; frame += 12)
    eachMode(*g, r, rig, frame, [&](const std::string& mode, const Stats& s) {
      const std::string at = mode + " frame " + std::to_string(frame);
      // Enough sections survive the skips (bare folds and fold-guard caps take ~240 of 584 at
      // frame 48) for the numbers to mean something.
      EXPECT_GE(s.count[kMeasured], 80) << at;
      // The 5 % target holds for the median section at every frame. It does not for the worst:
      // p95 up to 13.6 %, max up to 39.5 % (frames 24 - 48), where linear blend skinning
      // compresses the skin unevenly across the reach (palm-distal at frame 36: S 1.48 on one
      // side, 1.00 on the other; a per side only brings it from 38 % to 30 %); in restSpace also
      // by LBS shortening the offset (per material point up to 11.2 % at the finger creases,
      // docs/method.md#wrinkle-modes), which skinnedNormal does not (0.7 % median).
      EXPECT_LE(quantile(s.deviation, 0.5), 0.05) << at;
      EXPECT_LE(quantile(s.deviation, 0.95), 0.15) << at;
      if (mode == "skinnedNormal") EXPECT_LE(quantile(s.material, 0.95), 0.02) << at;
      // posedDistance evaluates the profile at the posed distance with the posed skin's own S
      // (posed_distance.h): the 5 % holds for 95 % of the sections at every frame (p95 2.2 - 4.2
      // %, median 0.8 - 1.8 %, against skinnedNormal's p95 up to 7.7 %). Its worst, 24 - 31 % at
      // frames 36 - 48, are palm-distal sections stretched 1.5x on one side and 1.0x on the other.
      if (mode == "posedDistance") {
        EXPECT_LE(quantile(s.deviation, 0.5), 0.02) << at;
        EXPECT_LE(quantile(s.deviation, 0.95), 0.05) << at;
        // Not vacuous: where LBS compresses unevenly, well under skinnedNormal's p95 (7.3 - 7.7 %).
        if (frame == 24 || frame == 36) {
          EXPECT_GT(skinnedNormalP95, 0.06) << at;
          EXPECT_LE(quantile(s.deviation, 0.95), 0.6 * skinnedNormalP95) << at;
        }
      }
      if (mode == "skinnedNormal") skinnedNormalP95 = quantile(s.deviation, 0.95);
      // Not vacuous: the same sections against the uncompressed profile h phi(x / a0) are off by
      // 13.7 - 15.4 % (median) at frame 24, 4 - 10x the compressed one.
      if (frame == 24) EXPECT_GE(quantile(s.uncompressed, 0.5), 3 * quantile(s.deviation, 0.5)) << at;
      // The skin's length: the 2 % target holds at rest only. Posed, the mesh realises the arc
      // length of the ideal profile h phi(x / (S_mesh a0)) for the depth applied (p95 <= 2.7 %),
      // but that depth is shallower than S_mesh needs: the sample's gain 0.25 and 3 h0 depth
      // limit by design, so the skin across the crease is 4.6 - 18 % (median, p95 up to 47 %)
      // shorter than at rest. Without them the length holds (next test).
      EXPECT_LE(quantile(s.realisedArc, 0.95), 0.03) << at;
      if (frame == 0) EXPECT_LE(quantile(s.arcError, 1), 0.02) << at;
    });
  if (const char* svg = std::getenv("FURROW_SECTION_SVG"); svg && GetParam() == "hand_rig.json") writeSectionPicture(*g, r, svg);
  // Not vacuous: the bare mesh in place of the wrinkled one fails both measures.
  g->setContext(graph::EvaluationContext::atFrame(48));
  g->setValue("deformer.mode", std::string("posedDistance"));
  const Stats none = measureFrame(*g, r, "bare.mesh");
  std::printf("%s frame 48 without the deformation: %s\n", rig, summary(none).c_str());
  EXPECT_GE(quantile(none.deviation, 0.5), 0.5);
  EXPECT_GE(quantile(none.realisedArc, 0.95), 0.1);
}

// Poses the fist is not (tests/common/random_hand_poses.h), the sections of each wrinkle mode.
// posedDistance's median stays within 1.0 - 1.6 % of h and its p95 is never above skinnedNormal's:
// strain driver 2.5 - 4.6 % (skinnedNormal 3.0 - 7.1 %, restSpace 7.1 - 12.0 %), joint driver 2.7 -
// 8.2 % (3.0 - 8.3 %). The joint driver's p95 above 5 % (poses 1 and 3) is the same sections in
// every mode: palm-proximal near where its branch and the thenar line meet it, where the lines'
// depths differ and their profiles add up (the crease floor 0.83 - 0.92 h, another line's bulge
// 0.09 h at 5.5 a0: not one line's profile).
TEST_P(PosedCrease, RandomHandPosesFollowTheCompressedProfile) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = loadWithBareSkin(GetParam());
  const Rig r = bindRig(*g);
  const test_support::TempDir dir;
  const auto poses =
      test_support::writeRandomHandPoses(g->getObject<SkeletonObject>("hand.skeleton")->skeleton, 20261225, 6, dir.path());
  for (const auto& pose : poses) {
    g->setValue("pose.file", pose.string());
    double skinnedNormalP95 = NAN;
    for (const std::string mode : {"restSpace", "skinnedNormal", "posedDistance"}) {
      g->setValue("deformer.mode", mode);
      const Stats s = measureFrame(*g, r, "skin.mesh");
      const std::string at = pose.filename().string() + " " + mode;
      std::printf("%s %s: %s\n", GetParam().c_str(), at.c_str(), summary(s).c_str());
      EXPECT_GE(s.count[kMeasured], 80) << at;
      if (mode == "skinnedNormal") skinnedNormalP95 = quantile(s.deviation, 0.95);
      if (mode != "posedDistance") continue;
      EXPECT_LE(quantile(s.deviation, 0.5), 0.02) << at;
      EXPECT_LE(quantile(s.deviation, 0.95), skinnedNormalP95 + 0.002) << at;
      if (GetParam() == "hand_rig_strain.json") EXPECT_LE(quantile(s.deviation, 0.95), 0.05) << at;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SampleRigs, PosedCrease,
                         ::testing::Values("hand_rig.json", "hand_rig_strain.json", "hand_rig.json remesh.anisotropic=false"),
                         [](const auto& info) { return test_support::sampleRigTestName(info.param); });

// Issue 12 item 1: the crease is a0 wide on the skin, however the UV map stretches. At rest,
// every a0 along every line, the crease's edge (phi(1) = 0: where the rest wrinkled surface's
// offset from the bare one, along the bare normal at the same material point, changes sign on the
// plane section) lies a0 from the line: the 3-D distance from that point to the line drawn on the
// bare rest mesh (its UV points every a0 / 16 lifted through the mesh). Relative errors per side.
std::vector<Eigen::Vector3d> liftedLine(const Rig& r, const mesh::UvLocator& locator, int l) {
  const region::WrinkleLine& line = r.lines->lines[static_cast<size_t>(l)];
  const mesh::Triangles& t = r.m->mesh.triangles;
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i + 1 < line.points.size(); ++i) {
    const Eigen::Vector2d a = line.points[i], d = line.points[i + 1] - a;
    const int steps = std::max(1, static_cast<int>(std::ceil(16 * d.norm() / region::halfWidthUv(line))));
    for (int k = 0; k <= steps; ++k)
      if (const auto loc = locator.locate(a + static_cast<double>(k) / steps * d))
        points.push_back(at(r.m->mesh.positions, t, *loc));
  }
  return points;
}

std::vector<double> restWidthErrors(const Rig& r) {
  const mesh::UvLocator locator(r.m->mesh.uvs, r.m->mesh.triangles);
  std::map<int, std::vector<Eigen::Vector3d>> lifted;
  std::vector<double> errors;
  for (const Rig::Site& s : r.sites) {
    const double a0 = r.lines->lines[static_cast<size_t>(s.line)].a0;
    const SectionCurve bare = cut(r, s, r.m->mesh.positions, r.m->mesh.positions, 8);
    if (!covers(bare, 2 * a0) || !bare.monotone()) continue;
    std::vector<double> offset(bare.p.size());
    for (size_t i = 0; i < bare.p.size(); ++i) {
      Eigen::Vector3d w = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
      for (const auto& [v, k] : bare.weights[i])
        w += k * r.restWrinkled.row(v).transpose(), n += k * r.m->mesh.normals.row(v).transpose();
      offset[i] = (w - bare.p[i]).dot(n.normalized());
    }
    const size_t on_line = nearestZero(bare);
    if (!(offset[on_line] < 0)) continue;  // flat there (h = 0)
    if (!lifted.count(s.line)) lifted[s.line] = liftedLine(r, locator, s.line);
    for (const int step : {-1, 1})
      for (size_t i = on_line; i + step < bare.p.size() && std::abs(bare.x0[i]) < 2 * a0; i += step) {
        const size_t j = i + step;
        if (offset[j] < 0) continue;
        const double u = offset[i] / (offset[i] - offset[j]);
        const Eigen::Vector3d edge = (1 - u) * bare.p[i] + u * bare.p[j];
        errors.push_back(distanceToPolyline(lifted[s.line], edge) / a0 - 1);
        break;
      }
  }
  return errors;
}

std::vector<double> magnitudes(std::vector<double> v) {
  for (double& x : v) x = std::abs(x);
  return v;
}

// |width / a0 - 1| of a rig at rest, with x0 on the skin (the default) and as UV * sigma.
struct WidthErrors {
  std::vector<double> skin, uv;
};

WidthErrors restWidthErrorsBothWays(graph::Graph& g, const char* rig) {
  WidthErrors e{restWidthErrors(bindRig(g)), {}};
  g.setValue("merge.distance", std::string("uv"));  // x0 = UV distance * sigma, as before issue 12
  e.uv = restWidthErrors(bindRig(g));
  const auto report = [rig](const char* what, const std::vector<double>& errors) {
    std::vector<double> wider, narrower;
    for (double x : errors) (x >= 0 ? wider : narrower).push_back(std::abs(x));
    std::printf(
        "%s: rest crease width, x0 %s: %zu edges, |width / a0 - 1| median / p95 / max %s %% (widest +%.1f %%, narrowest -%.1f "
        "%%)\n",
        rig, what, errors.size(), percentiles(magnitudes(errors)).c_str(), 100 * quantile(wider, 1), 100 * quantile(narrower, 1));
  };
  report("on the skin", e.skin);
  report("UV * sigma", e.uv);
  return e;
}

TEST(RestCreaseWidth, TheCreaseIsA0WideOnTheSkinEverywhereAlongEveryLine) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = loadWithBareSkin("hand_rig.json");
  const WidthErrors e = restWidthErrorsBothWays(*g, "hand_rig.json");
  // Measured: median 0.0 %, p95 0.1 %, max 1.6 % (x0 = UV * sigma: 2.8 / 14.4 / 25.4 %; with one
  // Jacobian averaged over each placement ray instead of acrossLineLength per step: 0.0 / 0.8 / 1.6 %).
  EXPECT_GE(e.skin.size(), 600u);
  EXPECT_LE(quantile(magnitudes(e.skin), 1), 0.02);
  // Not vacuous: with the UV model the widths follow the UV map's stretch.
  EXPECT_GE(quantile(magnitudes(e.uv), 1), 0.05);
}

// The same on the sample body: a coarse mesh (triangles ~3 cm) whose UV layout is 1.5-2.2x
// anisotropic under the limb lines, in UV tiles the reader made.
TEST(RestCreaseWidth, OnTheSampleBodyToo) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  if (test_support::sampleHand("body.glb").empty())
    GTEST_SKIP() << "samples/assets/body.glb missing: run samples/fetch_sample.sh";
  auto g = loadWithBareSkin("body_rig.json");
  const WidthErrors e = restWidthErrorsBothWays(*g, "body_rig.json");
  // Measured: median 0.0 %, p95 0.4 %, max 3.4 % over 108 edges (x0 = UV * sigma: 16.5 / 116 /
  // 133 %: the body's UV map stretches the limbs far more than the hand's; one Jacobian averaged
  // over each placement ray: 0.1 / 2.3 / 3.8 %).
  EXPECT_GE(e.skin.size(), 80u);
  EXPECT_LE(quantile(magnitudes(e.skin), 0.5), 0.01);
  EXPECT_LE(quantile(magnitudes(e.skin), 1), 0.05);
  EXPECT_GE(quantile(magnitudes(e.uv), 1), 0.5);  // not vacuous
}

// Beyond the sample's own lines: seeded variations of the hand rig's 22 lines (each moved across
// itself by up to 2 a0, turned by up to 12 degrees about its middle, its interior points jittered
// by a0 / 4, its a0 scaled by 0.6-1.6), none tuned for; the same width measure at rest. A set the
// lines stage refuses (a moved end left its UV chart) is counted and skipped.
graph::Json variedLines(graph::Graph& g, std::mt19937& rng) {
  const auto set = g.getObject<LineSetObject>("lines.lineSet");
  graph::Json lines = g.get<graph::Json>("lines.lines");
  std::uniform_real_distribution<double> unit(-1.0, 1.0), scale(0.6, 1.6);
  for (graph::Json& line : lines) {
    double sigma = 0;
    for (const auto& l : set->set.lines)
      if (l.name == line["name"].get<std::string>()) sigma = l.sigma;
    const double a0 = line["a0"].get<double>(), a0_uv = a0 / sigma;
    std::vector<Eigen::Vector2d> p;
    for (const auto& q : line["points"]) p.emplace_back(q[0].get<double>(), q[1].get<double>());
    const Eigen::Vector2d middle = 0.5 * (p.front() + p.back()), along = (p.back() - p.front()).normalized();
    const Eigen::Vector2d across(-along.y(), along.x());
    const Eigen::Rotation2Dd turn(unit(rng) * 12.0 * std::numbers::pi / 180.0);
    const Eigen::Vector2d shift = unit(rng) * 2.0 * a0_uv * across;
    for (size_t i = 0; i < p.size(); ++i) {
      Eigen::Vector2d q = middle + turn * (p[i] - middle) + shift;
      if (i > 0 && i + 1 < p.size()) q += 0.25 * a0_uv * Eigen::Vector2d(unit(rng), unit(rng));
      line["points"][i] = {q.x(), q.y()};
    }
    line["a0"] = a0 * scale(rng);
  }
  return lines;
}

TEST(RestCreaseWidth, OnSeededVariationsOfTheHandsLines) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  std::mt19937 rng(20261224);
  std::vector<double> errors;
  int built = 0, refused = 0;
  for (int variation = 0; variation < 4; ++variation) {
    auto g = loadWithBareSkin("hand_rig.json");
    g->setValue("lines.lines", variedLines(*g, rng));
    try {
      g->getObject<LineSetObject>("lines.lineSet");
    } catch (const graph::ComputeError& e) {
      std::printf("variation %d refused: %s\n", variation, e.what());
      ++refused;
      continue;
    }
    const std::vector<double> e = restWidthErrors(bindRig(*g));
    std::printf("variation %d: %zu edges, |width / a0 - 1| median / p95 / max %s %%\n", variation, e.size(),
                percentiles(magnitudes(e)).c_str());
    errors.insert(errors.end(), e.begin(), e.end());
    ++built;
  }
  std::printf("%d variations built, %d refused; all edges: %s %%\n", built, refused, percentiles(magnitudes(errors)).c_str());
  // Measured (seed 20261224): 4 of 4 built, 2,980 edges, median 0.0 %, p95 0.1 %, worst 1.6 %
  // (placement distance across the foot's segment only, without the correction by the distance
  // from the line near the jittered lines' corners: 0.0 / 0.2 / 2.9 %, crease edges 2.9 % too narrow
  // beside corners; one Jacobian averaged over each placement ray: 0.0 / 0.7 / 3.0 %). What is
  // left, up to 1.6 % too wide, is on the concave side of corners, where the level's outline has
  // a corner of its own between two mesh vertices.
  EXPECT_GE(built, 3);
  EXPECT_GE(errors.size(), 600u * static_cast<size_t>(built));
  EXPECT_LE(quantile(magnitudes(errors), 0.5), 0.005);
  EXPECT_LE(quantile(magnitudes(errors), 0.95), 0.005);
  EXPECT_LE(quantile(magnitudes(errors), 1), 0.02);
}

// The strain-driven rig with gain 1 and no depth limit on every line: the solver then keeps the
// skin's length for the S the strain driver measures, and on the output mesh the skin across the
// crease keeps its rest length: median within 1.0 % at every frame, in both modes.
TEST(PosedCreaseIncompressible, WithoutGainAndDepthLimitTheSkinKeepsItsRestLength) {
  FURROW_REQUIRE_SAMPLE_HAND(hand);
  auto g = loadWithBareSkin("hand_rig_strain.json");
  graph::Json lines = g->get<graph::Json>("lines.lines");
  for (graph::Json& line : lines) line["gain"] = 1.0, line.erase("depthLimit");
  g->setValue("lines.lines", lines);
  const Rig r = bindRig(*g);
  for (int frame = 12; frame <= 48; frame += 12)
    eachMode(*g, r, "strain rig, gain 1, no depth limit", frame, [&](const std::string& mode, const Stats& s) {
      const std::string at = mode + " frame " + std::to_string(frame);
      EXPECT_GE(s.arcError.size(), 25u) << at;
      EXPECT_LE(quantile(s.arcError, 0.5), 0.02) << at;
      // Not within 2 % for every section: p95 up to 6.1 %, max 7.0 % (frame 24), as the strain
      // driver's S is the base mesh's, smoothed over one reach along the line, not this point's.
      EXPECT_LE(quantile(s.arcError, 0.95), 0.08) << at;
    });
}

}  // namespace
}  // namespace furrow::nodes
