#include "robot/sim/sim_world.h"

#include <BulletCollision/Gimpact/btGImpactCollisionAlgorithm.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <LinearMath/btConvexHullComputer.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/check.h"
#include "robot/sim/bullet_eigen.h"
#include "robot/sim/convex_piece.h"

namespace packbot::robot::sim {
namespace {

constexpr char kContainerName[] = "container";
constexpr char kGripperName[] = "gripper";

// Collision filtering: the gripper never touches the item it holds; kinematic and static
// bodies do produce contact points with each other (for the guarded move), but no forces.
constexpr int kGroupContainer = 1 << 0;
constexpr int kGroupItem = 1 << 1;
constexpr int kGroupGripper = 1 << 2;
constexpr int kGroupHeld = 1 << 3;
constexpr int kMaskContainer = kGroupItem | kGroupGripper | kGroupHeld;
constexpr int kMaskItem = kGroupContainer | kGroupItem | kGroupGripper | kGroupHeld;
constexpr int kMaskGripper = kGroupContainer | kGroupItem;
constexpr int kMaskHeld = kGroupContainer | kGroupItem;

bool IsFinitePose(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0;
}

enum class BodyKind { kContainer, kItem, kGripper };

struct Body {
  std::string name;
  BodyKind kind = BodyKind::kItem;
  ItemId item_id = -1;
  std::vector<std::unique_ptr<btCollisionShape>> children;
  std::unique_ptr<btCollisionShape> shape;
  std::vector<btScalar> mesh_vertices;
  std::vector<int> mesh_indices;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_array;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> rigid;
  // Item mesh frame expressed in the body (centre-of-mass principal) frame.
  Eigen::Isometry3d T_body_item = Eigen::Isometry3d::Identity();
  double mass_kg = 0.0;
  btVector3 local_inertia{0, 0, 0};
  std::vector<Eigen::Vector3d> vertices_item_m;
  int num_pieces = 0;
};

// A convex piece shrunk by `margin` so that piece + margin is the original hull.
std::unique_ptr<btConvexHullShape> MakeHullShape(const std::vector<Eigen::Vector3d>& all_points,
                                                 double margin, double tolerance_m) {
  const std::vector<Eigen::Vector3d> points = SimplifiedHullVertices(all_points, tolerance_m);
  std::vector<double> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer computer;
  const btScalar shrunk = computer.compute(coords.data(), 3 * sizeof(double),
                                           static_cast<int>(points.size()), margin, 0.25);
  if (shrunk < 0 || computer.vertices.size() < 4) {
    computer.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()), 0, 0);
  }
  auto shape = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < computer.vertices.size(); ++i) {
    shape->addPoint(computer.vertices[i], /*recalculateLocalAabb=*/false);
  }
  shape->recalcLocalAabb();
  shape->setMargin(static_cast<btScalar>(shrunk > 0 ? shrunk : margin));
  return shape;
}

void ValidateOptions(const SimWorldOptions& o) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("SimWorldOptions: " + what);
  };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.wall_thickness_m)) fail("wall_thickness_m must be finite and > 0");
  if (!std::isfinite(o.friction) || o.friction < 0.0) fail("friction must be finite and >= 0");
  if (!std::isfinite(o.rolling_friction) || o.rolling_friction < 0.0 || !std::isfinite(o.spinning_friction) ||
      o.spinning_friction < 0.0) {
    fail("rolling_friction and spinning_friction must be finite and >= 0");
  }
  for (double damping : {o.linear_damping, o.angular_damping}) {
    if (!std::isfinite(damping) || damping < 0.0 || damping > 1.0) {
      fail("linear_damping and angular_damping must be in [0, 1]");
    }
  }
  if (!std::isfinite(o.restitution) || o.restitution < 0.0 || o.restitution > 1.0) {
    fail("restitution must be in [0, 1]");
  }
  if (!std::isfinite(o.gravity_m_s2)) fail("gravity_m_s2 must be finite");
  if (!positive(o.time_step_s) || o.time_step_s > 0.1) fail("time_step_s must be in (0, 0.1]");
  if (o.solver_iterations < 1) fail("solver_iterations must be >= 1");
  if (!positive(o.collision_margin_m) || o.collision_margin_m > 0.01) {
    fail("collision_margin_m must be in (0, 0.01]");
  }
  if (!std::isfinite(o.hull_tolerance_m) || o.hull_tolerance_m < 0.0 || o.hull_tolerance_m > 0.01) {
    fail("hull_tolerance_m must be in [0, 0.01] (metres; 0 keeps every hull vertex)");
  }
  if (!positive(o.gripper_length_m)) fail("gripper_length_m must be finite and > 0");
  if (!positive(o.gripper_radius_m)) fail("gripper_radius_m must be finite and > 0");
}

}  // namespace

