#include "mdock/synth/real_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "plate_warp.hpp"
#include "random.hpp"

namespace mdock::synth {

using detail::MixSeed;
using detail::Random;

namespace {

constexpr double kTwoPi = 6.283185307179586;

// Independent random streams of one real-world frame (after benchmark_scene.cpp's).
enum Stream : std::uint64_t { kPaintGrain = 21, kSensorNoise };

// ---------------------------------------------------------------------------------------
// CSV: fields separated by commas, a field in double quotes may hold commas ("" is a quote).

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

// The data lines of a CSV file after its header (comments '#' and blank lines skipped),
// each with its line number; false with *error when the file is unreadable or its header
// is not `header`.
bool ReadCsv(const std::string& path, const std::string& header,
             std::vector<std::pair<int, std::vector<std::string>>>* rows, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot read";
    return false;
  }
  std::string line;
  int number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!have_header) {
      if (line != header) {
        *error = path + ":" + std::to_string(number) + ": header must be '" + header + "', got '" +
                 line + "'";
        return false;
      }
      have_header = true;
      continue;
    }
    rows->emplace_back(number, SplitCsv(line));
  }
  if (!have_header) {
    *error = path + ": no header line '" + header + "'";
    return false;
  }
  return true;
}

std::string Where(const std::string& path, int line) { return path + ":" + std::to_string(line); }

