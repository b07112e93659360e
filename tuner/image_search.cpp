#include "tuner/image_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

#include "codecs/image_uses.h"
#include "core/gltf_materials.h"
#include "tuner/image_candidate_set.h"
#include "tuner/image_materials.h"

namespace jt::tuner {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

ImageSide side_of(const AssetImage& image) {
  return {image.width, image.height, image.mime, image.bytes.size()};
}

bool decodable(const std::string& mime) {
  return mime == "image/png" || mime == "image/jpeg" || mime == "image/webp" || mime == "image/avif";
}

// For each image, the image a texture draws instead of it when it is only some texture's
// alternative (a PNG kept for viewers without EXT_texture_webp): -1 when it is drawn or unused.
std::vector<long> drawn_instead(const GltfAsset& asset) {
  std::vector<long> instead(asset.images.size(), -1);
  std::vector<char> drawn(asset.images.size(), 0);
  const auto& textures = asset.doc.contains("textures") ? asset.doc["textures"] : nlohmann::json();
  if (!textures.is_array()) return instead;
  for (std::size_t t = 0; t < textures.size(); ++t) {
    long first = -1;
    for (long c : texture_image_choices(asset.doc, t)) {
      if (c < 0 || std::size_t(c) >= asset.images.size()) continue;
      if (first < 0 && decodable(asset.images[std::size_t(c)].mime)) {
        first = c;
        drawn[std::size_t(c)] = 1;
      } else if (first >= 0 && instead[std::size_t(c)] < 0) {
        instead[std::size_t(c)] = first;
      }
    }
  }
  for (std::size_t i = 0; i < instead.size(); ++i)
    if (drawn[i]) instead[i] = -1;
  return instead;
}

// Judges combinations of a geometry candidate and one candidate per image on the render.
class Judge {
 public:
  Judge(const CandidateGrid& grid, const AssetSource& source, ImageMaterials& materials)
      : grid_(grid), source_(source), materials_(materials) {
    for (std::size_t k = 0; k < grid.rendered_scorer()->cameras().size(); ++k) order_.push_back(k);
  }

  // The rendered JOD of geometry `g` with image i at sets[i].line[choice[i]], judged until it is
  // known to fall below `allowed` (then its JOD is an upper bound and it fails).
  RenderedScore score(const GridIndex& g, const std::vector<ImageCandidateSet>& sets,
                      const std::vector<std::size_t>& choice, double allowed) {
    std::string key = std::to_string(g.level) + "/" + std::to_string(g.qp_index);
    std::vector<ImageMaterials::Swap> swaps;
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const ImageCandidate& c = sets[s].line[choice[s]];
      key += ":" + std::to_string(choice[s]);
      if (!c.keep) swaps.push_back({sets[s].image, std::to_string(choice[s]), &c.image.bytes});
    }
    auto it = cache_.find(key);
    if (it != cache_.end() && (!it->second.stopped_early || it->second.jod < allowed)) return it->second;
    const codecs::Encoded& geometry = encoded(g);
    const render::Scene scene = render::build_scene(
        source_.asset(),
        [&](std::size_t i) -> const PrimitiveGeometry& {
          return source_.asset().primitives[i].tuned ? geometry.primitives[i]
                                                     : source_.asset().primitives[i].geometry;
        },
        materials_.with(swaps));
    RenderedStop stop;
    stop.below_cvvdp = 10.0 + allowed;
    stop.order = order_;
    const RenderedScore s = grid_.rendered_scorer()->score_scene(scene, &stop);
    ++judged_;
    // The view that failed goes first next time: the next combination most likely fails there too.
    if (s.jod < allowed) {
      auto w = std::find(order_.begin(), order_.end(), s.worst_view);
      std::rotate(order_.begin(), w, w + 1);
    }
    cache_[key] = s;
    return s;
  }
  std::size_t judged() const { return judged_; }

 private:
  const codecs::Encoded& encoded(const GridIndex& g) {
    const std::string key = std::to_string(g.level) + "/" + std::to_string(g.qp_index);
    auto it = encoded_.find(key);
    if (it != encoded_.end()) return it->second;
    codecs::EncodeOptions o = grid_.options().encode;
    o.qp = grid_.options().qps[g.qp_index];
    return encoded_.emplace(key, source_.encode(g.level, o)).first->second;
  }

  const CandidateGrid& grid_;
  const AssetSource& source_;
  ImageMaterials& materials_;
  std::vector<std::size_t> order_;
  std::map<std::string, RenderedScore> cache_;
  std::map<std::string, codecs::Encoded> encoded_;
  std::size_t judged_ = 0;
};

