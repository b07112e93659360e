# Draco encoding/decoding and the .drc/.glb containers; EXT_meshopt_compression encoding (meshoptimizer).
jodtune_module(codecs DEPS jodtune_core draco::draco meshoptimizer::meshoptimizer TBB::tbb)
