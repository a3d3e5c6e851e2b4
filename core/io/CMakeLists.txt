# io: HDF5 output and checkpoints (in progress)
