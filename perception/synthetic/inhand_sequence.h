#pragma once
// Synthetic in-hand scanning sequences (Ch. 4's problem, our data): a person in front of an
// RGB-D camera turns an item in one hand through all its sides and hands it over to the
// other hand (a regrasp) so that the faces the palm hid come into view. Rendered with our
// raycaster (RenderRgbd): the item with its texture, two skin-coloured hands with fingers
// over the item, forearms and sleeved upper arms, the person's torso and head, a table with
// distractors (skin-coloured and item-coloured ones among them) and a wall; depth noise
// growing with range, dropout at edges, grazing angles and dark surfaces, colour noise.
// Ground truth per frame: the item's exact mask and pose, and every pixel's scene label.
//
// Frames are rendered on demand and deterministically: frame i of a sequence is the same
// image on every call (seeded per frame; the same build gives the same bytes, another
// standard library or CPU may differ in the noise), so nothing large is stored.
//
// Frames: camera frame as in pinhole_camera.h (x right, y down, z forward); the person faces
// the camera about 0.85 m away and holds the item about options.item_distance_m away.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "geometry/image_io.h"
#include "geometry/mesh.h"
#include "perception/camera/depth_image.h"
#include "perception/camera/depth_noise.h"
#include "perception/camera/pinhole_camera.h"
#include "perception/synthetic/hand_model.h"
#include "perception/synthetic/surface_texture.h"

namespace packbot::perception {

/// What a pixel shows (the label image of a frame).
enum class SceneLabel : std::uint8_t {
  kNone = 0,  // no surface within the depth range
  kItem = 1,
  kHand = 2,        // palm, fingers, thumb and forearm skin
  kSleeve = 3,      // upper arms
  kPerson = 4,      // torso and head
  kDistractor = 5,  // objects on the table
  kTable = 6,
  kWall = 7,
};

/// "none", "item", "hand", "sleeve", "person", "distractor", "table", "wall".
std::string_view SceneLabelName(SceneLabel label);

struct InHandSequenceOptions {
  /// 300-800 frames at 30 fps in the dissertation's dataset.
  int num_frames = 450;
  double fps = 30.0;
  /// Grasps in turn, the hands alternating; each change is a handover of `handover_frames`
  /// (the incoming hand closes on the item, then the outgoing one leaves). 3 grasps: 2
  /// regrasps.
  int num_grasps = 3;
  int handover_frames = 40;
  PinholeIntrinsics intrinsics = Sr300LikeIntrinsics();
  DepthNoiseModel depth_noise;
  SurfaceDropoutModel surface_dropout;
  /// Colour noise, a fraction of full scale (ApplyColourNoise).
  double colour_noise_sigma = 0.02;
  /// The item's bounding-box centre this far in front of the camera (metres).
  double item_distance_m = 0.5;
  /// While a hand holds the item it turns it about the forearm by up to this angle each
  /// way, and tilts the wrist by up to `flexion_amplitude_rad`.
  double pronation_amplitude_rad = 1.75;
  double flexion_amplitude_rad = 0.5;
  /// The turn is slowed (its amplitude reduced) where a short hold would need a faster
  /// wrist than this (rad/s): a hand turns an item at a few radians per second.
  double max_turn_rate_rad_s = 4.0;
  /// Objects on the table behind the hands.
  int num_distractors = 6;
  HandDimensions hand;
  std::uint64_t seed = 1;
};

/// Throws std::invalid_argument naming the field for out-of-range options (num_frames < 2,
/// hold phases shorter than 30 frames, non-positive fps or distance, negative counts...).
void ValidateInHandOptions(const InHandSequenceOptions& options);

/// One rendered frame and its ground truth.
struct InHandFrame {
  int index = 0;
  /// With noise, as a sensor delivers them.
  geometry::Image8 colour;
  DepthImage depth;
  /// Row-major, per pixel: SceneLabel as a byte (exact, before noise).
  std::vector<std::uint8_t> labels;
  /// The item's pose in the camera frame.
  Eigen::Isometry3d T_camera_item = Eigen::Isometry3d::Identity();
  /// The grasp holding the item (the incoming one from the middle of a handover on).
  int grasp = 0;
  bool handover = false;

  /// The item's mask, row-major: 1 where labels == kItem.
  std::vector<std::uint8_t> ItemMask() const;
};

/// The scripted motion of a sequence: which grasp holds the item in each frame and where
/// the item and the hands are. Cheap to make; rendering is InHandSequence::Render.
class InHandSequence {
 public:
  /// `item_mesh` in its own frame (metres), drawn with `item_texture`. Throws
  /// std::invalid_argument for invalid options, a mesh without faces, or an item larger
  /// than 0.4 m (not a hand-held item).
  InHandSequence(geometry::TriangleMesh item_mesh, SurfaceTexture item_texture, InHandSequenceOptions options = {});
  ~InHandSequence();
  InHandSequence(InHandSequence&&) noexcept;
  InHandSequence& operator=(InHandSequence&&) noexcept;

  int num_frames() const;
  const InHandSequenceOptions& options() const;
  const geometry::TriangleMesh& item_mesh() const;
  /// The grasps in the order they hold the item (hand 0 holds the even ones, hand 1 the odd).
  const std::vector<BoxGrasp>& grasps() const;
  int num_regrasps() const { return static_cast<int>(grasps().size()) - 1; }

  /// Ground-truth item pose of frame `frame` (0-based); throws std::out_of_range.
  Eigen::Isometry3d T_camera_item(int frame) const;
  /// Which grasp holds the item in frame `frame` (as InHandFrame::grasp) and whether it is a
  /// handover frame, without rendering; throws std::out_of_range.
  struct Script {
    int grasp = 0;
    bool handover = false;
  };
  Script ScriptAt(int frame) const;
  /// The frame rendered with noise; throws std::out_of_range.
  InHandFrame Render(int frame) const;

 private:
  /// Throws std::out_of_range unless 0 <= frame < num_frames().
  void CheckFrame(int frame) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packbot::perception
