// The mother's control law: turning on the spot so that the station entry faces the child
// (Remark 1). The paper gives no law; this is ours.
#pragma once

namespace mdock::control {

struct MotherGains {
  // omega = -k_align * kh_n, kh_n = kh * min(seu / su, max_su_scale): kh scaled to the
  // criterion distance, since |kh| shrinks roughly as 1 / distance like su (Remark 2).
  double k_align_radps = 1.5;
  double max_omega_radps = 0.3;   // the mother turns slowly (section 3.3)
  double min_omega_radps = 0.02;  // outside the dead band, turn at least this fast
  double dead_band = 0.005;       // |kh_n| below this: aligned, no turn (dk / 4)
  double max_su_scale = 3.0;      // far away kh is noisy: do not amplify it more than this
};

// Remark 2: kh scaled to the criterion distance, kh * min(seu / su, max_su_scale).
double NormalisedSlope(const MotherGains& g, double kh, double su_px, double seu_px);

// Remark 1: kh < 0 means alpha < pi/2, and turning the mother counter-clockwise turns V_E
// counter-clockwise in {R} (alpha grows), so omega = -k kh_n (positive for kh < 0), with
// the dead band, the minimum speed outside it and the saturation. 0 when kh, su or seu is
// not finite.
double AlignOmega(const MotherGains& g, double kh, double su_px, double seu_px);

}  // namespace mdock::control
