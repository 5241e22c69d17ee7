#pragma once
// Running a case's commands as separate processes, their output appended to a log file.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace wetdem::verification {

// Replaces every {name} in `text` by its value; InputError naming the placeholder when one is unknown.
std::string substitute(const std::string& text, const std::map<std::string, std::string>& values);

// Runs argv[0] (searched in PATH unless it contains '/') with the working directory `cwd`, stdout and stderr
// appended to `log_path` after a "$ command" line. Returns the exit code (127 when it cannot be started,
// 128 + signal when killed). The children inherit OMP_WAIT_POLICY=passive unless it is set already.
// timeout_s > 0: a child still running after that many seconds gets SIGTERM, 5 s later SIGKILL, and the
// call returns `timed_out_code`. While it waits, a signal noted by note_interrupt() is already forwarded
// to the child (forward_signal_to_children); the call waits for the child to end, then throws Interrupted.
inline constexpr int timed_out_code = 124;
// One line appended to a log (run.log: the commands' output, the runner's notes between them).
void append_log_line(const std::string& log_path, const std::string& line);
int run_process(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path,
                double timeout_s = 0.0);

// A run ended by SIGINT/SIGTERM: the CLI exits with 128 + signal.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int sig);
  int signal;
};

// Async-signal-safe, for the CLI's signal handler: records the signal and sends it on to every live child.
void note_interrupt(int sig) noexcept;
void forward_signal_to_children(int sig) noexcept;
int interrupt_signal() noexcept; // 0 unless a signal was noted
// Throws Interrupted if a signal was noted.
void throw_if_interrupted();

// The command as one line for logs and reports (arguments with spaces quoted, newlines written as \n).
std::string command_line(const std::vector<std::string>& argv);

} // namespace wetdem::verification
