#pragma once
// The one writer path of wetdem: every file any command writes goes through here (docs/faults.md).
// Output that is never left half-written: write to a temporary file <target>.tmp.<pid> in the same folder,
// check every write, flush and close, then rename it over the target (rename is atomic on POSIX file
// systems). If anything throws before commit(), the temporary file is removed and whatever was at the target
// before is untouched. A process killed with SIGKILL leaves its temporary behind: the next AtomicFile in
// that folder removes temporaries of this pattern whose process is gone.
#include <filesystem>
#include <string>
#include <string_view>

namespace wetdem::io {

class AtomicFile {
public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temporary() const { return temp_; } // write here
  const std::filesystem::path& target() const { return target_; }
  void commit(); // renames the temporary file onto the target; InputError naming the target on failure

private:
  std::filesystem::path target_, temp_;
  int slot_ = -1; // in the registry of temporaries removed on a fatal signal
  bool committed_ = false;
};

// Writes `text` to `target` atomically: write, flush and close checked. Throws InputError naming the file and
// the system's reason (e.g. "No space left on device") on failure; the target is then untouched.
void write_text_atomically(const std::filesystem::path& target, std::string_view text);

// Appends `text` to the file's current content, atomically (read, append, write a new file, rename).
void append_text_atomically(const std::filesystem::path& target, std::string_view text);

// Creates `dir` if needed and proves it writable by creating and removing a probe file, before any work.
// Throws InputError naming `option` (e.g. "--out"), the folder and the system's reason.
void require_writable_folder(const std::filesystem::path& dir, std::string_view option);
// The folder a file will be written to (its parent, or "." for a bare name), probed as above.
void require_writable_file(const std::filesystem::path& file, std::string_view option);

// Removes <name>.tmp.<pid> files in `dir` whose process no longer exists (left by a killed run).
void remove_stale_temporaries(const std::filesystem::path& dir);

// Async-signal-safe: unlinks the temporary files of every AtomicFile alive in this process. Called by the
// CLI's handler of SIGINT/SIGTERM before it exits.
void remove_live_temporaries_signal_safe() noexcept;

} // namespace wetdem::io
