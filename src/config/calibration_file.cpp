#include "mdock/config/calibration_file.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "mdock/config/yaml_archive.hpp"
#include "mdock/util/range_check.hpp"

namespace mdock::config {

namespace {

// The file as it is written: one record per flist entry, its angle optional.
struct Record {
  double angle_deg = std::numeric_limits<double>::quiet_NaN();
  double kh = 0.0;
  double su_px = 0.0;
  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("angle_deg", angle_deg);  // optional: NaN when absent (checked below)
    a.Field("kh", kh, util::Required());
    a.Field("su_px", su_px, util::Required());
  }
};

struct Section {
  std::string source;
  double matching_distance_m = 0.5;
  double criterion_distance_m = 0.22;
  double seu_px = 203.0;
  std::vector<Record> flist;
  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("source", source);
    a.Field("matching_distance_m", matching_distance_m);
    a.Field("criterion_distance_m", criterion_distance_m);
    a.Field("seu_px", seu_px, util::Required());
    a.List("flist", flist);
  }
};

struct File {
  Section calibration;
  template <class Archive>
  void Serialize(Archive& a) {
    a.Section("calibration", calibration);
  }
};

}  // namespace

CalibrationFile ParseCalibrationFile(const std::string& yaml_text, const std::string& source_name) {
  const YAML::Node root = LoadYamlDocument(yaml_text, source_name);
  File file;
  std::vector<std::string> problems;
  if (!root["calibration"]) problems.push_back("calibration: missing section");
  if (root.IsMap()) YamlReader::ReadMapping(root, "", file, problems);
  CalibrationFile out;
  out.source = file.calibration.source;
  control::Calibration& c = out.calibration;
  c.matching_distance_m = file.calibration.matching_distance_m;
  c.criterion_distance_m = file.calibration.criterion_distance_m;
  c.seu_px = file.calibration.seu_px;
  for (std::size_t i = 0; i < file.calibration.flist.size(); ++i) {
    const Record& r = file.calibration.flist[i];
    c.flist.push_back({r.kh, r.su_px});
    out.angles_deg.push_back(r.angle_deg);
    // For the record only, but a number a reader can trust: within a turn when given.
    if (!std::isnan(r.angle_deg)) {
      util::CheckRange(problems, "calibration.flist[" + std::to_string(i) + "].angle_deg",
                       r.angle_deg, -360.0, 360.0);
    }
  }
  if (problems.empty()) {
    for (std::string& q : c.Validate()) problems.push_back("calibration." + q);
  }
  if (!problems.empty()) throw ConfigError(source_name, problems);
  control::PrepareLookup(c);
  return out;
}

CalibrationFile LoadCalibrationFile(const std::string& path) {
  return ParseCalibrationFile(ReadTextFile(path), path);
}

std::string FormatCalibrationFile(const CalibrationFile& calibration,
                                  const std::string& header_comment) {
  File file;
  const control::Calibration& c = calibration.calibration;
  file.calibration.source = calibration.source;
  file.calibration.matching_distance_m = c.matching_distance_m;
  file.calibration.criterion_distance_m = c.criterion_distance_m;
  file.calibration.seu_px = c.seu_px;
  for (std::size_t i = 0; i < c.flist.size(); ++i) {
    Record r;
    if (i < calibration.angles_deg.size()) r.angle_deg = calibration.angles_deg[i];
    r.kh = c.flist[i].kh;
    r.su_px = c.flist[i].su_px;
    file.calibration.flist.push_back(r);
  }
  std::ostringstream out;
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) out << "# " << line << "\n";
  // Measurements, to ten significant digits: what a file made by hand or on the robot has.
  out << WriteYaml(file, 10);
  return out.str();
}

}  // namespace mdock::config
