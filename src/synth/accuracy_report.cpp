#include "mdock/synth/accuracy_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "mdock/vision/detector.hpp"

namespace mdock::synth {

namespace {

using vision::DetectStatus;

double Median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

template <std::size_t N>
int BinOf(const double (&edges)[N], double value) {
  int bin = 0;
  while (bin + 1 < static_cast<int>(N) && value >= edges[bin + 1]) ++bin;
  return bin;
}

template <std::size_t N>
std::string BinLabel(const double (&edges)[N], int bin) {
  char buf[32];
  if (bin + 1 < static_cast<int>(N)) {
    std::snprintf(buf, sizeof buf, "%g-%g", edges[bin], edges[bin + 1]);
  } else {
    std::snprintf(buf, sizeof buf, "%g+", edges[bin]);
  }
  return buf;
}

// One table row over the positives in `rows`: found/total, the rate, the median errors of
// what was found, and why the rest were missed.
std::string Row(const std::string& label, const std::vector<FrameRecord>& rows) {
  const AccuracySummary s = Summarise(rows);
  int misses[7] = {};
  for (const FrameRecord& r : rows)
    if (r.kind == FrameKind::kPositive && r.fast != DetectStatus::kFound)
      ++misses[static_cast<int>(r.fast)];
  char buf[256];
  const double rate = s.positives > 0 ? 100.0 * s.found / s.positives : 0.0;
  std::snprintf(buf, sizeof buf,
                "  %-24s %5d/%-5d %6.1f %%  %7.3f  %7.3f  %6.2f %%   %4d %4d %4d %4d %4d\n",
                label.c_str(), s.found, s.positives, rate, s.median_du_px, s.median_dv_px,
                100.0 * s.median_su_rel_err, misses[static_cast<int>(DetectStatus::kNoCandidates)],
                misses[static_cast<int>(DetectStatus::kGroupTooSmall)],
                misses[static_cast<int>(DetectStatus::kTooFewBorderPoints)],
                misses[static_cast<int>(DetectStatus::kPoorBorderFit)],
                misses[static_cast<int>(DetectStatus::kNotAChecker)]);
  return buf;
}

std::string Header(const std::string& what) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s\n  %-24s %11s %8s  %7s  %7s  %8s   %4s %4s %4s %4s %4s\n",
                what.c_str(), "", "found", "rate", "med|du|", "med|dv|", "med|dsu|", "noc", "tiny",
                "bord", "fit", "chk");
  return buf;
}

// Rows grouped by key, in the order of first appearance or sorted by key.
std::string GroupTable(const std::string& title, const std::vector<FrameRecord>& positives,
                       const std::function<std::string(const FrameRecord&)>& key) {
  std::map<std::string, std::vector<FrameRecord>> groups;
  for (const FrameRecord& r : positives) groups[key(r)].push_back(r);
  std::string out = Header(title);
  for (const auto& [label, rows] : groups) out += Row(label, rows);
  return out;
}

}  // namespace

AccuracySummary Summarise(const std::vector<FrameRecord>& records) {
  AccuracySummary s;
  std::vector<double> du, dv, dsu;
  for (const FrameRecord& r : records) {
    ++s.frames;
    s.same += r.same ? 1 : 0;
    const bool found = r.fast == DetectStatus::kFound;
    switch (r.kind) {
      case FrameKind::kPositive:
        ++s.positives;
        if (!found) break;
        ++s.found;
        du.push_back(std::fabs(r.uh_px - r.uh_true_px));
        dv.push_back(std::fabs(r.vh_px - r.vh_true_px));
        if (r.su_true_px > 0) dsu.push_back(std::fabs(r.su_px - r.su_true_px) / r.su_true_px);
        break;
      case FrameKind::kNegative:
        ++s.negatives;
        s.negative_hits += found ? 1 : 0;
        break;
      case FrameKind::kDecoy:
        ++s.decoys;
        s.decoy_hits += found ? 1 : 0;
        break;
    }
  }
  s.median_du_px = Median(du);
  s.median_dv_px = Median(dv);
  s.median_su_rel_err = Median(dsu);
  return s;
}

