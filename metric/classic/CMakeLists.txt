# The metrics compared in Lavoué & Corsini 2010: Hausdorff and MRMS (METRO sampling), vertex RMS,
# GL1/GL2 (Karni & Gotsman), MSDM, 3DWPM1/3DWPM2 (Corsini et al.), SF (Bian et al.).
jodtune_module(metric_classic DEPS jodtune_metric_geometry jodtune_core TBB::tbb Eigen3::Eigen)
