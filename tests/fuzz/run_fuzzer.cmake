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
# One commit, one run: the same inputs from the fixed seed every time (docs/scenes.md, "Fuzzing").
# - Without address randomisation: UBSan's dynamic-type (vptr) check caches types by a hash of the vtable's
#   address, so with ASLR the branches it covers, and with them the inputs the fuzzer keeps, differ from run
#   to run. Where setarch -R is refused the fuzzer runs with ASLR, and its path may vary.
# - -reload=0: libFuzzer reads its corpus folder again every second by default, at moments that depend on
#   the machine's speed.
set(launch)
find_program(SETARCH setarch)
if(SETARCH)
  execute_process(COMMAND ${SETARCH} -R true RESULT_VARIABLE no_aslr OUTPUT_QUIET ERROR_QUIET)
  if(no_aslr EQUAL 0)
    set(launch ${SETARCH} -R)
  endif()
endif()
execute_process(COMMAND ${launch} ${FUZZER} -runs=${RUNS} -seed=20150201 -reload=0 -timeout=10 -max_len=4096
                        -rss_limit_mb=2048
                        ${CORPUS} WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                        ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second" done "${err}")
string(REGEX MATCH "#[0-9]+[ \t]+DONE[^\n]*" stats "${err}")
if(launch)
  set(aslr "address randomisation off")
else()
  set(aslr "address randomisation on (setarch -R unavailable): the path explored may vary")
endif()
message(STATUS "fuzzer: ${seeded} seeds; ${done}; ${aslr}; ${stats}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer exit code ${rc}\n${err}")
endif()
