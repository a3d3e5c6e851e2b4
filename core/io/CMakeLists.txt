add_library(bedshear_io AtomicWrite.cpp Hdf5.cpp Checkpoint.cpp CheckpointManifest.cpp RunOutput.cpp
  OutputFolder.cpp Trajectories.cpp Xdmf.cpp SnapshotReader.cpp SnapshotWriter.cpp Progress.cpp)
add_library(bedshear::io ALIAS bedshear_io)
target_link_libraries(bedshear_io PUBLIC bedshear::sim bedshear_hdf5 PRIVATE bedshear_warnings)
