# MSDM2 (Lavoué 2011), as MEPP2's MSDM2 filter computes it.
jodtune_module(metric_msdm2 DEPS jodtune_metric_geometry jodtune_core TBB::tbb)
