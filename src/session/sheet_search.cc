#include "session/sheet_search.h"

#include <algorithm>

namespace baxter {

std::vector<Eigen::Isometry3d> sheetSearchMoves(const SheetSearchConfig& config) {
  std::vector<Eigen::Isometry3d> moves;
  auto add = [&](double z, const Eigen::Vector3d& axis, double angle) {
    Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
    move.translation() = Eigen::Vector3d(0, 0, z);
    move.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    // Steps or tilts of 0 (a scenario's choice) would look from the same
    // place twice.
    auto same = [&](const Eigen::Isometry3d& other) { return other.isApprox(move, 1e-9); };
    if (move.isApprox(Eigen::Isometry3d::Identity(), 1e-9) || std::any_of(moves.begin(), moves.end(), same))
      return;
    moves.push_back(move);
  };
  const double b = config.back_away, t = config.tilt;
  for (int step = 1; step <= 3; ++step) add(-step * b, Eigen::Vector3d::UnitX(), 0);
  for (int step = 0; step <= 3; ++step) {
    add(-step * b, Eigen::Vector3d::UnitX(), t);
    add(-step * b, Eigen::Vector3d::UnitX(), -t);
    add(-step * b, Eigen::Vector3d::UnitY(), t);
    add(-step * b, Eigen::Vector3d::UnitY(), -t);
  }
  if (moves.size() > static_cast<size_t>(std::max(0, config.places))) moves.resize(config.places);
  return moves;
}

}  // namespace baxter
