# Perceptual and geometric mesh-distance metrics.
jodtune_module(metric DEPS jodtune_core CGAL::CGAL TBB::tbb Eigen3::Eigen)
