// OpenMP's wait policy for a plain `wetdem` command (issue #20 item 6). With the runtimes' default policy an
// idle OpenMP thread spins at every barrier; on a shared 2-core machine a busy second core then made a DEM
// step 2-14x slower (docs/measurements.md). wetdem therefore runs with OMP_WAIT_POLICY=PASSIVE unless the
// user has set OMP_WAIT_POLICY (any value, e.g. ACTIVE, is kept as it is).
#pragma once

namespace wetdem::cli {

// Call first in main(). When OMP_WAIT_POLICY is unset it sets PASSIVE. GCC's libgomp reads the variable once,
// in a constructor that runs when the library is loaded, before main(): for that runtime the process
// re-executes itself (/proc/self/exe, same argv, the variable now set) so that the policy takes effect;
// LLVM's libomp reads its environment at the first OpenMP call, so setting it suffices. If the re-execution
// fails the command runs on with the runtime's default policy and says so on stderr. Returns normally in the
// process that runs the command.
void use_passive_openmp_wait_policy(char** argv);

} // namespace wetdem::cli
