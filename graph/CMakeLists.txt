file(GLOB furrow_graph_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
furrow_add_library(NAME graph SOURCES ${furrow_graph_sources}
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(furrow_graph PUBLIC
  FURROW_SDK_VERSION_MAJOR=${PROJECT_VERSION_MAJOR} FURROW_SDK_VERSION_MINOR=${PROJECT_VERSION_MINOR})
