#include "io/Hdf5.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "common/Error.hpp"
#include "common/MemoryBudget.hpp"
#include "io/AtomicWrite.hpp"

namespace bedshear::h5 {

namespace {

// HDF5 prints its own error stack by default; bedshear reports through exceptions instead.
void quiet() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw IoError("HDF5 file '" + file + "': " + what);
}

struct Handle {  // closes any HDF5 id with its matching close function
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

}  // namespace

File File::create_in_memory(const std::string& path) {
  quiet();
  Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  // The core driver without a backing store: HDF5 never writes to the disk itself.
  if (fapl.id < 0 || H5Pset_fapl_core(fapl.id, 1 << 20, false) < 0)
    fail(path, "cannot set up an in-memory file");
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id);
  if (id < 0) fail(path, "cannot create in memory");
  return File(id, path);
}

std::string File::image() const {
  if (H5Fflush(id_, H5F_SCOPE_LOCAL) < 0) fail(path_, "cannot flush");
  const ssize_t size = H5Fget_file_image(id_, nullptr, 0);
  if (size < 0) fail(path_, "cannot take the file image");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(id_, bytes.data(), bytes.size()) != size)
    fail(path_, "cannot take the file image");
  return bytes;
}

File File::open(const std::string& path) {
  quiet();
  if (!std::filesystem::exists(path)) fail(path, "no such file");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) fail(path, "cannot open (not an HDF5 file, or damaged)");
  return File(id, path);
}

File::~File() {
  if (id_ >= 0) H5Fclose(id_);
}

