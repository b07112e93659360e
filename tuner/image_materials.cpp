#include "tuner/image_materials.h"

#include "core/image_codec.h"

namespace jt::tuner {

ImageMaterials::ImageMaterials(std::shared_ptr<const render::MaterialSet> base, std::string name)
    : base_(std::move(base)), name_(std::move(name)) {}

std::shared_ptr<const render::MaterialSet> ImageMaterials::with(const std::vector<Swap>& swaps) {
  if (swaps.empty()) return base_;
  auto set = std::make_shared<render::MaterialSet>(*base_);
  for (const Swap& s : swaps) {
    std::shared_ptr<const render::TextureImage> texture;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = decoded_.find({s.image, s.key});
      if (it != decoded_.end()) texture = it->second;
    }
    if (!texture) {
      // The same decoding load_materials applies to the images it reads, and the same mipmaps for
      // the same uses (the original's chains say which), so the candidate is minified as it is.
      render::TextureImage decoded = render::to_rgba(decode_image(
          *s.bytes, name_ + ": image " + std::to_string(s.image) + " (candidate " + s.key + ")"));
      if (s.image < base_->images.size()) render::build_mipmaps_like(decoded, base_->images[s.image]);
      texture = std::make_shared<const render::TextureImage>(std::move(decoded));
      std::lock_guard<std::mutex> lock(mutex_);
      decoded_[{s.image, s.key}] = texture;
    }
    if (s.image < set->images.size()) set->images[s.image] = *texture;
  }
  return set;
}

}  // namespace jt::tuner
