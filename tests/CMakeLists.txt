find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per folder; every tests/<folder>/test_*.cpp joins it.
foreach(suite unit physics regression)
  file(GLOB SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/test_*.cpp)
  if(SUITE_SOURCES)
    add_executable(fdem_${suite}_tests ${SUITE_SOURCES} support/test_environment.cpp)
    target_link_libraries(fdem_${suite}_tests PRIVATE fdem_lib GTest::gtest_main)
    target_include_directories(fdem_${suite}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(fdem_${suite}_tests PRIVATE
      FDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/cases"
      FDEM_EXAMPLES="${CMAKE_SOURCE_DIR}/cases/examples"
      FDEM_README="${CMAKE_SOURCE_DIR}/README.md"
      FDEM_EXE="$<TARGET_FILE:fdem>"
      FDEM_TEST_MESH_CACHE="${CMAKE_BINARY_DIR}/test_mesh_cache")
    add_dependencies(fdem_${suite}_tests fdem)
    # ctest runs two suites at once on two cores: one OpenMP thread each keeps
    # the cores from being oversubscribed (tests that need threads ask for them).
    gtest_discover_tests(fdem_${suite}_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
endforeach()

# The include rules of docs/architecture.md, followed transitively.
# fdem report's helpers (noise floor, positions along a crack, colours,
# tables): Python's unittest, with Debian's numpy and matplotlib.
add_test(NAME Report.PythonHelpers
         COMMAND /usr/bin/python3 -B ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report_helpers.py)
add_test(NAME Architecture.IncludeRules
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_layers.py ${CMAKE_SOURCE_DIR}/src)

add_subdirectory(fuzz)

# The VTU files read by VTK's own reader (tests/vtk/check_vtu.py); skipped,
# with a message, where Debian's python3-vtk9 is not installed.
add_test(NAME VtkReader.SnapshotAndMeshFiles
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk/check_vtu.py $<TARGET_FILE:fdem>
                 ${CMAKE_CURRENT_SOURCE_DIR}/cases/small_cracked.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/vtk_check)
set_tests_properties(VtkReader.SnapshotAndMeshFiles PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
  ENVIRONMENT "OMP_NUM_THREADS=1;FDEM_MESH_CACHE=${CMAKE_BINARY_DIR}/test_mesh_cache")

# The split tools' tables read by the scaling model (bench/, docs/performance.md).
if(FDEM_BUILD_BENCH)
  add_test(NAME Bench.split_stats_feed_the_model
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/split_stats_model.sh
                   $<TARGET_FILE:domain_split_stats> $<TARGET_FILE:metis_split_stats>
                   ${CMAKE_SOURCE_DIR}/bench/mpi_scaling_model.py
                   ${CMAKE_SOURCE_DIR}/cases/paper/horizontal.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/split_stats_model)
  set_tests_properties(Bench.split_stats_feed_the_model PROPERTIES TIMEOUT 120
    ENVIRONMENT "OMP_NUM_THREADS=1;FDEM_MESH_CACHE=${CMAKE_BINARY_DIR}/test_mesh_cache")
endif()

# Issue 18: mpirun -np 2 and -np 3 against one rank (tests/mpi/mpi_checks.sh);
# only in a build with MPI (FDEM_MPI). Two processors each: RUN_SERIAL keeps
# them from running beside the other tests on a small machine.
if(FDEM_MPI)
  foreach(check run_horizontal run_inclined resume_across_ranks sigterm_on_a_rank
                error_on_one_rank sweep every_term_across_ranks contact_divided
                balance_follows_speed)
    add_test(NAME Mpi.${check}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_checks.sh $<TARGET_FILE:fdem>
                     ${FDEM_MPIEXEC} ${check})
    set_tests_properties(Mpi.${check} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
      ENVIRONMENT "FDEM_MESH_CACHE=${CMAKE_BINARY_DIR}/test_mesh_cache")
  endforeach()
  # docs/cluster/*.sbatch: parsed, and run here with mpirun for srun.
  add_test(NAME Mpi.cluster_recipes
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/cluster_recipes.sh $<TARGET_FILE:fdem>
                   ${FDEM_MPIEXEC})
  set_tests_properties(Mpi.cluster_recipes PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
    ENVIRONMENT "FDEM_MESH_CACHE=${CMAKE_BINARY_DIR}/test_mesh_cache")
endif()
