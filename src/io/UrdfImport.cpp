#include "odyn/io/UrdfImport.h"

#include <urdf_parser/urdf_parser.h>

#include <cctype>
#include <cmath>
#include <filesystem>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"
#include "odyn/math/Rotation.h"
#include "odyn/multibody/constraints/Couplers.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/multibody/forces/JointFriction.h"
#include "odyn/multibody/forces/JointRateLimit.h"
#include "odyn/multibody/forces/JointStop.h"
#include "odyn/multibody/forces/RotationalSpringDamper.h"
#include "odyn/multibody/forces/SpringDamper.h"

namespace odyn {

namespace {

struct Frame {  // a pose: x_global = R x_local + p
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  Frame operator*(const Frame& o) const { return {R * o.R, R * o.p + p}; }
};

// A rigid motion's velocity: angular velocity w and the velocity v0 of the point of the
// moving frame at the global origin (global), so a point x moves at v0 + w x x.
struct Twist {
  Vec3 w = Vec3::Zero(), v0 = Vec3::Zero();
};

Frame toFrame(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Frame f;
  f.R = rotationMatrix(Quat(w, x, y, z).normalized());
  f.p = Vec3(pose.position.x, pose.position.y, pose.position.z);
  return f;
}

Vec3 toVec(const urdf::Vector3& v) { return Vec3(v.x, v.y, v.z); }

// urdfdom 3.0 passes some texts of the file to printf as the format of its error messages
// (a value that is not a number: "0%n" wrote through a null pointer; found by
// tests/fuzz/fuzz_urdf), so no '%' may reach it: none in the text, comments included (a
// comment opener inside an attribute value would hide one from a scan that skipped
// comments), and no character reference that TinyXML decodes to one (&#37;, &#x25;).
void requireNoPercentSign(const std::string& path, const std::string& text) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++i, ++column) {
    bool percent = text[i] == '%';
    if (text.compare(i, 2, "&#") == 0) {
      const bool hex = i + 2 < text.size() && (text[i + 2] == 'x' || text[i + 2] == 'X');
      std::size_t k = i + (hex ? 3 : 2);
      unsigned long value = 0;
      while (k < text.size() && std::isxdigit(static_cast<unsigned char>(text[k])) && value < 0x110000) {
        if (!hex && !std::isdigit(static_cast<unsigned char>(text[k]))) break;
        value = value * (hex ? 16 : 10) + static_cast<unsigned long>(std::isdigit(static_cast<unsigned char>(text[k]))
                                                                         ? text[k] - '0'
                                                                         : std::tolower(static_cast<unsigned char>(text[k])) - 'a' + 10);
        ++k;
      }
      percent = value == '%';
    }
    if (percent)
      throw InputError(path, line, column,
                       "a '%' in a URDF file (also in a comment or as &#37;) is refused: urdfdom would print it as a "
                       "format; write a mesh path's %20 as a space");
    if (text[i] == '\n') ++line, column = 0;
  }
}

// Builds the bodies, markers and joints of one URDF tree into the model.
class UrdfBuilder {
 public:
  UrdfBuilder(Model& model, const std::string& path, const UrdfPlacement& pl) : model_(model), path_(path), pl_(pl) {}
  void build();

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_, 0, 0, what); }
  [[noreturn]] void reject(const urdf::JointSharedPtr& j, const std::string& why) const {
    fail("joint '" + j->name + "': " + why);
  }
  void parse();
  std::string enter(const urdf::LinkConstSharedPtr& link, const Frame& linkFrame, const Twist& twist);
  Twist jointTwist(const urdf::JointSharedPtr& j, const Frame& jointFrame) const;
  Twist rootTwist() const;
  void weldRootToBase(const std::string& bodyName);
  void checkJoint(const urdf::JointSharedPtr& j) const;
  void connect(const std::string& parentBody, const urdf::JointSharedPtr& j, const urdf::LinkConstSharedPtr& child,
               const Frame& jointFrame);
  void addJoint(const urdf::JointSharedPtr& j, const MarkerRef& I, const MarkerRef& J);
  double initialPosition(const urdf::JointSharedPtr& j) const;
  double initialVelocity(const urdf::JointSharedPtr& j) const;
  Frame jointMotion(const urdf::JointSharedPtr& j) const;

  Model& model_;
  const std::string& path_;
  const UrdfPlacement& pl_;
  urdf::ModelInterfaceSharedPtr urdf_;
  urdf::LinkConstSharedPtr root_;
  const Body* baseBody_ = nullptr;
  Frame rootFrame_;
  int markerCount_ = 0;
};

