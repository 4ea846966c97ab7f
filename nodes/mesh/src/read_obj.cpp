// OBJ reader (tinyobjloader, double-precision build so written OBJ files read back exactly).
#include "furrow/mesh/read_mesh.h"
#include "furrow/mesh/vertex_normals.h"

#include <tiny_obj_loader.h>

#include <array>
#include <cmath>
#include <map>
#include <tuple>

namespace furrow::mesh {

namespace {

using CornerKey = std::tuple<int, int, int>;  // (v, vt, vn) indices of one face corner

// The unique face corners and the triangles over them, numbered in order of first use.
struct ObjCorners {
  std::map<CornerKey, int> vertex_of;  // (v, vt, vn) -> output vertex
  std::vector<CornerKey> corners;      // per output vertex
  std::vector<std::array<int, 3>> triangles;
  bool all_normals = true;
  size_t ignored_lines = 0;
};

// Parses the file (triangulated, materials looked up beside it); throws MeshFileError when it is
// not OBJ.
void parseObj(const std::filesystem::path& path, tinyobj::ObjReader& reader) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = path.parent_path().string();
  if (!reader.ParseFromFile(path.string(), config))
    throw MeshFileError(path.string(), "not a readable OBJ file: " + (reader.Error().empty() ? "parse error" : reader.Error()));
}

// The output vertex of one corner of face `who`, added on first use; throws MeshFileError on an
// out-of-range index or a corner without UV.
int cornerVertex(const std::string& file, const std::string& who, const tinyobj::attrib_t& attrib, const tinyobj::index_t& idx,
                 ObjCorners& c) {
  const long nv = static_cast<long>(attrib.vertices.size() / 3), nt = static_cast<long>(attrib.texcoords.size() / 2),
             nn = static_cast<long>(attrib.normals.size() / 3);
  if (idx.vertex_index < 0 || idx.vertex_index >= nv)
    throw MeshFileError(file, who + " refers to vertex " + std::to_string(idx.vertex_index + 1) + " of " + std::to_string(nv));
  if (idx.texcoord_index < 0) throw MeshFileError(file, who + " has a corner without UV (vt); the mesh needs UVs");
  if (idx.texcoord_index >= nt)
    throw MeshFileError(file, who + " refers to vt " + std::to_string(idx.texcoord_index + 1) + " of " + std::to_string(nt));
  if (idx.normal_index >= nn)
    throw MeshFileError(file, who + " refers to vn " + std::to_string(idx.normal_index + 1) + " of " + std::to_string(nn));
  if (idx.normal_index < 0) c.all_normals = false;
  const auto key = std::make_tuple(idx.vertex_index, idx.texcoord_index, idx.normal_index);
  const auto [it, inserted] = c.vertex_of.emplace(key, static_cast<int>(c.corners.size()));
  if (inserted) c.corners.push_back(key);
  return it->second;
}

// The corners and triangles of every shape in file order; the first shape names the mesh.
ObjCorners collectCorners(const std::string& file, const tinyobj::ObjReader& reader, LoadedMesh& result) {
  ObjCorners c;
  for (const auto& shape : reader.GetShapes()) {
    if (result.mesh_name.empty()) result.mesh_name = shape.name;
    c.ignored_lines += shape.lines.indices.size() + shape.points.indices.size();
    size_t corner = 0;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const int arity = shape.mesh.num_face_vertices[f];
      const std::string who = "face " + std::to_string(c.triangles.size()) + " (shape '" + shape.name + "')";
      if (arity != 3) throw MeshFileError(file, who + " has " + std::to_string(arity) + " corners after triangulation");
      std::array<int, 3> tri{};
      for (int k = 0; k < 3; ++k)
        tri[k] = cornerVertex(file, who, reader.GetAttrib(), shape.mesh.indices[corner + static_cast<size_t>(k)], c);
      c.triangles.push_back(tri);
      corner += 3;
    }
  }
  return c;
}

// One mesh vertex per corner (uv v flipped to glTF's convention, given normals made unit) and
// the triangles.
void fillMesh(const tinyobj::attrib_t& attrib, const ObjCorners& c, TriangleMesh& mesh) {
  const Eigen::Index n = static_cast<Eigen::Index>(c.corners.size());
  mesh.positions.resize(n, 3);
  mesh.uvs.resize(n, 2);
  mesh.normals.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto [v, t, nrm] = c.corners[static_cast<size_t>(i)];
    mesh.positions.row(i) << attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2];
    mesh.uvs.row(i) << attrib.texcoords[2 * t], 1.0 - attrib.texcoords[2 * t + 1];
    if (nrm >= 0) {
      // OBJ does not require unit normals; zero or non-finite ones are left for validateMesh.
      mesh.normals.row(i) << attrib.normals[3 * nrm], attrib.normals[3 * nrm + 1], attrib.normals[3 * nrm + 2];
      const double len = mesh.normals.row(i).norm();
      if (len > 0 && std::isfinite(len)) mesh.normals.row(i) /= len;
    }
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(c.triangles.size()), 3);
  for (size_t f = 0; f < c.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) mesh.triangles(static_cast<Eigen::Index>(f), k) = c.triangles[f][k];
}

}  // namespace

LoadedMesh readObj(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string file = path.string();
  checkMeshFile(path);
  tinyobj::ObjReader reader;
  parseObj(path, reader);
  LoadedMesh result;
  // tinyobjloader warns about missing .mtl files; materials are not used, so that note is dropped.
  if (!reader.Warning().empty() && reader.Warning().find("material") == std::string::npos)
    result.warnings.push_back(file + ": tinyobjloader: " + reader.Warning());
  const ObjCorners corners = collectCorners(file, reader, result);
  if (corners.triangles.empty()) throw MeshFileError(file, "no faces (f lines) found; file empty, truncated or not OBJ");
  if (corners.ignored_lines > 0) result.warnings.push_back(file + ": line/point elements ignored");

  TriangleMesh& mesh = result.mesh;
  fillMesh(reader.GetAttrib(), corners, mesh);
  if (!corners.all_normals) {
    mesh.normals = computeAreaWeightedNormals(mesh.positions, mesh.triangles).normals;
    result.warnings.push_back(file + ": some face corners have no normal (vn); computed area-weighted normals");
  }
  try {
    validateMesh(mesh, nullptr, "", options.checks);
  } catch (const std::invalid_argument& e) { throw MeshFileError(file, e.what()); }
  const UvTileResult tiles = separateUvTilesOnRead(mesh, options.uv_tiles, file, result.warnings);
  // The OBJ's shapes are merged into one mesh: one warning for the file.
  const std::string note = describeUvTiles(tiles, 0, mesh.triangleCount(), "the mesh");
  if (!note.empty()) result.warnings.push_back(file + ": " + note);
  return result;
}

}  // namespace furrow::mesh
