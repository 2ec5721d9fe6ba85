#include "perception/picking/picking_study.h"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "perception/picking/item_features.h"

namespace packbot::perception {
namespace {

// The ground-truth label most of the segment's pixels carry (0 when none is an item's).
std::uint8_t MajorityLabel(const ObjectSegment& s, const ScenePoints& points,
                           const std::vector<std::uint8_t>& labels) {
  std::map<std::uint8_t, int> count;
  for (int i : s.points)
    ++count[labels[static_cast<std::size_t>(points.pixel[static_cast<std::size_t>(i)])]];
  std::uint8_t best = 0;
  int n = 0;
  for (const auto& [label, c] : count)
    if (label > kTableLabel && c > n) best = label, n = c;
  return n * 2 > static_cast<int>(s.points.size()) ? best : 0;
}

double SurfaceError(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& T_true,
                    const Eigen::Isometry3d& T_est) {
  // ADD-S on the mesh's vertices (a coarse sample is enough for a mean).
  std::vector<Eigen::Vector3d> est;
  const std::size_t step = std::max<std::size_t>(1, mesh.vertices_m.size() / 400);
  for (std::size_t i = 0; i < mesh.vertices_m.size(); i += step)
    est.push_back(T_est * mesh.vertices_m[i]);
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < mesh.vertices_m.size(); i += step) {
    const Eigen::Vector3d p = T_true * mesh.vertices_m[i];
    double best = 1e300;
    for (const Eigen::Vector3d& q : est) best = std::min(best, (p - q).squaredNorm());
    sum += std::sqrt(best);
    ++n;
  }
  return sum / n;
}

// Rotations S (mesh frame, about the centre of mass) that map the item's surface onto itself
// within `tolerance_m`: the identity, and turns about the principal axes of its vertices.
std::vector<Eigen::Matrix3d> Symmetries(const geometry::TriangleMesh& mesh,
                                        const Eigen::Vector3d& com, double tolerance_m) {
  // Up to 300 query vertices against up to 6000 reference vertices (a sparse reference
  // would read its own spacing as asymmetry).
  std::vector<Eigen::Vector3d> v, ref;
  const std::size_t step = std::max<std::size_t>(1, mesh.vertices_m.size() / 300);
  const std::size_t ref_step = std::max<std::size_t>(1, mesh.vertices_m.size() / 6000);
  for (std::size_t i = 0; i < mesh.vertices_m.size(); i += step)
    v.push_back(mesh.vertices_m[i] - com);
  for (std::size_t i = 0; i < mesh.vertices_m.size(); i += ref_step)
    ref.push_back(mesh.vertices_m[i] - com);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : ref) cov += p * p.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  auto moves_less_than = [&](const Eigen::Matrix3d& S) {
    double sum = 0.0;
    for (const Eigen::Vector3d& p : v) {
      double best = 1e300;
      const Eigen::Vector3d q = S * p;
      for (const Eigen::Vector3d& r : ref) best = std::min(best, (q - r).squaredNorm());
      sum += std::sqrt(best);
    }
    return sum / static_cast<double>(v.size()) < tolerance_m;
  };
  // Turns about one principal axis, alone or after a half turn about another (a cylinder's
  // symmetries: about its axis, and upside down).
  std::vector<Eigen::Matrix3d> out = {Eigen::Matrix3d::Identity()};
  const Eigen::Matrix3d axes = eig.eigenvectors();
  for (int axis = 0; axis < 3; ++axis)
    for (int flip = -1; flip < 3; ++flip) {
      if (flip == axis) continue;
      const Eigen::Matrix3d F = flip < 0
                                    ? Eigen::Matrix3d::Identity()
                                    : Eigen::AngleAxisd(M_PI, axes.col(flip)).toRotationMatrix();
      for (int k = 0; k < 24; ++k) {
        if (k == 0 && flip < 0) continue;
        const Eigen::Matrix3d S =
            Eigen::AngleAxisd(2.0 * M_PI * k / 24, axes.col(axis)).toRotationMatrix() * F;
        if (moves_less_than(S)) out.push_back(S);
      }
    }
  return out;
}

}  // namespace

double Mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

ItemIdentifier TrainIdentifierOnScenes(const PickingSceneGenerator& gen, std::uint64_t seed,
                                       int first, int count,
                                       const PickingPerceptionOptions& perception,
                                       const IdentifierOptions& options, int* samples,
                                       std::vector<std::string>* failures) {
  std::vector<std::vector<float>> X;
  std::vector<int> y;
  for (int s = first; s < first + count; ++s) {
    const PickingScene scene = gen.Generate(seed, s);
    PickingView view;
    try {
      view =
          SegmentPickingArea(scene.frame.depth, scene.intrinsics, scene.T_world_camera, perception);
    } catch (const std::exception& e) {
      if (failures) failures->push_back("training scene " + std::to_string(s) + ": " + e.what());
      continue;
    }
    for (const ObjectSegment& seg : view.segments) {
      const std::uint8_t label = MajorityLabel(seg, view.points, scene.frame.labels);
      if (label == 0) continue;
      for (const PlacedItem& p : scene.items)
        if (p.label == label) {
          X.push_back(ItemFeatures(seg, view.points, scene.frame.colour, view.table));
          y.push_back(p.library_index);
        }
    }
  }
  if (X.empty())
    throw std::runtime_error("identifier training: the training scenes gave no segment");
  if (samples) *samples = static_cast<int>(X.size());
  return ItemIdentifier::Train(X, y, options);
}

