#include "switchit/sim/physical_panel.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/pose.h"
#include "geometry/primitives.h"
#include "robot/sim/bullet_eigen.h"

namespace packbot::switchit {
namespace {

using robot::sim::FromBt;
using robot::sim::ToBt;

using geometry::MakePose;

Eigen::Isometry3d At(const Eigen::Vector3d& p) { return Eigen::Isometry3d(Eigen::Translation3d(p)); }

perception::SurfaceTexture Solid(const Eigen::Vector3d& rgb) {
  perception::SurfaceTexture t;
  t.base_rgb = rgb;
  return t;
}

constexpr btScalar kMargin = 0.0005;
constexpr int kGroupPanel = 1, kGroupTip = 2, kGroupCarrier = 4;
// The arm's compliance across the actuator's axis: stiffness (N/m), damping (N s/m), and the
// most it gives (m).
constexpr double kLateralStiffnessNPerM = 5000.0;
constexpr double kLateralDampingNSPerM = 5.0;
constexpr btScalar kLateralPlayM = 0.004f;

}  // namespace

const char* TipShapeName(TipShape shape) {
  switch (shape) {
    case TipShape::kCylinder: return "cylinder";
    case TipShape::kScallop: return "scallop";
  }
  return "?";
}

TipShape TipShapeByName(const std::string& name) {
  if (name == "cylinder") return TipShape::kCylinder;
  if (name == "scallop") return TipShape::kScallop;
  throw std::invalid_argument("unknown tip shape '" + name + "' (cylinder or scallop)");
}

void ValidatePhysicalPanelOptions(const PhysicalPanelOptions& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("PhysicalPanelOptions: " + what); };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.time_step_s) || o.time_step_s > 0.005) fail("time_step_s must lie in (0, 0.005] s");
  if (o.solver_iterations < 1) fail("solver_iterations must be >= 1");
  if (!positive(o.actuator_speed_m_s)) fail("actuator_speed_m_s must be finite and > 0");
  if (!positive(o.actuator_force_n)) fail("actuator_force_n must be finite and > 0");
  if (!positive(o.servo_speed_rad_s)) fail("servo_speed_rad_s must be finite and > 0");
  if (!positive(o.tip_radius_m) || !positive(o.tip_length_m)) fail("tip_radius_m and tip_length_m must be finite and > 0");
  if (!(o.tip_friction >= 0.0) || !std::isfinite(o.tip_friction)) fail("tip_friction must be finite and >= 0");
  if (!(o.button_friction >= 0.0) || !std::isfinite(o.button_friction)) fail("button_friction must be finite and >= 0");
}

struct PhysicalPanelWorld::Impl {
  struct Button {
    PhysicalButtonSpec spec;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
    std::unique_ptr<btTypedConstraint> joint;
    btSliderConstraint* slider = nullptr;  // push buttons
    geometry::TriangleMesh mesh;           // in the body frame
    Eigen::Vector3d rest_m = Eigen::Vector3d::Zero();  // push: the cap's centre at rest
    double arm_m = 0.0;                    // toggle / rocker: the lever arm of the force (m)
    double centre_travel_m = 0.0;          // toggle / rocker: the arc from a rest to the centre
    double damping_ns_per_m = 0.0;         // push: the mechanism's viscous damping
    bool on = false, latched = false, armed = true;
    int changes = 0;
    double travel_m = 0.0, angle_rad = 0.0;
  };

  CalibratedArm truth;
  Eigen::Isometry3d T_panel_camera;
  PhysicalPanelOptions options;
  std::vector<PanelPart> plate_parts;  // the plate with its tag (RenderedPanel's)

  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;

  std::unique_ptr<btBoxShape> plate_shape;
  std::unique_ptr<btDefaultMotionState> plate_motion;
  std::unique_ptr<btRigidBody> plate;
  std::vector<Button> buttons;

  std::vector<std::unique_ptr<btCollisionShape>> tip_children;
  std::unique_ptr<btCompoundShape> tip_shape;
  std::unique_ptr<btDefaultMotionState> tip_motion;
  std::unique_ptr<btRigidBody> tip;
  std::unique_ptr<btSphereShape> carrier_shape;
  std::unique_ptr<btDefaultMotionState> carrier_motion;
  std::unique_ptr<btRigidBody> carrier;
  std::unique_ptr<btGeneric6DofSpring2Constraint> actuator;
  btJointFeedback feedback;

