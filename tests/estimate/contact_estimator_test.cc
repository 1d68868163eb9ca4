// The contact estimator on synthetic signals with known truth. One foot (limb 0) walks a
// cycle of 250 ms stance, 250 ms swing, stance again, 1 ms ticks; its joint angles, rates and
// torques are built from a foot trajectory and a ground force through the leg's own
// kinematics and inverse dynamics (tau = H qdd + C qd + G - J^T f_B), the other three feet
// stand loaded. Each case sets the switch as the fault it tests and compares the estimator's
// decisions with the truth.
#include "estimate/contact_estimator.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "model/leg_dynamics.h"
#include "model/leg_kinematics.h"
#include "model/robot_model.h"

namespace alphred {
namespace {

constexpr double kTick = 0.001;
constexpr double kLiftoff = 0.25, kTouchdown = 0.5, kEnd = 0.75;
constexpr double kLoadN = 85.0;        // m g / 2: a trot's stance foot
constexpr double kRampS = 0.02;        // the load comes and goes over 20 ms
constexpr double kStepHeightM = 0.08;

// Loaded once; the robot and estimators keep references to it.
const RobotModel& Params() {
  static const RobotModel params = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  return params;
}

// Truth of the walking foot at time t (world = body frame shifted up by the base height).
struct FootTruth {
  Vec3 p_W, v_W, a_W;      // foot-sphere centre
  Vec3 f_W;                // ground force on the foot
  bool contact;            // on the ground and loaded
};

// Clean cycle: loaded stance, unload over 20 ms before liftoff, a swing of 8 cm,
// touchdown at 0.5 s with the load coming on over 20 ms.
FootTruth CleanCycle(double t, const Vec3& p0_W, double radius) {
  FootTruth f;
  f.p_W = p0_W;
  f.p_W.z() = radius;
  f.v_W.setZero();
  f.a_W.setZero();
  f.f_W.setZero();
  if (t < kLiftoff) {
    f.f_W.z() = kLoadN * std::clamp((kLiftoff - t) / kRampS, 0.0, 1.0);
  } else if (t < kTouchdown) {
    // z = h (1 - cos(w s)) / 2: leaves and lands at rest, as the cycloid of D (4.1)-(4.4).
    const double w = 2.0 * M_PI / (kTouchdown - kLiftoff), s = t - kLiftoff;
    f.p_W.z() += 0.5 * kStepHeightM * (1.0 - std::cos(w * s));
    f.v_W.z() = 0.5 * kStepHeightM * w * std::sin(w * s);
    f.a_W.z() = 0.5 * kStepHeightM * w * w * std::cos(w * s);
  } else {
    f.f_W.z() = kLoadN * std::clamp((t - kTouchdown) / kRampS, 0.0, 1.0);
  }
  f.contact = t < kLiftoff || t >= kTouchdown;
  return f;
}

class ContactEstimatorTest : public ::testing::Test {
 protected:
  ContactEstimatorTest() : params_(Params()), kin_(params_.kinematics()), dyn_(params_), est_(params_) {
    p_WB_ = Vec3(0, 0, params_.mode_pose(ModePoseId::kDynamic).base_height_m);
    for (int i = 0; i < kNumLimbs; ++i) p0_W_[i] = p_WB_ + params_.mode_pose(ModePoseId::kDynamic).foot_pos_B_m[i];
  }

  // The estimator's input for the walking foot's truth, its switch, and the schedule.
  ContactEstimatorInput Input(double t, const FootTruth& truth, bool switch_closed) const {
    ContactEstimatorInput in;
    in.t_s = t;
    in.p_WB_m = p_WB_;
    const Vec3 g_B = GravityInBody(Mat3::Identity());
    for (int i = 0; i < kNumLimbs; ++i) {
      FootTruth f = truth;
      if (i != 0) {   // standing, loaded
        f = FootTruth{p0_W_[i], Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, kLoadN), true};
      }
      FootContactInput& fi = in.feet[i];
      const Vec3 p_BF = f.p_W - p_WB_;
      EXPECT_EQ(kin_.InverseKinematics(i, p_BF, &fi.q_rad), IkStatus::kOk);
      const Mat3 J = kin_.Jacobian(i, fi.q_rad);
      fi.qd_radps = J.inverse() * f.v_W;
      const Vec3 qdd = J.inverse() * (f.a_W - kin_.JacobianDot(i, fi.q_rad, fi.qd_radps) * fi.qd_radps);
      fi.tau_nm = dyn_.InverseDynamics(i, fi.q_rad, fi.qd_radps, qdd, g_B) - J.transpose() * f.f_W;
      fi.switch_closed = i == 0 ? switch_closed : true;
      const bool stance = i != 0 || t < kLiftoff || t >= kTouchdown;
      fi.scheduled_stance = stance;
      if (i != 0) {
        fi.elapsed_s = fi.remaining_s = std::numeric_limits<double>::infinity();
      } else if (t < kLiftoff) {
        fi.elapsed_s = t + 1.0;   // a stance that began long ago
        fi.remaining_s = kLiftoff - t;
      } else if (t < kTouchdown) {
        fi.elapsed_s = t - kLiftoff;
        fi.remaining_s = kTouchdown - t;
      } else {
        fi.elapsed_s = t - kTouchdown;
        fi.remaining_s = kEnd + 0.25 - t;
      }
    }
    return in;
  }

