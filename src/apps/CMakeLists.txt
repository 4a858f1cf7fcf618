file(GLOB app_cc CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
list(FILTER app_cc EXCLUDE REGEX "_test\\.cc$")
add_executable(keepaway3d ${app_cc})
target_link_libraries(keepaway3d PRIVATE ka_exp CLI11::CLI11 tomlplusplus::tomlplusplus)
