// The asset's materials with some images swapped for candidates, for rendering a candidate file
// without writing and re-reading it: render::MaterialSet holds one decoded texture per glTF image
// index, and a replacement keeps its image's index in the written file (core/gltf_image_replacement.h),
// so the re-read file draws exactly the swapped set. Decoded candidates are kept, so an image
// candidate judged in several combinations is decoded once.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "render/scene.h"
#include "render/texture.h"

namespace jt::tuner {

class ImageMaterials {
 public:
  // `base` is render::load_materials(asset); `name` labels decoding errors.
  ImageMaterials(std::shared_ptr<const render::MaterialSet> base, std::string name);

  // One replaced image: its index, a key naming the candidate (stable across calls) and its bytes.
  struct Swap {
    std::size_t image = 0;
    std::string key;
    const std::string* bytes = nullptr;
  };
  // The base set with every swap applied (the base itself when there is none).
  std::shared_ptr<const render::MaterialSet> with(const std::vector<Swap>& swaps);
  const std::shared_ptr<const render::MaterialSet>& base() const { return base_; }

 private:
  std::shared_ptr<const render::MaterialSet> base_;
  std::string name_;
  std::map<std::pair<std::size_t, std::string>, std::shared_ptr<const render::TextureImage>> decoded_;
  std::mutex mutex_;
};

}  // namespace jt::tuner