// Parses the file and places the root: the base body's frame (if any) times the placement.
void UrdfBuilder::parse() {
  if (!std::filesystem::exists(path_)) fail("URDF file does not exist");
  const std::string text = readTextFile(path_, "URDF file");
  requireNoPercentSign(path_, text);
  urdf_ = urdf::parseURDF(text);
  if (!urdf_) fail("malformed URDF: urdfdom could not parse the file");
  root_ = urdf_->getRoot();
  if (!root_) fail("URDF has no root link");
  Frame base;
  if (!pl_.base.empty()) {
    baseBody_ = model_.findBody(pl_.base);
    if (!baseBody_) fail("URDF base '" + pl_.base + "' is not a body of the model");
    const BodyProperties& bp = baseBody_->properties();
    base.R = rotationMatrix(bp.orientation.normalized());
    base.p = bp.position;
  }
  Frame placement;
  placement.R = rotationMatrix(pl_.orientation.normalized());
  placement.p = pl_.position;
  rootFrame_ = base * placement;
  for (const auto& [name, value] : pl_.initialPositions) {
    if (!urdf_->getJoint(name)) fail("initial position of '" + name + "': the URDF has no joint of that name");
    if (!std::isfinite(value)) fail("initial position of '" + name + "' must be finite");
  }
  for (const auto& [name, value] : pl_.initialVelocities) {
    if (!urdf_->getJoint(name)) fail("initial velocity of '" + name + "': the URDF has no joint of that name");
    if (!std::isfinite(value)) fail("initial velocity of '" + name + "' must be finite");
  }
}

// Creates the link's body (pre-order); returns the body its child joints attach to.
std::string UrdfBuilder::enter(const urdf::LinkConstSharedPtr& link, const Frame& linkFrame, const Twist& twist) {
  const std::string bodyName = pl_.prefix + link->name;
  const urdf::InertialSharedPtr in = link->inertial;
  if (!in || !(in->mass > 0)) {
    // A massless link can only be the root welded to the base (a mounting frame).
    if (link != root_ || !baseBody_) fail("link '" + link->name + "' has no inertial (mass); odyn needs one for every moving link");
    return pl_.base;
  }
  const Frame com = linkFrame * toFrame(in->origin);
  BodyProperties p;
  p.mass = in->mass;
  p.inertia << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
  p.position = com.p;
  p.orientation = quatFromMatrix(com.R);
  p.velocity = twist.v0 + twist.w.cross(com.p);
  p.angularVelocity = com.R.transpose() * twist.w;
  try {
    model_.addBody(bodyName, p);
  } catch (const ModelError& e) {
    fail(std::string("link '") + link->name + "': " + e.what());
  }
  if (link == root_ && baseBody_) weldRootToBase(bodyName);
  return bodyName;
}

// The root welded to the base at the placement frame.
void UrdfBuilder::weldRootToBase(const std::string& bodyName) {
  Body& b = *model_.findBody(bodyName);
  const std::string mk = "urdf_root";
  b.addMarkerGlobal(mk, rootFrame_.p, rootFrame_.R);
  Body& bb = *model_.findBody(pl_.base);
  const std::string bm = pl_.prefix + "urdf_mount";
  bb.addMarkerGlobal(bm, rootFrame_.p, rootFrame_.R);
  model_.add<FixedJoint>(pl_.prefix + "urdf_root_fixed", MarkerRef{pl_.base, bm}, MarkerRef{bodyName, mk});
}

// Checks a joint before the walk enters its child.
void UrdfBuilder::checkJoint(const urdf::JointSharedPtr& j) const {
  if (j->mimic) {
    const auto other = urdf_->getJoint(j->mimic->joint_name);
    if (!other) reject(j, "mimics joint '" + j->mimic->joint_name + "', which the URDF does not have");
    for (const urdf::Joint* x : std::initializer_list<const urdf::Joint*>{j.get(), other.get()})
      if (!(x->type == urdf::Joint::REVOLUTE || x->type == urdf::Joint::CONTINUOUS || x->type == urdf::Joint::PRISMATIC))
        reject(j, "a mimic joint and the joint it mimics must be revolute, continuous or prismatic");
    if (!std::isfinite(j->mimic->multiplier) || j->mimic->multiplier == 0.0 || !std::isfinite(j->mimic->offset))
      reject(j, "the mimic multiplier must be finite and non-zero, its offset finite");
  }
  const bool limited = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC;
  if (j->limits && limited && !pl_.ignoreLimits && !pl_.limitStops)
    reject(j, "joint limits: give the urdf entry 'limits: {stiffness: ..., damping: ...}' to model them as joint "
              "stops, or 'limits: ignore'");
  if (j->limits && limited && pl_.limitStops) {
    if (!(j->limits->lower < j->limits->upper)) reject(j, "the lower limit must be below the upper one");
    if (j->type == urdf::Joint::REVOLUTE && (j->limits->lower < -M_PI || j->limits->upper > M_PI))
      reject(j, "a revolute joint's limits must lie in [-pi, pi] to be joint stops");
  }
  if (pl_.initialPositions.count(j->name) &&
      !(j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS || j->type == urdf::Joint::PRISMATIC))
    reject(j, "an initial position is given, but the joint has no position (not revolute, continuous or prismatic)");
  if (pl_.initialVelocities.count(j->name) &&
      !(j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS || j->type == urdf::Joint::PRISMATIC))
    reject(j, "an initial velocity is given, but the joint has no position (not revolute, continuous or prismatic)");
  if (j->dynamics && !(std::isfinite(j->dynamics->friction) && j->dynamics->friction >= 0))
    reject(j, "joint friction must be finite and >= 0");
}

