#include "mjcf_writer.h"

#include <urdf_parser/urdf_parser.h>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/text_file.h"
#include "model/robot_model.h"

namespace baxter {

namespace {

std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string vec(double a, double b, double c) { return num(a) + " " + num(b) + " " + num(c); }

std::string vec(const Eigen::Vector3d& v) { return vec(v.x(), v.y(), v.z()); }

std::string quat(const Eigen::Quaterniond& q) {
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

std::string posQuat(const Eigen::Isometry3d& pose) {
  return "pos=\"" + vec(pose.translation()) + "\" quat=\"" + quat(Eigen::Quaterniond(pose.linear())) + "\"";
}

bool isArmJoint(const std::string& name) {
  for (const std::string side : {"left", "right"}) {
    for (const std::string& joint : armJointNames(side)) {
      if (joint == name) return true;
    }
  }
  return false;
}

int armJointIndex(const std::string& name) {
  const std::string suffix = name.substr(name.find('_') + 1);
  const char* names[] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
  for (int i = 0; i < kArmJoints; ++i) {
    if (suffix == names[i]) return i;
  }
  return -1;
}

class Writer {
 public:
  Writer(const std::string& urdf_path, const JointPoses& poses, const MjcfOptions& options)
      : urdf_path_(urdf_path), poses_(poses), options_(options) {
    const std::string xml = readTextFile(urdf_path, "robot description");
    urdf_ = urdf::parseURDF(xml);
    if (!urdf_) throw std::runtime_error(urdf_path + ": not a valid URDF (urdfdom could not parse it)");
    robot_ = RobotModel::fromUrdfString(xml, urdf_path);
  }

  std::string build() {
    std::ostringstream out;
    writeHeader(out, "baxter_draw", "0 0 -9.81");
    out << "  <worldbody>\n";
    if (options_.include_scene) {
      out << "    <light name=\"ceiling\" directional=\"true\" castshadow=\"false\" pos=\"0.6 0 3\" "
             "dir=\"0 0 -1\" diffuse=\"0.6 0.6 0.6\" specular=\"0 0 0\"/>\n";
      out << "    <camera name=\"" << kOverviewCameraName
          << "\" pos=\"2.3 -1.6 1.2\" xyaxes=\"0.57 0.82 0 -0.33 0.23 0.91\" fovy=\"45\"/>\n";
    }
    writeBody(out, urdf_->getRoot(), nullptr, Eigen::Isometry3d::Identity(), 2);
    if (options_.include_scene) writeScene(out);
    out << "  </worldbody>\n";
    if (options_.include_scene && options_.include_workspace) writeContactPairs(out);
    writeTendonsAndActuators(out);
    writeKeyframes(out);
    out << "</mujoco>\n";
    return out.str();
  }

  // The pen of the right hand alone, as the gripper holds it, hung from a
  // carrier that slides along the sheet's x and z axes above the sheet's
  // centre, with the same felt tip, paper and contact as the drawing model.
  std::string buildPenOnPaper(double carrier_mass) {
    std::ostringstream out;
    // No gravity: the arm's gravity compensation carries the pen, and the
    // carrier's push is the whole normal force.
    writeHeader(out, "pen_on_paper", "0 0 0");
    out << "  <worldbody>\n";
    writeScene(out);
    const SheetConfig& sheet = options_.scene.sheet;
    const urdf::LinkConstSharedPtr pen = urdf_->getLink("right_pen");
    const urdf::LinkConstSharedPtr tip = urdf_->getLink("right_pen_tip");
    if (!pen || !tip || !tip->parent_joint || !pen->inertial) {
      throw std::runtime_error(
          urdf_path_ + ": no right_pen with an inertial and a right_pen_tip to build the pen fixture from");
    }
    const Eigen::Isometry3d pen_to_tip = toIsometry(tip->parent_joint->parent_to_joint_origin_transform);
    // The carrier frame is the sheet frame moved so that the tip starts
    // 0.5 mm above the paper, the pen's axis along the sheet's normal.
    const Eigen::Isometry3d start =
        sheet.robotMsheet() * Eigen::Translation3d(0, 0, -pen_to_tip.translation().z() - 0.0005);
    out << "    <body name=\"" << kPenCarrierName << "\" " << posQuat(start) << ">\n";
    out << "      <inertial pos=\"0 0 0\" mass=\"" << num(carrier_mass)
        << "\" diaginertia=\"1e-3 1e-3 1e-3\"/>\n";
    out << "      <joint name=\"" << kPenCarrierSlideX << "\" type=\"slide\" axis=\"1 0 0\"/>\n";
    out << "      <joint name=\"" << kPenCarrierSlideZ << "\" type=\"slide\" axis=\"0 0 1\"/>\n";
    // MuJoCo takes a full tensor only in body axes: the URDF's, turned.
    const urdf::Inertial& in = *pen->inertial;
    const Eigen::Isometry3d inertial_frame = toIsometry(in.origin);
    Eigen::Matrix3d tensor;
    tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d i = inertial_frame.linear() * tensor * inertial_frame.linear().transpose();
    out << "      <body name=\"right_pen\">\n";
    out << "        <inertial pos=\"" << vec(inertial_frame.translation()) << "\" mass=\"" << num(in.mass)
        << "\" fullinertia=\"" << num(i(0, 0)) << " " << num(i(1, 1)) << " " << num(i(2, 2)) << " "
        << num(i(0, 1)) << " " << num(i(0, 2)) << " " << num(i(1, 2)) << "\"/>\n";
    writeAttachments(out, pen, Eigen::Isometry3d::Identity(), 4);
    out << "      </body>\n";
    out << "    </body>\n";
    out << "  </worldbody>\n";
    writeContactPairs(out);
    out << "  <actuator>\n";
    for (const char* joint : {kPenCarrierSlideX, kPenCarrierSlideZ}) {
      out << "    <motor name=\"" << joint << "\" joint=\"" << joint << "\" gear=\"1\"/>\n";
    }
    out << "  </actuator>\n";
    out << "</mujoco>\n";
    return out.str();
  }

 private:
  void writeHeader(std::ostringstream& out, const char* model, const char* gravity) {
    out << "<!-- Generated from " << urdf_path_ << " by baxter-draw; do not edit. -->\n";
    out << "<mujoco model=\"" << model << "\">\n";
    out << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" boundinertia=\"0\"/>\n";
    out << "  <option timestep=\"" << num(options_.timestep) << "\" gravity=\"" << gravity
        << "\" integrator=\"Euler\" cone=\""
        << (options_.pen_contact.elliptic_cone ? "elliptic" : "pyramidal") << "\" impratio=\""
        << num(options_.pen_contact.impratio) << "\" solver=\"PGS\"/>\n";
    writeVisual(out);
    writeAssets(out);
    out << "  <default>\n"
        << "    <geom contype=\"0\" conaffinity=\"0\" group=\"1\"/>\n"
        << "  </default>\n";
  }

  void writeVisual(std::ostringstream& out) {
    const CameraIntrinsics& camera = options_.scene.left_hand_camera;
    // Room for the camera's full 1280x800 sensor (its other modes are
    // windows of it), drawn at a height scaled by fx/fy (OffscreenRenderer).
    const int offwidth = std::max(1280, camera.width);
    const int offheight =
        static_cast<int>(std::ceil(std::max(800, camera.height) * std::max(1.0, camera.fx / camera.fy)) + 1);
    out << "  <visual>\n"
        << "    <quality shadowsize=\"0\" offsamples=\"0\"/>\n"
        << "    <global offwidth=\"" << offwidth << "\" offheight=\"" << offheight << "\"/>\n"
        << "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.35 0.35 0.35\" specular=\"0 0 0\"/>\n"
        << "    <map znear=\"0.01\" zfar=\"20\"/>\n"
        << "  </visual>\n";
  }

  void writeAssets(std::ostringstream& out) {
    out << "  <asset>\n";
    for (const auto& [name, material] : urdf_->materials_) {
      out << "    <material name=\"" << name << "\" rgba=\""
          << vec(material->color.r, material->color.g, material->color.b) << " " << num(material->color.a)
          << "\" specular=\"0.1\"/>\n";
    }
    if (options_.include_scene && options_.include_workspace) {
      const auto [width, height] = paperTextureSize(options_);
      out << "    <texture name=\"" << kPaperTextureName << "\" type=\"2d\" builtin=\"flat\" rgb1=\"1 1 1\" "
          << "rgb2=\"1 1 1\" width=\"" << width << "\" height=\"" << height << "\"/>\n";
      out << "    <material name=\"paper\" texture=\"" << kPaperTextureName
          << "\" texrepeat=\"1 1\" texuniform=\"false\" specular=\"0\" shininess=\"0\" reflectance=\"0\"/>\n";
      out << "    <material name=\"table\" rgba=\"0.55 0.42 0.30 1\" specular=\"0\"/>\n";
      out << "    <material name=\"board\" rgba=\"0.30 0.30 0.32 1\" specular=\"0\"/>\n";
    }
    if (options_.include_scene) {
      out << "    <material name=\"floor\" rgba=\"0.45 0.45 0.45 1\" specular=\"0\"/>\n";
    }
    out << "  </asset>\n";
  }

  void writeGeometry(std::ostringstream& out, const urdf::LinkConstSharedPtr& link,
                     const Eigen::Isometry3d& frame, const std::string& indent) {
    int index = 0;
    for (const auto& visual : link->visual_array) {
      if (!visual || !visual->geometry) continue;
      std::string shape;
      switch (visual->geometry->type) {
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*visual->geometry);
          shape = "type=\"sphere\" size=\"" + num(s.radius) + "\"";
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*visual->geometry);
          shape = "type=\"box\" size=\"" + vec(b.dim.x / 2, b.dim.y / 2, b.dim.z / 2) + "\"";
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*visual->geometry);
          shape = "type=\"cylinder\" size=\"" + num(c.radius) + " " + num(c.length / 2) + "\"";
          break;
        }
        default:
          throw std::runtime_error(urdf_path_ + ": link '" + link->name +
                                   "' has a mesh; the project's model uses primitives only");
      }
      out << indent << "<geom name=\"" << link->name << "_visual_" << index++ << "\" " << shape << " "
          << posQuat(frame * toIsometry(visual->origin));
      if (!visual->material_name.empty()) out << " material=\"" << visual->material_name << "\"";
      out << "/>\n";
    }
  }

  void writeInertial(std::ostringstream& out, const std::string& link, const std::string& indent) {
    // MuJoCo takes a full tensor only in body axes, which is how the core
    // keeps it; everything fixed to the link is merged in.
    const LinkInertial in = robot_.rigidBodyInertial(link);
    if (in.mass <= 0.0) return;
    const Eigen::Matrix3d& i = in.inertia;
    out << indent << "<inertial pos=\"" << vec(in.center_of_mass) << "\" mass=\"" << num(in.mass)
        << "\" fullinertia=\"" << num(i(0, 0)) << " " << num(i(1, 1)) << " " << num(i(2, 2)) << " "
        << num(i(0, 1)) << " " << num(i(0, 2)) << " " << num(i(1, 2)) << "\"/>\n";
  }

  // One MuJoCo body per movable URDF joint (and the root): links fixed to it
  // become its sites, geoms and cameras, which keeps the model small.
  void writeBody(std::ostringstream& out, const urdf::LinkConstSharedPtr& link,
                 const urdf::JointConstSharedPtr& parent_joint, const Eigen::Isometry3d& origin, int depth) {
    const std::string indent(2 * depth, ' ');
    const std::string inner(2 * depth + 2, ' ');
    const bool elastic = parent_joint && options_.series_elastic && isArmJoint(parent_joint->name);
    if (elastic) writeRotor(out, parent_joint, posQuat(origin), indent, inner);

    out << indent << "<body name=\"" << link->name << "\" " << posQuat(origin) << ">\n";
    writeInertial(out, link->name, inner);
    if (parent_joint) {
      const JointDescription& j = robot_.joint(parent_joint->name);
      out << inner << "<joint name=\"" << j.name << "\" type=\"hinge\" axis=\"" << vec(j.axis) << "\"";
      if (parent_joint->type == urdf::Joint::REVOLUTE) {
        out << " limited=\"true\" range=\"" << num(j.lower_limit) << " " << num(j.upper_limit) << "\"";
      }
      out << " damping=\"" << num(j.damping) << "\" frictionloss=\"" << num(j.friction) << "\"/>\n";
      joint_order_.push_back(j.name);
      if (!elastic && isArmJoint(j.name)) actuated_.push_back({j.name, j.name});
    }
    writeAttachments(out, link, Eigen::Isometry3d::Identity(), depth + 1);
    out << indent << "</body>\n";
  }

  void writeAttachments(std::ostringstream& out, const urdf::LinkConstSharedPtr& link,
                        const Eigen::Isometry3d& frame, int depth) {
    const std::string indent(2 * depth, ' ');
    // Every frame gets a site so that its pose and Jacobian can be read.
    out << indent << "<site name=\"" << link->name << "\" " << posQuat(frame)
        << " size=\"0.005\" group=\"5\"/>\n";
    writeGeometry(out, link, frame, indent);
    const bool left_hand = link->name == kLeftHandCameraName;
    if ((left_hand || link->name == kRightHandCameraName || link->name == kHeadCameraName) &&
        options_.include_scene) {
      // MuJoCo cameras look down their -z axis with y up: turn the optical
      // frame (z forward, y down) half a turn about x. Only the left hand
      // camera, the drawing's, has a mounting error. The field of view is
      // MuJoCo's default only: the renderer projects with the intrinsics.
      const CameraIntrinsics c = left_hand ? options_.scene.left_hand_camera : CameraIntrinsics{};
      const double fovy = 2.0 * std::atan(0.5 * c.height / c.fy) * 180.0 / M_PI;
      const Eigen::Isometry3d mount = left_hand ? options_.camera_mount_error : Eigen::Isometry3d::Identity();
      const Eigen::Isometry3d camera = frame * mount * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
      out << indent << "<camera name=\"" << link->name << "\" " << posQuat(camera) << " fovy=\"" << num(fovy)
          << "\"/>\n";
    }
    if (link->name.size() > 8 && link->name.compare(link->name.size() - 8, 8, "_pen_tip") == 0) {
      // The felt tip's contact: a sphere whose lowest point is the pen tip.
      const Eigen::Isometry3d contact = frame * Eigen::Translation3d(0, 0, -0.0025);
      out << indent << "<geom name=\"" << link->name << "_contact\" type=\"sphere\" size=\"0.0025\" "
          << posQuat(contact) << " rgba=\"0.05 0.05 0.05 1\" group=\"1\"/>\n";
      pen_contacts_.push_back(link->name + "_contact");
    }
    for (const auto& child : link->child_links) {
      const urdf::JointConstSharedPtr& joint = child->parent_joint;
      Eigen::Isometry3d child_frame = frame * toIsometry(joint->parent_to_joint_origin_transform);
      if (child->name == kRightPenName)
        child_frame = child_frame * Eigen::Translation3d(options_.pen_mount_error);
      if (joint->type == urdf::Joint::FIXED) {
        writeAttachments(out, child, child_frame, depth);
      } else if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
        writeBody(out, child, joint, child_frame, depth);
      } else {
        throw std::runtime_error(urdf_path_ + ": joint '" + joint->name +
                                 "' is neither fixed nor revolute; the generator supports only those");
      }
    }
  }

  void writeRotor(std::ostringstream& out, const urdf::JointConstSharedPtr& joint, const std::string& origin,
                  const std::string& indent, const std::string& inner) {
    const int index = armJointIndex(joint->name);
    const SeriesElasticConfig& sea = options_.actuators;
    const JointDescription& j = robot_.joint(joint->name);
    const std::string motor = joint->name + kMotorJointSuffix;
    out << indent << "<body name=\"" << joint->name << "_rotor\" " << origin << ">\n";
    // The rotor's mass is already in the parent link's inertial: the body is
    // a carrier for the motor hinge, whose inertia is the armature.
    out << inner << "<inertial pos=\"0 0 0\" mass=\"1e-09\" diaginertia=\"1e-12 1e-12 1e-12\"/>\n";
    out << inner << "<joint name=\"" << motor << "\" type=\"hinge\" axis=\"" << vec(j.axis)
        << "\" armature=\"" << num(sea.motor_armature[index]) << "\" damping=\""
        << num(sea.motor_damping[index]) << "\" frictionloss=\"" << num(sea.motor_friction[index])
        << "\"/>\n";
    out << indent << "</body>\n";
    joint_order_.push_back(motor);
    springs_.push_back(joint->name);
    actuated_.push_back({joint->name, motor});
  }

  void writeScene(std::ostringstream& out) {
    const TableConfig& table = options_.scene.table;
    const SheetConfig& sheet = options_.scene.sheet;
    const double table_thickness = 0.04;
    out << "    <geom name=\"floor\" type=\"plane\" size=\"3 3 0.1\" pos=\"0 0 -0.93\" material=\"floor\" "
           "group=\"0\"/>\n";
    if (!options_.include_workspace) return;  // an empty room
    out << "    <body name=\"table\" pos=\""
        << vec(table.center_x, table.center_y, table.top_height - table_thickness / 2) << "\">\n";
    out << "      <geom name=\"table_top\" type=\"box\" size=\""
        << vec(table.length_x / 2, table.width_y / 2, table_thickness / 2)
        << "\" material=\"table\" group=\"0\"/>\n";
    out << "    </body>\n";
    // The sheet body is the sheet frame o (z into the paper).
    out << "    <body name=\"sheet\" " << posQuat(sheet.robotMsheet()) << ">\n";
    out << "      <site name=\"sheet\" size=\"0.005\" group=\"5\"/>\n";
    // The paper geom is the paper and the board under it in one solid box,
    // so that the felt tip meets a single thick surface and cannot sink
    // through a 0.2 mm sheet into the board below.
    const double solid = sheet.paper_thickness + sheet.board_thickness;
    out << "      <geom name=\"paper\" type=\"box\" size=\""
        << vec(sheet.width / 2, sheet.height / 2, solid / 2) << "\" pos=\"" << vec(0, 0, solid / 2)
        << "\" material=\"paper\" group=\"0\"/>\n";
    out << "      <geom name=\"board\" type=\"box\" size=\""
        << vec(sheet.width / 2 + 0.02, sheet.height / 2 + 0.02, sheet.board_thickness / 2) << "\" pos=\""
        << vec(0, 0, sheet.paper_thickness + sheet.board_thickness / 2)
        << "\" material=\"board\" group=\"0\"/>\n";
    out << "    </body>\n";
  }

  // Only the felt tip touches anything, through explicit pairs: no geom takes
  // part in MuJoCo's broad phase, which saves a tenth of each step.
  void writeContactPairs(std::ostringstream& out) {
    out << "  <contact>\n";
    for (const std::string& pen : pen_contacts_) {
      for (const char* surface : {"paper", "table_top"}) {
        // The felt tip's contact (README, "The felt tip on the paper").
        const double f = options_.pen_friction;
        const PenContactConfig& c = options_.pen_contact;
        out << "    <pair geom1=\"" << pen << "\" geom2=\"" << surface << "\" condim=\""
            << (c.solver_friction ? 3 : 1) << "\" friction=\"" << num(f) << " " << num(f)
            << " 0.005 0.0001 0.0001\" solref=\"" << num(c.time_constant) << " " << num(c.damping_ratio)
            << "\" solimp=\"" << num(c.impedance_min) << " " << num(c.impedance_max) << " "
            << num(c.impedance_width) << "\"/>\n";
      }
    }
    out << "  </contact>\n";
  }

  void writeTendonsAndActuators(std::ostringstream& out) {
    if (!springs_.empty()) {
      out << "  <tendon>\n";
      for (const std::string& joint : springs_) {
        const int index = armJointIndex(joint);
        out << "    <fixed name=\"" << joint << kSpringTendonSuffix << "\" stiffness=\""
            << num(options_.actuators.spring_stiffness[index]) << "\" damping=\""
            << num(options_.actuators.spring_damping[index]) << "\" springlength=\"0\">\n"
            << "      <joint joint=\"" << joint << "\" coef=\"1\"/>\n"
            << "      <joint joint=\"" << joint << kMotorJointSuffix << "\" coef=\"-1\"/>\n"
            << "    </fixed>\n";
      }
      out << "  </tendon>\n";
    }
    out << "  <actuator>\n";
    for (const auto& [name, joint] : actuated_) {
      const double effort = options_.series_elastic
                                ? options_.actuators.motor_torque_limit[armJointIndex(name)]
                                : robot_.joint(name).effort_limit;
      out << "    <motor name=\"" << name << "\" joint=\"" << joint << "\" gear=\"1\" ctrllimited=\"true\" "
          << "ctrlrange=\"" << num(-effort) << " " << num(effort) << "\"/>\n";
    }
    out << "  </actuator>\n";
  }

  void writeKeyframes(std::ostringstream& out) {
    out << "  <keyframe>\n";
    const ArmChain left = robot_.armChain("base", "left_hand");
    const ArmChain right = robot_.armChain("base", "right_hand");
    for (const std::string& name : poses_.names()) {
      const BothArms& arms = poses_.get(name);
      // Motors are wound up by the spring deflection that holds the arm
      // against gravity, so the arm starts at rest.
      const JointVector left_gravity = left.gravityTorques(arms.left);
      const JointVector right_gravity = right.gravityTorques(arms.right);
      std::map<std::string, double> values;
      for (int i = 0; i < kArmJoints; ++i) {
        const std::string l = armJointNames("left")[i];
        const std::string r = armJointNames("right")[i];
        values[l] = arms.left[i];
        values[r] = arms.right[i];
        const double k = options_.actuators.spring_stiffness[i];
        values[l + kMotorJointSuffix] = arms.left[i] + left_gravity[i] / k;
        values[r + kMotorJointSuffix] = arms.right[i] + right_gravity[i] / k;
      }
      out << "    <key name=\"" << name << "\" qpos=\"";
      for (size_t i = 0; i < joint_order_.size(); ++i) {
        auto it = values.find(joint_order_[i]);
        out << (i ? " " : "") << num(it == values.end() ? 0.0 : it->second);
      }
      out << "\"/>\n";
    }
    out << "  </keyframe>\n";
  }

  std::string urdf_path_;
  const JointPoses& poses_;
  MjcfOptions options_;
  urdf::ModelInterfaceSharedPtr urdf_;
  RobotModel robot_;
  std::vector<std::string> joint_order_;
  std::vector<std::string> springs_;
  std::vector<std::string> pen_contacts_;
  std::vector<std::pair<std::string, std::string>> actuated_;  // actuator name, joint
};

}  // namespace

std::array<int, 2> paperTextureSize(const MjcfOptions& options) {
  if (!options.include_scene || !options.include_workspace) return {0, 0};
  const SheetConfig& sheet = options.scene.sheet;
  return {static_cast<int>(std::lround(sheet.width * 1000 * sheet.texture_px_per_mm)),
          static_cast<int>(std::lround(sheet.height * 1000 * sheet.texture_px_per_mm))};
}

std::string buildMjcf(const std::string& urdf_path, const JointPoses& poses, const MjcfOptions& options) {
  return Writer(urdf_path, poses, options).build();
}

std::string buildPenOnPaperMjcf(const std::string& urdf_path, const MjcfOptions& options,
                                double carrier_mass) {
  const JointPoses no_poses;
  return Writer(urdf_path, no_poses, options).buildPenOnPaper(carrier_mass);
}

}  // namespace baxter
