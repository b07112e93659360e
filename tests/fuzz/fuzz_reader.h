// Shared body of the reader fuzz targets: parse the bytes as one format, and when they load, run
// the topology facts too, so a reader that lets an inconsistent mesh through is caught there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/mesh_io.h"
#include "core/topology.h"

inline int fuzz_reader(const char* format, const std::uint8_t* data, std::size_t size) {
  try {
    const jt::LoadedMesh loaded =
        jt::parse_mesh(std::string_view(reinterpret_cast<const char*>(data), size), format, "fuzz-input");
    const jt::TopologyFacts facts = jt::topology_facts(loaded.mesh);
    if (facts.isolated_vertices != 0) __builtin_trap();  // cleaning must leave every vertex used
  } catch (const jt::MeshIoError&) {
    // Rejected cleanly: the outcome bad input should have.
  }
  return 0;
}
