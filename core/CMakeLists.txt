# Mesh type, readers, writers, cleaning and topology facts shared by every module.
# Draco is here because .glb/.gltf/.drc reading and writing go through Draco's own code.
# meshoptimizer decodes EXT_meshopt_compression buffer views (core/meshopt_views.h).
# libpng, libjpeg, libwebp and libheif (AVIF) decode the textures of glTF assets and write rendered
# views (image_codec).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
pkg_check_modules(HEIF REQUIRED IMPORTED_TARGET libheif)
jodtune_module(core DEPS Eigen3::Eigen draco::draco meshoptimizer::meshoptimizer CGAL::CGAL TBB::tbb
               nlohmann_json::nlohmann_json PNG::PNG JPEG::JPEG PkgConfig::WEBP PkgConfig::HEIF)

# The display models (core/display_model.h): ColorVideoVDP's display_models.json, compiled in.
set(display_models_json ${CMAKE_CURRENT_SOURCE_DIR}/data/display_models.json)
set(display_models_embedded ${CMAKE_CURRENT_BINARY_DIR}/display_models_embedded.cpp)
add_custom_command(
  OUTPUT ${display_models_embedded}
  COMMAND ${CMAKE_COMMAND} -DJSON=${display_models_json} -DOUT=${display_models_embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_display_models.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed_display_models.cmake ${display_models_json}
  COMMENT "Embedding the display models")
target_sources(jodtune_core PRIVATE ${display_models_embedded})