const char* CollisionShapeModeName(CollisionShapeMode mode) {
  switch (mode) {
    case CollisionShapeMode::kConvexDecomposition:
      return "convex_decomposition";
    case CollisionShapeMode::kGImpact:
      return "gimpact";
    case CollisionShapeMode::kConvexHull:
      return "convex_hull";
  }
  return "unknown";
}

struct SimWorld::Impl {
  Eigen::Vector3d size_m;
  SimWorldOptions options;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<Body> container;
  std::vector<std::unique_ptr<Body>> items;
  std::unique_ptr<Body> gripper;
  std::optional<ItemId> held;
  Eigen::Isometry3d T_gripper_item = Eigen::Isometry3d::Identity();
  long steps = 0;

  ~Impl() {
    if (!world) return;
    for (auto& item : items) world->removeRigidBody(item->rigid.get());
    if (gripper) world->removeRigidBody(gripper->rigid.get());
    if (container) world->removeRigidBody(container->rigid.get());
  }

  double dt() const { return options.time_step_s; }
  btScalar body_friction() const { return static_cast<btScalar>(std::sqrt(options.friction)); }
  btScalar body_restitution() const {
    return static_cast<btScalar>(std::sqrt(options.restitution));
  }

  Body& item(ItemId id) const {
    PB_CHECK_MSG(id >= 0 && id < static_cast<int>(items.size()), "no item with id " << id);
    return *items[id];
  }

  static const Body* BodyOf(const btCollisionObject* object) {
    return static_cast<const Body*>(object->getUserPointer());
  }

  Eigen::Isometry3d ItemPose(const Body& body) const {
    return FromBt(body.rigid->getWorldTransform()) * body.T_body_item;
  }

