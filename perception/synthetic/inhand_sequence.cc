#include "perception/synthetic/inhand_sequence.h"

#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/primitives.h"
#include "perception/camera/colour_noise.h"
#include "perception/synthetic/rgbd_renderer.h"
#include "perception/synthetic/seed_mix.h"

namespace packbot::perception {
namespace {

using internal::Mix;
constexpr double kPi = std::numbers::pi;

double Ease(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Eigen::Isometry3d Translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = t;
  return T;
}

Eigen::Isometry3d Pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

// A segment of the script: frames [begin, end) where grasp `grasp` holds the item
// (handover == false), or where it hands over to grasp + 1.
struct Phase {
  int begin = 0;
  int end = 0;
  int grasp = 0;
  bool handover = false;
};

// Where a hand is drawn in one frame: its geometry (of grasp `grasp`) placed at T_camera_hand.
struct HandPlacement {
  int grasp = 0;
  Eigen::Isometry3d T_camera_hand = Eigen::Isometry3d::Identity();
};

struct FrameState {
  Eigen::Isometry3d T_camera_item = Eigen::Isometry3d::Identity();
  std::vector<HandPlacement> hands;
  int grasp = 0;
  bool handover = false;
};

struct StaticMesh {
  geometry::TriangleMesh mesh;
  Eigen::Isometry3d T_camera_mesh = Eigen::Isometry3d::Identity();
  SurfaceTexture texture;
  SceneLabel label = SceneLabel::kNone;
};

// Where each hand's forearm should point (camera frame, wrist to elbow): down, away from the
// camera and out to the hand's side, as a person's arms holding something up to a camera.
Eigen::Vector3d DesiredForearm(int hand) {
  return Eigen::Vector3d(hand == 0 ? 0.35 : -0.35, 0.75, 0.55).normalized();
}

Eigen::Vector3d Shoulder(int hand) { return Eigen::Vector3d(hand == 0 ? 0.19 : -0.19, -0.03, 0.9); }

std::vector<BoxGrasp> AllGrasps() {
  std::vector<BoxGrasp> all;
  for (int palm_axis = 0; palm_axis < 3; ++palm_axis) {
    for (int palm_sign : {1, -1}) {
      for (int finger_axis = 0; finger_axis < 3; ++finger_axis) {
        if (finger_axis == palm_axis) continue;
        for (int finger_sign : {1, -1}) all.push_back({palm_axis, palm_sign, finger_axis, finger_sign});
      }
    }
  }
  return all;
}

// How much wider than a hand comfortably spans the grip across the fingers is (metres).
double GripOverWidth(const Eigen::AlignedBox3d& box, const BoxGrasp& g) {
  return std::max(0.0, box.sizes()[g.finger_axis] - 0.09);
}

}  // namespace

std::string_view SceneLabelName(SceneLabel label) {
  switch (label) {
    case SceneLabel::kNone: return "none";
    case SceneLabel::kItem: return "item";
    case SceneLabel::kHand: return "hand";
    case SceneLabel::kSleeve: return "sleeve";
    case SceneLabel::kPerson: return "person";
    case SceneLabel::kDistractor: return "distractor";
    case SceneLabel::kTable: return "table";
    case SceneLabel::kWall: return "wall";
  }
  return "unknown";
}

void ValidateInHandOptions(const InHandSequenceOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("InHandSequenceOptions: " + what); };
  if (o.num_frames < 2) fail("num_frames must be >= 2");
  if (o.num_grasps < 1) fail("num_grasps must be >= 1");
  if (o.handover_frames < 2) fail("handover_frames must be >= 2");
  const int hold = (o.num_frames - (o.num_grasps - 1) * o.handover_frames) / o.num_grasps;
  if (hold < 30) {
    fail("each grasp needs at least 30 frames of holding: " + std::to_string(o.num_frames) + " frames with " +
         std::to_string(o.num_grasps) + " grasps and " + std::to_string(o.handover_frames) +
         "-frame handovers leave " + std::to_string(hold) + " (use more frames or fewer grasps)");
  }
  if (!(std::isfinite(o.fps) && o.fps > 0.0)) fail("fps must be finite and > 0");
  if (!(std::isfinite(o.item_distance_m) && o.item_distance_m >= 0.2 && o.item_distance_m <= 0.8)) {
    fail("item_distance_m must lie in [0.2, 0.8] (the person stands 0.9 m from the camera)");
  }
  if (!(std::isfinite(o.pronation_amplitude_rad) && std::abs(o.pronation_amplitude_rad) <= kPi)) {
    fail("pronation_amplitude_rad must lie in [-pi, pi]");
  }
  if (!(std::isfinite(o.flexion_amplitude_rad) && std::abs(o.flexion_amplitude_rad) <= 0.5 * kPi)) {
    fail("flexion_amplitude_rad must lie in [-pi/2, pi/2]");
  }
  if (!(std::isfinite(o.max_turn_rate_rad_s) && o.max_turn_rate_rad_s > 0.0)) fail("max_turn_rate_rad_s must be > 0");
  if (!(std::isfinite(o.colour_noise_sigma) && o.colour_noise_sigma >= 0.0)) fail("colour_noise_sigma must be >= 0");
  if (o.num_distractors < 0 || o.num_distractors > 50) fail("num_distractors must lie in [0, 50]");
  ValidateIntrinsics(o.intrinsics);
  ValidateDepthNoise(o.depth_noise);
  ValidateSurfaceDropout(o.surface_dropout);
  ValidateHandDimensions(o.hand);
}

