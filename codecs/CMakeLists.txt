# Draco encoding/decoding and the .drc/.glb containers.
jodtune_module(codecs DEPS jodtune_core draco::draco TBB::tbb)
