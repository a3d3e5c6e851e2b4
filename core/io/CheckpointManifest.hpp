#pragma once
// A checkpoint's last dataset, "manifest": every other dataset of the file with its number of
// values. Each effect reads some of its state only when present (so that checkpoints of earlier
// versions restore); against the manifest, a dataset lost or shortened since is refused instead
// of restarting silently, and not bit-for-bit. A file without one is an earlier version's.
#include "io/Hdf5.hpp"

namespace bedshear {

void write_manifest(h5::File& f);

// IoError naming the first dataset missing, of another length, or not listed.
void check_manifest(const h5::File& f);

}  // namespace bedshear
