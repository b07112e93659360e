# Draco encoding/decoding and the .drc/.glb containers; image candidates through libvips;
# EXT_meshopt_compression encoding (meshoptimizer).
find_package(PkgConfig REQUIRED)
pkg_check_modules(VIPS REQUIRED IMPORTED_TARGET vips-cpp)
jodtune_module(codecs DEPS jodtune_core draco::draco meshoptimizer::meshoptimizer TBB::tbb PkgConfig::VIPS)
