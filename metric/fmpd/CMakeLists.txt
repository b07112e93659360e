# FMPD (Wang, Torkhani & Montanvert 2012), as the authors' MATLAB code computes it.
jodtune_module(metric_fmpd DEPS jodtune_metric_geometry jodtune_core TBB::tbb Eigen3::Eigen)