  ArmJoints joints, target;
  double owed_s = 0.0;  // simulated time asked for but not yet stepped
  double recess_m = 0.0;  // the scalloped tip's face behind its pins
  double time_s = 0.0, peak_force_n = 0.0;
  int halts = 0;

  ~Impl() {
    if (!world) return;
    if (actuator) world->removeConstraint(actuator.get());
    for (auto& b : buttons) {
      if (b.joint) world->removeConstraint(b.joint.get());
      if (b.body) world->removeRigidBody(b.body.get());
    }
    if (tip) world->removeRigidBody(tip.get());
    if (carrier) world->removeRigidBody(carrier.get());
    if (plate) world->removeRigidBody(plate.get());
  }

  // The actuator's base (the tip at zero extension) and its axis, panel frame.
  Eigen::Isometry3d CarrierPose(const ArmJoints& j) const {
    ArmJoints zero = j, one = j;
    zero.extension_m = 0.0;
    one.extension_m = 1.0;
    const Eigen::Vector3d p0 = T_panel_camera * truth.TipInCamera(zero);
    const Eigen::Vector3d x = (T_panel_camera * truth.TipInCamera(one) - p0).normalized();
    const Eigen::Vector3d helper = std::abs(x.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d y = helper.cross(x).normalized();
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = y;
    R.col(2) = x.cross(y);
    return MakePose(R, p0);
  }

  double MeasuredExtension() const {
    btTransform carrier_pose, tip_pose;
    carrier->getMotionState()->getWorldTransform(carrier_pose);
    tip_pose = tip->getWorldTransform();
    return (FromBt(carrier_pose).inverse() * FromBt(tip_pose).translation()).x();
  }

  std::unique_ptr<btRigidBody> AddBody(btCollisionShape* shape, double mass_kg, const Eigen::Isometry3d& pose,
                                       std::unique_ptr<btDefaultMotionState>* motion, double friction, int group,
                                       int mask, int collision_flags = 0) {
    btVector3 inertia(0, 0, 0);
    if (mass_kg > 0) shape->calculateLocalInertia(static_cast<btScalar>(mass_kg), inertia);
    *motion = std::make_unique<btDefaultMotionState>(ToBt(pose));
    btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass_kg), motion->get(), shape, inertia);
    info.m_friction = static_cast<btScalar>(friction);
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setCollisionFlags(body->getCollisionFlags() | collision_flags);
    world->addRigidBody(body.get(), group, mask);
    return body;
  }

  void AddButton(const PhysicalButtonSpec& spec) {
    const std::string where = "PhysicalButtonSpec '" + spec.name + "': ";
    try {
      ValidateForceStroke(spec.curve);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + e.what());
    }
    const Eigen::Vector3d& plate_size = options.plate.plate_size_m;
    if (!spec.centre_m.allFinite() || std::abs(spec.centre_m.x()) > 0.5 * plate_size.x() ||
        std::abs(spec.centre_m.y()) > 0.5 * plate_size.y()) {
      throw std::invalid_argument(where + "centre_m (" + std::to_string(spec.centre_m.x()) + ", " +
                                  std::to_string(spec.centre_m.y()) + ") lies off the plate (|x| <= " +
                                  std::to_string(0.5 * plate_size.x()) + ", |y| <= " + std::to_string(0.5 * plate_size.y()) +
                                  " m)");
    }
    Button b;
    b.spec = spec;
    const Eigen::Vector3d centre(spec.centre_m.x(), spec.centre_m.y(), 0.0);
    if (!(spec.moving_mass_kg >= 0.0) || !std::isfinite(spec.moving_mass_kg)) {
      throw std::invalid_argument(where + "moving_mass_kg must be finite and >= 0");
    }
    const double mass =
        spec.moving_mass_kg > 0.0 ? spec.moving_mass_kg : (spec.type == ButtonType::kPush ? 0.005 : 0.05);
    switch (spec.type) {
      case ButtonType::kPush: {
        if (!(spec.cap_radius_m > 0.0) || !(spec.cap_height_m > spec.curve.total_travel_m)) {
          throw std::invalid_argument(where + "a push button needs a cap radius > 0 and a cap standing prouder than its total travel");
        }
        if (spec.operation == Operation::kAlternating) {
          throw std::invalid_argument(where + "a push button is momentary or latching");
        }
        if (spec.operation == Operation::kLatching &&
            !(spec.latch_depth_m > 0.0 && spec.latch_depth_m < spec.curve.operating_travel_m)) {
          throw std::invalid_argument(where + "latch_depth_m must lie in (0, operating travel)");
        }
        // The cap reaches from its face down into the plate by its travel and 2 mm.
        const double length = spec.cap_height_m + spec.curve.total_travel_m + 0.002;
        b.rest_m = centre + Eigen::Vector3d(0, 0, spec.cap_height_m - 0.5 * length);
        auto shape = std::make_unique<btCylinderShapeZ>(
            btVector3(static_cast<btScalar>(spec.cap_radius_m), static_cast<btScalar>(spec.cap_radius_m),
                      static_cast<btScalar>(0.5 * length)));
        shape->setMargin(kMargin);
        b.mesh = geometry::MakeCylinder(spec.cap_radius_m, length, 32);
        b.shape = std::move(shape);
        b.body = AddBody(b.shape.get(), mass, At(b.rest_m), &b.motion, options.button_friction, kGroupPanel,
                         kGroupTip);
        // Slider frames: x along the press (-z of the panel), at the cap's rest.
        Eigen::Matrix3d R;
        R.col(0) = -Eigen::Vector3d::UnitZ();
        R.col(1) = Eigen::Vector3d::UnitY();
        R.col(2) = R.col(0).cross(R.col(1));
        const btTransform in_plate = ToBt(MakePose(R, b.rest_m + Eigen::Vector3d(0, 0, 0.5 * plate_size.z())));
        const btTransform in_cap = ToBt(MakePose(R, Eigen::Vector3d::Zero()));
        auto slider = std::make_unique<btSliderConstraint>(*plate, *b.body, in_plate, in_cap, true);
        slider->setLowerLinLimit(0);
        slider->setUpperLinLimit(static_cast<btScalar>(spec.curve.total_travel_m));
        slider->setLowerAngLimit(0);
        slider->setUpperAngLimit(0);
        // The stops do not bounce (Bullet's default restitution is 0.7).
        slider->setRestitutionLimLin(0.0);
        slider->setRestitutionLimAng(0.0);
        b.slider = slider.get();
        b.joint = std::move(slider);
        // A button's mechanism does not ring: the cap's motion is critically damped at the
        // curve's stiffness before the operating point (bounded for the explicit step's
        // stability). Undamped, a released cap chattered between the plate's stops and the
        // retreating tip, past the operating point and back, flipping a latch twice.
        {
          const double k = (spec.curve.operating_force_n - spec.curve.breakaway_force_n) / spec.curve.operating_travel_m;
          b.damping_ns_per_m = std::min(2.0 * std::sqrt(std::max(k, 0.0) * mass), 0.5 * mass / options.time_step_s);
        }
        break;
      }
      case ButtonType::kToggle:
      case ButtonType::kRocker: {
        if (!(spec.throw_rad > 0.0 && spec.throw_rad < 1.2)) {
          throw std::invalid_argument(where + "throw_rad must lie in (0, 1.2)");
        }
        const bool toggle = spec.type == ButtonType::kToggle;
        Eigen::Vector3d pivot = centre;
        if (toggle) {
          if (!(spec.lever_length_m > 0.0) || !(spec.lever_radius_m > 0.0)) {
            throw std::invalid_argument(where + "a toggle needs a lever length and radius > 0");
          }
          b.arm_m = spec.lever_length_m;
          auto shape = std::make_unique<btCylinderShapeZ>(
              btVector3(static_cast<btScalar>(spec.lever_radius_m), static_cast<btScalar>(spec.lever_radius_m),
                        static_cast<btScalar>(0.5 * spec.lever_length_m)));
          shape->setMargin(kMargin);
          b.shape = std::move(shape);
          b.mesh = geometry::MakeCylinder(spec.lever_radius_m, spec.lever_length_m, 16);
        } else {
          if (!(spec.rocker_size_m.allFinite() && spec.rocker_size_m.minCoeff() > 0.0)) {
            throw std::invalid_argument(where + "a rocker needs a positive size");
          }
          b.arm_m = 0.5 * spec.rocker_size_m.y();
          // The pivot stands high enough for the plate's ends to swing through the throw.
          pivot.z() = 0.5 * spec.rocker_size_m.z() + b.arm_m * std::sin(spec.throw_rad) + 0.001;
          auto shape = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * spec.rocker_size_m)));
          shape->setMargin(kMargin);
          b.shape = std::move(shape);
          b.mesh = geometry::MakeBox(spec.rocker_size_m);
        }
        b.centre_travel_m = spec.throw_rad * b.arm_m;
        if (spec.curve.operating_travel_m > b.centre_travel_m) {
          throw std::invalid_argument(where + "the operating travel is longer than the arc to the centre (" +
                                      std::to_string(b.centre_travel_m) + " m)");
        }
        // At rest on its starting side: a positive angle tips the lever's end (a rocker's
        // +y end into the plate) towards +y. Both turn about -x for a positive angle.
        const double angle = spec.start_up ? spec.throw_rad : -spec.throw_rad;
        const Eigen::Matrix3d R = Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
        const Eigen::Vector3d body_centre = toggle ? pivot + R * Eigen::Vector3d(0, 0, 0.5 * spec.lever_length_m) : pivot;
        b.body = AddBody(b.shape.get(), mass, MakePose(R, body_centre), &b.motion, options.button_friction, kGroupPanel,
                         kGroupTip);
        // Hinge frames: z along the panel's x (the axis), x along the panel's normal; the
        // body's frame is the plate's turned by the angle, so the hinge angle is 0 upright
        // and the limits are the throw either side.
        Eigen::Matrix3d hinge_axes;
        hinge_axes.col(0) = Eigen::Vector3d::UnitZ();
        hinge_axes.col(2) = Eigen::Vector3d::UnitX();
        hinge_axes.col(1) = hinge_axes.col(2).cross(hinge_axes.col(0));
        const Eigen::Vector3d pivot_in_plate = pivot + Eigen::Vector3d(0, 0, 0.5 * plate_size.z());
        const Eigen::Vector3d pivot_in_body = toggle ? Eigen::Vector3d(0, 0, -0.5 * spec.lever_length_m) : Eigen::Vector3d::Zero();
        auto hinge = std::make_unique<btHingeConstraint>(*plate, *b.body, ToBt(MakePose(hinge_axes, pivot_in_plate)),
                                                         ToBt(MakePose(hinge_axes, pivot_in_body)));
        hinge->setLimit(static_cast<btScalar>(-spec.throw_rad), static_cast<btScalar>(spec.throw_rad));
        b.joint = std::move(hinge);
        b.on = spec.start_up;
        b.angle_rad = angle;
        break;
      }
      default:
        throw std::invalid_argument(where + "a " + ButtonTypeName(spec.type) +
                                    " is not simulated yet (push, toggle and rocker are)");
    }
    world->addConstraint(b.joint.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
    buttons.push_back(std::move(b));
  }

  // The hinge angle of a toggle or rocker (+ towards +y), from its body's axes.
  double Angle(const Button& b) const {
    const Eigen::Matrix3d R = FromBt(b.body->getWorldTransform()).linear();
    if (b.spec.type == ButtonType::kToggle) {
      const Eigen::Vector3d axis = R.col(2);
      return std::atan2(axis.y(), axis.z());
    }
    const Eigen::Vector3d along = R.col(1);
    return std::atan2(-along.z(), along.y());
  }

  void ApplyButtonForces() {
    for (auto& b : buttons) {
      if (b.spec.type == ButtonType::kPush) {
        const double travel = b.slider->getLinearPos();
        b.travel_m = travel;
        const double speed_z = b.body->getLinearVelocity().z();
        b.body->applyCentralForce(
            btVector3(0, 0, static_cast<btScalar>(ForceAt(b.spec.curve, travel) - b.damping_ns_per_m * speed_z)));
        const double ot = b.spec.curve.operating_travel_m;
        bool on = b.on;
        if (b.spec.operation == Operation::kMomentary) {
          on = travel >= ot;
        } else {
          // A push-push latch: pressing past the operating point flips it, and its cam
          // catches again only once the cap has come back up near the latched rest depth
          // (a quarter of the way from it to the operating point), so a cap bouncing at the
          // bottom of one press does not flip it twice.
          if (b.armed && travel >= ot) {
            b.latched = !b.latched;
            b.armed = false;
            b.slider->setLowerLinLimit(static_cast<btScalar>(b.latched ? b.spec.latch_depth_m : 0.0));
          } else if (!b.armed && travel < 0.75 * b.spec.latch_depth_m + 0.25 * ot) {
            b.armed = true;
          }
          on = b.latched;
        }
        if (on != b.on) ++b.changes;
        b.on = on;
        continue;
      }
      const double angle = Angle(b);
      b.angle_rad = angle;
      const double side = angle >= 0.0 ? 1.0 : -1.0;
      const double arc = std::clamp((b.spec.throw_rad - std::abs(angle)) * b.arm_m, 0.0, b.centre_travel_m);
      // Over-centre: the spring holds the switch on its side with the force-stroke curve's
      // force at the lever's end, and snaps it over once it passes the centre.
      // The hinge's limits are its stops: the curve's hard stop (a cap bottoming out) does
      // not apply to a lever.
      const double torque = ForceAt(b.spec.curve, std::min(arc, b.spec.curve.total_travel_m)) * b.arm_m;
      b.body->applyTorque(btVector3(static_cast<btScalar>(-side * torque), 0, 0));
      // The contacts change over at the snap: a lever held near the centre keeps its state
      // until it is a quarter of its throw onto the other side.
      bool on = b.on;
      if (angle > 0.25 * b.spec.throw_rad) on = true;
      if (angle < -0.25 * b.spec.throw_rad) on = false;
      if (on != b.on) ++b.changes;
      b.on = on;
    }
  }

  void StepOnce() {
    const double dt = options.time_step_s;
    const double ds = options.servo_speed_rad_s * dt;
    joints.pan_rad += std::clamp(target.pan_rad - joints.pan_rad, -ds, ds);
    joints.tilt_rad += std::clamp(target.tilt_rad - joints.tilt_rad, -ds, ds);
    const btTransform pose = ToBt(CarrierPose(joints));
    carrier->getMotionState()->setWorldTransform(pose);
    carrier->setWorldTransform(pose);
    actuator->setServoTarget(0, static_cast<btScalar>(std::clamp(target.extension_m, 0.0, truth.geometry.max_extension_m)));
    ApplyButtonForces();
    world->stepSimulation(static_cast<btScalar>(dt), 1, static_cast<btScalar>(dt));
    time_s += dt;
    const Eigen::Vector3d axis = FromBt(pose.getBasis().getColumn(0));
    peak_force_n = std::max(peak_force_n, std::abs(FromBt(feedback.m_appliedForceBodyB).dot(axis)));
  }
};

