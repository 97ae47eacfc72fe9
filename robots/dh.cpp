#include "robots/dh.hpp"

#include "config/yaml_fields.hpp"

#include <cmath>
#include <stdexcept>

namespace armsight {
namespace {

/// The table's header keys.
struct DhHeader {
  DhConvention convention = DhConvention::kStandard;
  bool millimetres = false;
  bool radians = false;
  std::string base_frame = "base_link";
  std::string tool_frame;
};

}  // namespace

DhTable LoadDhTable(const std::string& path) {
  const YAML::Node root = config::YamlReader::LoadFile(path);
  const config::YamlReader r(path);
  using H = DhHeader;
  static const std::vector<config::Field<H>> header_fields = {
      config::Choice(
          "convention", &H::convention,
          {{"standard", DhConvention::kStandard}, {"modified", DhConvention::kModified}}),
      config::Choice("length_unit", &H::millimetres,
                     std::vector<std::pair<std::string, bool>>{{"m", false}, {"mm", true}}),
      config::Choice("angle_unit", &H::radians,
                     std::vector<std::pair<std::string, bool>>{{"deg", false}, {"rad", true}}),
      config::Text("base_frame", &H::base_frame),
      config::Text("tool_frame", &H::tool_frame),
  };
  if (!root.IsMap()) r.Fail(root, "", "expected a map with a 'rows' list");
  DhHeader h;
  config::ReadFields(root, r, "", header_fields, h, {"rows"});
  DhTable table;
  table.convention = h.convention;
  table.base_frame = h.base_frame;
  table.tool_frame = h.tool_frame;
  const double m = h.millimetres ? 1e-3 : 1.0;
  const double rad = h.radians ? 1.0 : M_PI / 180.0;
  const config::Range any = config::Range::Finite();
  const std::vector<config::Field<DhRow>> row_fields = {
      config::Text("joint", &DhRow::joint).Required(),
      config::Text("link", &DhRow::link),
      config::Number("theta_offset", &DhRow::theta_offset, any, rad),
      config::Number("d", &DhRow::d, any, m).Required(),
      config::Number("a", &DhRow::a, any, m).Required(),
      config::Number("alpha", &DhRow::alpha, any, rad).Required(),
  };
  const YAML::Node rows = root["rows"];
  if (!rows || !rows.IsSequence() || rows.size() == 0) {
    r.Fail(rows ? rows : root, "rows", "expected a non-empty list of DH rows");
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string row_path = "rows[" + std::to_string(i) + "]";
    if (!rows[i].IsMap())
      r.Fail(rows[i], row_path,
             "expected a DH row with keys joint, link, theta_offset, d, a, alpha");
    DhRow row;
    config::ReadFields(rows[i], r, row_path, row_fields, row);
    table.rows.push_back(row);
  }
  return table;
}

Eigen::Isometry3d DhTransform(DhConvention convention, double theta, double d, double a,
                              double alpha) {
  const Eigen::Isometry3d Rz(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d Rx(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  const Eigen::Isometry3d Tz(Eigen::Translation3d(0, 0, d));
  const Eigen::Isometry3d Tx(Eigen::Translation3d(a, 0, 0));
  return convention == DhConvention::kStandard ? Rz * Tz * Tx * Rx : Rx * Tx * Rz * Tz;
}

LinkPoses DhForwardKinematics(const DhTable& table, const Eigen::VectorXd& q) {
  if (q.size() != static_cast<Eigen::Index>(table.rows.size())) {
    throw std::invalid_argument("expected " + std::to_string(table.rows.size()) +
                                " joint values, got " + std::to_string(q.size()));
  }
  LinkPoses T_0(table.rows.size() + 1, Eigen::Isometry3d::Identity());
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const DhRow& r = table.rows[i];
    T_0[i + 1] = T_0[i] * DhTransform(table.convention, q[i] + r.theta_offset, r.d, r.a, r.alpha);
  }
  return T_0;
}

}  // namespace armsight
