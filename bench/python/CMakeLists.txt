# Python overhead benchmark: `cmake --build <dir> --target furrow_python_bench` runs
# bench_overhead.py (Python loop vs the same loop in C++ through furrow._bench_eval_frames).
if(NOT TARGET furrow_python)
  return()
endif()
add_custom_target(furrow_python_bench
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${FURROW_PYTHON_PATH} FURROW_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_overhead.py
  DEPENDS furrow_python
  USES_TERMINAL
  COMMENT "Python vs C++ per-frame cost of the sample hand rig")