// The joint's initial position (rad or m): the placement's, else 0.
double UrdfBuilder::initialPosition(const urdf::JointSharedPtr& j) const {
  auto it = pl_.initialPositions.find(j->name);
  return it == pl_.initialPositions.end() ? 0.0 : it->second;
}

double UrdfBuilder::initialVelocity(const urdf::JointSharedPtr& j) const {
  auto it = pl_.initialVelocities.find(j->name);
  return it == pl_.initialVelocities.end() ? 0.0 : it->second;
}

// What the joint's initial rate adds to its child's motion: a rotation about the axis through
// the joint frame's origin, or a translation along it.
Twist UrdfBuilder::jointTwist(const urdf::JointSharedPtr& j, const Frame& jointFrame) const {
  Twist t;
  const double rate = initialVelocity(j);
  if (rate == 0.0) return t;
  const Vec3 axis = (jointFrame.R * toVec(j->axis)).normalized();
  if (j->type == urdf::Joint::PRISMATIC) {
    t.v0 = rate * axis;
  } else {
    t.w = rate * axis;
    t.v0 = -t.w.cross(jointFrame.p);  // the axis passes through the joint frame's origin
  }
  return t;
}

// The root moves with the base body it is welded to (at rest when it has no base).
Twist UrdfBuilder::rootTwist() const {
  Twist t;
  if (!baseBody_) return t;
  const BodyProperties& bp = baseBody_->properties();
  t.w = rotationMatrix(bp.orientation.normalized()) * bp.angularVelocity;
  t.v0 = bp.velocity - t.w.cross(bp.position);
  return t;
}

// The child's link frame relative to the joint frame at the initial position: a rotation
// about the axis (revolute, continuous) or a shift along it (prismatic).
Frame UrdfBuilder::jointMotion(const urdf::JointSharedPtr& j) const {
  Frame m;
  const double value = initialPosition(j);
  if (value == 0.0) return m;
  const Vec3 axis = toVec(j->axis).normalized();
  if (j->type == urdf::Joint::PRISMATIC) m.p = value * axis;
  else m.R = rotationMatrix(quatFromAxisAngle(axis, value));
  return m;
}

// Adds the joint between the parent's body and the child's (post-order). The markers sit at
// the joint frame (the child's link frame at zero position); the child's is carried along
// by the initial position, so the joint's angle or travel reads it.
void UrdfBuilder::connect(const std::string& parentBody, const urdf::JointSharedPtr& j,
                          const urdf::LinkConstSharedPtr& child, const Frame& jointFrame) {
  if (j->type == urdf::Joint::FLOATING) return;
  if (j->type == urdf::Joint::PLANAR) reject(j, "planar joints are not supported");
  if (j->type == urdf::Joint::UNKNOWN) reject(j, "unknown joint type");
  const std::string cb = pl_.prefix + child->name;
  Body& parent = *model_.findBody(parentBody);
  Body& childBody = *model_.findBody(cb);
  Vec3 axis = jointFrame.R * toVec(j->axis);
  if (j->type != urdf::Joint::FIXED && !(axis.norm() > 1e-12)) reject(j, "axis must be a non-zero, finite vector");
  const Mat3 jf = j->type == urdf::Joint::FIXED ? jointFrame.R : frameFromZ(axis);
  const Frame moved = Frame{jointFrame.R, jointFrame.p} * jointMotion(j);
  const Mat3 childJf = moved.R * jointFrame.R.transpose() * jf;  // jf carried by the rotation
  const Vec3 childAt = moved.p;
  // Prefixed: the same URDF mounted twice with two prefixes gets distinct markers.
  std::string mk = pl_.prefix;
  mk += "urdf_";
  mk += std::to_string(markerCount_++);
  parent.addMarkerGlobal(mk, jointFrame.p, jf);
  childBody.addMarkerGlobal(mk, childAt, childJf);
  addJoint(j, MarkerRef{parentBody, mk}, MarkerRef{cb, mk});
}

