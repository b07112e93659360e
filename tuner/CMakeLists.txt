# The main job: candidate sweep, JOD budget, LOD swap tables, RD curves.
jodtune_module(tuner DEPS jodtune_lod jodtune_codecs jodtune_metric jodtune_retarget jodtune_core
               TBB::tbb nlohmann_json::nlohmann_json)
