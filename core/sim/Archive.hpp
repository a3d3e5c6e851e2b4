#pragma once
// What effects write into checkpoints and snapshots, without knowing the file format.
// io/ implements these on HDF5; tests implement them in memory.
#include <cstdint>
#include <string>
#include <vector>

namespace bedshear {

// Exact state for restart: everything an effect needs to continue bit-for-bit.
class StateWriter {
 public:
  virtual ~StateWriter() = default;
  virtual void put(const std::string& name, const std::vector<double>& data) = 0;
  virtual void put(const std::string& name, const std::vector<std::int64_t>& data) = 0;
};

class StateReader {
 public:
  virtual ~StateReader() = default;
  virtual std::vector<double> get_real(const std::string& name) const = 0;
  virtual std::vector<std::int64_t> get_int(const std::string& name) const = 0;
  virtual bool has(const std::string& name) const = 0;
};

// A named array for output: `shape` rows x columns (columns 1 for a scalar per row).
struct Dataset {
  std::string name;  // e.g. "contacts/force_normal"
  std::string unit;
  std::vector<double> data;
  std::vector<std::size_t> shape;
  std::string doc;
};

}  // namespace bedshear
