#include "reconstruction/model_study.h"

#include <chrono>
#include <exception>
#include <vector>

namespace packbot::reconstruction {

ModelScore ScoreModel(const perception::InHandSequence& sequence, std::optional<perception::SegmenterKind> segmenter,
                      const ScanOptions& scan, const perception::BaselineOptions& baselines) {
  ModelScore score;
  score.method = segmenter ? perception::SegmenterName(*segmenter) : "truth";
  score.frames = sequence.num_frames();
  try {
    // Masks of every frame, kept in memory (a byte per pixel).
    std::vector<std::vector<std::uint8_t>> masks(sequence.num_frames());
    const auto t0 = std::chrono::steady_clock::now();
    if (segmenter) {
      std::unique_ptr<perception::FrameSegmenter> method = perception::MakeSegmenter(*segmenter, baselines);
      const perception::InHandFrame first = sequence.Render(0);
      masks[0] = first.ItemMask();
      method->Start(first.colour, first.depth, masks[0]);
      double rendering_s = 0.0;
      for (int f = 1; f < sequence.num_frames(); ++f) {
        const auto r0 = std::chrono::steady_clock::now();
        const perception::InHandFrame frame = sequence.Render(f);
        rendering_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
        masks[f] = method->Segment(frame.colour, frame.depth);
      }
      score.segmentation_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - rendering_s;
    }
    auto load = [&](int i) {
      const perception::InHandFrame frame = sequence.Render(i);
      return MaskedView{frame.colour, frame.depth, segmenter ? masks[i] : frame.ItemMask()};
    };
    const ScanResult result = ScanItem(sequence.num_frames(), sequence.options().intrinsics, load, scan);
    score.keyframes = static_cast<int>(result.keyframes.size());
    score.joined_keyframes = result.ConnectedKeyframes();
    score.closed = result.poisson.closed;
    score.reconstruction_s = result.seconds.Total();
    const geometry::TriangleMesh truth =
        sequence.item_mesh().Transformed(sequence.T_camera_item(result.reference_frame));
    std::vector<Eigen::Vector3d> points;
    points.reserve(result.fused.size());
    for (const SurfacePoint& p : result.fused) points.push_back(p.position_m);
    score.cloud = PointsToSurfaceError(points, truth);
    score.mesh = MeshToSurfaceError(result.mesh, truth);
    score.ok = true;
  } catch (const std::exception& e) {
    score.ok = false;
    score.error = e.what();
  }
  return score;
}

}  // namespace packbot::reconstruction