std::string FormatAccuracyTables(const std::vector<FrameRecord>& records,
                                 const std::string& title) {
  std::vector<FrameRecord> positives;
  for (const FrameRecord& r : records)
    if (r.kind == FrameKind::kPositive) positives.push_back(r);
  const AccuracySummary s = Summarise(records);
  std::ostringstream out;
  char buf[512];
  out << title << "\n";
  std::snprintf(buf, sizeof buf,
                "positives found %d/%d (%.1f %%) | median |uh err| %.3f px, |vh err| %.3f px, "
                "|su err| %.2f %%\n",
                s.found, s.positives, s.positives > 0 ? 100.0 * s.found / s.positives : 0.0,
                s.median_du_px, s.median_dv_px, 100.0 * s.median_su_rel_err);
  out << buf;
  std::snprintf(buf, sizeof buf, "false positives: negatives %d/%d, decoys %d/%d\n",
                s.negative_hits, s.negatives, s.decoy_hits, s.decoys);
  out << buf;
  std::snprintf(buf, sizeof buf, "reference and fast detectors identical on %d/%d frames\n", s.same,
                s.frames);
  out << buf;
  out << "(columns: found/total, rate, median |uh|, |vh| errors in px and |su| error of the found;"
         " misses by status: no_candidates, group_too_small, too_few_border_points, "
         "poor_border_fit, not_a_checker)\n\n";
  out << Row("all positives", positives) << "\n";
  out << GroupTable("by imaged border tilt (deg)", positives, [](const FrameRecord& r) {
    return BinLabel(kTiltBinEdgesDeg, BinOf(kTiltBinEdgesDeg, r.tilt_deg));
  });
  out << "\n";
  // Width labels sort as text ("10-12" < "12-16" < "16-24" < "24+"); "0-10" would sort
  // first too.
  out << GroupTable("by width su (px)", positives, [](const FrameRecord& r) {
    return BinLabel(kWidthBinEdgesPx, BinOf(kWidthBinEdgesPx, r.su_true_px));
  });
  out << "\n";
  if (!positives.empty() && positives.front().light_unevenness >= 0) {
    out << GroupTable("by uneven light across the plate (1 - darkest / brightest)", positives,
                      [](const FrameRecord& r) {
                        return BinLabel(kUnevennessBinEdges,
                                        BinOf(kUnevennessBinEdges, r.light_unevenness));
                      });
    out << "\n";
    out << GroupTable("by white-balance cast |ln(R/B)|", positives, [](const FrameRecord& r) {
      return BinLabel(kCastBinEdges, BinOf(kCastBinEdges, r.cast));
    });
    out << "\n";
  }
  out << GroupTable("by red paint", positives, [](const FrameRecord& r) { return r.red; });
  out << "\n";
  out << GroupTable("by green paint", positives, [](const FrameRecord& r) { return r.green; });
  out << "\n";
  // The colours alone: the positives at the tilts and widths the synthetic corpus covers,
  // where the geometry does not miss them.
  std::vector<FrameRecord> fair;
  for (const FrameRecord& r : positives)
    if (r.tilt_deg < kFairMaxTiltDeg && r.su_true_px >= kFairMinSuPx) fair.push_back(r);
  char fair_title[128];
  std::snprintf(fair_title, sizeof fair_title, "by green paint, tilt < %g deg and su >= %g px only",
                kFairMaxTiltDeg, kFairMinSuPx);
  out << GroupTable(fair_title, fair, [](const FrameRecord& r) { return r.green; });
  out << "\n";
  std::snprintf(fair_title, sizeof fair_title, "by red paint, tilt < %g deg and su >= %g px only",
                kFairMaxTiltDeg, kFairMinSuPx);
  out << GroupTable(fair_title, fair, [](const FrameRecord& r) { return r.red; });
  out << "\n";
  out << GroupTable("by background", positives, [](const FrameRecord& r) { return r.photo; });
  out << "\n";
  // The pairs as a matrix of found/total: red paints down, green paints across.
  std::vector<std::string> reds, greens;
  for (const FrameRecord& r : positives) {
    if (std::find(reds.begin(), reds.end(), r.red) == reds.end()) reds.push_back(r.red);
    if (std::find(greens.begin(), greens.end(), r.green) == greens.end()) greens.push_back(r.green);
  }
  std::sort(reds.begin(), reds.end());
  std::sort(greens.begin(), greens.end());
  out << "by colour pair (found/total; red paints down, green paints across)\n";
  std::snprintf(buf, sizeof buf, "  %-14s", "");
  out << buf;
  for (const std::string& g : greens) {
    std::snprintf(buf, sizeof buf, " %13s", g.c_str());
    out << buf;
  }
  out << "\n";
  for (const std::string& red : reds) {
    std::snprintf(buf, sizeof buf, "  %-14s", red.c_str());
    out << buf;
    for (const std::string& g : greens) {
      int found = 0, total = 0;
      for (const FrameRecord& r : positives) {
        if (r.red != red || r.green != g) continue;
        ++total;
        found += r.fast == DetectStatus::kFound ? 1 : 0;
      }
      std::snprintf(buf, sizeof buf, " %13s",
                    (std::to_string(found) + "/" + std::to_string(total)).c_str());
      out << buf;
    }
    out << "\n";
  }
  // False positives by background and by decoy kind, where there were any.
  std::map<std::string, std::pair<int, int>> negatives_by_photo, decoys_by_kind;
  for (const FrameRecord& r : records) {
    const bool hit = r.fast == DetectStatus::kFound;
    if (r.kind == FrameKind::kNegative) {
      auto& [hits, total] = negatives_by_photo[r.photo];
      hits += hit ? 1 : 0;
      ++total;
    } else if (r.kind == FrameKind::kDecoy) {
      auto& [hits, total] = decoys_by_kind[ToString(r.decoy)];
      hits += hit ? 1 : 0;
      ++total;
    }
  }
  out << "\nfalse positives on negatives by background (hits/frames)\n ";
  for (const auto& [photo, ht] : negatives_by_photo)
    out << " " << photo << " " << ht.first << "/" << ht.second;
  out << "\nfalse positives on decoys by kind (hits/frames)\n ";
  for (const auto& [kind, ht] : decoys_by_kind)
    out << " " << kind << " " << ht.first << "/" << ht.second;
  out << "\n";
  return out.str();
}

