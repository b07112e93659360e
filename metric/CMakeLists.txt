# Mesh metrics, one static library per method folder; the catalog (catalog.h, here) is the one entry
# point by name and links every method. Dependencies (all -> geometry -> core):
#   geometry    shared machinery: adjacency, curvature tensor, closest points, Laplacians, colour maps
#   msdm2, fmpd, appearance, classic   one method (or family) each
#   catalog     -> msdm2, fmpd, appearance, classic
#   local       -> catalog (a named local map may be any catalog metric's per-vertex map)
add_subdirectory(geometry)
add_subdirectory(msdm2)
add_subdirectory(fmpd)
add_subdirectory(appearance)
add_subdirectory(classic)
jodtune_module(metric_catalog DEPS jodtune_metric_msdm2 jodtune_metric_fmpd jodtune_metric_appearance
               jodtune_metric_classic jodtune_metric_geometry jodtune_core)
add_subdirectory(local)