std::vector<std::uint8_t> InHandFrame::ItemMask() const {
  std::vector<std::uint8_t> mask(labels.size(), 0);
  for (size_t i = 0; i < labels.size(); ++i) mask[i] = labels[i] == static_cast<std::uint8_t>(SceneLabel::kItem);
  return mask;
}

struct InHandSequence::Impl {
  InHandSequenceOptions options;
  geometry::TriangleMesh item;
  SurfaceTexture item_texture;
  Eigen::AlignedBox3d box;
  std::vector<BoxGrasp> grasps;
  std::vector<HandGeometry> hands;  // per grasp, item frame
  std::array<SurfaceTexture, 2> skin;
  std::array<SurfaceTexture, 2> sleeve;
  // The item's orientation at the start, and while the hands hand it over (one per handover).
  Eigen::Matrix3d start_orientation = Eigen::Matrix3d::Identity();
  std::vector<Eigen::Matrix3d> handover_orientations;
  std::vector<Phase> phases;
  std::vector<StaticMesh> scene;

  void ChooseGrasps(std::mt19937_64& rng);
  // The item's pose with orientation R and its bounding-box centre in front of the camera.
  Eigen::Isometry3d Centred(const Eigen::Matrix3d& R) const;
  void BuildScript();
  void BuildScene(std::mt19937_64& rng);
  FrameState State(int frame) const;
};