bool ParseByte(const std::string& text, int* value) {
  if (text.empty() || text.size() > 3 || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  *value = std::stoi(text);
  return *value <= 255;
}

// ---------------------------------------------------------------------------------------
// sRGB transfer functions.

double SrgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double LinearToSrgb(double l) {
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

const std::array<float, 256>& DecodeLut() {
  static const std::array<float, 256> lut = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(SrgbToLinear(i / 255.0));
    return t;
  }();
  return lut;
}

// Linear [0, 1] to 8-bit sRGB through a table fine enough that it rounds as the formula
// would (the steepest slope, 12.92 near black, moves less than 0.05 code per entry).
constexpr int kEncodeSteps = 65536;
const std::vector<std::uint8_t>& EncodeLut() {
  static const std::vector<std::uint8_t> lut = [] {
    std::vector<std::uint8_t> t(kEncodeSteps + 1);
    for (int i = 0; i <= kEncodeSteps; ++i) {
      const double v = 255.0 * LinearToSrgb(static_cast<double>(i) / kEncodeSteps);
      t[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
    return t;
  }();
  return lut;
}

std::uint8_t EncodeLinear(float l) {
  const float c = std::clamp(l, 0.0f, 1.0f);
  return EncodeLut()[static_cast<int>(c * kEncodeSteps + 0.5f)];
}

cv::Mat DecodeToLinear(const cv::Mat& bgr8) {
  cv::Mat out(bgr8.size(), CV_32FC3);
  const std::array<float, 256>& lut = DecodeLut();
  for (int v = 0; v < bgr8.rows; ++v) {
    const auto* in = bgr8.ptr<cv::Vec3b>(v);
    auto* o = out.ptr<cv::Vec3f>(v);
    for (int u = 0; u < bgr8.cols; ++u) {
      o[u] = cv::Vec3f(lut[in[u][0]], lut[in[u][1]], lut[in[u][2]]);
    }
  }
  return out;
}

// A paint's reflectance (BGR, linear) times its jitter.
cv::Vec3f Reflectance(const Paint& p, const std::array<double, 3>& jitter_rgb) {
  return cv::Vec3f(static_cast<float>(SrgbToLinear(p.srgb[2] / 255.0) * jitter_rgb[2]),
                   static_cast<float>(SrgbToLinear(p.srgb[1] / 255.0) * jitter_rgb[1]),
                   static_cast<float>(SrgbToLinear(p.srgb[0] / 255.0) * jitter_rgb[0]));
}

double SmoothStep(double t) {  // 0 below -0.5, 1 above 0.5
  const double x = std::clamp(t + 0.5, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// The light on plate point (x, y) relative to plate_light: the fall-off runs from 1 on one
// rim of the plate to 1 - depth on the other; the shadow darkens one side of its edge.
double PlateLightAt(const RealWorldSpec& spec, double x, double y) {
  const double ga = std::cos(spec.gradient_angle_rad), gb = std::sin(spec.gradient_angle_rad);
  const double sa = std::cos(spec.shadow_angle_rad), sb = std::sin(spec.shadow_angle_rad);
  const double softness = std::max(spec.shadow_softness, 1e-3);
  const double d = std::clamp((x * ga + y * gb) / kPlateHalfSize, -1.0, 1.0);
  const double gradient = 1.0 - spec.gradient_depth * 0.5 * (d + 1.0);
  const double shadow =
      1.0 - spec.shadow_depth * SmoothStep((x * sa + y * sb - spec.shadow_offset) / softness);
  return gradient * shadow;
}

// The background: the spec's crop of its photo at the frame's size, linear.
cv::Mat PhotoBackground(const RealWorldSpec& spec, const BackgroundPhoto& photo) {
  const int w = spec.scene.width_px, h = spec.scene.height_px;
  const double aspect = static_cast<double>(w) / h;
  const double pw = photo.bgr.cols, ph = photo.bgr.rows;
  const double full_w = std::min(pw, ph * aspect);
  const double cw = full_w * std::clamp(spec.crop_scale, 0.05, 1.0), ch = cw / aspect;
  const int x0 = static_cast<int>(std::floor(std::clamp(spec.crop_u, 0.0, 1.0) * (pw - cw)));
  const int y0 = static_cast<int>(std::floor(std::clamp(spec.crop_v, 0.0, 1.0) * (ph - ch)));
  const cv::Rect roi(x0, y0, std::max(1, std::min(static_cast<int>(cw), photo.bgr.cols - x0)),
                     std::max(1, std::min(static_cast<int>(ch), photo.bgr.rows - y0)));
  cv::Mat crop;
  const bool shrink = roi.width >= w;
  cv::resize(photo.bgr(roi), crop, cv::Size(w, h), 0, 0,
             shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  if (spec.flip) cv::flip(crop, crop, 1);
  return DecodeToLinear(crop);
}

// The plate's texture in linear light: reflectances times the light on the plate.
cv::Mat PlateTexture(const RealWorldSpec& spec, const RealWorldLibrary& lib, int rho) {
  const int n = static_cast<int>(std::lround(2 * kPlateHalfSize * rho));
  const float plate = static_cast<float>(spec.plate_reflectance);
  const cv::Vec3f white(plate, plate, plate);
  const cv::Vec3f red = Reflectance(lib.reds[spec.red], spec.red_jitter);
  const cv::Vec3f green = Reflectance(lib.greens[spec.green], spec.green_jitter);
  cv::Mat texture(n, n, CV_32FC3);
  for (int j = 0; j < n; ++j) {
    const double y = -kPlateHalfSize + (j + 0.5) / rho;
    auto* row = texture.ptr<cv::Vec3f>(j);
    for (int i = 0; i < n; ++i) {
      const double x = -kPlateHalfSize + (i + 0.5) / rho;
      const int p = detail::PlatePatternAt(spec.scene.decoy, x, y);
      const double light = spec.plate_light * PlateLightAt(spec, x, y);
      row[i] = (p == 1 ? red : p == 2 ? green : white) * static_cast<float>(light);
    }
  }
  // Paint texture: a faint multiplicative grain (brush marks, paper), 1.5 % RMS.
  cv::RNG grain_rng(MixSeed(spec.scene.seed, kPaintGrain));
  cv::Mat grain(texture.size(), CV_32FC3);
  grain_rng.fill(grain, cv::RNG::NORMAL, 1.0, 0.015);
  cv::multiply(texture, grain, texture);
  return texture;
}

std::string Basename(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Library

bool LoadPaints(const std::string& path, RealWorldLibrary* lib, std::string* error) {
  std::vector<std::pair<int, std::vector<std::string>>> rows;
  if (!ReadCsv(path, "id,family,kind,r,g,b,name,source", &rows, error)) return false;
  for (const auto& [line, f] : rows) {
    if (f.size() != 8) {
      *error = Where(path, line) + ": expected 8 fields (id,family,kind,r,g,b,name,source), got " +
               std::to_string(f.size());
      return false;
    }
    Paint p;
    p.id = f[0];
    if (p.id.empty()) {
      *error = Where(path, line) + ": field 'id' is empty";
      return false;
    }
    if (f[1] != "red" && f[1] != "green") {
      *error = Where(path, line) + ": field 'family' must be red or green, got '" + f[1] + "'";
      return false;
    }
    p.red = f[1] == "red";
    if (f[2] != "paint" && f[2] != "reference") {
      *error = Where(path, line) + ": field 'kind' must be paint or reference, got '" + f[2] + "'";
      return false;
    }
    p.reference = f[2] == "reference";
    const char* names[3] = {"r", "g", "b"};
    for (int c = 0; c < 3; ++c) {
      if (!ParseByte(f[3 + c], &p.srgb[c])) {
        *error = Where(path, line) + ": field '" + names[c] +
                 "' must be an integer in [0, 255], got '" + f[3 + c] + "'";
        return false;
      }
    }
    p.name = f[6];
    p.source = f[7];
    if (p.source.empty()) {
      *error =
          Where(path, line) + ": field 'source' is empty (every colour names where it is from)";
      return false;
    }
    (p.red ? lib->reds : lib->greens).push_back(p);
  }
  if (lib->reds.empty() || lib->greens.empty()) {
    *error = path + ": needs at least one red and one green paint";
    return false;
  }
  return true;
}

bool LoadBackgrounds(const std::string& path, RealWorldLibrary* lib, std::string* error) {
  std::vector<std::pair<int, std::vector<std::string>>> rows;
  if (!ReadCsv(path, "path,package,scene", &rows, error)) return false;
  for (const auto& [line, f] : rows) {
    if (f.size() != 3 || f[0].empty()) {
      *error = Where(path, line) + ": expected 3 fields (path,package,scene) with a path";
      return false;
    }
    const std::filesystem::path file(f[0]);
    std::error_code ec;
    if (!std::filesystem::is_directory(file.parent_path(), ec)) {
      *error = file.parent_path().string() + ": missing directory (photos of Debian package " +
               f[1] + "; tools/install-deps.sh installs it)";
      return false;
    }
    if (!std::filesystem::is_regular_file(file, ec)) {
      *error = f[0] + ": missing file (listed at " + Where(path, line) + ", package " + f[1] + ")";
      return false;
    }
    BackgroundPhoto photo;
    photo.path = f[0];
    photo.package = f[1];
    photo.scene = f[2];
    cv::Mat bgr = cv::imread(photo.path, cv::IMREAD_COLOR);
    if (bgr.empty()) {
      *error = photo.path + ": cannot decode the image (listed at " + Where(path, line) + ")";
      return false;
    }
    const int side = std::max(bgr.cols, bgr.rows);
    if (side > kMaxPhotoSidePx) {
      const double s = static_cast<double>(kMaxPhotoSidePx) / side;
      cv::resize(bgr, photo.bgr, cv::Size(), s, s, cv::INTER_AREA);
    } else {
      photo.bgr = bgr;
    }
    lib->photos.push_back(std::move(photo));
  }
  if (lib->photos.empty()) {
    *error = path + ": lists no photos";
    return false;
  }
  return true;
}

std::array<double, 3> IlluminantRgb(double cct_k) {
  auto raw = [](double t) {
    t = std::clamp(t, 1667.0, 25000.0);
    const double t2 = t * t, t3 = t2 * t;
    const double x = t <= 4000 ? -0.2661239e9 / t3 - 0.2343589e6 / t2 + 0.8776956e3 / t + 0.179910
                               : -3.0258469e9 / t3 + 2.1070379e6 / t2 + 0.2226347e3 / t + 0.240390;
    const double x2 = x * x, x3 = x2 * x;
    const double y = t <= 2222   ? -1.1063814 * x3 - 1.34811020 * x2 + 2.18555832 * x - 0.20219683
                     : t <= 4000 ? -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867
                                 : 3.0817580 * x3 - 5.87338670 * x2 + 3.75112997 * x - 0.37001483;
    const double X = x / y, Y = 1.0, Z = (1.0 - x - y) / y;
    const double r = 3.2406 * X - 1.5372 * Y - 0.4986 * Z;
    const double g = -0.9689 * X + 1.8758 * Y + 0.0415 * Z;
    const double b = 0.0557 * X - 0.2040 * Y + 1.0570 * Z;
    return std::array<double, 3>{std::max(r, 1e-3) / g, 1.0, std::max(b, 1e-3) / g};
  };
  const std::array<double, 3> c = raw(cct_k), d65 = raw(6504);
  return {c[0] / d65[0], 1.0, c[2] / d65[2]};
}

// ---------------------------------------------------------------------------------------
// Corpus

namespace {

int ReferenceIndex(const std::vector<Paint>& paints) {
  for (std::size_t i = 0; i < paints.size(); ++i)
    if (paints[i].reference) return static_cast<int>(i);
  return -1;
}

int RandomPaint(Random& rng, const std::vector<Paint>& paints) {
  std::vector<int> real;
  for (std::size_t i = 0; i < paints.size(); ++i)
    if (!paints[i].reference) real.push_back(static_cast<int>(i));
  if (real.empty()) return rng.Int(0, static_cast<int>(paints.size()) - 1);
  return real[rng.Int(0, static_cast<int>(real.size()) - 1)];
}

// The camera, the light and the paints of one frame, over their full ranges.
void DrawCamera(Random& rng, const RealWorldLibrary& lib, double reference_fraction,
                RealWorldSpec& s) {
  s.photo = rng.Int(0, static_cast<int>(lib.photos.size()) - 1);
  s.crop_scale = rng.Uniform(0.35, 1.0);
  s.crop_u = rng.Uniform();
  s.crop_v = rng.Uniform();
  s.flip = rng.Chance(0.5);
  const int ref_red = ReferenceIndex(lib.reds), ref_green = ReferenceIndex(lib.greens);
  if (ref_red >= 0 && ref_green >= 0 && rng.Chance(reference_fraction)) {
    s.red = ref_red;
    s.green = ref_green;
  } else {
    s.red = RandomPaint(rng, lib.reds);
    s.green = RandomPaint(rng, lib.greens);
  }
  s.plate_reflectance = rng.Uniform(0.55, 0.88);  // white to light grey paint or card
  // Paint batches and gloss: +-10 % overall, +-6 % per channel.
  for (auto* jitter : {&s.red_jitter, &s.green_jitter}) {
    const double all = rng.Uniform(0.9, 1.1);
    for (double& c : *jitter) c = all * rng.Uniform(0.94, 1.06);
  }
  // The plate in shade (0.35) to in the sun (1.3) relative to the scene's exposure.
  s.plate_light = rng.LogUniform(0.35, 1.3);
  s.gradient_depth = rng.Chance(0.3) ? 0.0 : rng.Uniform(0.0, 0.5);
  s.gradient_angle_rad = rng.Uniform(0, kTwoPi);
  if (rng.Chance(0.25)) {  // a shadow edge across the plate
    s.shadow_depth = rng.Uniform(0.2, 0.6);
    s.shadow_angle_rad = rng.Uniform(0, kTwoPi);
    s.shadow_offset = rng.Uniform(-1.0, 1.0);
    s.shadow_softness = rng.Uniform(0.05, 0.6);
  } else {
    s.shadow_depth = 0;
  }
  // Tungsten (2700 K) to overcast daylight (7500 K); automatic white balance off by a
  // CCT factor of exp(N(0, 0.12)), and a green-magenta tint of N(0, 3 %).
  s.illuminant_k = rng.LogUniform(2700, 7500);
  s.white_balance_k = std::clamp(s.illuminant_k * std::exp(0.12 * rng.Normal()), 2000.0, 12000.0);
  s.tint = std::clamp(1.0 + 0.03 * rng.Normal(), 0.92, 1.08);
  s.exposure = rng.LogUniform(0.6, 1.5);
  s.vignette = rng.Uniform(0.0, 0.35);
  // A small CMOS sensor: a few thousand electrons at full scale (fewer at high gain).
  s.full_well_e = rng.LogUniform(1500, 10000);
  s.read_noise_e = rng.Uniform(2, 10);
}

CorpusOptions GeometryOptions(const RealWorldOptions& o) {
  CorpusOptions c;
  c.min_width_px = o.min_width_px;
  c.max_width_px = o.max_width_px;
  c.max_roll_deg = o.max_roll_deg;
  c.max_yaw_deg = o.max_yaw_deg;
  c.max_pitch_deg = o.max_pitch_deg;
  // Every half-border at least su / 2: the two halves of H_GS then make su >= min_su_px.
  c.min_half_border_px = 0.5 * o.min_su_px;
  c.max_border_tilt_deg = o.max_border_tilt_deg;
  return c;
}

RealWorldSpec Frame(const RealWorldOptions& o, const RealWorldLibrary& lib, std::uint64_t seed) {
  RealWorldSpec s;
  s.scene = MakeFairPositive(GeometryOptions(o), seed);
  // The photo is the scenery; the camera model replaces the synthetic photometry.
  s.scene.gain = 1;
  s.scene.cast_r = s.scene.cast_g = s.scene.cast_b = 1;
  s.scene.noise_sigma = 0;
  s.scene.num_distractors = 0;
  Random rng(MixSeed(seed, 20));
  DrawCamera(rng, lib, o.reference_fraction, s);
  return s;
}

}  // namespace

std::vector<RealWorldSpec> MakeRealWorldCorpus(const RealWorldOptions& o,
                                               const RealWorldLibrary& lib) {
  Random master(o.seed);
  std::vector<RealWorldSpec> specs;
  const int photos = static_cast<int>(lib.photos.size());
  for (int i = 0; i < o.positives; ++i) specs.push_back(Frame(o, lib, master.Next()));
  for (int i = 0; i < o.negatives; ++i) {
    RealWorldSpec s = Frame(o, lib, master.Next());
    s.scene.with_benchmark = false;
    s.photo = i % photos;  // every photo equally often
    specs.push_back(s);
  }
  for (int i = 0; i < o.decoys; ++i) {
    RealWorldSpec s = Frame(o, lib, master.Next());
    s.scene.decoy = static_cast<Decoy>(1 + i % kNumDecoyKinds);
    specs.push_back(s);
  }
  return specs;
}

// ---------------------------------------------------------------------------------------
// Rendering

SyntheticFrame RenderRealWorld(const RealWorldSpec& spec, const RealWorldLibrary& lib) {
  SyntheticFrame f;
  f.spec = spec.scene;
  f.truth = ComputeGroundTruth(spec.scene);
  const BackgroundPhoto& photo =
      lib.photos[std::clamp(spec.photo, 0, static_cast<int>(lib.photos.size()) - 1)];
  cv::Mat img = PhotoBackground(spec, photo);
  if (spec.scene.with_benchmark && f.truth.plate_margin_px > -1e299) {
    const int rho = detail::PlateTexelsPerUnit(f.truth.plate_to_image);
    detail::WarpPlateTexture(img, PlateTexture(spec, lib, rho), rho, f.truth.plate_to_image);
  }
  // The lens blurs the light before the sensor counts it.
  if (spec.scene.blur_sigma_px > 0) {
    cv::GaussianBlur(img, img, cv::Size(0, 0), spec.scene.blur_sigma_px, spec.scene.blur_sigma_px,
                     cv::BORDER_REFLECT);
  }
  // White-balance error, exposure, vignetting; then the sensor: photo-electrons with shot
  // noise (Poisson, sigma = sqrt(e), as a Gaussian) and read noise, clipped at full well.
  const std::array<double, 3> lit = IlluminantRgb(spec.illuminant_k);
  const std::array<double, 3> wb = IlluminantRgb(spec.white_balance_k);
  const double k[3] = {spec.exposure * lit[2] / wb[2], spec.exposure * spec.tint,
                       spec.exposure * lit[0] / wb[0]};  // B, G, R
  cv::RNG noise_rng(MixSeed(spec.scene.seed, kSensorNoise));
  cv::Mat unit(img.size(), CV_32FC3);
  noise_rng.fill(unit, cv::RNG::NORMAL, 0.0, 1.0);
  const double fw = spec.full_well_e, read2 = spec.read_noise_e * spec.read_noise_e;
  const double cu = 0.5 * (img.cols - 1), cv_ = 0.5 * (img.rows - 1);
  const double r2_corner = cu * cu + cv_ * cv_;
  cv::Mat out(img.size(), CV_8UC3);
  for (int v = 0; v < img.rows; ++v) {
    const auto* in = img.ptr<cv::Vec3f>(v);
    const auto* n = unit.ptr<cv::Vec3f>(v);
    auto* o = out.ptr<cv::Vec3b>(v);
    for (int u = 0; u < img.cols; ++u) {
      const double r2 = ((u - cu) * (u - cu) + (v - cv_) * (v - cv_)) / r2_corner;
      const double vig = 1.0 - spec.vignette * r2 * (2.0 - r2);  // flat centre, full at corners
      for (int c = 0; c < 3; ++c) {
        const double e = std::clamp(in[u][c] * k[c] * vig, 0.0, 1.0) * fw;
        const double noisy = e + std::sqrt(e + read2) * n[u][c];
        o[u][c] = EncodeLinear(static_cast<float>(noisy / fw));
      }
    }
  }
  if (spec.scene.jpeg_quality > 0) {
    std::vector<std::uint8_t> bytes;
    cv::imencode(".jpg", out, bytes,
                 {cv::IMWRITE_JPEG_QUALITY, std::clamp(spec.scene.jpeg_quality, 1, 100)});
    out = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
  f.bgr = out;
  return f;
}

double LightUnevenness(const RealWorldSpec& spec) {
  double lo = 1e300, hi = 0;
  for (int j = 0; j <= 20; ++j) {
    for (int i = 0; i <= 20; ++i) {
      const double l = PlateLightAt(spec, -1 + 0.1 * i, -1 + 0.1 * j);
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
  }
  return hi > 0 ? 1.0 - lo / hi : 0.0;
}

double WhiteBalanceCast(const RealWorldSpec& spec) {
  const std::array<double, 3> lit = IlluminantRgb(spec.illuminant_k);
  const std::array<double, 3> wb = IlluminantRgb(spec.white_balance_k);
  return std::fabs(std::log((lit[0] / wb[0]) / (lit[2] / wb[2])));
}

std::string Describe(const RealWorldSpec& s, const RealWorldLibrary& lib) {
  char buf[512];
  const std::string photo = s.photo >= 0 && s.photo < static_cast<int>(lib.photos.size())
                                ? Basename(lib.photos[s.photo].path)
                                : "?";
  std::snprintf(buf, sizeof buf,
                "photo=%s crop=(%.2f,%.2f,%.2f%s) red=%s green=%s plate=%.2f light=%.2f "
                "gradient=%.2f shadow=%.2f T=%.0fK wb=%.0fK tint=%.3f exposure=%.2f vignette=%.2f "
                "full_well=%.0fe read=%.1fe | ",
                photo.c_str(), s.crop_scale, s.crop_u, s.crop_v, s.flip ? " flipped" : "",
                lib.reds[s.red].id.c_str(), lib.greens[s.green].id.c_str(), s.plate_reflectance,
                s.plate_light, s.gradient_depth, s.shadow_depth, s.illuminant_k, s.white_balance_k,
                s.tint, s.exposure, s.vignette, s.full_well_e, s.read_noise_e);
  return buf + Describe(s.scene);
}

}  // namespace mdock::synth
