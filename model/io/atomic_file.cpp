#include "io/atomic_file.hpp"

#include "core/errors.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <unistd.h>

namespace wetdem::io {

namespace {
// Temporaries alive in this process, in fixed storage a signal handler may read without allocating.
constexpr int registry_slots = 64;
constexpr std::size_t registry_path_max = 4096;
struct Registry {
  std::array<std::atomic<bool>, registry_slots> used{};
  std::array<std::array<char, registry_path_max>, registry_slots> path{};
};
Registry& registry() {
  static Registry r;
  return r;
}

int register_temporary(const std::filesystem::path& p) {
  const std::string& s = p.native();
  if (s.size() >= registry_path_max) return -1;
  Registry& r = registry();
  for (int k = 0; k < registry_slots; ++k) {
    bool expected = false;
    if (r.used[k].compare_exchange_strong(expected, true)) {
      std::memcpy(r.path[k].data(), s.c_str(), s.size() + 1);
      return k;
    }
  }
  return -1; // all slots taken: a signal then leaves this one behind, the next run removes it
}

void unregister_temporary(int slot) {
  if (slot >= 0) registry().used[slot].store(false);
}

[[noreturn]] void fail_write(const std::filesystem::path& target, const std::string& step, int err) {
  throw InputError("cannot write " + target.string() + " (" + step + "): " + std::strerror(err));
}

// "<name>.tmp.<digits>" -> the pid; 0 when the name is not of this pattern.
pid_t temporary_owner(const std::string& name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0) return 0;
  const std::string digits = name.substr(at + 5);
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    return 0;
  return static_cast<pid_t>(std::stol(digits));
}

bool process_gone(pid_t pid) {
  return pid > 0 && pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH;
}

void clean_once(const std::filesystem::path& dir) {
  static std::mutex m;
  static std::set<std::string> done;
  {
    const std::lock_guard<std::mutex> lock(m);
    if (!done.insert(dir.string()).second) return;
  }
  remove_stale_temporaries(dir);
}
} // namespace

void remove_stale_temporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (process_gone(temporary_owner(name))) {
      std::error_code ignored;
      std::filesystem::remove(it->path(), ignored);
    }
  }
}

void remove_live_temporaries_signal_safe() noexcept {
  Registry& r = registry();
  for (int k = 0; k < registry_slots; ++k)
    if (r.used[k].load()) ::unlink(r.path[k].data());
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  temp_ = target_;
  temp_ += ".tmp." + std::to_string(::getpid());
  clean_once(target_.parent_path());
  slot_ = register_temporary(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
  unregister_temporary(slot_);
}

void AtomicFile::commit() {
  if (::rename(temp_.c_str(), target_.c_str()) != 0) fail_write(target_, "rename", errno);
  committed_ = true;
}

void write_text_atomically(const std::filesystem::path& target, std::string_view text) {
  AtomicFile f(target);
  const int fd = ::open(f.temporary().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_write(target, "open " + f.temporary().string(), errno);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      fail_write(target, "write", err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int err = errno;
    ::close(fd);
    fail_write(target, "flush", err);
  }
  if (::close(fd) != 0) fail_write(target, "close", errno);
  f.commit();
}

void append_text_atomically(const std::filesystem::path& target, std::string_view text) {
  std::string all;
  if (std::filesystem::exists(target)) {
    std::ifstream in(target, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (!in && !in.eof()) throw InputError("cannot read " + target.string() + " to append to it");
    all = s.str();
  }
  all += text;
  write_text_atomically(target, all);
}

void require_writable_folder(const std::filesystem::path& dir, std::string_view option) {
  const std::filesystem::path d = dir.empty() ? "." : dir;
  const std::string where = std::string(option) + " " + d.string();
  std::error_code ec;
  std::filesystem::create_directories(d, ec);
  if (ec) throw InputError(where + ": cannot create the folder: " + ec.message());
  if (!std::filesystem::is_directory(d, ec)) throw InputError(where + ": not a folder");
  const std::filesystem::path probe = d / (".wetdem-probe.tmp." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(where + ": folder not writable: " + std::strerror(errno));
  const bool wrote = ::write(fd, "x", 1) == 1;
  const int err = errno;
  ::close(fd);
  ::unlink(probe.c_str());
  if (!wrote) throw InputError(where + ": folder not writable: " + std::strerror(err));
  clean_once(d);
}

void require_writable_file(const std::filesystem::path& file, std::string_view option) {
  if (file.empty()) throw InputError(std::string(option) + ": an output file name is required");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(std::string(option) + " " + file.string() + ": is a folder, a file name is expected");
  require_writable_folder(file.parent_path(), option);
}

} // namespace wetdem::io
