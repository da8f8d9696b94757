#include "report/run_log.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace baxter {

namespace {

std::vector<LogColumn> buildColumns() {
  std::vector<LogColumn> columns;
  columns.push_back({"time_s", [](const SessionTick& t, const Eigen::Isometry3d&) { return t.time; },
                     std::chars_format::fixed, 4});
  const std::pair<const char*, JointVector SessionTick::*> joints[] = {
      {"q", &SessionTick::q},
      {"q_des", &SessionTick::q_desired},
      {"dq", &SessionTick::dq},
      {"effort", &SessionTick::effort},
      {"torque", &SessionTick::commanded_torque}};
  for (const auto& [group, member] : joints) {
    for (int i = 0; i < kArmJoints; ++i) {
      columns.push_back(
          {group + std::to_string(i),
           [member = member, i](const SessionTick& t, const Eigen::Isometry3d&) { return (t.*member)[i]; }});
    }
  }
  const std::pair<const char*, Eigen::Vector3d SessionTick::*> points[] = {
      {"pen_", &SessionTick::pen_position}, {"ref_", &SessionTick::pen_reference}};
  for (const auto& [prefix, member] : points) {
    for (int i = 0; i < 3; ++i) {
      columns.push_back(
          {prefix + std::string(1, "xyz"[i]),
           [member = member, i](const SessionTick& t, const Eigen::Isometry3d&) { return (t.*member)[i]; }});
    }
  }
  // Above the believed paper surface (the sheet's z points into the paper).
  columns.push_back({"pen_height_m", [](const SessionTick& t, const Eigen::Isometry3d& oMr) {
                       return -(oMr * t.pen_position).z();
                     }});
  for (int i = 0; i < 3; ++i) {
    columns.push_back({std::string("force_") + "xyz"[i],
                       [i](const SessionTick& t, const Eigen::Isometry3d&) { return t.force_in_sheet[i]; }});
  }
  columns.push_back(
      {"normal_force_n", [](const SessionTick& t, const Eigen::Isometry3d&) { return t.normal_force; }});
  columns.push_back(
      {"true_force_n", [](const SessionTick& t, const Eigen::Isometry3d&) { return t.true_force; }});
  columns.push_back(
      {"height_offset_m", [](const SessionTick& t, const Eigen::Isometry3d&) { return t.height_offset; }});
  columns.push_back({"contact",
                     [](const SessionTick& t, const Eigen::Isometry3d&) { return t.contact ? 1.0 : 0.0; },
                     std::chars_format::fixed, 0});
  columns.push_back({"drawing",
                     [](const SessionTick& t, const Eigen::Isometry3d&) { return t.drawing ? 1.0 : 0.0; },
                     std::chars_format::fixed, 0});
  columns.push_back(
      {"stroke", [](const SessionTick& t, const Eigen::Isometry3d&) { return static_cast<double>(t.stroke); },
       std::chars_format::fixed, 0});
  return columns;
}

}  // namespace

const std::vector<LogColumn>& logColumns() {
  static const std::vector<LogColumn> columns = buildColumns();
  return columns;
}

int logColumnNumber(const std::string& name) {
  const std::vector<LogColumn>& columns = logColumns();
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == name) return static_cast<int>(i) + 1;
  }
  throw std::logic_error("the log has no column " + name);
}

void writeLogCsv(const std::string& path, const std::vector<SessionTick>& log, const Eigen::Isometry3d& rMo,
                 size_t stride, const std::vector<std::string>& only) {
  const std::vector<LogColumn>& all = logColumns();
  std::vector<const LogColumn*> columns;
  for (const LogColumn& column : all) {
    if (only.empty() || std::find(only.begin(), only.end(), column.name) != only.end())
      columns.push_back(&column);
  }
  for (const std::string& name : only) logColumnNumber(name);  // a misspelt name is a bug
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write the log");
  std::string text;
  for (size_t c = 0; c < columns.size(); ++c) text += (c ? "," : "") + columns[c]->name;
  text += "\n";
  const Eigen::Isometry3d oMr = rMo.inverse();
  // Rows into one buffer, written in blocks: the formatting is most of a
  // log's cost, and std::to_chars is several times faster than printf.
  constexpr size_t kBlock = 1 << 20;
  text.reserve(kBlock + 4096);
  char buffer[64];
  for (size_t row = 0; row < log.size(); row += stride) {
    for (size_t c = 0; c < columns.size(); ++c) {
      if (c) text += ',';
      const LogColumn& column = *columns[c];
      const std::to_chars_result r = std::to_chars(
          buffer, buffer + sizeof buffer, column.value(log[row], oMr), column.format, column.precision);
      text.append(buffer, r.ptr);
    }
    text += '\n';
    if (text.size() >= kBlock) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out.flush()) throw std::runtime_error(path + ": cannot write the log");
}

}  // namespace baxter
