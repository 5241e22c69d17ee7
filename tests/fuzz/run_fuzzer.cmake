# Copies the seed scenes into a fresh corpus folder and runs the fuzzer for RUNS inputs with a fixed seed, in a
# fresh empty working folder (WORKDIR): the parser looks up the files a scene names (packings, snapshots)
# relative to it, and what it finds must not depend on what the build tree holds. Each seed keeps its folder in
# its name (cases/<case>/case.toml -> <case>-case.toml): the cases' scenes share file names.
file(REMOVE_RECURSE ${CORPUS} ${WORKDIR})
file(MAKE_DIRECTORY ${CORPUS} ${WORKDIR})
set(copied 0)
foreach(s IN LISTS SEEDS)
  get_filename_component(folder ${s} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  get_filename_component(name ${s} NAME)
  file(COPY_FILE ${s} ${CORPUS}/${folder}-${name} ONLY_IF_DIFFERENT)
  math(EXPR copied "${copied} + 1")
endforeach()
file(GLOB seeded ${CORPUS}/*)
list(LENGTH seeded seeded)
if(NOT seeded EQUAL copied)
  message(FATAL_ERROR "fuzzer: ${copied} seeds gave ${seeded} corpus files (two seeds with one name)")
endif()
execute_process(COMMAND ${FUZZER} -runs=${RUNS} -seed=20150201 -timeout=10 -max_len=4096 -rss_limit_mb=2048
                        ${CORPUS} WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                        ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second" done "${err}")
message(STATUS "fuzzer: ${seeded} seeds; ${done}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer exit code ${rc}\n${err}")
endif()
