#pragma once
// A small RAII writer over the HDF5 C API: groups, 1-D/2-D/3-D double and integer datasets, string
// attributes. Every failure throws InputError naming the file and the object.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace wetdem::io {

class Hdf5Writer {
public:
  explicit Hdf5Writer(const std::filesystem::path& file); // creates (truncates) the file
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  void group(const std::string& path);
  // dims: {n} or {n, m} or {n, m, k}; data row-major, size = product of dims.
  void dataset(const std::string& path, std::span<const double> data, std::vector<std::uint64_t> dims);
  void dataset(const std::string& path, std::span<const std::int64_t> data, std::vector<std::uint64_t> dims);
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void dataset(const std::string& path, std::span<const std::uint8_t> data, std::vector<std::uint64_t> dims);
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute(const std::string& object, const std::string& name, std::span<const std::int64_t> values);
  void close();

private:
  std::filesystem::path file_;
  std::int64_t id_ = -1;
};

// Writes `file` through the one atomic writer (io/atomic_file.hpp): fill(h5) writes into a temporary beside
// it, which replaces `file` only once it is complete and closed; an exception from fill leaves `file` as it
// was.
void write_hdf5_atomically(const std::filesystem::path& file, const std::function<void(Hdf5Writer&)>& fill);

} // namespace wetdem::io

namespace wetdem::io {
// HDF5 prints its diagnostic stack to stderr on every failed call unless silenced. wetdem reports failures
// itself (InputError naming file and object), so the CLI turns the stack off; `--debug-hdf5` (or
// WETDEM_DEBUG_HDF5=1) turns it on. Call it first, before any other HDF5 call: it also switches off HDF5's
// atexit clean-up, which crashes on a file whose close failed (full disk).
void set_hdf5_diagnostics(bool on);
} // namespace wetdem::io
