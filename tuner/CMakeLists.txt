# The main job: candidate sweep, JOD budget, LOD swap tables, RD curves.
# It scores with MSDM2, FMPD, the appearance metric and ColorVideoVDP directly, not through the
# catalog; calibrate fits with retarget/study.
jodtune_module(tuner DEPS jodtune_lod jodtune_codecs jodtune_metric_msdm2 jodtune_metric_fmpd
               jodtune_metric_appearance jodtune_metric_geometry jodtune_cvvdp jodtune_render
               jodtune_retarget_study jodtune_retarget jodtune_core TBB::tbb nlohmann_json::nlohmann_json)
# The page --html writes inlines three.js from the source tree's tools/web/node_modules.
set_source_files_properties(html_report.cpp PROPERTIES
  COMPILE_DEFINITIONS "JODTUNE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
