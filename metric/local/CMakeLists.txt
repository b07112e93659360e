# Local distortion maps of Guo et al. 2015: the 12 per-vertex attributes, their differences at the
# test vertices' projections, Gaussian averaging, and maps named by attribute or catalog metric.
jodtune_module(metric_local DEPS jodtune_metric_catalog jodtune_metric_geometry jodtune_core TBB::tbb Eigen3::Eigen)
