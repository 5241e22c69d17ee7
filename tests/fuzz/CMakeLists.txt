# Fuzzing the scene parser: 100,000 mutated scenes (seeded by the case scenes and tests/fuzz/corpus) must give
# no crash, hang (> 10 s on one input) or sanitizer report. Needs clang and libclang-rt-14-dev (ci/install-deps.sh).
find_program(WETDEM_CLANGXX NAMES clang++-14 clang++)
if(NOT WETDEM_CLANGXX)
  message(STATUS "clang++ not found: the scene fuzzer test is not registered")
  return()
endif()
set(fuzz_build ${CMAKE_CURRENT_BINARY_DIR}/build)
set(fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME "fuzz: build the scene fuzzer (clang, ASan, UBSan)"
         COMMAND ${CMAKE_COMMAND} -E env CXX=${WETDEM_CLANGXX}
                 ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/project ${fuzz_build}
                 --build-generator ${CMAKE_GENERATOR} --build-target fuzz_scene
                 --build-options -DCMAKE_CXX_COMPILER=${WETDEM_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
                                 -DWETDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR})
set_tests_properties("fuzz: build the scene fuzzer (clang, ASan, UBSan)" PROPERTIES LABELS "unit;fuzz"
                     FIXTURES_SETUP wetdem_fuzzer TIMEOUT 900)
file(GLOB seed_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*/*.toml ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
add_test(NAME "fuzz: 100000 mutated scenes"
         COMMAND ${CMAKE_COMMAND} -DFUZZER=${fuzz_build}/fuzz_scene -DCORPUS=${fuzz_corpus}
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/workdir "-DSEEDS=${seed_scenes}" -DRUNS=100000 -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
set_tests_properties("fuzz: 100000 mutated scenes" PROPERTIES LABELS "unit;fuzz" FIXTURES_REQUIRED wetdem_fuzzer
                     TIMEOUT 900)