  // Runs the cycle with a given switch signal; records limb 0's decision edges.
  struct Edges {
    double liftoff_s = NAN, touchdown_s = NAN;
    int flips_in_swing = 0;       // decision changes strictly inside (liftoff + 30 ms, touchdown)
    int wrong_in_stance = 0;      // ticks deciding "no contact" in the settled stances
    double max_p_swing = 0.0;     // largest probability mid-swing
  };
  Edges Walk(const std::function<bool(double, const FootTruth&)>& switch_of,
            const std::function<FootTruth(double)>& truth_of, double tick_s = kTick) {
    est_.Reset({true, true, true, true});
    Edges e;
    bool last = true;
    for (int k = 0; k <= static_cast<int>(kEnd / tick_s); ++k) {
      const double t = k * tick_s;
      const FootTruth truth = truth_of(t);
      const FootContactEstimate& r = est_.Update(Input(t, truth, switch_of(t, truth)))[0];
      for (int i = 1; i < kNumLimbs; ++i) EXPECT_TRUE(est_.estimates()[i].contact) << "limb " << i << " t " << t;
      EXPECT_GE(r.probability, 0.0);
      EXPECT_LE(r.probability, 1.0);
      if (last && !r.contact && std::isnan(e.liftoff_s)) e.liftoff_s = t;
      if (!last && r.contact && t > kLiftoff + 0.03 && std::isnan(e.touchdown_s)) e.touchdown_s = t;
      if (r.contact != last && t > kLiftoff + 0.03 && t < kTouchdown) ++e.flips_in_swing;
      if (t > kLiftoff + 0.03 && t < kTouchdown - 0.03) e.max_p_swing = std::max(e.max_p_swing, r.probability);
      const bool settled_stance = t < kLiftoff - kRampS || t > kTouchdown + 0.03;
      if (settled_stance && !r.contact) ++e.wrong_in_stance;
      last = r.contact;
    }
    return e;
  }

  FootTruth Clean(double t) const { return CleanCycle(t, p0_W_[0], params_.foot_radius_m); }

