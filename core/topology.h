// Topology facts `jodtune info` reports and the later modules check (boundaries, manifoldness,
// components). Sort-based edge lists and union-find: no maps, linear memory.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace jt {

struct TopologyFacts {
  std::size_t edges = 0;                  // distinct undirected edges
  std::size_t boundary_edges = 0;         // edges with one face
  std::size_t non_manifold_edges = 0;     // edges with more than two faces
  std::size_t non_manifold_vertices = 0;  // vertices whose faces do not form one edge-connected fan
  std::size_t components = 0;             // connected pieces (vertices linked through faces)
  std::size_t isolated_vertices = 0;      // vertices no face uses (0 after load_mesh's cleaning)
};

TopologyFacts topology_facts(const Mesh& mesh);

// Component label per vertex, labels 0..count-1 in order of first vertex; returns count.
// A vertex no face uses is a component of its own.
std::size_t connected_components(const Mesh& mesh, std::vector<std::uint32_t>& vertex_component);

// 1 for each vertex on a boundary edge (an edge with exactly one face), else 0.
std::vector<std::uint8_t> boundary_vertex_flags(const Mesh& mesh);

}  // namespace jt
