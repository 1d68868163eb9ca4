// Auto-clamp, D 5.2.1: "the end-effectors are closed with a max yaw torque of 3 Nm ... when
// the end-effectors make contact with the box there is a large position error; the max torque
// is then slowly increased until the position error begins to decrease", i.e. the box starts
// to flex. The pads are commanded inside the faces (D 5.2.2: 1 cm), so a pad that stands on a
// face keeps a steady error; a face that yields lets it close part of that centimetre.
//
// Input per pad and cycle: e = L (q1_cmd - q1) s (m), the yaw position error carried to the pad
// (task/clamp_force.h: L the lever, s the press sign; e > 0 while pressing). The logic:
//   closing   cap = initial_cap_nm; both pads' e above contact_error_m for contact_s: contact
//             (a pad not stopped by a face closes to its target and its error vanishes)
//   raising   cap += rate_nmps dt; the pair's error e_0 + e_1 against its peak since contact:
//             once it falls decrease_m below it the faces flex, clamped at that cap. The sum,
//             not each pad: a box that slides between the pads (unequal levers push it to
//             one side) closes one pad's error as much as it opens the other's; a flex closes
//             both (seen in pick_box4: the box crept 0.7 mm toward one pad at 7 N m), so each
//             pad must also have closed decrease_m / 3. A pad whose error falls under half
//             contact_error_m has lost the face (the box slid or turned away): failed
//   clamped   the cap stays (the caller may set its own from here, D 5.2.2)
//   failed    no contact within close_timeout_s, or cap_max_nm reached without a flex
// Fixed-size state, no allocation.
#pragma once

#include <array>
#include <cstdint>

namespace alphred::task {

struct AutoClampConfig {
  double initial_cap_nm = 3.0;      // D 5.2.1
  double rate_nmps = 2.0;           // "slowly": 15 N at a 0.6 m lever in ~3 s
  double cap_max_nm = 24.0;         // the BEAR's continuous torque; past it the box does not flex
  double contact_error_m = 0.004;   // of the 0.01 m commanded inside the face
  double contact_s = 0.2;
  double decrease_m = 0.001;        // the pair below its peak: the flex, clear of the encoders' 0.23 mm steps at the pad
  double close_timeout_s = 3.0;
};

enum class AutoClampState : std::uint8_t { kIdle, kClosing, kRaising, kClamped, kFailed };
const char* ToString(AutoClampState state);

class AutoClamp {
 public:
  explicit AutoClamp(const AutoClampConfig& config = {}) : config_(config) {}

  void Start(double t_s);
  // One cycle of duration dt_s with the two pads' errors; returns the state after it.
  AutoClampState Update(double t_s, double dt_s, const std::array<double, 2>& e_pad_m);

  AutoClampState state() const { return state_; }
  double cap_nm() const { return cap_nm_; }               // the yaw torque limit to command now
  double clamp_cap_nm() const { return clamp_cap_nm_; }   // the cap at the flex (kClamped)
  double t_contact_s() const { return t_contact_s_; }
  double t_clamped_s() const { return t_clamped_s_; }
  int flexed_pad() const { return flexed_pad_; }   // the pad that closed more at the flex
  const char* failure() const { return failure_; }        // string literal

 private:
  AutoClampConfig config_;
  AutoClampState state_ = AutoClampState::kIdle;
  double t0_s_ = 0.0, t_contact_s_ = -1.0, t_clamped_s_ = -1.0, t_both_s_ = -1.0;
  double cap_nm_ = 0.0, clamp_cap_nm_ = 0.0;
  double peak_m_ = 0.0;          // of e_0 + e_1
  std::array<double, 2> at_peak_m_{};
  int flexed_pad_ = -1;
  const char* failure_ = "";
};

}  // namespace alphred::task