  void BuildContainer() {
    container = std::make_unique<Body>();
    container->name = kContainerName;
    container->kind = BodyKind::kContainer;
    auto compound = std::make_unique<btCompoundShape>();
    const double t = options.wall_thickness_m;
    const double L = size_m.x(), W = size_m.y(), H = size_m.z();
    // (full size, centre) of the floor and the four walls.
    const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boxes = {
        {{L + 2 * t, W + 2 * t, t}, {L / 2, W / 2, -t / 2}},
        {{t, W + 2 * t, H}, {-t / 2, W / 2, H / 2}},
        {{t, W + 2 * t, H}, {L + t / 2, W / 2, H / 2}},
        {{L, t, H}, {L / 2, -t / 2, H / 2}},
        {{L, t, H}, {L / 2, W + t / 2, H / 2}},
    };
    for (const auto& [size, centre] : boxes) {
      auto box = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(size / 2)));
      box->setMargin(static_cast<btScalar>(options.collision_margin_m));
      btTransform pose = btTransform::getIdentity();
      pose.setOrigin(ToBt(centre));
      compound->addChildShape(pose, box.get());
      container->children.push_back(std::move(box));
    }
    container->shape = std::move(compound);
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, container->shape.get());
    info.m_friction = body_friction();
    info.m_restitution = body_restitution();
    info.m_rollingFriction = static_cast<btScalar>(options.rolling_friction);
    info.m_spinningFriction = static_cast<btScalar>(options.spinning_friction);
    container->rigid = std::make_unique<btRigidBody>(info);
    container->rigid->setUserPointer(container.get());
    world->addRigidBody(container->rigid.get(), kGroupContainer, kMaskContainer);
  }

  // Creates the gripper at T_world_gripper, or moves it there.
  void PutGripper(const Eigen::Isometry3d& T_world_gripper) {
    if (!gripper) {
      BuildGripper(T_world_gripper);
      return;
    }
    gripper->rigid->setWorldTransform(ToBt(T_world_gripper));
    gripper->rigid->setInterpolationWorldTransform(ToBt(T_world_gripper));
    gripper->motion->setWorldTransform(ToBt(T_world_gripper));
  }

  void BuildGripper(const Eigen::Isometry3d& T_world_gripper) {
    gripper = std::make_unique<Body>();
    gripper->name = kGripperName;
    gripper->kind = BodyKind::kGripper;
    auto compound = std::make_unique<btCompoundShape>();
    const double r = options.gripper_radius_m, half = options.gripper_length_m / 2;
    auto cylinder = std::make_unique<btCylinderShapeZ>(btVector3(r, r, half));
    cylinder->setMargin(static_cast<btScalar>(std::min(options.collision_margin_m, r / 2)));
    btTransform pose = btTransform::getIdentity();
    pose.setOrigin(btVector3(0, 0, half));
    compound->addChildShape(pose, cylinder.get());
    gripper->children.push_back(std::move(cylinder));
    gripper->shape = std::move(compound);
    gripper->motion = std::make_unique<btDefaultMotionState>(ToBt(T_world_gripper));
    btRigidBody::btRigidBodyConstructionInfo info(0, gripper->motion.get(), gripper->shape.get());
    info.m_friction = body_friction();
    info.m_restitution = body_restitution();
    gripper->rigid = std::make_unique<btRigidBody>(info);
    gripper->rigid->setCollisionFlags(gripper->rigid->getCollisionFlags() |
                                      btCollisionObject::CF_KINEMATIC_OBJECT);
    gripper->rigid->setActivationState(DISABLE_DEACTIVATION);
    gripper->rigid->setUserPointer(gripper.get());
    world->addRigidBody(gripper->rigid.get(), kGroupGripper, kMaskGripper);
  }

  // Sets a kinematic body's pose for the next step (Bullet derives its velocity).
  static void SetKinematicTarget(Body& body, const btTransform& T_world_body) {
    body.motion->setWorldTransform(T_world_body);
  }

  void SetGripperTarget(const Eigen::Isometry3d& T_world_gripper) {
    SetKinematicTarget(*gripper, ToBt(T_world_gripper));
    if (held) {
      Body& body = item(*held);
      SetKinematicTarget(body, ToBt(T_world_gripper * T_gripper_item * body.T_body_item.inverse()));
    }
  }

  void StepOnce() {
    world->stepSimulation(static_cast<btScalar>(dt()), 1, static_cast<btScalar>(dt()));
    ++steps;
  }

  void ReleaseHeld() {
    if (!held) return;
    Body& body = item(*held);
    btRigidBody* rigid = body.rigid.get();
    world->removeRigidBody(rigid);
    rigid->setCollisionFlags(rigid->getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
    rigid->setMassProps(static_cast<btScalar>(body.mass_kg), body.local_inertia);
    rigid->updateInertiaTensor();
    rigid->setLinearVelocity(btVector3(0, 0, 0));
    rigid->setAngularVelocity(btVector3(0, 0, 0));
    rigid->clearForces();
    rigid->forceActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(rigid, kGroupItem, kMaskItem);
    held.reset();
  }
};

SimWorld::SimWorld(const Eigen::Vector3d& container_inner_size_m, const SimWorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!container_inner_size_m.allFinite() || (container_inner_size_m.array() <= 0.0).any()) {
    throw std::invalid_argument("SimWorld: container_inner_size_m must be finite and > 0");
  }
  ValidateOptions(options);
  Impl& w = *impl_;
  w.size_m = container_inner_size_m;
  w.options = options;
  w.config = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<btCollisionDispatcher>(w.config.get());
  btGImpactCollisionAlgorithm::registerAlgorithm(w.dispatcher.get());
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  w.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  w.world = std::make_unique<btDiscreteDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(),
                                                      w.solver.get(), w.config.get());
  w.world->setGravity(btVector3(0, 0, static_cast<btScalar>(-options.gravity_m_s2)));
  w.world->getSolverInfo().m_numIterations = options.solver_iterations;
  w.BuildContainer();
}

