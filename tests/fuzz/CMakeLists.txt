# The fuzz targets, one per input format that fdem reads. With FDEM_FUZZ
# (clang) each links libFuzzer and is run by `make fuzz`; in a test build
# each links replay_corpus.cpp instead and replays its corpus as a test.
set(FDEM_FUZZ_TARGETS case_reader set_override msh_import)

foreach(target ${FDEM_FUZZ_TARGETS})
  if(FDEM_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp replay_corpus.cpp)
    add_test(NAME FuzzCorpus.${target}
             COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(FuzzCorpus.${target} PROPERTIES TIMEOUT 120
                         ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE fdem_lib)
endforeach()
