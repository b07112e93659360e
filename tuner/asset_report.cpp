#include "tuner/asset_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace jt::tuner {

namespace {
nlohmann::json bits_or_null(int bits) { return bits ? nlohmann::json(bits) : nlohmann::json(nullptr); }

double saved_percent(std::size_t before, std::size_t after) {
  return before ? 100.0 * (double(before) - double(after)) / double(before) : 0.0;
}
}  // namespace

nlohmann::json image_outcome_json(const ImageOutcome& i) {
  auto side = [](const ImageSide& s) {
    return nlohmann::json{
        {"width", s.width}, {"height", s.height}, {"mime_type", s.mime}, {"bytes", s.bytes}};
  };
  return {{"image", i.image},
          {"uses", i.uses},
          {"in", side(i.in)},
          {"out", side(i.out)},
          {"kept", i.kept},
          {"encoder", i.kept ? nlohmann::json(nullptr) : nlohmann::json(i.encoder)},
          {"quality", i.quality ? nlohmann::json(i.quality) : nlohmann::json(nullptr)},
          {"scale", i.scale},
          {"psnr_db", i.psnr && std::isfinite(*i.psnr) ? nlohmann::json(*i.psnr) : nlohmann::json(nullptr)},
          {"candidates", i.candidates},
          {"judged", i.judged},
          {"reason", i.reason}};
}

nlohmann::json asset_json(const AssetOutcome& o) {
  nlohmann::json prims = nlohmann::json::array();
  for (const PrimitiveOutcome& p : o.primitives) {
    nlohmann::json bits = nlohmann::json::object();
    for (const AttributeChoice& c : p.attribute_bits)
      bits[c.semantic] = {
          {"bits", c.bits ? nlohmann::json(c.bits) : nlohmann::json("lossless")},
          {"rule", c.rule},
          {"max_error", c.bits ? nlohmann::json(c.max_error) : nlohmann::json(0.0)},
          {"unit", c.unit},
          {"meshopt",
           {{"bits", c.meshopt.bits ? nlohmann::json(c.meshopt.bits) : nlohmann::json("lossless")},
            {"max_error", c.meshopt.bits ? c.meshopt.max_error : 0.0}}}};
    prims.push_back(
        {{"mesh", p.mesh},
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
         {"qg",
          p.tuned ? (p.qg ? nlohmann::json(p.qg) : nlohmann::json("lossless")) : nlohmann::json(nullptr)},
         {"attribute_bits", bits},
         {"bytes_in", p.bytes_in},
         {"bytes_out", p.bytes_out},
         {"codec", p.codec},
         {"codec_note", p.codec_note.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.codec_note)},
         {"codec_bytes",
          {{"draco", p.draco_bytes ? nlohmann::json(p.draco_bytes) : nlohmann::json(nullptr)},
           {"meshopt", p.meshopt_bytes ? nlohmann::json(p.meshopt_bytes) : nlohmann::json(nullptr)},
           {"input", p.input_bytes ? nlohmann::json(p.input_bytes) : nlohmann::json(nullptr)}}},
         {"decode_seconds", p.decode_seconds},
         {"jod", p.jod ? nlohmann::json(*p.jod) : nlohmann::json(nullptr)},
         {"msdm2", p.msdm2 ? nlohmann::json(*p.msdm2) : nlohmann::json(nullptr)},
         {"fmpd", p.fmpd ? nlohmann::json(*p.fmpd) : nlohmann::json(nullptr)}});
  }
  nlohmann::json images = nlohmann::json::array();
  for (const ImageOutcome& i : o.images) images.push_back(image_outcome_json(i));
  nlohmann::json search = nullptr;
  if (o.images_judged)
    search = {
        {"judged", *o.images_judged},
        {"encoded", o.images_encoded ? nlohmann::json(*o.images_encoded) : nlohmann::json(nullptr)},
        {"seconds", o.images_seconds ? nlohmann::json(*o.images_seconds) : nlohmann::json(nullptr)},
        {"rendered_jod",
         o.images_rendered_jod ? nlohmann::json(*o.images_rendered_jod) : nlohmann::json(nullptr)},
        {"keep_file_bytes", o.keep_file_bytes ? nlohmann::json(*o.keep_file_bytes) : nlohmann::json(nullptr)},
        {"note", o.images_note}};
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
      {"image_bytes_in", o.image_bytes_in},
      {"image_bytes_out", o.image_bytes},
      {"images", images},
      {"image_search", search},
      {"geometry_bytes_in", o.geometry_bytes_in},
      {"geometry_bytes_out", o.geometry_bytes_out},
      {"other_bytes", o.other_bytes},
      {"codec",
       {{"choice", o.codec_choice},
        {"primitives", o.codec_counts},
        {"rule",
         o.codec_choice == "auto"
             ? "per primitive the fewest bytes of draco, meshopt and its encoding as read; the file no "
               "larger than the input"
             : "forced: every tuned primitive " + o.codec_choice +
                   " where the codec takes it (codec_note says where not)"}}},
      {"decode_seconds",
       {{"draco", o.decode_seconds_draco},
        {"meshopt", o.decode_seconds_meshopt},
        {"measured_on", o.decode_measured_on}}},
      {"kept_input", o.kept_input},
      {"kept_input_reason", o.kept_input ? nlohmann::json(o.kept_input_reason) : nlohmann::json(nullptr)},
      {"primitives", prims}};
}