PhysicalPanelWorld::PhysicalPanelWorld(const CalibratedArm& truth, const Eigen::Isometry3d& T_camera_panel,
                                       const std::vector<PhysicalButtonSpec>& buttons,
                                       const PhysicalPanelOptions& options, const ArmJoints& start)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  ValidatePhysicalPanelOptions(options);
  ValidateArmGeometry(truth.geometry);
  w.truth = truth;
  w.T_panel_camera = T_camera_panel.inverse();
  w.options = options;
  w.plate_parts = {RenderedPanel(options.plate).parts().front()};  // checks the plate and tag
  w.joints = w.target = start;
  w.joints.extension_m = w.target.extension_m = std::clamp(start.extension_m, 0.0, truth.geometry.max_extension_m);

  w.config = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<btCollisionDispatcher>(w.config.get());
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  w.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  w.world = std::make_unique<btDiscreteDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(), w.solver.get(),
                                                      w.config.get());
  w.world->setGravity(btVector3(0, -9.81f, 0));
  w.world->getSolverInfo().m_numIterations = options.solver_iterations;

  const Eigen::Vector3d& plate = options.plate.plate_size_m;
  w.plate_shape = std::make_unique<btBoxShape>(ToBt(Eigen::Vector3d(0.5 * plate)));
  w.plate = w.AddBody(w.plate_shape.get(), 0.0, At(Eigen::Vector3d(0, 0, -0.5 * plate.z())), &w.plate_motion,
                      options.button_friction, kGroupPanel, kGroupTip);
  for (const auto& spec : buttons) {
    for (const auto& b : w.buttons) {
      if (b.spec.name == spec.name) throw std::invalid_argument("PhysicalButtonSpec: two buttons named '" + spec.name + "'");
    }
    w.AddButton(spec);
  }

  // The fingertip: its contact end at the body's origin, the body's x axis the actuator's.
  w.tip_shape = std::make_unique<btCompoundShape>();
  const double r = options.tip_radius_m, length = options.tip_length_m;
  const double recess = options.tip_shape == TipShape::kScallop ? 0.008 : 0.0;
  w.recess_m = recess;
  auto cylinder = std::make_unique<btCylinderShapeX>(
      btVector3(static_cast<btScalar>(0.5 * length), static_cast<btScalar>(r), static_cast<btScalar>(r)));
  cylinder->setMargin(kMargin);
  w.tip_shape->addChildShape(ToBt(At(Eigen::Vector3d(-0.5 * length - recess, 0, 0))), cylinder.get());
  w.tip_children.push_back(std::move(cylinder));
  if (options.tip_shape == TipShape::kScallop) {
    // A crown of rounded pins around the recessed face: a lever's end that enters the
    // recess is held by the pins instead of sliding off the face.
    const double pin = 0.0015;
    for (int k = 0; k < 8; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 8;
      auto capsule = std::make_unique<btCapsuleShapeX>(static_cast<btScalar>(pin), static_cast<btScalar>(recess - 2 * pin));
      w.tip_shape->addChildShape(
          ToBt(At(Eigen::Vector3d(-0.5 * recess, (r - pin) * std::cos(a), (r - pin) * std::sin(a)))), capsule.get());
      w.tip_children.push_back(std::move(capsule));
    }
  }
  const Eigen::Isometry3d carrier_pose = w.CarrierPose(w.joints);
  Eigen::Isometry3d tip_pose = carrier_pose;
  tip_pose.translation() += carrier_pose.linear().col(0) * w.joints.extension_m;
  w.tip = w.AddBody(w.tip_shape.get(), 0.02, tip_pose, &w.tip_motion, options.tip_friction, kGroupTip, kGroupPanel);
  w.carrier_shape = std::make_unique<btSphereShape>(0.001f);
  w.carrier = w.AddBody(w.carrier_shape.get(), 0.0, carrier_pose, &w.carrier_motion, 0.0, kGroupCarrier, 0,
                        btCollisionObject::CF_KINEMATIC_OBJECT);
  w.actuator = std::make_unique<btGeneric6DofSpring2Constraint>(*w.carrier, *w.tip, btTransform::getIdentity(),
                                                                btTransform::getIdentity());
  w.actuator->setLinearLowerLimit(btVector3(0, -kLateralPlayM, -kLateralPlayM));
  w.actuator->setLinearUpperLimit(btVector3(static_cast<btScalar>(truth.geometry.max_extension_m), kLateralPlayM, kLateralPlayM));
  // A printed arm is not rigid: across its axis the tip gives like a stiff spring (without
  // it, a tip pressing a cap a little off its axis wedges it in its guide like a drawer).
  for (int axis = 1; axis <= 2; ++axis) {
    w.actuator->enableSpring(axis, true);
    w.actuator->setStiffness(axis, static_cast<btScalar>(kLateralStiffnessNPerM));
    w.actuator->setDamping(axis, static_cast<btScalar>(kLateralDampingNSPerM));
    w.actuator->setEquilibriumPoint(axis, 0);
  }
  w.actuator->setAngularLowerLimit(btVector3(0, 0, 0));
  w.actuator->setAngularUpperLimit(btVector3(0, 0, 0));
  w.actuator->enableMotor(0, true);
  w.actuator->setServo(0, true);
  w.actuator->setTargetVelocity(0, static_cast<btScalar>(options.actuator_speed_m_s));
  w.actuator->setMaxMotorForce(0, static_cast<btScalar>(options.actuator_force_n));
  w.actuator->setServoTarget(0, static_cast<btScalar>(w.joints.extension_m));
  w.actuator->setJointFeedback(&w.feedback);
  w.world->addConstraint(w.actuator.get(), true);
  // Let the buttons settle against their stops.
  for (int k = 0; k < 40; ++k) w.StepOnce();
  w.time_s = 0.0;
  w.peak_force_n = 0.0;
  for (auto& b : w.buttons) b.changes = 0;
}

