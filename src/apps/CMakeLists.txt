file(GLOB app_cc CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cc")
list(FILTER app_cc EXCLUDE REGEX "_test\\.cc$")
add_executable(keepaway3d ${app_cc})
target_link_libraries(keepaway3d PRIVATE ka_exp ka_viewer CLI11::CLI11 tomlplusplus::tomlplusplus)
if(KA_PCH)
  target_precompile_headers(keepaway3d PRIVATE ${KA_PCH_STD} <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>)
endif()
add_test(NAME cli_contract COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" "$<TARGET_FILE:keepaway3d>")
# MPI is optional (top-level CMakeLists.txt): without it `sweep --mpi` is refused
set(ka_sweep_mpi 0)
if(MPI_CXX_FOUND)
  target_link_libraries(keepaway3d PRIVATE MPI::MPI_CXX)
  target_compile_definitions(keepaway3d PRIVATE KA_HAVE_MPI=1)
  set(ka_sweep_mpi 1)
endif()
# the sweep end to end: one process, shards + merge, and MPI ranks when built with MPI
add_test(NAME sweep_contract COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli_test.sh" "$<TARGET_FILE:keepaway3d>"
         ${ka_sweep_mpi} "${MPIEXEC_EXECUTABLE}")
# monitor logs and the replay page end to end
add_test(NAME view_contract COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/view_cli_test.sh" "$<TARGET_FILE:keepaway3d>"
         "${KA_TESTDATA_DIR}")
# simspark keepaway killed and resumed on the real server (skipped without one)
add_test(NAME keepaway_live_resume COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/keepaway_live_test.sh" "$<TARGET_FILE:keepaway3d>"
         "${PROJECT_SOURCE_DIR}")
set_tests_properties(keepaway_live_resume PROPERTIES SKIP_RETURN_CODE 77 LABELS live)
