#include "core/primitive_weld.h"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace jt {

PrimitiveGeometry merge_identical_vertices(const PrimitiveGeometry& g) {
  const std::size_t n = g.num_vertices();
  std::size_t width = 0;
  for (const VertexAttribute& a : g.attributes) width += a.components;
  // One flat row of floats per vertex, so vertices compare with one memcmp (bitwise: -0 and 0 or
  // two NaN payloads stay apart, which is what "identical" must mean for a lossless merge).
  std::vector<float> rows(n * width);
  std::size_t column = 0;
  for (const VertexAttribute& a : g.attributes) {
    for (std::size_t v = 0; v < n; ++v)
      std::memcpy(&rows[v * width + column], a.at(v), sizeof(float) * a.components);
    column += a.components;
  }
  const auto row = [&](std::uint32_t v) { return rows.data() + std::size_t(v) * width; };
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const int c = std::memcmp(row(a), row(b), sizeof(float) * width);
    return c < 0 || (c == 0 && a < b);
  });
  // Each vertex points at the first (lowest-numbered) copy of its row.
  std::vector<std::uint32_t> representative(n);
  for (std::size_t i = 0; i < n; ++i)
    representative[order[i]] =
        i > 0 && std::memcmp(row(order[i]), row(order[i - 1]), sizeof(float) * width) == 0
            ? representative[order[i - 1]]
            : order[i];
  constexpr std::uint32_t kUnset = 0xffffffffu;
  std::vector<std::uint32_t> renumber(n, kUnset);
  PrimitiveGeometry out;
  out.attributes.reserve(g.attributes.size());
  for (const VertexAttribute& a : g.attributes) {
    VertexAttribute copy = a;
    copy.values.clear();
    out.attributes.push_back(std::move(copy));
  }
  out.indices.resize(g.indices.size());
  std::uint32_t next = 0;
  for (std::size_t k = 0; k < g.indices.size(); ++k) {
    const std::uint32_t r = representative[g.indices[k]];
    if (renumber[r] == kUnset) {
      renumber[r] = next++;
      for (std::size_t i = 0; i < g.attributes.size(); ++i) {
        const float* p = g.attributes[i].at(r);
        out.attributes[i].values.insert(out.attributes[i].values.end(), p, p + g.attributes[i].components);
      }
    }
    out.indices[k] = renumber[r];
  }
  return out;
}

}  // namespace jt
