#include "odyn/io/UrdfImport.h"

#include <urdf_parser/urdf_parser.h>

#include <filesystem>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"
#include "odyn/math/Rotation.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/multibody/forces/RotationalSpringDamper.h"
#include "odyn/multibody/forces/SpringDamper.h"

namespace odyn {

namespace {

struct Frame {  // a pose: x_global = R x_local + p
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  Frame operator*(const Frame& o) const { return {R * o.R, R * o.p + p}; }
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

}  // namespace

void addUrdf(Model& model, const std::string& path, const UrdfPlacement& pl) {
  auto fail = [&](const std::string& what) -> void { throw InputError(path, 0, 0, what); };
  if (!std::filesystem::exists(path)) fail("URDF file does not exist");
  checkInputFile(path, "URDF file");
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(path);
  if (!urdf) fail("malformed URDF: urdfdom could not parse the file");
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) fail("URDF has no root link");

  const Body* baseBody = nullptr;
  Frame base;
  if (!pl.base.empty()) {
    baseBody = model.findBody(pl.base);
    if (!baseBody) fail("URDF base '" + pl.base + "' is not a body of the model");
    const BodyProperties& bp = baseBody->properties();
    base.R = rotationMatrix(bp.orientation.normalized());
    base.p = bp.position;
  }
  Frame placement;
  placement.R = rotationMatrix(pl.orientation.normalized());
  placement.p = pl.position;
  const Frame rootFrame = base * placement;

  // Walk the tree at zero joint positions: each link's frame in global coordinates. The walk
  // is iterative (a chain of thousands of links overflowed the stack as a recursion) and
  // keeps the recursion's order: a link's body when the walk enters it, the joint to its
  // parent when the walk leaves it.
  int markerCount = 0;
  // Creates the link's body (pre-order); returns the body its child joints attach to.
  auto enter = [&](const urdf::LinkConstSharedPtr& link, const Frame& linkFrame) -> std::string {
    const std::string bodyName = pl.prefix + link->name;
    const urdf::InertialSharedPtr in = link->inertial;
    bool isBody = true;
    if (!in || !(in->mass > 0)) {
      // A massless link can only be the root welded to the base (a mounting frame).
      if (link != root || !baseBody) fail("link '" + link->name + "' has no inertial (mass); odyn needs one for every moving link");
      isBody = false;
    }
    std::string thisBody = isBody ? bodyName : pl.base;
    if (isBody) {
      const Frame com = linkFrame * toFrame(in->origin);
      BodyProperties p;
      p.mass = in->mass;
      p.inertia << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
      p.position = com.p;
      p.orientation = quatFromMatrix(com.R);
      try {
        model.addBody(bodyName, p);
      } catch (const ModelError& e) {
        fail(std::string("link '") + link->name + "': " + e.what());
      }
      if (link == root && baseBody) {
        // Root welded to the base at the placement frame.
        Body& b = *model.findBody(bodyName);
        const std::string mk = "urdf_root";
        b.addMarkerGlobal(mk, rootFrame.p, rootFrame.R);
        Body& bb = *model.findBody(pl.base);
        const std::string bm = pl.prefix + "urdf_mount";
        bb.addMarkerGlobal(bm, rootFrame.p, rootFrame.R);
        model.add<FixedJoint>(pl.prefix + "urdf_root_fixed", MarkerRef{pl.base, bm}, MarkerRef{bodyName, mk});
      }
    }
    return thisBody;
  };
  auto reject = [&](const urdf::JointSharedPtr& j, const std::string& why) { fail("joint '" + j->name + "': " + why); };
  // Checks a joint before the walk enters its child.
  auto checkJoint = [&](const urdf::JointSharedPtr& j) {
    if (j->mimic) reject(j, "mimic joints are not supported");
    if (j->limits && !pl.ignoreLimits &&
        (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC))
      reject(j, "joint limits are not modelled by odyn; set 'limits: ignore' on the urdf entry to accept that");
    if (j->dynamics && j->dynamics->friction != 0) reject(j, "joint friction is not supported");
  };
  // Adds the joint between the parent's body and the child's (post-order).
  auto connect = [&](const std::string& thisBody, const urdf::JointSharedPtr& j, const urdf::LinkConstSharedPtr& child,
                   const Frame& childFrame) {
    const std::string jn = pl.prefix + j->name;
    if (j->type == urdf::Joint::FLOATING) return;
    if (j->type == urdf::Joint::PLANAR) reject(j, "planar joints are not supported");
    if (j->type == urdf::Joint::UNKNOWN) reject(j, "unknown joint type");
    const std::string cb = pl.prefix + child->name;
    Body& parent = *model.findBody(thisBody);
    Body& childBody = *model.findBody(cb);
    Vec3 axis = childFrame.R * toVec(j->axis);
    if (j->type != urdf::Joint::FIXED && !(axis.norm() > 1e-12))
      reject(j, "axis must be a non-zero, finite vector");
    const Mat3 jf = j->type == urdf::Joint::FIXED ? childFrame.R : frameFromZ(axis);
    // Prefixed: the same URDF mounted twice with two prefixes gets distinct markers.
    std::string mk = pl.prefix;
    mk += "urdf_";
    mk += std::to_string(markerCount++);
    parent.addMarkerGlobal(mk, childFrame.p, jf);
    childBody.addMarkerGlobal(mk, childFrame.p, jf);
    const MarkerRef I{thisBody, mk}, J{cb, mk};
    switch (j->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        model.add<RevoluteJoint>(jn, I, J);
        if (j->dynamics && j->dynamics->damping > 0)
          model.add<RotationalSpringDamper>(jn + "_damping", I, J, 0.0, j->dynamics->damping);
        break;
      case urdf::Joint::PRISMATIC:
        model.add<TranslationalJoint>(jn, I, J);
        if (j->dynamics && j->dynamics->damping > 0) {
          SpringDamperParameters sd;
          sd.damping = j->dynamics->damping;
          model.add<SpringDamper>(jn + "_damping", I, J, sd);
        }
        break;
      default:
        model.add<FixedJoint>(jn, I, J);
    }
  };
  struct Visit {
    urdf::LinkConstSharedPtr link;
    Frame frame;
    std::string body;
    urdf::JointSharedPtr joint;  // to the parent (null at the root)
    std::size_t next = 0;        // next child joint to walk
  };
  std::vector<Visit> stack;
  stack.push_back({root, rootFrame, enter(root, rootFrame), nullptr, 0});
  while (!stack.empty()) {
    Visit& top = stack.back();
    if (top.next < top.link->child_joints.size()) {
      const urdf::JointSharedPtr j = top.link->child_joints[top.next++];
      const urdf::LinkConstSharedPtr child = urdf->getLink(j->child_link_name);
      const Frame childFrame = top.frame * toFrame(j->parent_to_joint_origin_transform);
      checkJoint(j);
      std::string childBody = enter(child, childFrame);  // may reallocate the stack: top is not used after
      stack.push_back({child, childFrame, std::move(childBody), j, 0});
    } else {
      const Visit done = stack.back();
      stack.pop_back();
      if (!stack.empty()) connect(stack.back().body, done.joint, done.link, done.frame);
    }
  }
}

}  // namespace odyn
