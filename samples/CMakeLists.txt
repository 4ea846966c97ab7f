# Samples: the sample node plugin (built in tree for the tests, and out of tree in CI).
add_subdirectory(plugin)