void UrdfBuilder::addJoint(const urdf::JointSharedPtr& j, const MarkerRef& I, const MarkerRef& J) {
  const std::string jn = pl_.prefix + j->name;
  switch (j->type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      model_.add<RevoluteJoint>(jn, I, J);
      if (j->dynamics && j->dynamics->damping > 0)
        model_.add<RotationalSpringDamper>(jn + "_damping", I, J, 0.0, j->dynamics->damping);
      break;
    case urdf::Joint::PRISMATIC:
      model_.add<TranslationalJoint>(jn, I, J);
      if (j->dynamics && j->dynamics->damping > 0) {
        SpringDamperParameters sd;
        sd.damping = j->dynamics->damping;
        model_.add<SpringDamper>(jn + "_damping", I, J, sd);
      }
      break;
    default:
      model_.add<FixedJoint>(jn, I, J);
  }
  const bool moving = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS || j->type == urdf::Joint::PRISMATIC;
  if (moving && j->dynamics && j->dynamics->friction > 0) {
    JointFrictionParameters f;
    f.translation = j->type == urdf::Joint::PRISMATIC;
    f.friction = j->dynamics->friction;
    f.smoothing = pl_.frictionSmoothing;
    model_.add<JointFriction>(jn + "_friction", I, J, f);
  }
  // The velocity limit is watched (events when exceeded), not enforced: the joints are passive.
  if (pl_.watchVelocityLimits && moving && j->limits && j->limits->velocity > 0 && std::isfinite(j->limits->velocity))
    model_.add<JointRateLimit>(jn + "_rate_limit", I, J, j->type == urdf::Joint::PRISMATIC, j->limits->velocity);
  if (j->limits && pl_.limitStops && (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC)) {
    JointStopParameters p;
    p.translation = j->type == urdf::Joint::PRISMATIC;
    p.lower = j->limits->lower;
    p.upper = j->limits->upper;
    p.stiffness = pl_.stopStiffness;
    p.damping = pl_.stopDamping;
    p.onset = pl_.stopOnset;
    model_.add<JointStop>(jn + "_limit", I, J, p);
  }
}

// Walks the tree at the initial joint positions: each link's frame in global coordinates. The walk
// is iterative (a chain of thousands of links overflowed the stack as a recursion) and keeps
// the recursion's order: a link's body when the walk enters it, the joint to its parent
// when the walk leaves it.
void UrdfBuilder::build() {
  parse();
  struct Visit {
    urdf::LinkConstSharedPtr link;
    Frame frame;
    std::string body;
    urdf::JointSharedPtr joint;  // to the parent (null at the root)
    std::size_t next = 0;        // next child joint to walk
    Frame jointFrame;            // the link's frame at its joint's zero position
    Twist twist;                 // the link's initial motion
  };
  std::vector<Visit> stack;
  const Twist root = rootTwist();
  stack.push_back({root_, rootFrame_, enter(root_, rootFrame_, root), nullptr, 0, rootFrame_, root});
  while (!stack.empty()) {
    Visit& top = stack.back();
    if (top.next < top.link->child_joints.size()) {
      const urdf::JointSharedPtr j = top.link->child_joints[top.next++];
      const urdf::LinkConstSharedPtr child = urdf_->getLink(j->child_link_name);
      const Frame jointFrame = top.frame * toFrame(j->parent_to_joint_origin_transform);
      checkJoint(j);
      const Frame childFrame = jointFrame * jointMotion(j);
      const Twist jt = jointTwist(j, jointFrame);
      const Twist childTwist{top.twist.w + jt.w, top.twist.v0 + jt.v0};
      std::string childBody = enter(child, childFrame, childTwist);  // may reallocate the stack: top is not used after
      stack.push_back({child, childFrame, std::move(childBody), j, 0, jointFrame, childTwist});
    } else {
      const Visit done = stack.back();
      stack.pop_back();
      if (!stack.empty()) connect(stack.back().body, done.joint, done.link, done.jointFrame);
    }
  }
  // Mimic joints: value = multiplier * other + offset, a coupler once every joint exists.
  for (const auto& [name, j] : urdf_->joints_)
    if (j->mimic)
      model_.add<JointCoupler>(pl_.prefix + name + "_mimic", pl_.prefix + j->mimic->joint_name, pl_.prefix + name,
                               j->mimic->multiplier, j->mimic->offset);
}

}  // namespace

void addUrdf(Model& model, const std::string& path, const UrdfPlacement& placement) {
  UrdfBuilder(model, path, placement).build();
}

}  // namespace odyn