SimWorld::~SimWorld() = default;
SimWorld::SimWorld(SimWorld&&) noexcept = default;
SimWorld& SimWorld::operator=(SimWorld&&) noexcept = default;

ItemId SimWorld::AddItem(const SimItemSpec& spec, const Eigen::Isometry3d& T_world_item) {
  Impl& w = *impl_;
  const std::string where = "SimWorld::AddItem('" + spec.name + "'): ";
  if (spec.name.empty() || spec.name == kContainerName || spec.name == kGripperName) {
    throw std::invalid_argument(where + "the name must be non-empty and not '" +
                                kContainerName + "' or '" + kGripperName + "'");
  }
  if (FindItem(spec.name)) throw std::invalid_argument(where + "an item of that name exists");
  if (!std::isfinite(spec.mass_kg) || spec.mass_kg <= 0.0) {
    throw std::invalid_argument(where + "mass_kg must be finite and > 0");
  }
  if (!spec.com_mesh_m.allFinite()) throw std::invalid_argument(where + "com_mesh_m is not finite");
  const Eigen::Matrix3d& I = spec.inertia_com_kg_m2;
  if (!I.allFinite() || (I - I.transpose()).norm() > 1e-9 * std::max(1e-12, I.norm())) {
    throw std::invalid_argument(where + "inertia_com_kg_m2 must be finite and symmetric");
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(I);
  if (eigen.info() != Eigen::Success || eigen.eigenvalues().minCoeff() <= 0.0) {
    throw std::invalid_argument(where + "inertia_com_kg_m2 must be positive definite");
  }
  if (!IsFinitePose(T_world_item)) {
    throw std::invalid_argument(where + "T_world_item must be finite with a rotation matrix");
  }
  if (spec.shape_mode != CollisionShapeMode::kConvexDecomposition) {
    // DecomposeConvex validates the mesh itself.
    const geometry::MeshValidationReport report = geometry::ValidateMesh(spec.mesh);
    if (!report.IsClosedManifold()) {
      std::string problems;
      for (const auto& p : report.Problems()) problems += " " + p;
      throw std::invalid_argument(where + "the mesh is not closed:" + problems);
    }
  }

  auto body = std::make_unique<Body>();
  body->name = spec.name;
  body->kind = BodyKind::kItem;
  body->item_id = static_cast<ItemId>(w.items.size());
  body->mass_kg = spec.mass_kg;
  body->vertices_item_m = spec.mesh.vertices_m;
  Eigen::Matrix3d R_item_body = eigen.eigenvectors();
  if (R_item_body.determinant() < 0) R_item_body.col(2) *= -1.0;
  Eigen::Isometry3d T_item_body = Eigen::Isometry3d::Identity();
  T_item_body.linear() = R_item_body;
  T_item_body.translation() = spec.com_mesh_m;
  body->T_body_item = T_item_body.inverse();
  const Eigen::Vector3d moments = eigen.eigenvalues();
  body->local_inertia = ToBt(moments);
  const double margin = w.options.collision_margin_m;

  if (spec.shape_mode == CollisionShapeMode::kGImpact) {
    for (const auto& v : spec.mesh.vertices_m) {
      const Eigen::Vector3d p = body->T_body_item * v;
      body->mesh_vertices.insert(body->mesh_vertices.end(), {static_cast<btScalar>(p.x()),
                                                             static_cast<btScalar>(p.y()),
                                                             static_cast<btScalar>(p.z())});
    }
    for (const auto& f : spec.mesh.faces) body->mesh_indices.insert(body->mesh_indices.end(), {f[0], f[1], f[2]});
    body->mesh_array = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(spec.mesh.faces.size()), body->mesh_indices.data(), 3 * sizeof(int),
        static_cast<int>(spec.mesh.vertices_m.size()), body->mesh_vertices.data(),
        3 * sizeof(btScalar));
    auto shape = std::make_unique<btGImpactMeshShape>(body->mesh_array.get());
    shape->setMargin(static_cast<btScalar>(margin));
    shape->updateBound();
    body->shape = std::move(shape);
    body->num_pieces = 1;
  } else {
    std::vector<ConvexHull> hulls;
    if (spec.shape_mode == CollisionShapeMode::kConvexDecomposition) {
      hulls = DecomposeConvex(spec.mesh, w.options.decomposition, w.options.decomposition_cache_dir)
                  .hulls;
    } else {
      hulls = {ConvexHull{spec.mesh.vertices_m}};
    }
    auto compound = std::make_unique<btCompoundShape>();
    const btTransform T_body_item = ToBt(body->T_body_item);
    for (const auto& hull : hulls) {
      auto child = MakeHullShape(hull.vertices_m, margin, w.options.hull_tolerance_m);
      compound->addChildShape(T_body_item, child.get());
      body->children.push_back(std::move(child));
    }
    body->shape = std::move(compound);
    body->num_pieces = static_cast<int>(hulls.size());
  }

  body->motion = std::make_unique<btDefaultMotionState>(ToBt(T_world_item * T_item_body));
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(spec.mass_kg),
                                                body->motion.get(), body->shape.get(),
                                                body->local_inertia);
  info.m_friction = w.body_friction();
  info.m_restitution = w.body_restitution();
  info.m_rollingFriction = static_cast<btScalar>(w.options.rolling_friction);
  info.m_spinningFriction = static_cast<btScalar>(w.options.spinning_friction);
  info.m_linearDamping = static_cast<btScalar>(w.options.linear_damping);
  info.m_angularDamping = static_cast<btScalar>(w.options.angular_damping);
  body->rigid = std::make_unique<btRigidBody>(info);
  body->rigid->setActivationState(DISABLE_DEACTIVATION);
  body->rigid->setUserPointer(body.get());
  w.world->addRigidBody(body->rigid.get(), kGroupItem, kMaskItem);
  w.items.push_back(std::move(body));
  return static_cast<ItemId>(w.items.size() - 1);
}