void InHandSequence::Impl::ChooseGrasps(std::mt19937_64& rng) {
  const std::vector<BoxGrasp> all = AllGrasps();
  // First grasp: any with a comfortable grip (the narrowest grips when none is), at random.
  double least = 1e9;
  for (const BoxGrasp& g : all) least = std::min(least, GripOverWidth(box, g));
  std::vector<BoxGrasp> comfortable;
  for (const BoxGrasp& g : all) {
    if (GripOverWidth(box, g) <= least + 1e-9) comfortable.push_back(g);
  }
  grasps.push_back(comfortable[rng() % comfortable.size()]);
  hands.push_back(MakeGraspingHand(box, grasps[0], options.hand));
  // Later grasps: the palm on a face no palm has covered yet (any other face when all have
  // been) and not on a face the outgoing hand's fingers are on; of those, the one whose
  // forearm leaves the item at the angle the two arms make (so that both hands can hold it
  // at the handover with their forearms where a person's arms are), then the easiest grip.
  const double arms_angle = std::acos(DesiredForearm(0).dot(DesiredForearm(1)));
  for (int g = 1; g < options.num_grasps; ++g) {
    const BoxGrasp& previous = grasps.back();
    const Eigen::Vector3d previous_forearm = hands.back().forearm_direction;
    std::optional<BoxGrasp> best;
    double best_score = -1e9;
    for (int relax = 0; relax < 2 && !best; ++relax) {
      for (const BoxGrasp& c : all) {
        if (c.palm_axis == previous.finger_axis) continue;
        if (c.palm_axis == previous.palm_axis && c.palm_sign == previous.palm_sign) continue;
        bool covered = false;
        for (const BoxGrasp& used : grasps) covered |= used.palm_axis == c.palm_axis && used.palm_sign == c.palm_sign;
        if (covered && relax == 0) continue;
        const HandGeometry h = MakeGraspingHand(box, c, options.hand);
        const double angle = std::acos(std::clamp(h.forearm_direction.dot(previous_forearm), -1.0, 1.0));
        const double score = -std::abs(angle - arms_angle) - 3.0 * GripOverWidth(box, c);
        if (score > best_score + 1e-12) {
          best_score = score;
          best = c;
        }
      }
    }
    grasps.push_back(*best);
    hands.push_back(MakeGraspingHand(box, *best, options.hand));
  }
  // Orientations. At the start the first forearm points where the arm is, rolled about it so
  // that the palm is behind the item (the camera sees the item, not the back of the hand).
  const Eigen::Vector3d desired = DesiredForearm(0);
  const Eigen::Matrix3d align = Eigen::Quaterniond::FromTwoVectors(hands[0].forearm_direction, desired).toRotationMatrix();
  const Eigen::Vector3d palm_normal = T_item_grasp(box, grasps[0]).linear().col(2);
  double best_roll = 0.0, best_facing = -2.0;
  for (int k = 0; k < 72; ++k) {
    const double roll = 2.0 * kPi * k / 72.0;
    const double facing = -(Eigen::AngleAxisd(roll, desired) * (align * palm_normal)).z();
    if (facing > best_facing) best_facing = facing, best_roll = roll;
  }
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  start_orientation = Eigen::AngleAxisd(best_roll + jitter(rng), desired).toRotationMatrix() * align;
  // At each handover both forearms as close as possible to where the two arms are: the
  // rotation that best maps the outgoing and incoming forearm directions onto the arms'
  // (Kabsch on the two directions).
  for (int g = 0; g + 1 < options.num_grasps; ++g) {
    const int out_hand = g % 2, in_hand = (g + 1) % 2;
    Eigen::Matrix3d H = hands[g].forearm_direction * DesiredForearm(out_hand).transpose() +
                        hands[g + 1].forearm_direction * DesiredForearm(in_hand).transpose();
    // A third pair keeps the solution a proper rotation when the two directions are parallel.
    const Eigen::Vector3d a = hands[g].forearm_direction.cross(hands[g + 1].forearm_direction);
    const Eigen::Vector3d b = DesiredForearm(out_hand).cross(DesiredForearm(in_hand));
    if (a.norm() > 1e-9) H += 0.5 * a.normalized() * b.normalized().transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
    handover_orientations.push_back(svd.matrixV() * D * svd.matrixU().transpose());
  }
}

Eigen::Isometry3d InHandSequence::Impl::Centred(const Eigen::Matrix3d& R) const {
  return Pose(R, Eigen::Vector3d(0.0, 0.0, options.item_distance_m) - R * box.center());
}

void InHandSequence::Impl::BuildScript() {
  const int n = options.num_frames, g = options.num_grasps, h = options.handover_frames;
  const int hold = (n - (g - 1) * h) / g;
  int frame = 0;
  for (int i = 0; i < g; ++i) {
    const int length = i + 1 == g ? n - frame : hold;
    phases.push_back({frame, frame + length, i, false});
    frame += length;
    if (i + 1 < g) {
      phases.push_back({frame, frame + h, i, true});
      frame += h;
    }
  }
}