PickingStudyResult RunPickingStudy(const PickingSceneGenerator& gen, const PickingStudyOptions& o) {
  if (o.scenes < 2) throw std::invalid_argument("picking study: at least 2 scenes");
  if (!(o.train_fraction > 0.0 && o.train_fraction < 1.0))
    throw std::invalid_argument("picking study: train fraction in (0, 1)");
  PickingStudyResult r;
  r.train_scenes = std::max(
      1, std::min(o.scenes - 1, static_cast<int>(std::lround(o.scenes * o.train_fraction))));
  r.test_scenes = o.scenes - r.train_scenes;
  const std::vector<PickingItem>& lib = gen.library();

  const ItemIdentifier identifier = TrainIdentifierOnScenes(
      gen, o.seed, 0, r.train_scenes, o.perception, o.identifier, &r.train_samples, &r.failures);
  std::vector<ItemShape> shapes;
  for (const PickingItem& item : lib) shapes.push_back({item.mesh, item.com_mesh_m});
  const PoseEstimator estimator(shapes, o.pose);
  std::vector<std::vector<Eigen::Matrix3d>> symmetries;
  for (const PickingItem& item : lib)
    symmetries.push_back(Symmetries(item.mesh, item.com_mesh_m, 0.003));

  const auto t0 = std::chrono::steady_clock::now();
  for (int s = r.train_scenes; s < o.scenes; ++s) {
    const PickingScene scene = gen.Generate(o.seed, s);
    std::vector<const PlacedItem*> visible;
    for (const PlacedItem& p : scene.items) {
      int pixels = 0;
      for (std::uint8_t l : scene.frame.labels) pixels += l == p.label;
      if (pixels >= o.min_visible_pixels)
        visible.push_back(&p);
      else
        ++r.hidden_items;
    }
    auto tally = [&](const PlacedItem& p) -> std::pair<PickingTally*, PickingTally*> {
      return {&r.all, &r.by_category[lib[static_cast<std::size_t>(p.library_index)].category]};
    };
    for (const PlacedItem* p : visible) {
      auto [a, c] = tally(*p);
      ++a->items;
      ++c->items;
    }
    try {
      const PickingView view = SegmentPickingArea(scene.frame.depth, scene.intrinsics,
                                                  scene.T_world_camera, o.perception);
      for (const PlacedItem* p : visible) {
        const ObjectSegment* mine = nullptr;
        for (const ObjectSegment& seg : view.segments)
          if (MajorityLabel(seg, view.points, scene.frame.labels) == p->label) {
            mine = &seg;
            break;
          }
        if (mine == nullptr) continue;
        auto [a, c] = tally(*p);
        ++a->segmented;
        ++c->segmented;
        const int id =
            identifier.Identify(ItemFeatures(*mine, view.points, scene.frame.colour, view.table));
        if (id != p->library_index) continue;
        ++a->identified;
        ++c->identified;
        try {
          std::vector<Eigen::Vector3d> pts;
          for (int i : mine->points)
            pts.push_back(view.points.p_world_m[static_cast<std::size_t>(i)]);
          const PoseEstimate est =
              estimator.Estimate(id, pts, view.table, scene.T_world_camera.translation());
          const PickingItem& item = lib[static_cast<std::size_t>(id)];
          const double pos =
              (est.T_world_item * item.com_mesh_m - p->T_world_item * item.com_mesh_m).norm();
          const double rot = Eigen::AngleAxisd(est.T_world_item.rotation().transpose() *
                                               p->T_world_item.rotation())
                                 .angle();
          const double surf = SurfaceError(item.mesh, p->T_world_item, est.T_world_item);
          double sym = rot;
          for (const Eigen::Matrix3d& S : symmetries[static_cast<std::size_t>(id)])
            sym = std::min(sym, Eigen::AngleAxisd(est.T_world_item.rotation().transpose() *
                                                  p->T_world_item.rotation() * S)
                                    .angle());
          for (PickingTally* t : {a, c}) {
            t->position_error_m.push_back(pos);
            t->rotation_error_rad.push_back(rot);
            t->symmetric_rotation_error_rad.push_back(sym);
            t->surface_error_m.push_back(surf);
          }
        } catch (const std::exception& e) {
          // The item was identified; its pose is not scored (a failure with its cause).
          r.failures.push_back("scene " + std::to_string(s) + ", item " +
                               std::to_string(p->library_index) + " pose: " + e.what());
        }
      }
    } catch (const std::exception& e) {
      r.failures.push_back("scene " + std::to_string(s) + ": " + e.what());
    }
  }
  r.seconds_per_test_scene =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
      std::max(1, r.test_scenes);
  return r;
}

}  // namespace packbot::perception
