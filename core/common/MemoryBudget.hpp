#pragma once
// Sizes a scene asks for are checked against the machine's memory before anything is allocated,
// so that `count = 1e9` or a 4096 x 4096 grid is refused with the memory it would need instead
// of failing (or swapping) half-way through building the run.
#include <string>

namespace bedshear {

// Bytes of physical memory of this machine (0 when unknown: then nothing is refused).
double physical_memory_bytes();

// Throws InputError at `where` when `bytes` (computed in double, so it cannot overflow) is not
// finite or exceeds the physical memory; the message says how much `what` would need.
void check_memory(double bytes, const std::string& where, const std::string& what,
                  const std::string& remedy);

// "3.2 GB", "512 kB".
std::string format_bytes(double bytes);

}  // namespace bedshear
