#include "mdock/config/calibration_file.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "mdock/config/system_config.hpp"
#include "system_sections.hpp"
#include "yaml_fields.hpp"

namespace mdock::config {

CalibrationFile ParseCalibrationFile(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = LoadYamlDocument(yaml_text, source_name);
  CalibrationFile file;
  control::Calibration& c = file.calibration;
  FieldReader r;
  bool has_section = false;
  bool has_seu = false;
  r.Section(root, "calibration", [&](const YAML::Node& n, const std::string& p) {
    has_section = true;
    has_seu = static_cast<bool>(n["seu_px"]);
    r.Read(n, p, "source", file.source);
    r.Read(n, p, "matching_distance_m", c.matching_distance_m);
    r.Read(n, p, "criterion_distance_m", c.criterion_distance_m);
    r.Read(n, p, "seu_px", c.seu_px);
    r.Sequence(n, p, "flist", [&](const YAML::Node& e, const std::string& q) {
      control::CalibrationEntry entry;
      double angle_deg = std::numeric_limits<double>::quiet_NaN();
      if (!e["kh"]) r.AddProblem(q + ".kh: missing");
      if (!e["su_px"]) r.AddProblem(q + ".su_px: missing");
      r.Read(e, q, "kh", entry.kh);
      r.Read(e, q, "su_px", entry.su_px);
      r.Read(e, q, "angle_deg", angle_deg);
      c.flist.push_back(entry);
      file.angles_deg.push_back(angle_deg);
    });
  });
  r.RejectUnknown(root, "");
  std::vector<std::string> problems = r.problems();
  if (!has_section) problems.push_back("calibration: missing section");
  if (has_section && !has_seu) problems.push_back("calibration.seu_px: missing");
  if (problems.empty()) {
    for (std::string& q : c.Validate()) problems.push_back("calibration." + q);
  }
  if (!problems.empty()) throw ConfigError(source_name, problems);
  control::PrepareLookup(c);
  return file;
}

CalibrationFile LoadCalibrationFile(const std::string& path) {
  return ParseCalibrationFile(ReadTextFile(path), path);
}

std::string FormatCalibrationFile(const CalibrationFile& file, const std::string& header_comment) {
  std::ostringstream out;
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) out << "# " << line << "\n";
  const control::Calibration& c = file.calibration;
  out << std::setprecision(10);
  out << "calibration:\n";
  out << "  source: \"" << file.source << "\"\n";
  out << "  matching_distance_m: " << c.matching_distance_m << "\n";
  out << "  criterion_distance_m: " << c.criterion_distance_m << "\n";
  out << "  seu_px: " << c.seu_px << "\n";
  out << "  flist:\n";
  for (std::size_t i = 0; i < c.flist.size(); ++i) {
    out << "    - {";
    if (i < file.angles_deg.size() && std::isfinite(file.angles_deg[i])) {
      out << "angle_deg: " << file.angles_deg[i] << ", ";
    }
    out << "kh: " << c.flist[i].kh << ", su_px: " << c.flist[i].su_px << "}\n";
  }
  return out.str();
}

}  // namespace mdock::config
