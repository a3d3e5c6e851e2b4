#pragma once
// Every output file reaches the disk through here: written whole to `<path>.partial`, each
// write(2) and the close(2) checked, then renamed into place. A full disk or any other write
// failure therefore leaves the previous file (or none) and never half of one; the temporary is
// removed and IoError names the file (and says so when the disk is full).
#include <string>
#include <string_view>

namespace bedshear {

void write_atomically(const std::string& path, std::string_view bytes);

}  // namespace bedshear