  const RobotModel& params_;
  const LegKinematics& kin_;
  LegDynamics dyn_;
  ContactEstimator est_;
  Vec3 p_WB_;
  LimbArray3 p0_W_{};
};

// A switch as a robot has it: closes above 10 N, reported `delay_s` later.
std::function<bool(double, const FootTruth&)> Switch(std::function<FootTruth(double)> truth, double delay_s,
                                                     double close_delay_s = 0.0) {
  return [truth, delay_s, close_delay_s](double t, const FootTruth&) {
    const bool opened_late = truth(t - delay_s).f_W.z() > 10.0;
    bool closed_long = true;   // closed for the whole extra closing delay
    for (double s = 0; s <= close_delay_s + 1e-12; s += kTick) closed_long = closed_long && truth(t - delay_s - s).f_W.z() > 10.0;
    return opened_late && closed_long;
  };
}

TEST_F(ContactEstimatorTest, ModelsFollowTheirClosedForms) {
  const ContactEstimatorConfig& c = est_.config();
  auto phi = [](double x) { return 0.5 * (1.0 + std::erf(x / std::sqrt(2.0))); };
  // Mid-stance and mid-swing are clipped at the floor; each scheduled transition is 1/2.
  EXPECT_NEAR(est_.ScheduleProbability(true, 0.1, 0.1), 1.0 - c.model_floor, 1e-12);
  EXPECT_NEAR(est_.ScheduleProbability(false, 0.1, 0.1), c.model_floor, 1e-12);
  EXPECT_NEAR(est_.ScheduleProbability(true, 0.0, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(est_.ScheduleProbability(false, 0.0, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(est_.ScheduleProbability(false, 0.2, 0.01), 2.0 - 1.0 - phi(0.01 / c.phase_sigma_s), 1e-9);
  EXPECT_NEAR(est_.ScheduleProbability(true, std::numeric_limits<double>::infinity(),
                                       std::numeric_limits<double>::infinity()),
              1.0 - c.model_floor, 1e-12);
  EXPECT_NEAR(est_.HeightProbability(c.height_mu_m), 0.5, 1e-12);
  EXPECT_NEAR(est_.HeightProbability(c.height_mu_m + 0.5 * c.height_sigma_m), 1.0 - phi(0.5), 1e-12);
  EXPECT_NEAR(est_.HeightProbability(0.0), 1.0 - phi(-c.height_mu_m / c.height_sigma_m), 1e-12);
  EXPECT_NEAR(est_.HeightProbability(1.0), c.model_floor, 1e-12);
  EXPECT_NEAR(est_.ForceProbability(c.force_mu_n), 0.5, 1e-12);
  EXPECT_NEAR(est_.ForceProbability(c.force_mu_n - c.force_sigma_n), phi(-1.0), 1e-12);
  EXPECT_NEAR(est_.ForceProbability(1e4), 1.0 - c.model_floor, 1e-12);
}

TEST_F(ContactEstimatorTest, GroundForceInvertsTheLegDynamics) {
  // Reference: torques built by the leg's inverse dynamics for a known force and motion.
  const Vec3 g_B = GravityInBody(Mat3::Identity());
  FootContactInput f;
  f.q_rad = Vec3(0.1, -0.6, 1.4);
  f.qd_radps = Vec3(0.5, -2.0, 3.0);
  const Vec3 qdd(4.0, -30.0, 50.0), f_B(12.0, -7.0, 90.0);
  const Mat3 J = kin_.Jacobian(1, f.q_rad);
  f.tau_nm = dyn_.InverseDynamics(1, f.q_rad, f.qd_radps, qdd, g_B) - J.transpose() * f_B;
  Vec3 out;
  ASSERT_TRUE(est_.GroundForce(1, f, qdd, g_B, &out));
  EXPECT_LT((out - f_B).norm(), 1e-9);
  // A swinging leg's inertia is not a ground force.
  f.tau_nm = dyn_.InverseDynamics(1, f.q_rad, f.qd_radps, qdd, g_B);
  ASSERT_TRUE(est_.GroundForce(1, f, qdd, g_B, &out));
  EXPECT_LT(out.norm(), 1e-9);
}

TEST_F(ContactEstimatorTest, CleanStepIsFollowed) {
  auto truth = [this](double t) { return Clean(t); };
  const Edges e = Walk(Switch(truth, 0.005), truth);
  EXPECT_EQ(e.wrong_in_stance, 0);
  EXPECT_EQ(e.flips_in_swing, 0);
  // Liftoff: the load goes over the last 20 ms of the stance; the decision follows within
  // the ramp and at most 10 ms after the foot leaves.
  EXPECT_GE(e.liftoff_s, kLiftoff - kRampS);
  EXPECT_LE(e.liftoff_s, kLiftoff + 0.010);
  EXPECT_LT(e.max_p_swing, 0.05);
  // Touchdown at 0.5 s: accepted within 10 ms.
  EXPECT_GE(e.touchdown_s, kTouchdown);
  EXPECT_LE(e.touchdown_s, kTouchdown + 0.010);
}

TEST_F(ContactEstimatorTest, DecisionsDoNotDependOnTheControlRate) {
  // The PD stack runs at 700 Hz, the MPC's leg control at 1 kHz: the same walk gives the
  // same decisions, within a 700 Hz tick or two.
  auto truth = [this](double t) { return Clean(t); };
  const Edges fast = Walk(Switch(truth, 0.005, 0.010), truth, 0.001);
  const Edges slow = Walk(Switch(truth, 0.005, 0.010), truth, 1.0 / 700.0);
  EXPECT_NEAR(slow.liftoff_s, fast.liftoff_s, 2.0 / 700.0);
  EXPECT_NEAR(slow.touchdown_s, fast.touchdown_s, 2.0 / 700.0);
  EXPECT_EQ(slow.flips_in_swing, 0);
  EXPECT_EQ(slow.wrong_in_stance, 0);
}

TEST_F(ContactEstimatorTest, FalsePulseMidSwingIsRejected) {
  auto truth = [this](double t) { return Clean(t); };
  auto sw = Switch(truth, 0.005);
  // The switch closes for 20 ms in the middle of the swing (D 4.3.5's false positive).
  auto faulty = [sw](double t, const FootTruth& f) { return sw(t, f) || (t >= 0.36 && t < 0.38); };
  const Edges e = Walk(faulty, truth);
  EXPECT_EQ(e.flips_in_swing, 0);
  EXPECT_LT(e.max_p_swing, 0.05);
  EXPECT_LE(e.touchdown_s, kTouchdown + 0.010);
  EXPECT_GE(e.touchdown_s, kTouchdown);
}

TEST_F(ContactEstimatorTest, LateSwitchDoesNotDelayTheTouchdown) {
  auto truth = [this](double t) { return Clean(t); };
  // 5 ms delay and 10 ms more on closing: the switch reports the touchdown ~15 ms late.
  const Edges late = Walk(Switch(truth, 0.005, 0.010), truth);
  EXPECT_EQ(late.wrong_in_stance, 0);
  EXPECT_EQ(late.flips_in_swing, 0);
  EXPECT_GE(late.touchdown_s, kTouchdown);
  EXPECT_LE(late.touchdown_s, kTouchdown + 0.010);
  // Reference: the switch itself.
  double switch_closes = NAN;
  auto sw = Switch(truth, 0.005, 0.010);
  for (double t = kTouchdown; t < kEnd && std::isnan(switch_closes); t += kTick)
    if (sw(t, truth(t))) switch_closes = t;
  EXPECT_GT(switch_closes, late.touchdown_s);
}

TEST_F(ContactEstimatorTest, SwitchThatNeverClosesStillGivesTheTouchdown) {
  // A broken (always open) switch: force and height carry the decision.
  auto truth = [this](double t) { return Clean(t); };
  const Edges e = Walk([](double, const FootTruth&) { return false; }, truth);
  EXPECT_GE(e.touchdown_s, kTouchdown);
  EXPECT_LE(e.touchdown_s, kTouchdown + 0.015);
  EXPECT_EQ(e.wrong_in_stance, 0);
}

TEST_F(ContactEstimatorTest, SlippingFootStaysInContact) {
  // Low friction: after touchdown the foot slides at 0.5 m/s along x with the friction force
  // mu f_n (mu = 0.3) against the motion, and skips (unloads entirely) for 4 ms once. A
  // sliding, loaded foot is on the ground: the slip is the limb state machine's business
  // (D 4.1.1), not a lost contact.
  auto truth = [this](double t) {
    FootTruth f = Clean(t);
    if (t >= kTouchdown + 0.03) {
      f.p_W.x() += 0.5 * (t - kTouchdown - 0.03);
      f.v_W.x() = 0.5;
      const bool skip = t >= 0.62 && t < 0.624;
      f.f_W = skip ? Vec3::Zero() : Vec3(-0.3 * kLoadN, 0.0, kLoadN);
      f.contact = !skip;
    }
    return f;
  };
  const Edges e = Walk(Switch(truth, 0.005), truth);
  EXPECT_EQ(e.wrong_in_stance, 0);
  EXPECT_LE(e.touchdown_s, kTouchdown + 0.010);
}

TEST_F(ContactEstimatorTest, FootThatLosesTheGroundInStanceIsDropped) {
  // Reference for the case above: a foot that really leaves the ground mid-stance (lifted
  // 3 cm and unloaded from 0.62 s on) is no longer in contact within 15 ms.
  auto truth = [this](double t) {
    FootTruth f = Clean(t);
    if (t >= 0.62) {
      f.p_W.z() += std::min(0.03, 0.5 * (t - 0.62));
      f.v_W.z() = t < 0.68 ? 0.5 : 0.0;
      f.f_W.setZero();
      f.contact = false;
    }
    return f;
  };
  est_.Reset({true, true, true, true});
  double lost = NAN;
  for (int k = 0; k <= static_cast<int>(kEnd / kTick); ++k) {
    const double t = k * kTick;
    const FootTruth f = truth(t);
    const bool sw = truth(t - 0.005).f_W.z() > 10.0;
    if (!est_.Update(Input(t, f, sw))[0].contact && t > 0.6 && std::isnan(lost)) lost = t;
  }
  EXPECT_GE(lost, 0.62);
  EXPECT_LE(lost, 0.62 + 0.015);
}

TEST(ContactEstimatorConfigTest, RejectsInconsistentSettings) {
  const RobotModel p = Params();
  ContactEstimatorConfig c;
  c.open_threshold = 0.7;   // above close_threshold
  EXPECT_THROW(ContactEstimator(p, c), std::invalid_argument);
  c = {};
  c.model_floor = 0.0;
  EXPECT_THROW(ContactEstimator(p, c), std::invalid_argument);
  c = {};
  c.phase_sigma_s = -1.0;
  EXPECT_THROW(ContactEstimator(p, c), std::invalid_argument);
}

}  // namespace
}  // namespace alphred
