#include "tuner/tune_output.h"

#include <algorithm>
#include <cmath>

#include "core/file_bytes.h"
#include "core/mesh_io.h"
#include "tuner/animation_report.h"
#include "tuner/asset_report.h"
#include "tuner/decode_cost.h"
#include "tuner/report.h"

namespace jt::tuner {

namespace {

// Each tuned primitive of the chosen candidate scored alone with the geometric metrics, at the
// asset's viewing, to say which primitive is worst. (With one primitive that is the asset's JOD.)
void score_primitives(const AssetSource& source, std::size_t level, const TuneRun& run,
                      const TuneOptions& options, AssetOutcome& asset) {
  const MetricChoice choice =
      options.grid.metric == MetricChoice::Cvvdp ? MetricChoice::Both : options.grid.metric;
  const auto pairs = source.primitive_pairs(level, run.chosen_options());
  const CandidateRecord& chosen = run.result.candidates[*run.result.chosen];
  double worst = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i].reference.faces.empty() || pairs[i].candidate.faces.empty()) continue;
    const ReferenceScorer scorer(pairs[i].reference, choice);
    const MetricValues v = scorer.measure(pairs[i].candidate);
    const retarget::CandidateKind kind =
        chosen.ratio >= 1.0 ? retarget::CandidateKind::Quantization : retarget::CandidateKind::Both;
    const Judgement j = judge(v, kind, run.result.viewing, options.grid.distance_model,
                              options.grid.params ? options.grid.params->types : retarget::TypeTable{},
                              options.grid.params ? &options.grid.params->table : nullptr);
    PrimitiveOutcome& p = asset.primitives[i];
    p.jod = j.jod;
    if (std::isfinite(v.msdm2)) p.msdm2 = v.msdm2;
    if (std::isfinite(v.fmpd)) p.fmpd = v.fmpd;
    if (!asset.worst_primitive || j.jod < worst) {
      worst = j.jod;
      asset.worst_primitive = i;
    }
  }
}

// The input file as it came: byte for byte when it is a .glb written as a .glb; otherwise
// serialized again with nothing replaced (a .gltf's buffers and images beside it).
std::size_t write_input_unchanged(const AssetSource& source, const std::string& input_path,
                                  const std::string& out) {
  if (lower_extension(input_path) == "glb" && lower_extension(out) == "glb") {
    const std::string bytes = read_file_bytes(input_path);
    write_file_atomically(out, bytes);
    return bytes.size();
  }
  return source.write_unchanged(out);
}

}  // namespace

TuneOutput finish_tune(const TuneInput& input, const std::string& input_path, const TuneOptions& options,
                       const TuneRun& run, const std::string& out, bool ship) {
  TuneOutput o;
  const TuneResult& r = run.result;
  o.report = tune_report(input_facts(input_path, input.loaded), options, r);
  const auto* asset_source = dynamic_cast<const AssetSource*>(&run.grid->source());
  if (asset_source && r.chosen) {
    const std::size_t level = r.candidate_index[*r.chosen].level;
    o.asset = asset_source->describe(level, run.chosen_options(),
                                     r.images ? r.images->slots() : ImageReplacements{});
    AssetOutcome& a = *o.asset;
    if (r.images) {
      a.images = r.images->images;
      a.images_judged = r.images->judged;
      a.images_encoded = r.images->encoded;
      a.images_seconds = r.images->seconds;
      a.images_rendered_jod = r.images->rendered_jod;
      a.keep_file_bytes = r.images->keep_file_bytes;
      a.images_note = r.images->note;
    } else {
      a.images = kept_images(asset_source->asset(), options.images.mode == ImageMode::Keep
                                                        ? "kept: images are kept as read (image mode keep)"
                                                        : "kept: no candidate within budget to build on");
    }
    if (o.asset->primitives.size() > 1) score_primitives(*asset_source, level, run, options, *o.asset);
  }
  // Never larger than the input (unless a codec was forced): the input itself is a candidate with
  // nothing lost (its own geometry is the reference), so a larger choice loses to it.
  // (Only for a choice that is shipped: a failed search writes nothing and reports its best.)
  bool keep_input = false;
  // The chosen file's bytes with its animations as the animation search chose them.
  const std::size_t chosen_bytes = !o.asset                               ? 0
                                   : r.animations && r.animations->chosen ? r.animations->file_bytes
                                                                          : o.asset->output_bytes;
  if (o.asset && ship && options.grid.encode.codec == codecs::CodecChoice::Auto &&
      chosen_bytes > o.asset->input_bytes) {
    keep_input = true;
    std::vector<ImageOutcome> images =
        kept_images(asset_source->asset(), "kept: the input is written unchanged");
    o.asset = asset_source->describe_unchanged(run.chosen_options());
    o.asset->images = std::move(images);
    o.asset->kept_input = true;
    o.asset->kept_input_reason =
        std::string(r.within_budget ? "the best candidate within budget (" : "the best-effort candidate (") +
        std::to_string(chosen_bytes) + " bytes) is larger than the input (" +
        std::to_string(o.asset->input_bytes) + " bytes): the input is written unchanged";
  }
  if (!out.empty() && ship && r.chosen) {
    o.written_bytes =
        keep_input ? write_input_unchanged(*asset_source, input_path, out) : run.write_chosen(out);
    if (o.asset) o.asset->output_bytes = o.written_bytes;
  }
  // The decoding cost of what was written, measured on the file itself.
  if (o.asset && (o.written_bytes || keep_input)) {
    const DecodeSeconds d = o.written_bytes ? measure_decode_seconds(read_gltf_asset(out))
                                            : measure_decode_seconds(asset_source->asset());
    o.asset->decode_seconds_draco = d.draco;
    o.asset->decode_seconds_meshopt = d.meshopt;
    o.asset->decode_measured_on = std::string(o.written_bytes ? "the written file" : "the input file") +
                                  ": " + std::to_string(d.draco_streams) + " Draco streams, " +
                                  std::to_string(d.meshopt_views) +
                                  " meshopt views, the libraries' decoders, fastest of 5";
  }
  o.report["warnings"] = input_warnings(input);
  if (o.asset) {
    AssetOutcome& a = *o.asset;
    a.other_bytes = a.output_bytes - std::min(a.output_bytes, a.image_bytes + a.geometry_bytes_out);
    o.report["asset"] = asset_json(a);
    add_animation_report(o.report["asset"],
                         keep_input
                             ? kept_animations(asset_source->asset(), "kept: the input is written unchanged")
                             : animation_result(r, asset_source->asset(), options));
  }
  return o;
}

}  // namespace jt::tuner
