#pragma once
// Damaging an HDF5 file in place, as a crafted or half-copied file would be: a dataset removed,
// or replaced by doubles of other extents.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <string>
#include <vector>

namespace bedshear::test {

inline void drop_dataset(const std::string& file, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0) << file;
  H5Ldelete(f, name.c_str(), H5P_DEFAULT);
  H5Fclose(f);
}

// Replaces dataset `name` by one of the given extents, every value `fill`.
inline void replace_dataset(const std::string& file, const std::string& name,
                            std::vector<hsize_t> dims, double fill) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0) << file;
  H5Ldelete(f, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t set =
      H5Dcreate2(f, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::size_t n = 1;
  for (hsize_t d : dims) n *= d;
  const std::vector<double> data(n, fill);
  if (n > 0) H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(set);
  H5Sclose(space);
  H5Fclose(f);
}

}  // namespace bedshear::test
