# The `furrow` command-line tool. Each subcommand lives in its own *_command.cpp and registers
# itself with FURROW_CLI_COMMAND, so adding a command touches no shared file.
file(GLOB furrow_cli_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
list(SORT furrow_cli_commands)
add_executable(furrow main.cpp cli_registry.cpp cli_common.cpp cli_inputs.cpp frame_loop.cpp stroke_files.cpp ${furrow_cli_commands})
target_include_directories(furrow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(furrow PRIVATE FURROW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(furrow PRIVATE -Wall -Wextra)
target_link_libraries(furrow PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Furrow::graph)
# Areas add their libraries to the tool with: target_link_libraries(furrow PRIVATE Furrow::<area>)
# from their own CMakeLists (host_adapters is configured after nodes).
file(GLOB furrow_cli_links CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/links/*.cmake)
list(SORT furrow_cli_links)
foreach(link ${furrow_cli_links})
  include(${link})
endforeach()
install(TARGETS furrow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