void InHandSequence::Impl::BuildScene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto add = [&](geometry::TriangleMesh mesh, const Eigen::Isometry3d& T, SurfaceTexture texture, SceneLabel label) {
    scene.push_back({std::move(mesh), T, std::move(texture), label});
  };
  auto mottled = [&](Eigen::Vector3d base, Eigen::Vector3d accent, double feature) {
    SurfaceTexture t;
    t.pattern = TexturePattern::kMottled;
    t.base_rgb = base;
    t.accent_rgb = accent;
    t.feature_size_m = feature;
    t.seed = rng();
    return t;
  };
  // The wall far behind (beyond the 1 m cut-off) and the table top between camera and person.
  add(geometry::MakeBox({4.0, 3.0, 0.1}), Translation({0.0, 0.0, 2.2}),
      mottled({0.82, 0.8, 0.74}, {0.72, 0.7, 0.66}, 0.2), SceneLabel::kWall);
  const double table_y = 0.3;
  add(geometry::MakeBox({1.6, 0.04, 1.0}), Translation({0.0, table_y + 0.02, 0.85}),
      mottled({0.55, 0.38, 0.22}, {0.42, 0.27, 0.15}, 0.03), SceneLabel::kTable);
  // The person: a shirt-coloured torso, a head of the first hand's skin.
  SurfaceTexture shirt = RandomLabelTexture(rng(), 0.08);
  shirt.pattern = TexturePattern::kMottled;
  add(geometry::MakeBox({0.42, 0.62, 0.22}), Translation({0.0, 0.27, 1.0}), shirt, SceneLabel::kPerson);
  add(geometry::MakeSphere(0.1, 32, 16), Translation({0.0, -0.2, 0.98}), skin[0], SceneLabel::kPerson);
  // Distractors standing on the table: boxes, cans and balls; some skin-coloured, some in the
  // item's own colours (the two confusions a segmenter must survive).
  for (int d = 0; d < options.num_distractors; ++d) {
    const int kind = static_cast<int>(rng() % 3);
    const Eigen::Vector3d size(0.04 + 0.08 * unit(rng), 0.04 + 0.1 * unit(rng), 0.04 + 0.08 * unit(rng));
    geometry::TriangleMesh mesh = kind == 0   ? geometry::MakeBox(size)
                                  : kind == 1 ? geometry::MakeCylinder(0.5 * size.x(), size.y(), 32)
                                              : geometry::MakeSphere(0.5 * size.x(), 24, 12);
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    double half_height = 0.5 * size.y();
    if (kind == 1) R = Eigen::AngleAxisd(0.5 * kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();  // axis up (-y)
    if (kind == 2) half_height = 0.5 * size.x();
    R = Eigen::AngleAxisd(2 * kPi * unit(rng), Eigen::Vector3d::UnitY()).toRotationMatrix() * R;
    const Eigen::Vector3d at(-0.5 + unit(rng), table_y - half_height, 0.55 + 0.45 * unit(rng));
    SurfaceTexture texture;
    const double which = unit(rng);
    if (which < 0.3) {
      texture = RandomSkinTexture(rng());
    } else if (which < 0.6) {
      texture = item_texture;
      texture.seed = rng();  // the item's colours, another layout
    } else {
      texture = RandomLabelTexture(rng());
    }
    add(std::move(mesh), Pose(R, at), texture, SceneLabel::kDistractor);
  }
}

