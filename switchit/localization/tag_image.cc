#include "switchit/localization/tag_image.h"

#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/tag36h11.h>

#include <stdexcept>
#include <string>

namespace packbot::switchit {

geometry::Image8 Tag36h11Image(int id) {
  apriltag_family_t* family = tag36h11_create();
  if (id < 0 || id >= static_cast<int>(family->ncodes)) {
    const int n = static_cast<int>(family->ncodes);
    tag36h11_destroy(family);
    throw std::invalid_argument("Tag36h11Image: tag id " + std::to_string(id) + " is not in [0, " +
                                std::to_string(n - 1) + "]");
  }
  image_u8_t* im = apriltag_to_image(family, id);
  geometry::Image8 out(im->width, im->height, 1);
  for (int y = 0; y < im->height; ++y) {
    for (int x = 0; x < im->width; ++x) *out.at(x, y) = im->buf[y * im->stride + x];
  }
  image_u8_destroy(im);
  tag36h11_destroy(family);
  return out;
}

}  // namespace packbot::switchit
