# QEM simplification and chains of levels of detail.
jodtune_module(lod DEPS jodtune_core OpenMeshCore OpenMeshTools TBB::tbb)
# OpenMesh's VectorT leaves its coordinates uninitialized by design (speed), which GCC reports when
# its property arrays grow; the warning is about OpenMesh's headers, not about this code.
target_compile_options(jodtune_lod PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
