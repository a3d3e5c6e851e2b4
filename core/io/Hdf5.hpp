#pragma once
// A thin RAII layer over the HDF5 C API: only what bedshear's files need. Every failure throws
// IoError naming the file and the object.
#include <hdf5.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/Vec3.hpp"

namespace bedshear::h5 {

class File {
 public:
  // Built in memory (HDF5 itself never writes to the disk); image() gives the file's bytes.
  static File create_in_memory(const std::string& path);
  static File open(const std::string& path);  // read-only
  File(File&& o) noexcept : id_(o.id_), path_(std::move(o.path_)) { o.id_ = -1; }
  File& operator=(File&&) = delete;
  File(const File&) = delete;
  ~File();

  // Datasets; `name` may contain groups ("grains/position"), created as needed.
  void write(const std::string& name, const std::vector<double>& data, std::size_t columns = 1,
             const std::string& unit = "");
  void write(const std::string& name, const std::vector<Vec3>& data, const std::string& unit = "");
  void write(const std::string& name, const std::vector<std::int64_t>& data);
  void write(const std::string& name, const std::vector<int>& data);
  void write_strings(const std::string& name, const std::vector<std::string>& data);
  void attribute(const std::string& object, const std::string& key, double value);
  void attribute(const std::string& object, const std::string& key, long long value);
  void attribute(const std::string& object, const std::string& key, const std::string& value);

  bool exists(const std::string& name) const;
  // Readers check the dataset's rank and extents before sizing a buffer (IoError otherwise):
  // read_real takes rank 1, or rank 2 of `columns` columns (0: any) flattened row by row;
  // read_vec3 takes (N, 3); read_int and read_strings take rank 1.
  std::vector<double> read_real(const std::string& name, std::size_t columns = 0) const;
  std::vector<Vec3> read_vec3(const std::string& name) const;
  std::vector<std::int64_t> read_int(const std::string& name) const;
  std::vector<std::string> read_strings(const std::string& name) const;
  double attribute_real(const std::string& object, const std::string& key) const;
  long long attribute_int(const std::string& object, const std::string& key) const;
  std::string attribute_text(const std::string& object, const std::string& key) const;
  std::vector<std::string> children(const std::string& group) const;
  // Every dataset below `group` ("/": the whole file) as its full name and element count, in
  // name order.
  std::vector<std::pair<std::string, std::size_t>> datasets(const std::string& group = "/") const;
  bool is_group(const std::string& name) const;

  const std::string& path() const { return path_; }
  std::string image() const;

 private:
  File(hid_t id, std::string path) : id_(id), path_(std::move(path)) {}
  void ensure_parent(const std::string& name);
  hid_t id_;
  std::string path_;
};

// A file built in memory and written to `path` by commit() through write_atomically
// (io/AtomicWrite.hpp): a run killed at any moment, or a full disk, leaves either the old file
// or the complete new one, never half of one. Without commit() nothing reaches the disk.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  File& file() { return *file_; }
  void commit();

 private:
  std::string path_;
  std::unique_ptr<File> file_;
};

}  // namespace bedshear::h5
