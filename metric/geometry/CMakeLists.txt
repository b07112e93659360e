# What the metrics share: vertex adjacency, sphere walks, the normal-cycle curvature tensor, closest
# points on a surface (CGAL AABB tree), corner geometry and the Laplacians built on it, colour maps.
jodtune_module(metric_geometry DEPS jodtune_core CGAL::CGAL TBB::tbb Eigen3::Eigen)
