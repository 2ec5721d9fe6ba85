#include "perception/synthetic/inhand_dataset.h"

namespace packbot::perception {
namespace {

std::uint64_t StableHash(std::string_view text) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a: the same on every platform and run
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

InHandSequenceSpec Spec(const char* id, TexturePattern pattern, Eigen::Vector3d base, Eigen::Vector3d accent,
                        double feature_m, int frames) {
  InHandSequenceSpec s;
  s.item_id = id;
  s.texture.pattern = pattern;
  s.texture.base_rgb = base;
  s.texture.accent_rgb = accent;
  s.texture.feature_size_m = feature_m;
  s.texture.seed = StableHash(id);
  s.num_frames = frames;
  s.seed = StableHash(std::string(id) + "/sequence");
  return s;
}

}  // namespace

std::vector<InHandSequenceSpec> DefaultInHandSequences() {
  using V = Eigen::Vector3d;
  const TexturePattern label = TexturePattern::kLabel, mottled = TexturePattern::kMottled;
  return {
      Spec("ycb_001_chips_can", label, V(0.75, 0.1, 0.1), V(0.95, 0.8, 0.2), 0.012, 480),
      Spec("ycb_006_mustard_bottle", label, V(0.95, 0.8, 0.1), V(0.1, 0.2, 0.6), 0.012, 520),
      Spec("ycb_003_cracker_box", label, V(0.8, 0.12, 0.1), V(0.95, 0.75, 0.1), 0.015, 600),
      Spec("ycb_004_sugar_box", label, V(0.93, 0.9, 0.8), V(0.2, 0.3, 0.7), 0.014, 560),
      Spec("ycb_010_potted_meat_can", label, V(0.15, 0.25, 0.6), V(0.95, 0.8, 0.2), 0.01, 420),
      Spec("ycb_005_tomato_soup_can", label, V(0.8, 0.1, 0.1), V(0.93, 0.92, 0.88), 0.01, 400),
      Spec("ycb_011_banana", mottled, V(0.92, 0.8, 0.25), V(0.62, 0.52, 0.2), 0.015, 380),
      Spec("ycb_016_pear", mottled, V(0.7, 0.75, 0.25), V(0.52, 0.6, 0.18), 0.012, 350),
      Spec("ycb_018_plum", mottled, V(0.35, 0.1, 0.3), V(0.5, 0.16, 0.36), 0.01, 320),
      Spec("ycb_012_strawberry", mottled, V(0.8, 0.1, 0.1), V(0.62, 0.05, 0.08), 0.006, 300),
      Spec("ycb_017_orange", mottled, V(0.95, 0.55, 0.1), V(0.88, 0.45, 0.05), 0.008, 340),
      Spec("ycb_014_lemon", mottled, V(0.95, 0.88, 0.2), V(0.86, 0.78, 0.14), 0.008, 330),
      Spec("ycb_009_gelatin_box", label, V(0.8, 0.15, 0.2), V(0.94, 0.93, 0.9), 0.01, 380),
  };
}

SurfaceTexture TextureForItem(std::string_view item_id, std::string_view category) {
  const std::uint64_t h = StableHash(item_id);
  SurfaceTexture t = RandomLabelTexture(h);
  if (category == "fruit") {
    t.pattern = TexturePattern::kMottled;
    t.accent_rgb = t.base_rgb * 0.8;
    t.feature_size_m = 0.01;
  }
  return t;
}

InHandSequenceSpec InHandSpecForItem(std::string_view item_id, std::string_view category) {
  for (const InHandSequenceSpec& d : DefaultInHandSequences()) {
    if (d.item_id == item_id) return d;
  }
  InHandSequenceSpec spec;
  spec.item_id = std::string(item_id);
  spec.texture = TextureForItem(item_id, category);
  return spec;
}

}  // namespace packbot::perception
