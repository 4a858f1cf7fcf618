ka_module(core DEPS nlohmann_json::nlohmann_json ZLIB::ZLIB)

# The source revision, from git, checked at every build (core/version.h).
set(ka_revision_cc "${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cc")
add_custom_target(ka_revision
  COMMAND "${CMAKE_COMMAND}" -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${ka_revision_cc} -P "${PROJECT_SOURCE_DIR}/cmake/revision.cmake"
  BYPRODUCTS "${ka_revision_cc}"
  COMMENT "source revision")
target_sources(ka_core PRIVATE "${ka_revision_cc}")
add_dependencies(ka_core ka_revision)