PhysicalPanelWorld::~PhysicalPanelWorld() = default;

void PhysicalPanelWorld::Command(const ArmJoints& target) { impl_->target = target; }

ArmJoints PhysicalPanelWorld::Measured() {
  ArmJoints m = impl_->joints;
  m.extension_m = std::clamp(impl_->MeasuredExtension(), 0.0, impl_->truth.geometry.max_extension_m);
  return m;
}

void PhysicalPanelWorld::Halt() noexcept {
  impl_->target = impl_->joints;
  impl_->target.extension_m = impl_->MeasuredExtension();
  ++impl_->halts;
}

double PhysicalPanelWorld::NowS() { return impl_->time_s; }

void PhysicalPanelWorld::WaitS(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) throw std::invalid_argument("WaitS: seconds must be finite and >= 0");
  // Whole steps; the remainder is carried to the next wait, so short waits add up.
  impl_->owed_s += seconds;
  while (impl_->owed_s >= 0.5 * impl_->options.time_step_s) {
    impl_->StepOnce();
    impl_->owed_s -= impl_->options.time_step_s;
  }
}

int PhysicalPanelWorld::num_buttons() const { return static_cast<int>(impl_->buttons.size()); }
const PhysicalButtonSpec& PhysicalPanelWorld::button(int index) const { return impl_->buttons.at(index).spec; }