int SimWorld::num_items() const { return static_cast<int>(impl_->items.size()); }

const std::string& SimWorld::item_name(ItemId id) const { return impl_->item(id).name; }

std::optional<ItemId> SimWorld::FindItem(const std::string& name) const {
  for (const auto& body : impl_->items) {
    if (body->name == name) return body->item_id;
  }
  return std::nullopt;
}

int SimWorld::NumCollisionPieces(ItemId id) const { return impl_->item(id).num_pieces; }

Eigen::Isometry3d SimWorld::ItemPose(ItemId id) const { return impl_->ItemPose(impl_->item(id)); }

BodyVelocity SimWorld::ItemVelocity(ItemId id) const {
  const Body& body = impl_->item(id);
  return {FromBt(body.rigid->getLinearVelocity()), FromBt(body.rigid->getAngularVelocity())};
}

bool SimWorld::IsInsideContainer(ItemId id, double tolerance_m) const {
  const Body& body = impl_->item(id);
  const Eigen::Isometry3d T = impl_->ItemPose(body);
  const Eigen::Array3d lo = Eigen::Array3d::Constant(-tolerance_m);
  const Eigen::Array3d hi = impl_->size_m.array() + tolerance_m;
  for (const auto& v : body.vertices_item_m) {
    const Eigen::Array3d p = (T * v).array();
    if ((p < lo).any() || (p > hi).any()) return false;
  }
  return true;
}

