// Fuzz targets: the glTF/GLB and OBJ readers (nodes/mesh/read_mesh.h). One source, two targets:
// FURROW_FUZZ_OBJ selects readObj; otherwise readGltf, with the input written as .glb when it
// starts with the GLB magic "glTF" and as .gltf (JSON) otherwise.
// Contract checked: any file either reads or throws MeshFileError (nothing else escapes), and
// what reads passes the reader's own checks (validateMesh, validateSkeleton).
#include "fuzz_support.h"

#include <furrow/mesh/read_mesh.h>

#include <cstring>

using namespace furrow;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
#ifdef FURROW_FUZZ_OBJ
  const std::filesystem::path path = fuzz::inputAsFile(data, size, ".obj");
#else
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::filesystem::path path = fuzz::inputAsFile(data, size, binary ? ".glb" : ".gltf");
#endif
  mesh::LoadedMesh loaded;
  try {
    loaded = mesh::readMesh(path);
  } catch (const mesh::MeshFileError&) { return 0; }
  try {
    mesh::validateMesh(loaded.mesh, loaded.skeleton ? &*loaded.skeleton : nullptr, "read");
    if (loaded.skeleton) mesh::validateSkeleton(*loaded.skeleton);
  } catch (const std::exception& e) {
    fuzz::contractViolated(std::string("a mesh that reads fails its own checks: ") + e.what());
  }
  return 0;
}