int PhysicalPanelWorld::ButtonIndex(const std::string& name) const {
  std::string names;
  for (size_t k = 0; k < impl_->buttons.size(); ++k) {
    if (impl_->buttons[k].spec.name == name) return static_cast<int>(k);
    names += (names.empty() ? "" : ", ") + impl_->buttons[k].spec.name;
  }
  throw std::invalid_argument("no button named '" + name + "' (the panel has: " + names + ")");
}

PhysicalButtonState PhysicalPanelWorld::State(int index) const {
  const auto& b = impl_->buttons.at(index);
  PhysicalButtonState s;
  s.on = b.on;
  s.led_on = b.spec.led && b.on;
  s.travel_m = b.travel_m;
  s.angle_rad = b.angle_rad;
  s.changes = b.changes;
  return s;
}

Eigen::Vector3d PhysicalPanelWorld::TipPanel() const { return FromBt(impl_->tip->getWorldTransform().getOrigin()); }

double PhysicalPanelWorld::TakePeakActuatorForceN() {
  const double f = impl_->peak_force_n;
  impl_->peak_force_n = 0.0;
  return f;
}

int PhysicalPanelWorld::halts() const { return impl_->halts; }

std::vector<PanelPart> PhysicalPanelWorld::Parts(bool with_tip) const {
  std::vector<PanelPart> parts = impl_->plate_parts;
  for (const auto& b : impl_->buttons) {
    Eigen::Vector3d rgb(0.15, 0.15, 0.2);
    if (b.spec.type == ButtonType::kPush) {
      rgb = !b.spec.led ? Eigen::Vector3d(0.85, 0.25, 0.2)
                        : (b.on ? Eigen::Vector3d(0.35, 1.0, 0.45) : Eigen::Vector3d(0.05, 0.25, 0.08));
    }
    parts.push_back({b.spec.name, b.mesh, FromBt(b.body->getWorldTransform()), Solid(rgb)});
  }
  if (with_tip) {
    const double length = impl_->options.tip_length_m;
    const Eigen::Matrix3d z_to_x = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    parts.push_back({"tip", geometry::MakeCylinder(impl_->options.tip_radius_m, length, 24),
                     FromBt(impl_->tip->getWorldTransform()) * MakePose(z_to_x, Eigen::Vector3d(-0.5 * length - impl_->recess_m, 0, 0)),
                     Solid(Eigen::Vector3d(0.1, 0.1, 0.1))});
  }
  return parts;
}

}  // namespace packbot::switchit
