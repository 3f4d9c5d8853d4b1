find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fdem_lib benchmark::benchmark)
endforeach()
# Not a benchmark: the domain split's loads for the MPI scaling model.
add_executable(domain_split_stats ${CMAKE_CURRENT_SOURCE_DIR}/domain_split_stats.cpp)
target_link_libraries(domain_split_stats PRIVATE fdem_lib)
# Not a benchmark: a METIS partition's loads against the bands', for the
# same model (docs/performance.md, "METIS against the bands").
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
add_executable(metis_split_stats ${CMAKE_CURRENT_SOURCE_DIR}/metis_split_stats.cpp)
target_include_directories(metis_split_stats PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(metis_split_stats PRIVATE fdem_lib ${METIS_LIBRARY})