// The smallest index in [lo + 1, hi] that passes, given that `hi` passes, assuming that along
// the line passing is monotone (a cheaper candidate that fails means every cheaper one fails).
template <class Passes>
std::size_t bisect(long lo, std::size_t hi, Passes passes) {
  while (long(hi) - lo > 1) {
    const std::size_t mid = std::size_t(lo + (long(hi) - lo) / 2);
    if (passes(mid))
      hi = mid;
    else
      lo = long(mid);
  }
  return hi;
}

}  // namespace

ImageReplacements ImageSearchResult::slots() const { return replacement_slots(replacements, fallback); }

bool ImageSearchResult::any_replaced() const { return jt::any_replaced(replacements); }

std::vector<ImageOutcome> kept_images(const GltfAsset& asset, const std::string& reason) {
  const std::vector<codecs::ImageUse> uses = codecs::image_uses(asset.doc);
  std::vector<ImageOutcome> out(asset.images.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].image = i;
    if (i < uses.size()) out[i].uses = uses[i].labels;
    out[i].in = out[i].out = side_of(asset.images[i]);
    out[i].candidates = 1;
    out[i].reason = reason;
  }
  return out;
}

ImageSearchResult search_images(const CandidateGrid& grid, const AssetSource& source,
                                const std::vector<CandidateRecord>& candidates,
                                const std::vector<GridIndex>& index, std::size_t chosen,
                                const SearchOptions& search, const ImageSearchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const GltfAsset& asset = source.asset();
  ImageSearchResult out;
  out.fallback = options.fallback;
  out.images = kept_images(asset, "");
  out.replacements.resize(asset.images.size());
  out.geometry = out.anchor = chosen;
  codecs::EncodeOptions encode = grid.options().encode;
  auto encode_at = [&](std::size_t c) {
    codecs::EncodeOptions o = encode;
    o.qp = grid.options().qps[index[c].qp_index];
    return o;
  };
  out.keep_file_bytes = out.file_bytes = source.glb_bytes(index[chosen].level, encode_at(chosen), {});
  if (!grid.rendered_scorer() || grid.options().metric != MetricChoice::Cvvdp) {
    for (ImageOutcome& o : out.images)
      o.reason = "kept: the geometric metrics do not see textures (images are judged by the rendered JOD)";
    out.note = "images kept: not judged by the rendered JOD";
    return out;
  }

  // Which images can be searched, and why the others are kept.
  const std::vector<codecs::ImageUse> uses = codecs::image_uses(asset.doc);
  const std::vector<long> instead = drawn_instead(asset);
  std::vector<std::size_t> searchable;
  for (std::size_t i = 0; i < asset.images.size(); ++i) {
    ImageOutcome& o = out.images[i];
    if (i >= uses.size() || !uses[i].used())
      o.reason = "kept: no material uses it";
    else if (!decodable(asset.images[i].mime))
      o.reason = "kept: " + asset.images[i].mime + " cannot be decoded here";
    else if (instead[i] >= 0)
      o.reason = "kept: a fallback; its textures draw image " + std::to_string(instead[i]);
    else
      searchable.push_back(i);
  }
  if (searchable.empty()) {
    out.note = "no image to tune";
    return out;
  }
  std::stable_sort(searchable.begin(), searchable.end(), [&](std::size_t a, std::size_t b) {
    return asset.images[a].bytes.size() > asset.images[b].bytes.size();
  });

  // Step 1: the anchor geometry.
  std::size_t image_total = 0;
  for (std::size_t i : searchable) image_total += asset.images[i].bytes.size();
  const double geometry_bytes = double(candidates[chosen].drc_bytes);
  const double share =
      std::clamp(1.0 - double(image_total) / (double(image_total) + geometry_bytes), 0.2, 0.8);
  const double threshold = search.threshold;
  auto fully_passed = [&](std::size_t c) {
    const CandidateRecord& r = candidates[c];
    return r.within_budget && r.rendered && !r.rendered->stopped_early;
  };
  std::optional<std::size_t> anchor;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (!fully_passed(c) || candidates[c].judgement.jod < -share * threshold) continue;
    if (!anchor || candidates[c].bytes < candidates[*anchor].bytes) anchor = c;
  }
  if (!anchor)  // nothing scored leaves the images that much: the best-looking that passed
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (fully_passed(c) && (!anchor || candidates[c].judgement.jod > candidates[*anchor].judgement.jod))
        anchor = c;
  if (!anchor) anchor = chosen;
  out.anchor = *anchor;
  double current = candidates[*anchor].judgement.jod;

  // Step 2: the images, each along its line.
  const auto encode_start = std::chrono::steady_clock::now();
  std::vector<ImageCandidateSet> sets;
  for (std::size_t i : searchable) {
    const std::string name = asset.name + ": image " + std::to_string(i);
    sets.push_back(image_candidate_set(asset.images[i], i, uses[i], decode_image(asset.images[i].bytes, name),
                                       options, name));
    out.encoded += sets.back().encoded;
  }
  out.encode_seconds = seconds_since(encode_start);
  ImageMaterials materials(render::load_materials(asset), asset.name);
  Judge judge(grid, source, materials);
  std::vector<std::size_t> choice(sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s) choice[s] = sets[s].line.size() - 1;
  GridIndex geometry = index[*anchor];
  const double room = threshold + current;  // what the anchor leaves
  std::size_t cumulative = 0;
  std::vector<double> allowed_at(sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s) {
    cumulative += asset.images[sets[s].image].bytes.size();
    const double allowed =
        s + 1 == sets.size() ? -threshold : current - room * double(cumulative) / double(image_total);
    allowed_at[s] = allowed;
    ImageOutcome& o = out.images[sets[s].image];
    const std::size_t before = judge.judged();
    double found = current;
    const std::size_t pick = bisect(-1, sets[s].line.size() - 1, [&](std::size_t k) {
      std::vector<std::size_t> trial = choice;
      trial[s] = k;
      const RenderedScore r = judge.score(geometry, sets, trial, allowed);
      if (r.jod < allowed) return false;
      found = r.jod;
      return true;
    });
    o.judged = judge.judged() - before;
    o.candidates = sets[s].line.size();
    if (pick + 1 < sets[s].line.size()) {
      // `found` belongs to the last passing trial, which is `pick` (bisection ends on its last pass).
      choice[s] = pick;
      current = found;
    }
  }

  // Step 3: the geometry again, the images fixed.
  std::vector<std::size_t> cheaper;
  for (std::size_t c = 0; c < candidates.size(); ++c)
    if (fully_passed(c) && candidates[c].bytes < candidates[*anchor].bytes) cheaper.push_back(c);
  std::sort(cheaper.begin(), cheaper.end(),
            [&](std::size_t a, std::size_t b) { return candidates[a].bytes < candidates[b].bytes; });
  cheaper.push_back(*anchor);
  double geometry_jod = current;
  const std::size_t g = bisect(-1, cheaper.size() - 1, [&](std::size_t k) {
    const RenderedScore r = judge.score(index[cheaper[k]], sets, choice, -threshold);
    if (r.jod < -threshold) return false;
    geometry_jod = r.jod;
    return true;
  });
  if (cheaper[g] != *anchor) current = geometry_jod;
  geometry = index[cheaper[g]];

  // Step 4: the result against every image kept.
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const ImageCandidate& c = sets[s].line[choice[s]];
    if (!c.keep) out.replacements[sets[s].image] = {c.image.bytes, c.image.mime};
  }
  ImageReplacements ranked = out.slots();
  ranked.fallback = false;  // ranked by the new images' own bytes (ImageSearchOptions::fallback)
  const std::size_t tuned_bytes = source.glb_bytes(geometry.level, encode_at(cheaper[g]), ranked);
  out.judged = judge.judged();
  if (!out.any_replaced() || tuned_bytes >= out.keep_file_bytes) {
    out.replacements.assign(asset.images.size(), {});
    for (std::size_t s = 0; s < sets.size(); ++s)
      out.images[sets[s].image].reason =
          "kept: no smaller combination of the " + std::to_string(sets[s].line.size()) +
          " candidates on its line kept the asset within budget with a smaller file";
    out.note = "images kept: the geometry search's choice is the smallest file";
    out.seconds = seconds_since(start);
    return out;
  }
  out.geometry = cheaper[g];
  out.file_bytes = source.glb_bytes(geometry.level, encode_at(cheaper[g]), out.slots());
  out.rendered_jod = current;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const ImageCandidate& c = sets[s].line[choice[s]];
    ImageOutcome& o = out.images[sets[s].image];
    const std::string budget = "JOD >= " + fixed(allowed_at[s], 2);
    if (c.keep) {
      o.reason = "kept: every smaller candidate on its line (" + std::to_string(sets[s].line.size() - 1) +
                 ") took the asset below " + budget;
      continue;
    }
    o.kept = false;
    o.encoder = codecs::encoder_name(c.encoder);
    o.quality = c.quality;
    o.scale = c.scale;
    o.psnr = c.psnr;
    o.out = {c.image.width, c.image.height, c.image.mime, c.image.bytes.size()};
    o.reason = "the cheapest of " + std::to_string(sets[s].line.size()) + " candidates (" +
               std::to_string(sets[s].encoded) + " encoded) keeping the whole asset at " + budget +
               ", found by bisection over the " + std::to_string(choice[s]) + " cheaper ones on its line";
  }
  out.note = "geometry: anchor " + std::to_string(out.anchor) + " (JOD " +
             fixed(candidates[*anchor].judgement.jod, 3) + ", images' share of the budget " +
             fixed(1.0 - share, 2) + "), final " + std::to_string(out.geometry);
  out.seconds = seconds_since(start);
  return out;
}

}  // namespace jt::tuner
