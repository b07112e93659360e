# Offscreen renders of assets and meshes (Embree 3 ray casting, shading here) for image metrics.
find_package(embree 3 REQUIRED)
jodtune_module(render DEPS jodtune_core embree TBB::tbb)
