# Mesh type, readers, writers, cleaning and topology facts shared by every module.
# Draco is here because .glb/.gltf/.drc reading and writing go through Draco's own code.
jodtune_module(core DEPS Eigen3::Eigen draco::draco CGAL::CGAL TBB::tbb nlohmann_json::nlohmann_json)
