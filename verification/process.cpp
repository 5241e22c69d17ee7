#include "process.hpp"

#include "core/errors.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace wetdem::verification {

namespace {
std::atomic<int> noted_signal{0};
constexpr int child_slots = 64;
std::array<std::atomic<pid_t>, child_slots> live_children{};

int add_child(pid_t pid) {
  for (int k = 0; k < child_slots; ++k) {
    pid_t none = 0;
    if (live_children[k].compare_exchange_strong(none, pid)) return k;
  }
  return -1;
}

// Waits for `pid`; SIGTERM at the deadline, SIGKILL 5 s later (and 10 s after an interrupt was forwarded).
int wait_child(pid_t pid, double timeout_s, bool& timed_out) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  clock::time_point terminated{}, interrupted{};
  bool sent_term = false, sent_kill = false, saw_interrupt = false;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) return 127;
    if (!saw_interrupt && noted_signal.load() != 0) {
      saw_interrupt = true;
      interrupted = clock::now();
    }
    if (!sent_term && timeout_s > 0.0 && since(start) > timeout_s) {
      timed_out = sent_term = true;
      terminated = clock::now();
      kill(-pid, SIGTERM);
    }
    if (!sent_kill &&
        ((sent_term && since(terminated) > 5.0) || (saw_interrupt && since(interrupted) > 10.0))) {
      sent_kill = true;
      kill(-pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 127;
}
} // namespace

Interrupted::Interrupted(int sig)
    : std::runtime_error(std::string("interrupted by ") + (sig == SIGINT    ? "SIGINT"
                                                           : sig == SIGTERM ? "SIGTERM"
                                                                            : "a signal")),
      signal(sig) {}

void note_interrupt(int sig) noexcept {
  int none = 0;
  noted_signal.compare_exchange_strong(none, sig);
}

void forward_signal_to_children(int sig) noexcept {
  for (auto& c : live_children) {
    const pid_t pid = c.load();
    if (pid > 0) kill(-pid, sig); // the child's process group (run_process makes one per child)
  }
}

int interrupt_signal() noexcept {
  return noted_signal.load();
}

void throw_if_interrupted() {
  if (const int sig = noted_signal.load()) throw Interrupted(sig);
}

std::string substitute(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] != '{') {
      out += text[i++];
      continue;
    }
    const std::size_t close = text.find('}', i);
    if (close == std::string::npos) throw InputError("'" + text + "': unclosed '{' in a command argument");
    const std::string name = text.substr(i + 1, close - i - 1);
    const auto it = values.find(name);
    if (it == values.end()) {
      std::string allowed;
      for (const auto& [k, v] : values)
        allowed += (allowed.empty() ? "{" : ", {") + k + "}";
      throw InputError("'" + text + "': unknown placeholder {" + name + "} (allowed: " + allowed + ")");
    }
    out += it->second;
    i = close + 1;
  }
  return out;
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& arg : argv) {
    std::string a;
    for (char c : arg)
      a += c == '\n' ? std::string("\\n") : std::string(1, c); // one line, always
    const bool quote = a.empty() || a.find_first_of(" \t'\"") != std::string::npos;
    if (!s.empty()) s += ' ';
    if (quote) s += '\'';
    s += a;
    if (quote) s += '\'';
  }
  return s;
}

void append_log_line(const std::string& log_path, const std::string& line) {
  std::ofstream log(log_path, std::ios::app);
  log << line << '\n';
}

int run_process(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path,
                double timeout_s) {
  throw_if_interrupted();
  append_log_line(log_path, "$ " + command_line(argv) + "   (in " + cwd + ")");
  // Case commands run side by side (--jobs, ctest -j, several cases on shared cores): libgomp's default
  // spin-waiting threads then steal each other's cores. Measured on 2 loaded cores, the 64-sphere lattice run
  // takes 1.84 s with spinning and 0.05 s passive. Results do not depend on it; a value the user set is kept.
  static const bool passive_openmp = setenv("OMP_WAIT_POLICY", "passive", 0) == 0;
  (void)passive_openmp;
  std::vector<char*> args;
  for (const auto& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    signal(SIGINT, SIG_DFL); // the child installs its own handlers
    signal(SIGTERM, SIG_DFL);
    setpgid(0, 0); // its own process group: a forwarded signal or the timeout reaches its children too
    const int fd = open(log_path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    if (chdir(cwd.c_str()) != 0) {
      dprintf(STDERR_FILENO, "cannot enter %s: %s\n", cwd.c_str(), std::strerror(errno));
      _exit(127);
    }
    execvp(args[0], args.data());
    dprintf(STDERR_FILENO, "cannot run %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  setpgid(pid, pid); // also here: no race with the child's own call
  const int slot = add_child(pid);
  if (const int sig = noted_signal.load()) kill(-pid, sig); // a signal that came between fork and add_child
  bool timed_out = false;
  const int rc = wait_child(pid, timeout_s, timed_out);
  if (slot >= 0) live_children[slot].store(0);
  if (timed_out) {
    std::ostringstream line;
    line << "wetdem verify: timed out after " << timeout_s
         << " s (the case's timeout_s); the command was stopped";
    append_log_line(log_path, line.str());
    return timed_out_code;
  }
  throw_if_interrupted();
  return rc;
}

} // namespace wetdem::verification
