#pragma once
// The reading counterpart of io/hdf5_writer.hpp: whole datasets and attributes by path, with their shape.
// A missing file, a file that is not HDF5, or a missing object is an InputError naming the file and object.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wetdem::io {

class Hdf5Reader {
public:
  explicit Hdf5Reader(const std::filesystem::path& file);
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  bool exists(const std::string& path) const; // a group or dataset, e.g. "/dynamics"
  bool has_attribute(const std::string& object, const std::string& name) const;
  // The dataset's shape, without reading it; InputError when it is missing.
  std::vector<std::uint64_t> shape(const std::string& path) const;
  // dims receives the dataset's shape.
  std::vector<double> doubles(const std::string& path, std::vector<std::uint64_t>& dims) const;
  std::vector<std::int64_t> integers(const std::string& path, std::vector<std::uint64_t>& dims) const;
  std::vector<std::uint8_t> bytes(const std::string& path, std::vector<std::uint64_t>& dims) const;
  double attribute_double(const std::string& object, const std::string& name) const;
  std::vector<std::int64_t> attribute_integers(const std::string& object, const std::string& name) const;
  std::string attribute_string(const std::string& object, const std::string& name) const;

private:
  std::filesystem::path file_;
  std::int64_t id_ = -1;
};

} // namespace wetdem::io
