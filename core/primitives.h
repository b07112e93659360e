// Procedural meshes: the analytic surfaces tests check curvature on, and demo inputs.
#pragma once

#include "core/mesh.h"

namespace jt {

// Icosahedron subdivided `levels` times (20·4^levels faces), vertices on the sphere of `radius`.
Mesh make_icosphere(double radius, int levels);
// n×n quads (2n² triangles) covering [0,size]² in the z = 0 plane; an open disc-like surface.
Mesh make_grid_plane(int n, double size);
// Open cylinder of `radius` and `height` along z: `around` segments, `along` rows of quads.
Mesh make_cylinder(double radius, double height, int around, int along);
// Torus with major radius R and minor radius r, closed, genus 1.
Mesh make_torus(double R, double r, int around, int tube);

}  // namespace jt
