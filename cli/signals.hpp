#pragma once
// SIGINT and SIGTERM (docs/faults.md). Two behaviours:
//   exit_now (every command but verify and reference update): the handler removes this process's live
//     temporary files (io/atomic_file.hpp), prints one line (what was kept, how to continue) and exits with
//     128 + signal (130, 143). Every finished piece of work was already committed atomically, so nothing
//     else needs saving and nothing half-written stays behind.
//   forward (verify, reference update): the signal is sent on to the running case commands, the command
//     waits for them to end, then stops with Interrupted (exit 128 + signal).
#include <cstddef>
#include <string>

namespace wetdem::cli {

enum class OnSignal { exit_now, forward };
void install_signal_handlers(OnSignal mode);

// exit_now: the line printed on a signal is "wetdem: interrupted by SIG...; " + before + <count> + after,
// where <count> is the last value given to set_interrupt_count (the part is left out while it is negative).
void set_interrupt_note(const std::string& before, const std::string& after);
void set_interrupt_count(long count);

} // namespace wetdem::cli