void SimWorld::Attach(ItemId id, const Eigen::Isometry3d& T_item_gripper) {
  Impl& w = *impl_;
  PB_CHECK_MSG(!w.held, "the gripper already holds '" << w.item(*w.held).name << "'");
  PB_CHECK_MSG(IsFinitePose(T_item_gripper), "T_item_gripper must be a finite rigid transform");
  Body& body = w.item(id);
  w.PutGripper(w.ItemPose(body) * T_item_gripper);
  btRigidBody* rigid = body.rigid.get();
  w.world->removeRigidBody(rigid);
  rigid->setMassProps(0, btVector3(0, 0, 0));
  rigid->setCollisionFlags(rigid->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  rigid->setLinearVelocity(btVector3(0, 0, 0));
  rigid->setAngularVelocity(btVector3(0, 0, 0));
  rigid->clearForces();
  rigid->setInterpolationWorldTransform(rigid->getWorldTransform());
  body.motion->setWorldTransform(rigid->getWorldTransform());
  rigid->forceActivationState(DISABLE_DEACTIVATION);
  w.world->addRigidBody(rigid, kGroupHeld, kMaskHeld);
  w.held = id;
  w.T_gripper_item = T_item_gripper.inverse();
}

void SimWorld::PlaceGripper(const Eigen::Isometry3d& T_world_gripper) {
  Impl& w = *impl_;
  PB_CHECK_MSG(!w.held, "PlaceGripper: the gripper holds '" << w.item(*w.held).name << "'; release it first");
  if (!IsFinitePose(T_world_gripper)) {
    throw std::invalid_argument("SimWorld::PlaceGripper: T_world_gripper must be a finite rigid transform");
  }
  w.PutGripper(T_world_gripper);
}

std::optional<ItemId> SimWorld::held_item() const { return impl_->held; }

std::optional<Eigen::Isometry3d> SimWorld::GripperPose() const {
  if (!impl_->gripper) return std::nullopt;
  return FromBt(impl_->gripper->rigid->getWorldTransform());
}

GripperMoveResult SimWorld::MoveGripperStraight(const Eigen::Vector3d& p_world_target_m,
                                                double speed_m_s, const GuardedMoveOptions& guard) {
  Impl& w = *impl_;
  PB_CHECK_MSG(w.gripper != nullptr, "MoveGripperStraight needs a gripper (call Attach first)");
  if (!std::isfinite(speed_m_s) || speed_m_s <= 0.0) {
    throw std::invalid_argument("SimWorld::MoveGripperStraight: speed_m_s must be finite and > 0");
  }
  if (!p_world_target_m.allFinite()) {
    throw std::invalid_argument("SimWorld::MoveGripperStraight: the target is not finite");
  }
  GripperMoveResult result;
  // Start from the last commanded pose, not from where the last step left the body.
  btTransform commanded;
  w.gripper->motion->getWorldTransform(commanded);
  const Eigen::Isometry3d T_start = FromBt(commanded);
  const Eigen::Vector3d start = T_start.translation();
  const double distance = (p_world_target_m - start).norm();
  const long n_steps =
      distance == 0.0 ? 0 : static_cast<long>(std::ceil(distance / (speed_m_s * w.dt()) - 1e-9));
  std::map<std::pair<std::string, std::string>, ContactPair> touched;
  for (long k = 1; k <= n_steps; ++k) {
    const double s = std::min(1.0, static_cast<double>(k) * speed_m_s * w.dt() / distance);
    Eigen::Isometry3d T = T_start;
    T.translation() = start + s * (p_world_target_m - start);
    w.SetGripperTarget(T);
    w.StepOnce();
    result.duration_s += w.dt();

    // Total contact force on the gripper + held item, and contacts with the container.
    Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
    double min_static_distance = 0.0;
    btDispatcher* dispatcher = w.world->getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      const Body* a = Impl::BodyOf(manifold->getBody0());
      const Body* b = Impl::BodyOf(manifold->getBody1());
      auto is_tool = [&](const Body* body) {
        return body->kind == BodyKind::kGripper || (w.held && body->item_id == *w.held &&
                                                   body->kind == BodyKind::kItem);
      };
      const bool tool_a = is_tool(a), tool_b = is_tool(b);
      if (tool_a == tool_b) continue;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& point = manifold->getContactPoint(p);
        const double distance_m = point.getDistance();
        if (distance_m > 0.0) continue;
        const double impulse = point.getAppliedImpulse();
        // The impulse acts on body 0 along normalWorldOnB and on body 1 against it.
        const Eigen::Vector3d f = FromBt(point.m_normalWorldOnB) * (impulse / w.dt());
        force_n += tool_a ? f : Eigen::Vector3d(-f);
        const Body* other = tool_a ? b : a;
        if (other->kind == BodyKind::kContainer) {
          min_static_distance = std::min(min_static_distance, distance_m);
        }
        auto key = std::minmax(a->name, b->name);
        ContactPair& pair = touched[{key.first, key.second}];
        if (pair.num_points == 0) {
          pair.body_a = key.first;
          pair.body_b = key.second;
          pair.min_distance_m = distance_m;
        }
        ++pair.num_points;
        pair.min_distance_m = std::min(pair.min_distance_m, distance_m);
        pair.max_impulse_n_s = std::max(pair.max_impulse_n_s, impulse);
      }
    }
    result.max_force_n = std::max(result.max_force_n, force_n.norm());
    std::ostringstream reason;
    if (force_n.norm() > guard.max_force_n) {
      reason << "contact force " << force_n.norm() << " N > " << guard.max_force_n << " N";
    } else if (-min_static_distance > guard.max_static_penetration_m) {
      reason << "pressed " << -min_static_distance * 1e3 << " mm into the container";
    }
    if (!reason.str().empty()) {
      result.guarded_stop = true;
      result.guard_reason = reason.str();
      // Hold still where the guard tripped.
      w.SetGripperTarget(T);
      if (guard.release_on_stop) w.ReleaseHeld();
      break;
    }
    if (k == n_steps) result.reached_target = true;
  }
  if (n_steps == 0) result.reached_target = true;
  for (auto& [key, pair] : touched) result.contacts.push_back(pair);
  return result;
}

