// PNG and JPEG files as the metric's Image (display-encoded values in [0, 1]), for the CLI and the
// tests. Alpha is dropped, as the reference does with RGBA input; 16-bit PNG is reduced to 8 bits.
#pragma once

#include <string>

#include "metric/cvvdp/cvvdp.h"

namespace jt::metric::cvvdp {

// std::runtime_error, one line naming the file, when it cannot be read or decoded.
Image load_image(const std::string& path);

// True for names ending in .png, .jpg or .jpeg (any case): what load_image() reads.
bool is_image_file(const std::string& path);

}  // namespace jt::metric::cvvdp
