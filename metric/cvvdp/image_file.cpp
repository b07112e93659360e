#include "metric/cvvdp/image_file.h"

#include <algorithm>
#include <stdexcept>

#include "core/file_bytes.h"
#include "core/image_codec.h"
#include "core/mesh_io.h"

namespace jt::metric::cvvdp {

Image load_image(const std::string& path) {
  Image8 decoded;
  try {
    decoded = read_image_file(path);
  } catch (const MeshIoError& e) {
    throw std::runtime_error(e.what());
  }
  // Grey images repeat their one channel; alpha is dropped, as the reference does with RGBA input.
  Image img{decoded.width, decoded.height,
            std::vector<float>(std::size_t(decoded.width) * decoded.height * 3)};
  const int c = decoded.channels;
  for (std::size_t i = 0; i < std::size_t(decoded.width) * decoded.height; ++i)
    for (int k = 0; k < 3; ++k) img.rgb[i * 3 + k] = decoded.pixels[i * c + (c >= 3 ? k : 0)] / 255.f;
  return img;
}

bool is_image_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == "png" || ext == "jpg" || ext == "jpeg";
}

}  // namespace jt::metric::cvvdp
