#include "vision/haptic_sheet.h"

#include "control/joint_move.h"

#include <cmath>
#include <stdexcept>

#include "vision/pose_solver.h"

namespace baxter {

Eigen::Isometry3d sheetFromThreePoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                       const Eigen::Vector3d& p3) {
  const Eigen::Vector3d x = (p2 - p1).normalized();
  const Eigen::Vector3d toward_p3 = p3 - p1;
  const Eigen::Vector3d z = x.cross(toward_p3).normalized();
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear().col(0) = x;
  frame.linear().col(1) = z.cross(x);
  frame.linear().col(2) = z;
  frame.translation() = (p2 + p3) / 2;
  return frame;
}

Eigen::Isometry3d planeThroughPoints(const std::array<Eigen::Vector3d, 3>& points,
                                     const Eigen::Vector3d& into) {
  Eigen::Vector3d normal = (points[1] - points[0]).cross(points[2] - points[0]).normalized();
  if (normal.dot(into) < 0) normal = -normal;
  Eigen::Isometry3d plane = Eigen::Isometry3d::Identity();
  plane.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal).toRotationMatrix();
  plane.translation() = (points[0] + points[1] + points[2]) / 3;
  return plane;
}

Eigen::Isometry3d refineWithTouchedPlane(const Eigen::Isometry3d& visual, const Eigen::Isometry3d& touched) {
  const Eigen::Vector3d normal = touched.linear().col(2);
  Eigen::Isometry3d refined = visual;
  // The least rotation that brings the visual normal onto the touched one.
  refined.linear() =
      Eigen::Quaterniond::FromTwoVectors(visual.linear().col(2), normal).toRotationMatrix() * visual.linear();
  // The visual origin moved along the normal onto the touched plane.
  const double off_plane = normal.dot(visual.translation() - touched.translation());
  refined.translation() = visual.translation() - off_plane * normal;
  return refined;
}

namespace {

void moveTo(RobotBackend& robot, const JointVector& target, const JointVector& left_hold, double joint_speed,
            const std::function<void()>& each_tick) {
  JointMove move;
  move.seconds = 0.8;
  move.joint_speed = joint_speed;
  move.hold_ticks = 250;
  move.other_hold = left_hold;
  if (each_tick) move.each_tick = [&](int, int) { each_tick(); };
  moveRightArm(robot, target, move);
}

}  // namespace

TouchResult touchThreePoints(RobotBackend& robot, DrawingController& controller, const ArmChain& pen_chain,
                             const std::array<Eigen::Vector3d, 3>& points,
                             const Eigen::Isometry3d& believed_rMo, const JointVector& left_hold,
                             const HapticConfig& config, const std::function<void(int dot)>& each_tick,
                             const std::array<std::string, 3>* point_names) {
  TouchResult result;
  const Eigen::Vector3d axis = believed_rMo.linear().col(2);
  const std::array<std::string, 3> names =
      point_names ? *point_names
                  : std::array<std::string, 3>{"upper-left dot", "upper-right dot", "lower-left dot"};
  for (int i = 0; i < 3; ++i) {
    const std::function<void()> tick = each_tick ? std::function<void()>([&] { each_tick(i); }) : nullptr;
    RobotState state;
    robot.read(state);
    PoseTarget above;
    above.pose = believed_rMo;
    above.pose.translation() = points[i] - config.approach_height * axis;
    above.free_rotation_about_z = true;
    const PoseSolution solution = solvePose(pen_chain, above, state.right.position);
    if (!solution.converged) {
      throw std::runtime_error("the " + names[i] + " is out of the pen's reach");
    }
    moveTo(robot, solution.q, left_hold, config.move_joint_speed, tick);
    robot.read(state);
    controller.start(robot, state);
    ControlInput input;
    ControlOutput output;
    input.rMo = believed_rMo;
    input.period = robot.controlPeriod();
    const double start = robot.time();
    double pressed_since = -1;
    // The pen tip and the pressing force over the settle time, averaged.
    Eigen::Vector3d tip_sum = Eigen::Vector3d::Zero();
    double force_sum = 0;
    int pressed_ticks = 0;
    double depth = -config.approach_height;
    bool touched = false;
    while (robot.time() - start < config.timeout) {
      robot.read(input.state);
      // The reference goes down slowly until the force says the paper is there.
      if (output.normal_force < config.contact_force)
        depth = std::min(depth + config.descent_speed * input.period, config.max_depth);
      input.target.position = points[i] + depth * axis;
      input.target.velocity.setZero();
      input.target.axis = axis;
      input.target.drawing = true;
      controller.update(input, output);
      if (output.status != ControlStatus::kOk) {
        throw std::runtime_error("touching the " + names[i] + " stopped: " + statusName(output.status));
      }
      robot.write(ArmSide::kRight, output.command);
      robot.write(ArmSide::kLeft, {CommandMode::kPosition, left_hold});
      robot.waitForNextTick();
      if (tick) tick();
      if (output.normal_force >= config.contact_force) {
        if (pressed_since < 0) {
          pressed_since = robot.time();
          tip_sum.setZero();
          force_sum = 0;
          pressed_ticks = 0;
        }
        robot.read(state);
        tip_sum += state.endpoint.pose.translation();
        force_sum += output.normal_force;
        ++pressed_ticks;
        if (robot.time() - pressed_since >= config.settle_time) {
          touched = true;
          break;
        }
      } else {
        pressed_since = -1;
      }
    }
    if (!touched) {
      throw std::runtime_error("the pen found no paper under the " + names[i] + " within " +
                               std::to_string(static_cast<int>(std::lround(config.max_depth * 1000))) +
                               " mm past the believed sheet");
    }
    // Where the paper's surface is: the pressing tip's indentation taken
    // back out.
    result.contacts[i] = tip_sum / pressed_ticks - config.indentation * axis;
    result.forces[i] = force_sum / pressed_ticks;
    // Back up before the next dot.
    PoseTarget up = above;
    const PoseSolution lift = solvePose(pen_chain, up, state.right.position);
    moveTo(robot, lift.q, left_hold, config.move_joint_speed, tick);
  }
  result.rMo = sheetFromThreePoints(result.contacts[0], result.contacts[1], result.contacts[2]);
  return result;
}

}  // namespace baxter