void File::ensure_parent(const std::string& name) {
  std::size_t pos = 0;
  while ((pos = name.find('/', pos + 1)) != std::string::npos) {
    const std::string g = name.substr(0, pos);
    if (H5Lexists(id_, g.c_str(), H5P_DEFAULT) > 0) continue;
    Handle h{H5Gcreate2(id_, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    if (h.id < 0) fail(path_, "cannot create group " + g);
  }
}

namespace {
void write_raw(hid_t file, const std::string& path, const std::string& name, hid_t type,
               const void* data, hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  Handle space{H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose};
  Handle set{H5Dcreate2(file, name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose};
  if (set.id < 0) fail(path, "cannot create dataset " + name);
  if (rows > 0 && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(path, "cannot write dataset " + name);
}
}  // namespace

void File::write(const std::string& name, const std::vector<double>& data, std::size_t columns,
                 const std::string& unit) {
  ensure_parent(name);
  write_raw(id_, path_, name, H5T_NATIVE_DOUBLE, data.data(), data.size() / columns, columns);
  if (!unit.empty()) attribute(name, "unit", unit);
}

void File::write(const std::string& name, const std::vector<Vec3>& data, const std::string& unit) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  ensure_parent(name);
  write_raw(id_, path_, name, H5T_NATIVE_DOUBLE, data.data(), data.size(), 3);
  if (!unit.empty()) attribute(name, "unit", unit);
}

void File::write(const std::string& name, const std::vector<std::int64_t>& data) {
  ensure_parent(name);
  write_raw(id_, path_, name, H5T_NATIVE_INT64, data.data(), data.size(), 1);
}

void File::write(const std::string& name, const std::vector<int>& data) {
  ensure_parent(name);
  write_raw(id_, path_, name, H5T_NATIVE_INT, data.data(), data.size(), 1);
}

void File::write_strings(const std::string& name, const std::vector<std::string>& data) {
  ensure_parent(name);
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  std::vector<const char*> ptrs;
  for (const auto& s : data) ptrs.push_back(s.c_str());
  write_raw(id_, path_, name, type.id, ptrs.data(), ptrs.size(), 1);
}

namespace {
hid_t open_object(hid_t file, const std::string& path, const std::string& object) {
  const hid_t o = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  if (o < 0) fail(path, "no object " + object);
  return o;
}
void write_attr(hid_t file, const std::string& path, const std::string& object,
                const std::string& key, hid_t type, const void* value) {
  Handle obj{open_object(file, path, object), H5Oclose};
  if (H5Aexists(obj.id, key.c_str()) > 0) H5Adelete(obj.id, key.c_str());
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle a{H5Acreate2(obj.id, key.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0 || H5Awrite(a.id, type, value) < 0)
    fail(path, "cannot write attribute " + object + "@" + key);
}
}  // namespace

void File::attribute(const std::string& object, const std::string& key, double value) {
  write_attr(id_, path_, object, key, H5T_NATIVE_DOUBLE, &value);
}
void File::attribute(const std::string& object, const std::string& key, long long value) {
  write_attr(id_, path_, object, key, H5T_NATIVE_LLONG, &value);
}
void File::attribute(const std::string& object, const std::string& key, const std::string& value) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  const char* p = value.c_str();
  write_attr(id_, path_, object, key, type.id, &p);
}

bool File::exists(const std::string& name) const {
  std::size_t pos = 0;
  while ((pos = name.find('/', pos + 1)) != std::string::npos)
    if (H5Lexists(id_, name.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0;
}

namespace {

// The extents of a dataset, checked: rank 1, or 2 when `columns` is not 1 (then the second
// extent must equal `columns` unless it is 0, any), and no more elements than memory holds.
// A crafted file may declare any rank and extents; buffers are sized from these checks only.
std::vector<hsize_t> checked_extents(hid_t set, const std::string& path, const std::string& name,
                                     std::size_t columns) {
  Handle space{H5Dget_space(set), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank < 0) fail(path, "cannot read the shape of dataset " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 1)), 1);
  if (rank > 0 && H5Sget_simple_extent_dims(space.id, dims.data(), nullptr) != rank)
    fail(path, "cannot read the shape of dataset " + name);
  const int max_rank = columns == 1 ? 1 : 2;
  if (rank < 1 || rank > max_rank)
    fail(path, fmt::format("dataset {} has {} dimensions, expected {}", name, rank,
                           max_rank == 1 ? "1" : "1 or 2"));
  if (columns > 1 && (rank != 2 || dims[1] != columns))
    fail(path, fmt::format("dataset {} is shaped ({}), expected (N, {})", name,
                           fmt::join(dims, ", "), columns));
  double total = 1;
  for (hsize_t d : dims) total *= static_cast<double>(d);
  const double memory = physical_memory_bytes();
  if (memory > 0 && total * 8 > memory)
    fail(path,
         fmt::format("dataset {} declares {:g} elements, more than memory holds", name, total));
  return dims;
}

template <class T>
std::vector<T> read_all(hid_t file, const std::string& path, const std::string& name, hid_t type,
                        std::size_t columns, std::size_t per_row_out) {
  Handle set{H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail(path, "no dataset " + name);
  hsize_t total = 1;
  for (hsize_t d : checked_extents(set.id, path, name, columns)) total *= d;
  if (total % per_row_out != 0)
    fail(path,
         fmt::format("dataset {} holds {} numbers, not rows of {}", name, total, per_row_out));
  std::vector<T> out(total / per_row_out);
  if (total > 0 && H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(path, "cannot read dataset " + name);
  return out;
}
}  // namespace

std::vector<double> File::read_real(const std::string& name, std::size_t columns) const {
  return read_all<double>(id_, path_, name, H5T_NATIVE_DOUBLE, columns, 1);
}
std::vector<Vec3> File::read_vec3(const std::string& name) const {
  return read_all<Vec3>(id_, path_, name, H5T_NATIVE_DOUBLE, 3, 3);
}
std::vector<std::int64_t> File::read_int(const std::string& name) const {
  return read_all<std::int64_t>(id_, path_, name, H5T_NATIVE_INT64, 1, 1);
}

std::vector<std::string> File::read_strings(const std::string& name) const {
  Handle set{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (set.id < 0) fail(path_, "no dataset " + name);
  const hsize_t n = checked_extents(set.id, path_, name, 1).at(0);
  Handle space{H5Dget_space(set.id), H5Sclose};
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  std::vector<char*> ptrs(n, nullptr);
  if (n > 0 && H5Dread(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
    fail(path_, "cannot read dataset " + name);
  std::vector<std::string> out(ptrs.begin(), ptrs.end());
  if (n > 0) H5Dvlen_reclaim(type.id, space.id, H5P_DEFAULT, ptrs.data());
  return out;
}

namespace {
// Opens an attribute that must hold one value: reading an array into one would overrun it.
hid_t open_attr(hid_t file, const std::string& path, const std::string& object,
                const std::string& key, Handle& obj) {
  obj.id = open_object(file, path, object);
  const hid_t a = H5Aopen(obj.id, key.c_str(), H5P_DEFAULT);
  if (a < 0) fail(path, "no attribute " + object + "@" + key);
  Handle space{H5Aget_space(a), H5Sclose};
  if (H5Sget_simple_extent_npoints(space.id) != 1) {
    H5Aclose(a);
    fail(path, "attribute " + object + "@" + key + " holds more than one value");
  }
  return a;
}
void read_attr(hid_t a, hid_t type, void* out, const std::string& path, const std::string& what) {
  if (H5Aread(a, type, out) < 0) fail(path, "cannot read attribute " + what);
}
}  // namespace

double File::attribute_real(const std::string& object, const std::string& key) const {
  Handle obj{-1, H5Oclose};
  Handle a{open_attr(id_, path_, object, key, obj), H5Aclose};
  double v = 0;
  read_attr(a.id, H5T_NATIVE_DOUBLE, &v, path_, object + "@" + key);
  return v;
}

long long File::attribute_int(const std::string& object, const std::string& key) const {
  Handle obj{-1, H5Oclose};
  Handle a{open_attr(id_, path_, object, key, obj), H5Aclose};
  long long v = 0;
  read_attr(a.id, H5T_NATIVE_LLONG, &v, path_, object + "@" + key);
  return v;
}

std::string File::attribute_text(const std::string& object, const std::string& key) const {
  Handle obj{-1, H5Oclose};
  Handle a{open_attr(id_, path_, object, key, obj), H5Aclose};
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  char* p = nullptr;
  read_attr(a.id, type.id, &p, path_, object + "@" + key);
  std::string s = p ? p : "";
  H5free_memory(p);
  return s;
}

bool File::is_group(const std::string& name) const {
  if (!exists(name)) return false;
  Handle g{H5Gopen2(id_, name.c_str(), H5P_DEFAULT), H5Gclose};
  return g.id >= 0;
}

std::vector<std::string> File::children(const std::string& group) const {
  std::vector<std::string> names;
  if (!exists(group) && group != "/") return names;
  Handle g{H5Gopen2(id_, group.c_str(), H5P_DEFAULT), H5Gclose};
  if (g.id < 0) return names;
  H5G_info_t info;
  H5Gget_info(g.id, &info);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len =
        H5Lget_name_by_idx(g.id, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail(path_, "cannot list group " + group);
    std::string n(static_cast<std::size_t>(len), '\0');
    H5Lget_name_by_idx(g.id, ".", H5_INDEX_NAME, H5_ITER_INC, i, n.data(), n.size() + 1,
                       H5P_DEFAULT);
    names.push_back(n);
  }
  return names;
}

std::vector<std::pair<std::string, std::size_t>> File::datasets(const std::string& group) const {
  // Walked with a list, not recursion, and to a bounded depth: a crafted file may nest groups
  // without end.
  constexpr int kMaxDepth = 32;
  constexpr std::size_t kMaxObjects = std::size_t{1} << 20;
  std::vector<std::pair<std::string, std::size_t>> out;
  std::vector<std::pair<std::string, int>> open{{group, 0}};
  while (!open.empty()) {
    const auto [at, depth] = open.back();
    open.pop_back();
    if (depth > kMaxDepth)
      fail(path_, fmt::format("groups below {} nest deeper than {}", group, kMaxDepth));
    if (out.size() + open.size() > kMaxObjects)
      fail(path_, fmt::format("more than {} objects below {}", kMaxObjects, group));
    const std::string prefix = at == "/" ? "" : at + "/";
    for (const std::string& child : children(at)) {
      const std::string name = prefix + child;
      if (is_group(name)) {
        open.emplace_back(name, depth + 1);
        continue;
      }
      Handle set{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
      if (set.id < 0) fail(path_, "cannot open dataset " + name);
      Handle space{H5Dget_space(set.id), H5Sclose};
      const hssize_t n = H5Sget_simple_extent_npoints(space.id);
      if (n < 0) fail(path_, "cannot read the shape of dataset " + name);
      out.emplace_back(name, static_cast<std::size_t>(n));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

AtomicFile::AtomicFile(const std::string& path)
    : path_(path), file_(std::make_unique<File>(File::create_in_memory(path))) {}

void AtomicFile::commit() {
  const std::string bytes = file_->image();
  file_.reset();
  write_atomically(path_, bytes);
}

}  // namespace bedshear::h5
