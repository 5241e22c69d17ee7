#include "io/hdf5_writer.hpp"

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

#include <algorithm>
#include <hdf5.h>

namespace wetdem::io {

namespace {
void check(herr_t status, const std::filesystem::path& file, const std::string& what) {
  if (status < 0)
    throw InputError("HDF5: cannot write " + what + " in " + file.string() + " (is the disk full?)");
}
hid_t checked(hid_t id, const std::filesystem::path& file, const std::string& what) {
  if (id < 0) throw InputError("HDF5: cannot create " + what + " in " + file.string());
  return id;
}

// Dataset creation: no modification times (a file is a function of its content, byte for byte: a resumed run
// equals an uninterrupted one) and, for a non-empty dataset, the Fletcher32 checksum over chunks of at most
// about 1 MiB, so a damaged file is refused on reading instead of read wrong (docs/faults.md).
hid_t dataset_properties(const std::vector<hsize_t>& dims, std::size_t element_size) {
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl, 0);
  std::uint64_t n = 1;
  for (auto x : dims)
    n *= x;
  if (n == 0 || dims.empty()) return dcpl;
  std::vector<hsize_t> chunk = dims;
  std::uint64_t row = element_size; // bytes of one index of the first dimension
  for (std::size_t k = 1; k < dims.size(); ++k)
    row *= dims[k];
  constexpr std::uint64_t chunk_bytes = 1u << 20;
  chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], chunk_bytes / std::max<std::uint64_t>(row, 1)));
  H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  H5Pset_fletcher32(dcpl);
  return dcpl;
}

template <class T>
void write_dataset(hid_t fid, const std::filesystem::path& file, const std::string& path,
                   std::span<const T> data, const std::vector<std::uint64_t>& dims, hid_t type) {
  std::vector<hsize_t> d(dims.begin(), dims.end());
  std::uint64_t n = 1;
  for (auto x : dims)
    n *= x;
  if (n != data.size()) throw InputError("HDF5: dataset " + path + " has the wrong size");
  const hid_t space = checked(H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), file, path);
  const hid_t dcpl = dataset_properties(d, sizeof(T));
  const hid_t set = H5Dcreate2(fid, path.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Sclose(space);
  checked(set, file, path);
  const herr_t st = n == 0 ? 0 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  const herr_t closed = H5Dclose(set);
  check(st < 0 ? st : closed, file, path);
}

template <class Write>
void with_attribute(hid_t fid, const std::filesystem::path& file, const std::string& object,
                    const std::string& name, hid_t type, Write write) {
  const hid_t obj = checked(H5Oopen(fid, object.c_str(), H5P_DEFAULT), file, object);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = attr < 0 ? -1 : write(attr);
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Oclose(obj);
  check(st, file, object + "@" + name);
}
} // namespace

Hdf5Writer::Hdf5Writer(const std::filesystem::path& file) : file_(file) {
  const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_obj_track_times(fcpl, 0); // the root group too: no times in the file
  id_ = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  checked(id_, file, "the file");
}

Hdf5Writer::~Hdf5Writer() {
  if (id_ >= 0) H5Fclose(id_); // after a failure: the caller's AtomicFile removes the temporary
}

// The identifier is given up before the close is checked: a failed H5Fclose (a full disk) is never followed
// by a second close of the same identifier in the destructor (issue #17: SIGSEGV).
void Hdf5Writer::close() {
  const hid_t id = id_;
  id_ = -1;
  if (id >= 0) {
    const herr_t flushed = H5Fflush(id, H5F_SCOPE_GLOBAL);
    const herr_t closed = H5Fclose(id);
    check(flushed < 0 ? flushed : closed, file_, "the file (flush and close)");
  }
}

void Hdf5Writer::group(const std::string& path) {
  const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, 0);
  const hid_t g = H5Gcreate2(id_, path.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  H5Gclose(checked(g, file_, path));
}

void Hdf5Writer::dataset(const std::string& path, std::span<const double> data,
                         std::vector<std::uint64_t> dims) {
  write_dataset(id_, file_, path, data, dims, H5T_NATIVE_DOUBLE);
}

void Hdf5Writer::dataset(const std::string& path, std::span<const std::int64_t> data,
                         std::vector<std::uint64_t> dims) {
  write_dataset(id_, file_, path, data, dims, H5T_NATIVE_INT64);
}

void Hdf5Writer::dataset(const std::string& path, std::span<const std::uint8_t> data,
                         std::vector<std::uint64_t> dims) {
  write_dataset(id_, file_, path, data, dims, H5T_NATIVE_UINT8);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name,
                           std::span<const std::int64_t> values) {
  const hid_t obj = checked(H5Oopen(id_, object.c_str(), H5P_DEFAULT), file_, object);
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t attr = H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t st = attr < 0 ? -1 : H5Awrite(attr, H5T_NATIVE_INT64, values.data());
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Oclose(obj);
  check(st, file_, object + "@" + name);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  with_attribute(id_, file_, object, name, type, [&](hid_t a) { return H5Awrite(a, type, value.c_str()); });
  H5Tclose(type);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, double value) {
  with_attribute(id_, file_, object, name, H5T_NATIVE_DOUBLE,
                 [&](hid_t a) { return H5Awrite(a, H5T_NATIVE_DOUBLE, &value); });
}

} // namespace wetdem::io

namespace wetdem::io {
void set_hdf5_diagnostics(bool on) {
  // HDF5 1.10 keeps a file whose close failed (a full disk) in its tables and crashes (SIGSEGV in
  // H5F__close_cb) when it tries again in its atexit handler. Every file wetdem opens is closed explicitly,
  // so the handler is not needed: it is switched off before the library initialises.
  H5dont_atexit();
  if (on)
    H5Eset_auto2(H5E_DEFAULT, reinterpret_cast<H5E_auto2_t>(H5Eprint2), stderr);
  else
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}
void write_hdf5_atomically(const std::filesystem::path& file, const std::function<void(Hdf5Writer&)>& fill) {
  AtomicFile out(file);
  {
    Hdf5Writer h5(out.temporary());
    fill(h5);
    h5.close();
  }
  out.commit();
}

} // namespace wetdem::io
