#include "vision/hand_eye.h"

#include <fcntl.h>
#include <unistd.h>
#include <visp3/vision/vpHandEyeCalibration.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>

#include "vision/visp_eigen.h"

namespace baxter {

void poseSpread(const std::vector<Eigen::Isometry3d>& poses, double& distance, double& angle) {
  distance = angle = 0.0;
  if (poses.empty()) return;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  const Eigen::Quaterniond first(poses.front().linear());
  for (const Eigen::Isometry3d& p : poses) {
    centre += p.translation();
    Eigen::Quaterniond q(p.linear());
    if (q.dot(first) < 0) q.coeffs() = -q.coeffs();
    sum += q.coeffs();
  }
  centre /= static_cast<double>(poses.size());
  const Eigen::Quaterniond mean(Eigen::Vector4d(sum.normalized()));
  for (const Eigen::Isometry3d& p : poses) {
    distance = std::max(distance, (p.translation() - centre).norm());
    angle = std::max(angle, Eigen::AngleAxisd(mean.inverse() * Eigen::Quaterniond(p.linear())).angle());
  }
}

namespace {

// vpHandEyeCalibration::calibrate prints its residuals on the standard
// output, every time (ViSP 3.5): a program's output is its own, so the
// output goes to /dev/null meanwhile. The residuals are measured here
// anyway (HandEyeSolution's spread).
int calibrateQuietly(const std::vector<vpHomogeneousMatrix>& cMo, const std::vector<vpHomogeneousMatrix>& rMe,
                     vpHomogeneousMatrix& eMc) {
  static std::mutex one_at_a_time;
  const std::lock_guard<std::mutex> lock(one_at_a_time);
  std::fflush(stdout);
  std::cout.flush();
  const int saved = ::dup(STDOUT_FILENO);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (saved >= 0 && null >= 0) ::dup2(null, STDOUT_FILENO);
  if (null >= 0) ::close(null);
  int status = -1;
  try {
    status = vpHandEyeCalibration::calibrate(cMo, rMe, eMc);
  } catch (...) {
    status = -1;
  }
  std::fflush(stdout);
  std::cout.flush();
  if (saved >= 0) {
    ::dup2(saved, STDOUT_FILENO);
    ::close(saved);
  }
  return status;
}

}  // namespace

HandEyeSolution solveEyeInHand(const std::vector<Eigen::Isometry3d>& cMo,
                               const std::vector<Eigen::Isometry3d>& rMe) {
  HandEyeSolution solution;
  if (cMo.size() != rMe.size() || cMo.size() < 3) return solution;
  std::vector<vpHomogeneousMatrix> c, r;
  for (size_t i = 0; i < cMo.size(); ++i) {
    c.push_back(toVisp(cMo[i]));
    r.push_back(toVisp(rMe[i]));
    for (size_t j = 0; j < i; ++j) {
      const double turn = Eigen::AngleAxisd(rMe[j].linear().transpose() * rMe[i].linear()).angle();
      solution.widest_turn_deg = std::max(solution.widest_turn_deg, turn * 180.0 / M_PI);
    }
  }
  vpHomogeneousMatrix eMc;
  if (calibrateQuietly(c, r, eMc) != 0) return solution;
  solution.eMc = fromVisp(eMc);
  // A rotation that is not one (a degenerate set of views) is no solution.
  const Eigen::Matrix3d R = solution.eMc.linear();
  if (!R.allFinite() || !solution.eMc.translation().allFinite() ||
      !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
    return solution;
  std::vector<Eigen::Isometry3d> sheets;
  for (size_t i = 0; i < cMo.size(); ++i) sheets.push_back(rMe[i] * solution.eMc * cMo[i]);
  double distance = 0.0, angle = 0.0;
  poseSpread(sheets, distance, angle);
  solution.sheet_spread_mm = distance * 1000.0;
  solution.sheet_spread_deg = angle * 180.0 / M_PI;
  solution.solved = true;
  return solution;
}

}  // namespace baxter