std::string asset_summary(const AssetOutcome& o) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "asset: file %zu -> %zu bytes (%.1f%% saved); geometry %zu -> %zu bytes (%.1f%% saved); "
                "images %zu -> %zu bytes%s\n",
                o.input_bytes, o.output_bytes, saved_percent(o.input_bytes, o.output_bytes),
                o.geometry_bytes_in, o.geometry_bytes_out,
                saved_percent(o.geometry_bytes_in, o.geometry_bytes_out), o.image_bytes_in, o.image_bytes,
                o.image_bytes == o.image_bytes_in ? " (kept)" : "");
  out << buf;
  if (o.kept_input) out << "  " << o.kept_input_reason << "\n";
  std::string counts;
  for (const auto& [codec, n] : o.codec_counts)
    counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + codec;
  std::snprintf(buf, sizeof buf, "  codec %s: primitives %s; decoding %.2f ms Draco, %.2f ms meshopt\n",
                o.codec_choice.c_str(), counts.c_str(), 1e3 * o.decode_seconds_draco,
                1e3 * o.decode_seconds_meshopt);
  out << buf;
  if (o.images_rendered_jod) {
    std::snprintf(
        buf, sizeof buf,
        "  images: whole asset rendered JOD %.3f with them; %zu combinations rendered, %zu candidates "
        "encoded, %.1f s\n",
        *o.images_rendered_jod, o.images_judged.value_or(0), o.images_encoded.value_or(0),
        o.images_seconds.value_or(0.0));
    out << buf;
  }
  for (const ImageOutcome& i : o.images) {
    std::string uses;
    for (const std::string& u : i.uses) uses += (uses.empty() ? "" : ", ") + u;
    if (i.kept) {
      std::snprintf(buf, sizeof buf, "  image %zu (%s): %ux%u %s %zu bytes; ", i.image,
                    uses.empty() ? "unused" : uses.c_str(), i.in.width, i.in.height, i.in.mime.c_str(),
                    i.in.bytes);
      out << buf << i.reason << "\n";
    } else {
      std::snprintf(buf, sizeof buf, "  image %zu (%s): %ux%u %s %zu -> %ux%u %s", i.image, uses.c_str(),
                    i.in.width, i.in.height, i.in.mime.c_str(), i.in.bytes, i.out.width, i.out.height,
                    i.encoder.c_str());
      out << buf;
      if (i.quality) out << " q" << i.quality;
      out << " " << i.out.bytes << " bytes\n";
    }
  }
  for (const PrimitiveOutcome& p : o.primitives) {
    if (!p.tuned)
      out << "  mesh " << p.mesh << " primitive " << p.primitive << " kept as it was: " << p.reason << "\n";
    if (p.tuned && !p.codec_note.empty())
      out << "  mesh " << p.mesh << " primitive " << p.primitive << ": " << p.codec_note << "\n";
    if (p.tuned && p.draco_input)
      out << "  mesh " << p.mesh << " primitive " << p.primitive
          << " was Draco-compressed already: the reference is the decoded input\n";
  }
  return out.str();
}

}  // namespace jt::tuner