std::string FormatAccuracyCsv(const std::vector<FrameRecord>& records) {
  std::ostringstream out;
  out << "index,kind,photo,red,green,decoy,tilt_deg,su_true_px,uh_true_px,vh_true_px,"
         "light_unevenness,cast,fast,reference,same,uh_px,vh_px,su_px\n";
  char buf[512];
  for (std::size_t i = 0; i < records.size(); ++i) {
    const FrameRecord& r = records[i];
    const char* kind = r.kind == FrameKind::kPositive   ? "positive"
                       : r.kind == FrameKind::kNegative ? "negative"
                                                        : "decoy";
    std::snprintf(buf, sizeof buf,
                  "%zu,%s,%s,%s,%s,%s,%.3f,%.3f,%.4f,%.4f,%.3f,%.3f,%s,%s,%d,%.4f,%.4f,%.4f\n", i,
                  kind, r.photo.c_str(), r.red.c_str(), r.green.c_str(), ToString(r.decoy),
                  r.tilt_deg, r.su_true_px, r.uh_true_px, r.vh_true_px, r.light_unevenness, r.cast,
                  vision::ToString(r.fast), vision::ToString(r.reference), r.same ? 1 : 0, r.uh_px,
                  r.vh_px, r.su_px);
    out << buf;
  }
  return out.str();
}

}  // namespace mdock::synth
