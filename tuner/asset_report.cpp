#include "tuner/asset_report.h"

#include <cstdio>
#include <sstream>

namespace jt::tuner {

namespace {
nlohmann::json bits_or_null(int bits) { return bits ? nlohmann::json(bits) : nlohmann::json(nullptr); }

double saved_percent(std::size_t before, std::size_t after) {
  return before ? 100.0 * (double(before) - double(after)) / double(before) : 0.0;
}
}  // namespace

nlohmann::json asset_json(const AssetOutcome& o) {
  nlohmann::json prims = nlohmann::json::array();
  for (const PrimitiveOutcome& p : o.primitives) {
    nlohmann::json bits = nlohmann::json::object();
    for (const AttributeChoice& c : p.attribute_bits)
      bits[c.semantic] = {{"bits", c.bits ? nlohmann::json(c.bits) : nlohmann::json("lossless")},
                          {"rule", c.rule},
                          {"max_error", c.bits ? nlohmann::json(c.max_error) : nlohmann::json(0.0)},
                          {"unit", c.unit}};
    prims.push_back({{"mesh", p.mesh},
                     {"primitive", p.primitive},
                     {"name", p.name},
                     {"tuned", p.tuned},
                     {"reason", p.tuned ? nlohmann::json(nullptr) : nlohmann::json(p.reason)},
                     {"reference", p.draco_input ? "the decoded Draco input" : "the input"},
                     {"faces_in", p.faces_in},
                     {"faces_out", p.faces_out},
                     {"vertices_in", p.vertices_in},
                     {"vertices_out", p.vertices_out},
                     {"qp", bits_or_null(p.qp)},
                     {"qn", bits_or_null(p.qn)},
                     {"qt", bits_or_null(p.qt)},
                     {"qc", bits_or_null(p.qc)},
                     {"qg", p.tuned ? (p.qg ? nlohmann::json(p.qg) : nlohmann::json("lossless"))
                                    : nlohmann::json(nullptr)},
                     {"attribute_bits", bits},
                     {"bytes_in", p.bytes_in},
                     {"bytes_out", p.bytes_out},
                     {"jod", p.jod ? nlohmann::json(*p.jod) : nlohmann::json(nullptr)},
                     {"msdm2", p.msdm2 ? nlohmann::json(*p.msdm2) : nlohmann::json(nullptr)},
                     {"fmpd", p.fmpd ? nlohmann::json(*p.fmpd) : nlohmann::json(nullptr)}});
  }
  return {
      {"input_bytes", o.input_bytes},
      {"qp_meaning",
       "position bits over the asset's largest world-space bounding-box side, one grid for every primitive"},
      {"position_step", o.position_step},
      {"jod_rule",
       "the asset's JOD is its merged world-space mesh's; each primitive's own is for information"},
      {"worst_primitive", o.worst_primitive ? nlohmann::json(*o.worst_primitive) : nlohmann::json(nullptr)},
      {"output_bytes", o.output_bytes},
      {"image_bytes", o.image_bytes},
      {"geometry_bytes_in", o.geometry_bytes_in},
      {"geometry_bytes_out", o.geometry_bytes_out},
      {"other_bytes", o.other_bytes},
      {"primitives", prims}};
}

std::string asset_summary(const AssetOutcome& o) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "asset: file %zu -> %zu bytes (%.1f%% saved); geometry %zu -> %zu bytes (%.1f%% saved); "
                "images %zu bytes kept\n",
                o.input_bytes, o.output_bytes, saved_percent(o.input_bytes, o.output_bytes),
                o.geometry_bytes_in, o.geometry_bytes_out,
                saved_percent(o.geometry_bytes_in, o.geometry_bytes_out), o.image_bytes);
  out << buf;
  for (const PrimitiveOutcome& p : o.primitives) {
    if (!p.tuned)
      out << "  mesh " << p.mesh << " primitive " << p.primitive << " kept as it was: " << p.reason << "\n";
    if (p.tuned && p.draco_input)
      out << "  mesh " << p.mesh << " primitive " << p.primitive
          << " was Draco-compressed already: the reference is the decoded input\n";
  }
  return out.str();
}

}  // namespace jt::tuner
