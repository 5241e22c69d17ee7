// wetdem_fault_tool: damages HDF5 files the way the fault suite needs (tests/faults/README in
// docs/faults.md). Not part of wetdem; used by the ctest label `faults` only.
//   fault_tool set  FILE DATASET INDEX VALUE   overwrite one double of a dataset through HDF5 (a value that
//                                              passes the checksum: NaN, 1e10 ...)
//   fault_tool attr FILE OBJECT NAME VALUE     overwrite a double attribute (a patched grid attribute)
//   fault_tool flip FILE DATASET               flip one bit inside the dataset's first stored chunk, behind
//                                              HDF5's back (what a bad disk or a copy error does)
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <hdf5.h>
#include <string>
#include <vector>

namespace {
int fail(const std::string& what) {
  std::fprintf(stderr, "fault_tool: %s\n", what.c_str());
  return 1;
}

int set_value(const char* file, const char* path, hsize_t index, double value) {
  const hid_t f = H5Fopen(file, H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) return fail("cannot open file");
  const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  if (d < 0) return fail("no dataset");
  const hid_t space = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::vector<hsize_t> at(static_cast<std::size_t>(rank));
  for (int k = rank - 1; k >= 0; --k) { // flat index -> coordinates
    at[static_cast<std::size_t>(k)] = index % dims[static_cast<std::size_t>(k)];
    index /= dims[static_cast<std::size_t>(k)];
  }
  H5Sselect_elements(space, H5S_SELECT_SET, 1, at.data());
  const hsize_t one = 1;
  const hid_t mem = H5Screate_simple(1, &one, nullptr);
  const herr_t st = H5Dwrite(d, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, &value);
  H5Sclose(mem);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return st < 0 ? fail("write failed") : 0;
}

int set_attribute(const char* file, const char* object, const char* name, double value) {
  const hid_t f = H5Fopen(file, H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) return fail("cannot open file");
  const hid_t a = H5Aopen_by_name(f, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return fail("no attribute");
  const herr_t st = H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(a);
  H5Fclose(f);
  return st < 0 ? fail("write failed") : 0;
}

int flip_bit(const char* file, const char* path) {
  haddr_t addr = HADDR_UNDEF;
  hsize_t size = 0;
  {
    const hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return fail("cannot open file");
    const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    if (d < 0) return fail("no dataset");
    const hid_t space = H5Dget_space(d);
    unsigned mask = 0;
    std::vector<hsize_t> offset(8);
    if (H5Dget_chunk_info(d, space, 0, offset.data(), &mask, &addr, &size) < 0) {
      addr = H5Dget_offset(d); // contiguous storage
      size = H5Dget_storage_size(d);
    }
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
  }
  if (addr == HADDR_UNDEF || size == 0) return fail("dataset has no stored data");
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  const auto at = static_cast<std::streamoff>(addr + size / 2);
  io.seekg(at);
  char c = 0;
  io.read(&c, 1);
  c = static_cast<char>(c ^ 0x10);
  io.seekp(at);
  io.write(&c, 1);
  return io ? 0 : fail("cannot rewrite the byte");
}
} // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "set" && argc == 6)
    return set_value(argv[2], argv[3], std::strtoull(argv[4], nullptr, 10), std::strtod(argv[5], nullptr));
  if (cmd == "attr" && argc == 6)
    return set_attribute(argv[2], argv[3], argv[4], std::strtod(argv[5], nullptr));
  if (cmd == "flip" && argc == 4) return flip_bit(argv[2], argv[3]);
  return fail(
      "usage: fault_tool set FILE DATASET INDEX VALUE | attr FILE OBJECT NAME VALUE | flip FILE DATASET");
}
