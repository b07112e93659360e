# QEM simplification and chains of levels of detail.
jodtune_module(lod DEPS jodtune_core OpenMeshCore OpenMeshTools TBB::tbb)
