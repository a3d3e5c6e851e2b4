#include "common/MemoryBudget.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

#include "common/Error.hpp"

namespace bedshear {

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

std::string format_bytes(double bytes) {
  if (!std::isfinite(bytes)) return fmt::format("{:g} B", bytes);
  const char* unit[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int k = 0;
  while (bytes >= 1000 && k < 6) {
    bytes /= 1000;
    ++k;
  }
  return fmt::format("{:.3g} {}", bytes, unit[k]);
}

void check_memory(double bytes, const std::string& where, const std::string& what,
                  const std::string& remedy) {
  const double have = physical_memory_bytes();
  if (std::isfinite(bytes) && (have <= 0 || bytes <= have)) return;
  const std::string need = std::isfinite(bytes) ? "at least " + format_bytes(bytes)
                                                : std::string("more memory than any machine has");
  throw InputError(
      where, fmt::format("{} would need {} (this machine has {})", what, need, format_bytes(have)),
      remedy);
}

}  // namespace bedshear
