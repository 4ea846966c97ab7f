# Fuzz targets (issue 16): the rig loader, the wrinkle-lines reader, the lines reader with the
# region stage (region_pipeline, issue 11), the pose reader, and the glTF/GLB and OBJ readers.
# Seed corpora live in corpus/<target>/, crash
# reproducers in regressions/<target>/.
#
# With FURROW_FUZZ (the `fuzz` preset, clang-14) each target links libFuzzer; tools/test.sh fuzz
# runs them (regressions first, under libFuzzer's memory and time limits). In every other build
# each target links replay_main.cpp instead and the test suite replays its seeds once (so the
# ASan step checks them with GCC too); regressions stay with libFuzzer, since some of them
# allocate without bound until fixed.
set(furrow_fuzz_targets rig_loader lines_reader region_pipeline pose_reader gltf_reader obj_reader)
set(furrow_fuzz_source_rig_loader rig_loader_fuzzer.cpp)
set(furrow_fuzz_deps_rig_loader Furrow::nodes)
set(furrow_fuzz_source_lines_reader lines_reader_fuzzer.cpp)
set(furrow_fuzz_deps_lines_reader Furrow::region)
set(furrow_fuzz_source_region_pipeline lines_reader_fuzzer.cpp)
set(furrow_fuzz_deps_region_pipeline Furrow::region)
set(furrow_fuzz_source_pose_reader pose_reader_fuzzer.cpp)
set(furrow_fuzz_deps_pose_reader Furrow::animation)
set(furrow_fuzz_source_gltf_reader mesh_reader_fuzzer.cpp)
set(furrow_fuzz_deps_gltf_reader Furrow::mesh)
set(furrow_fuzz_source_obj_reader mesh_reader_fuzzer.cpp)
set(furrow_fuzz_deps_obj_reader Furrow::mesh)

foreach(target ${furrow_fuzz_targets})
  set(exe furrow_fuzz_${target})
  if(FURROW_FUZZ)
    add_executable(${exe} ${furrow_fuzz_source_${target}})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} ${furrow_fuzz_source_${target}} replay_main.cpp)
    if(FURROW_BUILD_TESTS)
      add_test(NAME fuzz_replay.${target} COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    endif()
  endif()
  target_compile_options(${exe} PRIVATE -Wall -Wextra)
  target_link_libraries(${exe} PRIVATE ${furrow_fuzz_deps_${target}})
endforeach()
target_compile_definitions(furrow_fuzz_obj_reader PRIVATE FURROW_FUZZ_OBJ)
target_compile_definitions(furrow_fuzz_region_pipeline PRIVATE FURROW_FUZZ_REGION)

# Not a test: regenerates the committed mesh seeds (corpus/gltf_reader, corpus/obj_reader).
add_executable(furrow_fuzz_make_mesh_seeds make_mesh_seeds.cpp)
target_link_libraries(furrow_fuzz_make_mesh_seeds PRIVATE Furrow::mesh)