void SimWorld::Release() { impl_->ReleaseHeld(); }

void SimWorld::RemoveGripper() {
  Impl& w = *impl_;
  w.ReleaseHeld();
  if (!w.gripper) return;
  w.world->removeRigidBody(w.gripper->rigid.get());
  w.gripper.reset();
}

void SimWorld::Step(int steps) {
  for (int i = 0; i < steps; ++i) impl_->StepOnce();
}

SettleResult SimWorld::Settle(double max_time_s, double max_linear_m_s, double max_angular_rad_s,
                              double still_time_s) {
  Impl& w = *impl_;
  if (!std::isfinite(max_time_s) || max_time_s < 0.0 || !std::isfinite(still_time_s) ||
      still_time_s < 0.0) {
    throw std::invalid_argument("SimWorld::Settle: times must be finite and >= 0");
  }
  SettleResult result;
  const long max_steps = std::lround(max_time_s / w.dt());
  const long still_steps = std::max(1L, std::lround(still_time_s / w.dt()));
  long still = 0, k = 0;
  for (; k < max_steps; ++k) {
    w.StepOnce();
    bool slow = true;
    for (const auto& body : w.items) {
      if (w.held && body->item_id == *w.held) continue;
      slow = slow && body->rigid->getLinearVelocity().length() < max_linear_m_s &&
             body->rigid->getAngularVelocity().length() < max_angular_rad_s;
    }
    still = slow ? still + 1 : 0;
    if (still >= still_steps) {
      result.settled = true;
      ++k;
      break;
    }
  }
  result.simulated_time_s = static_cast<double>(k) * w.dt();
  return result;
}

std::vector<ContactPair> SimWorld::Contacts(double max_distance_m) const {
  const Impl& w = *impl_;
  std::map<std::pair<std::string, std::string>, ContactPair> pairs;
  btDispatcher* dispatcher = w.world->getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const Body* a = Impl::BodyOf(manifold->getBody0());
    const Body* b = Impl::BodyOf(manifold->getBody1());
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.getDistance() > max_distance_m) continue;
      auto key = std::minmax(a->name, b->name);
      ContactPair& pair = pairs[{key.first, key.second}];
      if (pair.num_points == 0) {
        pair.body_a = key.first;
        pair.body_b = key.second;
        pair.min_distance_m = point.getDistance();
      }
      ++pair.num_points;
      pair.min_distance_m = std::min<double>(pair.min_distance_m, point.getDistance());
      pair.max_impulse_n_s = std::max<double>(pair.max_impulse_n_s, point.getAppliedImpulse());
    }
  }
  std::vector<ContactPair> result;
  for (auto& [key, pair] : pairs) result.push_back(pair);
  return result;
}

double SimWorld::time_s() const { return static_cast<double>(impl_->steps) * impl_->dt(); }
long SimWorld::num_steps() const { return impl_->steps; }
const Eigen::Vector3d& SimWorld::container_inner_size_m() const { return impl_->size_m; }
const SimWorldOptions& SimWorld::options() const { return impl_->options; }

}  // namespace packbot::robot::sim
