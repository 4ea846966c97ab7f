// Writes the glTF/GLB and OBJ seeds of the mesh fuzz targets from a tiny procedural finger (a few
// dozen vertices, so each seed is a few KB): skinned and unskinned .glb, an embedded .gltf, and
// an .obj. Usage: furrow_fuzz_make_mesh_seeds GLTF_CORPUS_DIR OBJ_CORPUS_DIR
// The output is deterministic (the writers are), so the committed seeds can be regenerated.
#include <furrow/mesh/procedural_finger.h>
#include <furrow/mesh/write_mesh.h>

#include <cstdio>
#include <filesystem>

using namespace furrow::mesh;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s GLTF_CORPUS_DIR OBJ_CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path gltf = argv[1], obj = argv[2];
  FingerOptions options;
  options.bones = 2;
  options.around = 3;
  options.along = 2;
  const ProceduralFinger finger = makeProceduralFinger(options);
  // A bend of joint 1 over one second and a morph target moving one vertex: the reader's
  // animation and (skipped) morph paths get seeds too.
  GltfExtras extras;
  Animation bend{"bend", {}, std::nullopt};
  JointTrack track;
  track.joint = 1;
  track.times = {0.0, 1.0};
  track.values.resize(2, 4);
  track.values << 0, 0, 0, 1, 0, 0, 0.38268343236508978, 0.92387953251128674;
  bend.joint_tracks.push_back(track);
  extras.animations.push_back(bend);
  MorphTarget dent{"dent", Displacements::Zero(finger.mesh.vertexCount(), 3), {}};
  dent.positions(0, 0) = -0.001;
  extras.morph_targets.push_back(dent);
  writeGltf(gltf / "finger_skinned.glb", finger.mesh, &finger.skeleton, extras);
  GltfWriteOptions text;
  text.binary = false;
  writeGltf(gltf / "finger_skinned.gltf", finger.mesh, &finger.skeleton, {}, text);
  TriangleMesh unskinned = finger.mesh;
  unskinned.joints.resize(0, 4);
  unskinned.weights.resize(0, 4);
  writeGltf(gltf / "finger_unskinned.glb", unskinned, nullptr);
  writeObj(obj / "finger.obj", finger.mesh, "finger");
  return 0;
}
