// baxter-pose-finder: solves the drawing_ready pose of models/poses.yaml for
// the default scene and prints it as YAML, with what each arm reaches.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "model/joint_poses.h"
#include "model/model_files.h"
#include "model/robot_model.h"
#include "model/scene_config.h"
#include "vision/pose_solver.h"

namespace {

std::string yamlList(const baxter::JointVector& q) {
  std::string out = "[";
  char buffer[32];
  for (int i = 0; i < baxter::kArmJoints; ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%.4f", i ? ", " : "", q[i]);
    out += buffer;
  }
  return out + "]";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Solve the drawing_ready pose for the default scene"};
  // Pen tip above the near-right corner of the table, outside the sheet,
  // where the right arm leaves the camera's view of the sheet clear.
  std::vector<double> pen_position{0.38, -0.55, -0.05};
  double camera_height = 0.6;
  double camera_offset_y = 0.05;
  app.add_option("--pen-position", pen_position, "pen tip position in the robot base frame, m")
      ->expected(3)
      ->capture_default_str();
  app.add_option("--camera-height", camera_height, "camera height above the sheet, m")->capture_default_str();
  app.add_option("--camera-offset-y", camera_offset_y, "camera offset towards the robot's left, m")
      ->capture_default_str();
  // Aiming beyond the sheet's centre moves the sheet down in the picture.
  double camera_aim_beyond = 0.0;
  app.add_option("--camera-aim-beyond", camera_aim_beyond,
                 "aim point beyond the sheet centre (away from the robot), m")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    using namespace baxter;
    const RobotModel robot = RobotModel::fromUrdfFile(defaultUrdfPath());
    const JointPoses poses = JointPoses::load(defaultPosesPath());
    const SceneConfig scene;
    const Eigen::Isometry3d rMo = scene.sheet.robotMsheet();

    PoseTarget pen;
    pen.pose = rMo;  // pen axis along the sheet normal, into the paper
    pen.pose.translation() = Eigen::Vector3d(pen_position[0], pen_position[1], pen_position[2]);
    pen.free_rotation_about_z = true;
    const PoseSolution right =
        solvePose(robot.armChain("base", "right_pen_tip"), pen, poses.get("untuck").right);

    // The camera looks at the sheet centre from above, image x along sheet x.
    PoseTarget camera;
    const Eigen::Vector3d centre = rMo.translation();
    const Eigen::Vector3d position = centre + Eigen::Vector3d(0, camera_offset_y, camera_height);
    const Eigen::Vector3d aim = centre + Eigen::Vector3d(camera_aim_beyond, 0, 0);
    const Eigen::Vector3d z = (aim - position).normalized();
    const Eigen::Vector3d sheet_x = rMo.linear().col(0);
    const Eigen::Vector3d x = (sheet_x - sheet_x.dot(z) * z).normalized();
    camera.pose.linear().col(0) = x;
    camera.pose.linear().col(1) = z.cross(x);
    camera.pose.linear().col(2) = z;
    camera.pose.translation() = position;
    const PoseSolution left =
        solvePose(robot.armChain("base", "left_hand_camera"), camera, poses.get("untuck").left);

    std::printf("# right pen tip: %s, position error %.2e m, axis error %.2e rad\n",
                right.converged ? "converged" : "NOT converged", right.position_error,
                right.orientation_error);
    std::printf("# left camera: %s, position error %.2e m, orientation error %.2e rad\n",
                left.converged ? "converged" : "NOT converged", left.position_error, left.orientation_error);
    std::printf("drawing_ready:\n  left: %s\n  right: %s\n", yamlList(left.q).c_str(),
                yamlList(right.q).c_str());
    return right.converged && left.converged ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "baxter-pose-finder: " << e.what() << "\n";
    return 1;
  }
}
