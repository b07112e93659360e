#include "tuner/tune_output.h"

#include <algorithm>

#include "tuner/asset_report.h"
#include "tuner/report.h"

namespace jt::tuner {

TuneOutput finish_tune(const TuneInput& input, const std::string& input_path, const TuneOptions& options,
                       const TuneRun& run, const std::string& out, bool ship) {
  TuneOutput o;
  const TuneResult& r = run.result;
  o.report = tune_report(input_facts(input_path, input.loaded), options, r);
  const auto* asset_source = dynamic_cast<const AssetSource*>(&run.grid->source());
  if (asset_source && r.chosen)
    o.asset = asset_source->describe(r.candidate_index[*r.chosen].level, run.chosen_options());
  if (!out.empty() && ship && r.chosen) {
    o.written_bytes = run.write_chosen(out);
    if (o.asset) o.asset->output_bytes = o.written_bytes;
  }
  if (o.asset) {
    AssetOutcome& a = *o.asset;
    a.other_bytes = a.output_bytes - std::min(a.output_bytes, a.image_bytes + a.geometry_bytes_out);
    o.report["asset"] = asset_json(a);
  }
  return o;
}

}  // namespace jt::tuner
