#include "furrow/mesh/atomic_file.h"
#include "furrow/mesh/mesh_checks.h"
#include "furrow/mesh/write_mesh.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace furrow::mesh {

void writeObj(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& object_name) {
  MeshCheckOptions checks;
  checks.require_normals = mesh.normals.rows() > 0;
  validateMesh(mesh, nullptr, "writeObj", checks);
  const std::string file = path.string();
  AtomicFileSet files;  // written to a temporary file beside `path`, renamed when complete
  const std::filesystem::path staged = files.stage(path);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(staged.c_str(), "wb"), &std::fclose);
  if (!out) throw MeshFileError(file, "cannot open for writing");
  std::FILE* f = out.get();
  // "%.17g" is locale-independent for the C locale the library never changes.
  std::fprintf(f, "# written by Furrow\no %s\n", object_name.c_str());
  const Eigen::Index n = mesh.positions.rows();
  for (Eigen::Index v = 0; v < n; ++v)
    std::fprintf(f, "v %.17g %.17g %.17g\n", mesh.positions(v, 0), mesh.positions(v, 1), mesh.positions(v, 2));
  for (Eigen::Index v = 0; v < n; ++v) std::fprintf(f, "vt %.17g %.17g\n", mesh.uvs(v, 0), 1.0 - mesh.uvs(v, 1));
  const bool normals = mesh.normals.rows() > 0;
  if (normals)
    for (Eigen::Index v = 0; v < n; ++v)
      std::fprintf(f, "vn %.17g %.17g %.17g\n", mesh.normals(v, 0), mesh.normals(v, 1), mesh.normals(v, 2));
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    std::fputc('f', f);
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.triangles(t, k) + 1;
      normals ? std::fprintf(f, " %d/%d/%d", i, i, i) : std::fprintf(f, " %d/%d", i, i);
    }
    std::fputc('\n', f);
  }
  if (std::fflush(f) != 0 || std::ferror(f) || std::fclose(out.release()) != 0)
    throw MeshFileError(file, std::string("write failed (") + std::strerror(errno) + ")");
  files.commit();
}

}  // namespace furrow::mesh