FrameState InHandSequence::Impl::State(int frame) const {
  const Phase* phase = &phases.front();
  for (const Phase& p : phases) {
    if (frame >= p.begin && frame < p.end) phase = &p;
  }
  FrameState state;
  state.grasp = phase->grasp;
  state.handover = phase->handover;
  const double s = (frame - phase->begin + 0.5) / (phase->end - phase->begin);
  if (!phase->handover) {
    // The holding hand carries the item from the orientation it got it in to the one it
    // hands it over in, meanwhile turning it about the forearm (pronation) and tilting the
    // wrist (flexion), pivoting at the wrist, and drifting a little; the turns are zero at
    // the ends.
    const int g = phase->grasp;
    const Eigen::Quaterniond from(g == 0 ? start_orientation : handover_orientations[static_cast<size_t>(g - 1)]);
    const Eigen::Quaterniond to(g + 1 < static_cast<int>(grasps.size()) ? handover_orientations[static_cast<size_t>(g)]
                                                                         : from.toRotationMatrix());
    const Eigen::Isometry3d base = Centred(from.slerp(Ease(s), to).toRotationMatrix());
    const HandGeometry& hand = hands[static_cast<size_t>(g)];
    const Eigen::Vector3d axis = base.linear() * hand.forearm_direction;
    const Eigen::Vector3d wrist = base * (hand.elbow_m - options.hand.forearm_length_m * hand.forearm_direction);
    Eigen::Vector3d flex_axis = axis.cross(Eigen::Vector3d::UnitZ());
    if (flex_axis.norm() < 1e-6) flex_axis = Eigen::Vector3d::UnitX();
    flex_axis.normalize();
    const double envelope = std::sin(kPi * s);
    const double sign = g % 2 == 0 ? 1.0 : -1.0;
    // Peak rate of A sin(2 pi s) over a hold of T seconds is 2 pi A / T; a quarter of the
    // limit is left for the carrying and the flexion.
    const double hold_s = (phase->end - phase->begin) / options.fps;
    const double amplitude =
        std::min(std::abs(options.pronation_amplitude_rad), 0.75 * options.max_turn_rate_rad_s * hold_s / (2.0 * kPi));
    const double pronation = sign * amplitude * std::sin(2.0 * kPi * s);
    const double flexion = std::min(options.flexion_amplitude_rad, 0.15 * options.max_turn_rate_rad_s * hold_s / (3.0 * kPi)) *
                           envelope * std::sin(3.0 * kPi * s);
    const Eigen::Vector3d drift = envelope * Eigen::Vector3d(0.03 * std::sin(2.0 * kPi * 1.3 * s),
                                                             0.02 * std::sin(2.0 * kPi * 0.7 * s + 1.0),
                                                             0.02 * std::sin(2.0 * kPi * s));
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(pronation, axis) * Eigen::AngleAxisd(flexion, flex_axis)).toRotationMatrix();
    const Eigen::Isometry3d M = Translation(drift + wrist) * Pose(R, Eigen::Vector3d::Zero()) * Translation(-wrist);
    state.T_camera_item = M * base;
    state.hands.push_back({g, state.T_camera_item});
    return state;
  }
  // Handover, the item still: the incoming hand closes in the first half, the outgoing hand
  // leaves in the second; a hand away from the item backs off its palm, then withdraws along
  // its forearm, out of view.
  const Eigen::Isometry3d T_handover = Centred(handover_orientations[static_cast<size_t>(phase->grasp)]);
  state.T_camera_item = T_handover;
  auto away = [&](int grasp, double t) {
    const HandGeometry& hand = hands[grasp];
    const Eigen::Vector3d palm_normal = T_item_grasp(box, grasps[grasp]).linear().col(2);
    const Eigen::Vector3d offset =
        -0.12 * Ease(2.0 * t) * palm_normal + 0.45 * Ease(2.0 * t - 1.0) * hand.forearm_direction;
    return HandPlacement{grasp, T_handover * Translation(offset)};
  };
  const double in = 1.0 - Ease(2.0 * s), out = Ease(2.0 * s - 1.0);
  if (out < 1.0) state.hands.push_back(away(phase->grasp, out));
  if (in < 1.0) state.hands.push_back(away(phase->grasp + 1, in));
  if (s >= 0.5) state.grasp = phase->grasp + 1;
  return state;
}

InHandSequence::InHandSequence(geometry::TriangleMesh item_mesh, SurfaceTexture item_texture,
                               InHandSequenceOptions options)
    : impl_(std::make_unique<Impl>()) {
  ValidateInHandOptions(options);
  ValidateTexture(item_texture);
  if (item_mesh.faces.empty()) throw std::invalid_argument("InHandSequence: the item mesh has no faces");
  const Eigen::AlignedBox3d box = item_mesh.Bounds();
  if (!box.sizes().allFinite() || box.sizes().maxCoeff() > 0.4) {
    throw std::invalid_argument("InHandSequence: the item is " + std::to_string(box.sizes().maxCoeff()) +
                                " m long; a hand-held item is under 0.4 m (is the mesh in millimetres?)");
  }
  impl_->options = std::move(options);
  impl_->item = std::move(item_mesh);
  impl_->item_texture = std::move(item_texture);
  impl_->box = box;
  std::mt19937_64 rng(Mix(impl_->options.seed));
  for (int h = 0; h < 2; ++h) {
    impl_->skin[h] = RandomSkinTexture(rng());
    impl_->sleeve[h] = RandomLabelTexture(rng(), 0.05);
    impl_->sleeve[h].pattern = TexturePattern::kMottled;
  }
  impl_->skin[1] = impl_->skin[0];  // one person
  impl_->skin[1].seed = rng();
  impl_->sleeve[1] = impl_->sleeve[0];
  impl_->ChooseGrasps(rng);
  impl_->BuildScript();
  impl_->BuildScene(rng);
}

