#include "signals.hpp"

#include "io/atomic_file.hpp"
#include "process.hpp"

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <pthread.h>
#include <unistd.h>

namespace wetdem::cli {

namespace {
std::array<char, 2048> note_before{}, note_after{};
std::atomic<long> note_count{-1};

void put(const char* s) {
  const std::size_t n = std::strlen(s);
  if (write(STDERR_FILENO, s, n) < 0) {
  }
}

void put_number(long v) {
  char buf[24];
  int i = sizeof buf;
  buf[--i] = '\0';
  do {
    buf[--i] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v > 0 && i > 0);
  put(buf + i);
}

const char* name_of(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

extern "C" void exit_now_handler(int sig) {
  io::remove_live_temporaries_signal_safe();
  put("\nwetdem: interrupted by ");
  put(name_of(sig));
  if (note_before[0] != '\0') {
    put("; ");
    put(note_before.data());
    const long n = note_count.load();
    if (n >= 0) put_number(n);
    put(note_after.data());
  }
  put("\n");
  _exit(128 + sig);
}

extern "C" void forward_handler(int sig) {
  const bool first = verification::interrupt_signal() == 0;
  verification::note_interrupt(sig);
  verification::forward_signal_to_children(sig);
  if (first) {
    put("\nwetdem: ");
    put(name_of(sig));
    put(" received: stopping the running case commands and waiting for them to end\n");
  }
}

void copy(std::array<char, 2048>& to, const std::string& s) {
  const std::size_t n = std::min(s.size(), to.size() - 1);
  std::memcpy(to.data(), s.data(), n);
  to[n] = '\0';
}
} // namespace

void install_signal_handlers(OnSignal mode) {
  struct sigaction sa {};
  sa.sa_handler = mode == OnSignal::exit_now ? exit_now_handler : forward_handler;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void set_interrupt_note(const std::string& before, const std::string& after) {
  // The note changes as a run proceeds: SIGINT and SIGTERM wait while it is copied (no torn message).
  sigset_t block, previous;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &block, &previous);
  copy(note_after, after);
  copy(note_before, before);
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
}

void set_interrupt_count(long count) {
  note_count.store(count);
}

} // namespace wetdem::cli
