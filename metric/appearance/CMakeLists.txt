# The appearance metric of Nehmé et al. (light-material interaction), with its Lebedev quadrature.
jodtune_module(metric_appearance DEPS jodtune_metric_geometry jodtune_core TBB::tbb Eigen3::Eigen)