InHandSequence::~InHandSequence() = default;
InHandSequence::InHandSequence(InHandSequence&&) noexcept = default;
InHandSequence& InHandSequence::operator=(InHandSequence&&) noexcept = default;

int InHandSequence::num_frames() const { return impl_->options.num_frames; }
const InHandSequenceOptions& InHandSequence::options() const { return impl_->options; }
const geometry::TriangleMesh& InHandSequence::item_mesh() const { return impl_->item; }
const std::vector<BoxGrasp>& InHandSequence::grasps() const { return impl_->grasps; }

void InHandSequence::CheckFrame(int frame) const {
  if (frame < 0 || frame >= num_frames()) {
    throw std::out_of_range("InHandSequence: frame " + std::to_string(frame) + " outside 0.." +
                            std::to_string(num_frames() - 1));
  }
}

Eigen::Isometry3d InHandSequence::T_camera_item(int frame) const {
  CheckFrame(frame);
  return impl_->State(frame).T_camera_item;
}

InHandSequence::Script InHandSequence::ScriptAt(int frame) const {
  CheckFrame(frame);
  const FrameState state = impl_->State(frame);
  return {state.grasp, state.handover};
}

InHandFrame InHandSequence::Render(int frame) const {
  const Impl& m = *impl_;
  CheckFrame(frame);
  const FrameState state = m.State(frame);
  const Eigen::Isometry3d& T_camera_item_now = state.T_camera_item;
  std::vector<geometry::TriangleMesh> upper_arms;
  upper_arms.reserve(state.hands.size());
  std::vector<TexturedSceneMesh> scene;
  for (const StaticMesh& s : m.scene) {
    scene.push_back({{&s.mesh, s.T_camera_mesh}, s.texture, static_cast<std::uint8_t>(s.label)});
  }
  scene.push_back({{&m.item, T_camera_item_now}, m.item_texture, static_cast<std::uint8_t>(SceneLabel::kItem)});
  for (const HandPlacement& placed : state.hands) {
    const HandGeometry& hand = m.hands[placed.grasp];
    const int side = placed.grasp % 2;
    const auto hand_label = static_cast<std::uint8_t>(SceneLabel::kHand);
    scene.push_back({{&hand.hand, placed.T_camera_hand}, m.skin[side], hand_label});
    scene.push_back({{&hand.forearm, placed.T_camera_hand}, m.skin[side], hand_label});
    // The upper arm from the elbow to the shoulder, in a sleeve.
    const Eigen::Vector3d elbow = placed.T_camera_hand * hand.elbow_m;
    const Eigen::Vector3d shoulder = Shoulder(side);
    const Eigen::Vector3d axis = shoulder - elbow;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
    T.translation() = 0.5 * (elbow + shoulder);
    upper_arms.push_back(geometry::MakeCapsule(0.042, axis.norm(), 20, 4));
    scene.push_back({{&upper_arms.back(), T}, m.sleeve[side], static_cast<std::uint8_t>(SceneLabel::kSleeve)});
  }
  const RgbdFrame clean = RenderRgbd(scene, m.options.intrinsics, Eigen::Isometry3d::Identity());
  const std::uint64_t frame_seed = Mix(m.options.seed ^ Mix(static_cast<std::uint64_t>(frame) + 0x5eed));
  InHandFrame out;
  out.index = frame;
  out.T_camera_item = T_camera_item_now;
  out.grasp = state.grasp;
  out.handover = state.handover;
  out.labels = clean.labels;
  out.colour = ApplyColourNoise(clean.colour, m.options.colour_noise_sigma, Mix(frame_seed ^ 1));
  out.depth = ApplySurfaceDropout(ApplyDepthNoise(clean.depth, m.options.depth_noise, Mix(frame_seed ^ 2)),
                                  clean.incidence_cos, clean.albedo_luma, m.options.surface_dropout,
                                  Mix(frame_seed ^ 3));
  return out;
}

}  // namespace packbot::perception
