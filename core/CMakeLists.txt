# Mesh type, readers, writers, cleaning and topology facts shared by every module.
# Draco is here because .glb/.gltf/.drc reading and writing go through Draco's own code.
# libpng, libjpeg and libwebp decode the textures of glTF assets and write rendered views (image_codec).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
jodtune_module(core DEPS Eigen3::Eigen draco::draco CGAL::CGAL TBB::tbb nlohmann_json::nlohmann_json
               PNG::PNG JPEG::JPEG PkgConfig::WEBP)
