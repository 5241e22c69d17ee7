#include "io/hdf5_reader.hpp"

#include "core/errors.hpp"

#include <hdf5.h>

namespace wetdem::io {

namespace {
constexpr hid_t defaults = 0; // H5P_DEFAULT / H5S_ALL without the macros' C casts

// Silences HDF5's error-stack printing while we probe; failures are reported as InputError instead.
class Quiet {
public:
  Quiet() {
    H5Eget_auto2(defaults, &handler_, &data_);
    H5Eset_auto2(defaults, nullptr, nullptr);
  }
  Quiet(const Quiet&) = delete;
  Quiet& operator=(const Quiet&) = delete;
  ~Quiet() { H5Eset_auto2(defaults, handler_, data_); }

private:
  H5E_auto2_t handler_ = nullptr;
  void* data_ = nullptr;
};

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw InputError(file.string() + ": " + what);
}

std::vector<std::uint64_t> dataset_shape(hid_t set) {
  const hid_t space = H5Dget_space(set);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> d(static_cast<std::size_t>(rank > 0 ? rank : 0));
  if (rank > 0) H5Sget_simple_extent_dims(space, d.data(), nullptr);
  H5Sclose(space);
  return {d.begin(), d.end()};
}

hid_t open_dataset(hid_t fid, const std::filesystem::path& file, const std::string& path) {
  const hid_t set = H5Dopen2(fid, path.c_str(), defaults);
  if (set < 0) fail(file, "dataset " + path + " is missing");
  return set;
}

template <class T>
std::vector<T> read_dataset(hid_t fid, const std::filesystem::path& file, const std::string& path, hid_t type,
                            std::vector<std::uint64_t>& dims) {
  const Quiet quiet;
  const hid_t set = open_dataset(fid, file, path);
  dims = dataset_shape(set);
  std::uint64_t n = 1;
  for (auto x : dims)
    n *= x;
  std::vector<T> out(n);
  const herr_t st = n == 0 ? 0 : H5Dread(set, type, defaults, defaults, defaults, out.data());
  H5Dclose(set);
  if (st < 0) fail(file, "cannot read dataset " + path + ": the file is damaged (checksum or storage error)");
  return out;
}

template <class Read>
void with_attribute(hid_t fid, const std::filesystem::path& file, const std::string& object,
                    const std::string& name, Read read) {
  const Quiet quiet;
  const hid_t obj = H5Oopen(fid, object.c_str(), defaults);
  if (obj < 0) fail(file, "object " + object + " is missing");
  const hid_t attr = H5Aexists(obj, name.c_str()) > 0 ? H5Aopen(obj, name.c_str(), defaults) : -1;
  const herr_t st = attr < 0 ? -1 : read(attr);
  if (attr >= 0) H5Aclose(attr);
  H5Oclose(obj);
  if (st < 0) fail(file, "attribute " + object + "@" + name + " is missing or unreadable");
}
} // namespace

Hdf5Reader::Hdf5Reader(const std::filesystem::path& file) : file_(file) {
  const Quiet quiet;
  if (H5Fis_hdf5(file.c_str()) <= 0) fail(file, "not a readable HDF5 file");
  id_ = H5Fopen(file.c_str(), H5F_ACC_RDONLY, defaults);
  if (id_ < 0) fail(file, "cannot open the HDF5 file");
}

Hdf5Reader::~Hdf5Reader() {
  if (id_ >= 0) H5Fclose(id_);
}

bool Hdf5Reader::exists(const std::string& path) const {
  const Quiet quiet;
  return H5Lexists(id_, path.c_str(), defaults) > 0;
}

bool Hdf5Reader::has_attribute(const std::string& object, const std::string& name) const {
  const Quiet quiet;
  return H5Aexists_by_name(id_, object.c_str(), name.c_str(), defaults) > 0;
}

std::vector<std::uint64_t> Hdf5Reader::shape(const std::string& path) const {
  const Quiet quiet;
  const hid_t set = open_dataset(id_, file_, path);
  auto dims = dataset_shape(set);
  H5Dclose(set);
  return dims;
}

std::vector<double> Hdf5Reader::doubles(const std::string& path, std::vector<std::uint64_t>& dims) const {
  return read_dataset<double>(id_, file_, path, H5T_NATIVE_DOUBLE, dims);
}
std::vector<std::int64_t> Hdf5Reader::integers(const std::string& path,
                                               std::vector<std::uint64_t>& dims) const {
  return read_dataset<std::int64_t>(id_, file_, path, H5T_NATIVE_INT64, dims);
}
std::vector<std::uint8_t> Hdf5Reader::bytes(const std::string& path, std::vector<std::uint64_t>& dims) const {
  return read_dataset<std::uint8_t>(id_, file_, path, H5T_NATIVE_UINT8, dims);
}

double Hdf5Reader::attribute_double(const std::string& object, const std::string& name) const {
  double v = 0.0;
  with_attribute(id_, file_, object, name, [&](hid_t a) { return H5Aread(a, H5T_NATIVE_DOUBLE, &v); });
  return v;
}

std::vector<std::int64_t> Hdf5Reader::attribute_integers(const std::string& object,
                                                         const std::string& name) const {
  std::vector<std::int64_t> v;
  with_attribute(id_, file_, object, name, [&](hid_t a) {
    const hid_t space = H5Aget_space(a);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
    v.resize(static_cast<std::size_t>(n > 0 ? n : 0));
    return v.empty() ? herr_t{0} : H5Aread(a, H5T_NATIVE_INT64, v.data());
  });
  return v;
}

std::string Hdf5Reader::attribute_string(const std::string& object, const std::string& name) const {
  std::string v;
  with_attribute(id_, file_, object, name, [&](hid_t a) {
    const hid_t type = H5Aget_type(a);
    if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0) {
      H5Tclose(type);
      return herr_t{-1};
    }
    v.assign(H5Tget_size(type), '\0');
    const herr_t st = H5Aread(a, type, v.data());
    H5Tclose(type);
    v.resize(v.find('\0') == std::string::npos ? v.size() : v.find('\0'));
    return st;
  });
  return v;
}

} // namespace wetdem::io
