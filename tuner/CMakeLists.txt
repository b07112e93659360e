# The main job: candidate sweep, JOD budget, LOD swap tables, RD curves.
jodtune_module(tuner DEPS jodtune_lod jodtune_codecs jodtune_metric jodtune_retarget jodtune_core
               TBB::tbb nlohmann_json::nlohmann_json)
# The page --html writes inlines three.js from the source tree's tools/web/node_modules.
set_source_files_properties(html_report.cpp PROPERTIES
  COMPILE_DEFINITIONS "JODTUNE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
