#include "gait/gait_schedule.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/check.h"
#include "core/config_error.h"
#include "core/yaml_reader.h"
#include "gait/gait_config.h"
#include "model/robot_model.h"
#include "tolerances.h"

namespace alphred {
namespace {

const RobotModel& Alphred2() {
  static const RobotModel model = LoadRobotModel(std::string(ALPHRED_SOURCE_DIR) + "/robots/alphred2");
  return model;
}
// ALPHRED-2's roles: limb 0 front-left, 1 hind-left, 2 hind-right, 3 front-right.
const LimbRoles& Roles() { return Alphred2().roles; }

// Fraction of [0, T) that leg spends in stance, sampled at n mid-points.
double MeasuredDuty(const GaitSchedule& s, int leg, int n) {
  int in_stance = 0;
  for (int k = 0; k < n; ++k) in_stance += s.Contact(leg, (k + 0.5) * s.period_s() / n);
  return static_cast<double>(in_stance) / n;
}

// The reader is ToString's inverse (the only place a gait's name is parsed).
TEST(GaitType, ReaderRoundTripsAndRejectsUnknownNames) {
  const auto gait_block = [](const std::string& name) {
    return YamlMap(YAML::Load("name: " + name), "f.yaml", "gait");
  };
  for (int g = 0; g < kNumGaitTypes; ++g) {
    const auto gait = static_cast<GaitType>(g);
    EXPECT_EQ(ReadGaitType(gait_block(ToString(gait)), "name", gait == GaitType::kStand ? GaitType::kTrot : GaitType::kStand),
              gait);
  }
  EXPECT_STREQ(ToString(GaitType::kFlyingTrot), "flying_trot");
  try {
    ReadGaitType(gait_block("gallop"), "name", GaitType::kStand);
    FAIL() << "gallop parsed";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "gait.name");
    EXPECT_NE(std::string(e.what()).find("gallop"), std::string::npos);
  }
}

TEST(GaitSchedule, RejectsNonPositiveTimes) {
  EXPECT_THROW(GaitSchedule(GaitType::kTrot, Roles(), 0.0, 0.25), ConfigError);
  EXPECT_THROW(GaitSchedule(GaitType::kTrot, Roles(), 0.25, -0.1), ConfigError);
  EXPECT_THROW(GaitSchedule(GaitType::kTrot, Roles(), std::numeric_limits<double>::quiet_NaN(), 0.25), ConfigError);
  EXPECT_NO_THROW(GaitSchedule(GaitType::kStand, Roles(), 0.0, 0.0));   // stand ignores the timing
}

TEST(GaitSchedule, DutyFactorsAreStanceOverPeriodAndMatchTheIndicator) {
  struct Case { GaitType gait; double st, sw; };
  for (const Case c : {Case{GaitType::kTrot, 0.25, 0.25}, Case{GaitType::kFlyingTrot, 0.12, 0.16},
                       Case{GaitType::kWalk, 0.75, 0.25}, Case{GaitType::kAmble, 0.4, 0.2},
                       Case{GaitType::kPace, 0.3, 0.2}, Case{GaitType::kBound, 0.2, 0.3},
                       Case{GaitType::kPronk, 0.2, 0.15}}) {
    const GaitSchedule s(c.gait, Roles(), c.st, c.sw);
    const double beta = c.st / (c.st + c.sw);
    EXPECT_NEAR(s.duty_factor(), beta, test::kTimeTol) << ToString(c.gait);
    constexpr int kSamples = 10000;   // the sampled fraction is exact to 1 / kSamples
    for (int leg = 0; leg < kNumLimbs; ++leg)
      EXPECT_NEAR(MeasuredDuty(s, leg, kSamples), beta, 1.0 / kSamples) << ToString(c.gait) << " leg " << leg;
  }
  EXPECT_EQ(GaitSchedule(GaitType::kStand, Roles(), 0.25, 0.25).duty_factor(), 1.0);
}

TEST(GaitSchedule, TrotIndicatorAndPhasesAtChosenTimes) {
  const GaitSchedule s(GaitType::kTrot, Roles(), 0.25, 0.25);
  // t = 0.1 s: legs 0, 2 at cycle phase 0.2 (stance, 0.1 s in); legs 1, 3 at 0.7 (swing, 0.1 s in).
  const LegPhase p0 = s.Phase(0, 0.1), p1 = s.Phase(1, 0.1);
  EXPECT_TRUE(p0.in_stance);
  EXPECT_NEAR(p0.phase, 0.4, test::kTimeTol);
  EXPECT_NEAR(p0.elapsed_s, 0.1, test::kTimeTol);
  EXPECT_NEAR(p0.remaining_s, 0.15, test::kTimeTol);
  EXPECT_NEAR(p0.time_to_liftoff_s, 0.15, test::kTimeTol);
  EXPECT_NEAR(p0.time_to_touchdown_s, 0.40, test::kTimeTol);
  EXPECT_FALSE(p1.in_stance);
  EXPECT_NEAR(p1.phase, 0.4, test::kTimeTol);
  EXPECT_NEAR(p1.remaining_s, 0.15, test::kTimeTol);
  EXPECT_NEAR(p1.time_to_touchdown_s, 0.15, test::kTimeTol);
  EXPECT_NEAR(p1.time_to_liftoff_s, 0.40, test::kTimeTol);
  // C_i(t) of D (3.2) at chosen times (touchdown of legs 0, 2 at 0, 0.5, 1.0, ...).
  struct Sample { double t; ContactPattern c; };
  for (const Sample& x : {Sample{0.01, {true, false, true, false}}, Sample{0.26, {false, true, false, true}},
                          Sample{0.49, {false, true, false, true}}, Sample{0.51, {true, false, true, false}},
                          Sample{10.3, {false, true, false, true}}, Sample{10.2, {true, false, true, false}}, Sample{-0.1, {false, true, false, true}}}) {
    EXPECT_EQ(s.Contacts(x.t), x.c) << "t = " << x.t;
  }
}

TEST(GaitSchedule, PairsMoveInPhase) {
  const GaitSchedule trot(GaitType::kTrot, Roles(), 0.25, 0.25), pace(GaitType::kPace, Roles(), 0.25, 0.25),
      bound(GaitType::kBound, Roles(), 0.25, 0.25), pronk(GaitType::kPronk, Roles(), 0.25, 0.25);
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.0013 + k * 0.00371;
    const ContactPattern ct = trot.Contacts(t), cp = pace.Contacts(t), cb = bound.Contacts(t),
                         cq = pronk.Contacts(t);
    const LegPhase a = trot.Phase(0, t), b = trot.Phase(2, t);
    EXPECT_EQ(ct[0], ct[2]);
    EXPECT_EQ(ct[1], ct[3]);
    EXPECT_NE(ct[0], ct[1]);   // duty 1/2: exactly one pair down
    EXPECT_NEAR(a.phase, b.phase, test::kTimeTol);
    EXPECT_EQ(cp[0], cp[1]);   // left side
    EXPECT_EQ(cp[2], cp[3]);   // right side
    EXPECT_NE(cp[0], cp[2]);
    EXPECT_EQ(cb[0], cb[3]);   // front
    EXPECT_EQ(cb[1], cb[2]);   // rear
    EXPECT_NE(cb[0], cb[1]);
    EXPECT_TRUE(cq[0] == cq[1] && cq[1] == cq[2] && cq[2] == cq[3]);
  }
}

TEST(GaitSchedule, FlyingTrotHasAFlightPhaseAfterEachPairsLiftoff) {
  const GaitSchedule s(GaitType::kFlyingTrot, Roles(), 0.12, 0.16);   // D 4.3.6.2; T = 0.28 s
  // Pair 0&2 stance [0, 0.12), pair 1&3 stance [0.14, 0.26): flight in (0.12, 0.14) and (0.26, 0.28).
  const ContactPattern none{false, false, false, false};
  EXPECT_EQ(s.Contacts(0.125), none);
  EXPECT_EQ(s.Contacts(0.135), none);
  EXPECT_EQ(s.Contacts(0.265), none);
  EXPECT_EQ(s.Contacts(0.28 + 0.275), none);
  EXPECT_EQ(s.Contacts(0.05), (ContactPattern{true, false, true, false}));
  EXPECT_EQ(s.Contacts(0.20), (ContactPattern{false, true, false, true}));
  // Flight fraction = 2 (T_swing - T_stance) / 2 / T = 0.04 / 0.28.
  constexpr int kSamples = 28000;
  int flight = 0;
  for (int k = 0; k < kSamples; ++k) flight += s.Contacts((k + 0.5) * 0.28 / kSamples) == none;
  EXPECT_NEAR(static_cast<double>(flight) / kSamples, 0.04 / 0.28, 1.0 / kSamples);
}

TEST(GaitSchedule, WalkLiftsOneFootAtATimeInLateralSequence) {
  const GaitSchedule s(GaitType::kWalk, Roles(), 0.75, 0.25);   // beta = 3/4
  for (int k = 0; k < 4000; ++k) {
    const ContactPattern c = s.Contacts(0.0007 + k * 0.00123);
    EXPECT_EQ(c[0] + c[1] + c[2] + c[3], 3);
  }
  // Touchdowns a quarter period apart in the order LH (1), LF (0), RH (2), RF (3).
  const double t = 1e-6;
  const double T = s.period_s();
  EXPECT_NEAR(s.Phase(1, t).elapsed_s, t, test::kTimeTol);   // LH touched down at 0
  EXPECT_NEAR(s.Phase(0, t).time_to_touchdown_s, 0.25 * T - t, test::kTimeTol);
  EXPECT_NEAR(s.Phase(2, t).time_to_touchdown_s, 0.50 * T - t, test::kTimeTol);
  EXPECT_NEAR(s.Phase(3, t).time_to_touchdown_s, 0.75 * T - t, test::kTimeTol);
}

TEST(GaitSchedule, PhaseBookkeepingIsConsistent) {
  const GaitSchedule s(GaitType::kAmble, Roles(), 0.3, 0.2, 0.05);
  for (int k = 0; k < 3000; ++k) {
    const double t = -0.5 + k * 0.00117;
    for (int leg = 0; leg < kNumLimbs; ++leg) {
      const LegPhase p = s.Phase(leg, t);
      ASSERT_GE(p.phase, 0.0);
      ASSERT_LT(p.phase, 1.0);
      EXPECT_NEAR(p.elapsed_s + p.remaining_s, p.duration_s, test::kTimeTol);
      EXPECT_NEAR(p.duration_s, p.in_stance ? 0.3 : 0.2, test::kTimeTol);
      // Consistent with the indicator just before the next event and just after it.
      const double next = p.in_stance ? p.time_to_liftoff_s : p.time_to_touchdown_s;
      EXPECT_EQ(s.Contact(leg, t + next - 1e-6), p.in_stance);
      EXPECT_EQ(s.Contact(leg, t + next + 1e-6), !p.in_stance);
    }
  }
}

TEST(GaitSchedule, StandIsAlwaysInStance) {
  const GaitSchedule s(GaitType::kStand, Roles(), 0.25, 0.25);
  for (double t : {0.0, 0.1, 7.3}) {
    EXPECT_EQ(s.Contacts(t), (ContactPattern{true, true, true, true}));
    EXPECT_TRUE(std::isinf(s.Phase(2, t).time_to_liftoff_s));
  }
}

TEST(GaitSchedule, PredictionSamplesTheScheduleAtEachStage) {
  const GaitSchedule s(GaitType::kFlyingTrot, Roles(), 0.12, 0.16);
  GaitPrediction pred;
  s.Predict(0.3, 0.03, 10, &pred);
  EXPECT_EQ(pred.num_stages, 10);
  for (int k = 0; k < 10; ++k)
    for (int leg = 0; leg < kNumLimbs; ++leg) {
      const LegPhase p = s.Phase(leg, 0.3 + k * 0.03);
      EXPECT_EQ(pred.contact(k, leg), p.in_stance);
      EXPECT_NEAR(pred.stages[k][leg].phase, p.phase, test::kTimeTol);
    }
  // Hand values: t = 0.3 + 0.03 k; leg 0 cycle time (t mod 0.28): stance below 0.12.
  EXPECT_TRUE(pred.contact(0, 0));    // 0.02
  EXPECT_TRUE(pred.contact(3, 0));    // 0.11
  EXPECT_FALSE(pred.contact(4, 0));   // 0.14
  EXPECT_FALSE(pred.contact(5, 0));   // 0.17
  EXPECT_TRUE(pred.contact(5, 1));    // 0.17: leg 1 is 0.03 s into its stance [0.14, 0.26)
  EXPECT_FALSE(pred.contact(1, 1));   // 0.05: leg 1 in swing
  EXPECT_THROW(s.Predict(0.0, 0.03, kMaxGaitHorizon + 1, &pred), InvariantError);
}

// alphred2's robot.yaml with its limbs renumbered: new limb k is old limb perm[k] (the limb
// list and every per-limb list of the modes permuted alike), written to a temporary folder.
std::string PermutedAlphred2(const std::array<int, kNumLimbs>& perm) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(ALPHRED_SOURCE_DIR) / "robots" / "alphred2";
  YAML::Node root = YAML::LoadFile((src / "robot.yaml").string());
  auto permute = [&](YAML::Node list) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (int k = 0; k < kNumLimbs; ++k) out.push_back(YAML::Clone(list[perm[k]]));
    return out;
  };
  root["limbs"] = permute(root["limbs"]);
  for (auto mode : root["modes"]) {
    mode.second["stance"] = permute(mode.second["stance"]);
    mode.second["foot_pos_B_m"] = permute(mode.second["foot_pos_B_m"]);
  }
  root["mjcf"] = (src / "alphred2.xml").string();
  const fs::path dir = fs::temp_directory_path() / ("alphred_gait_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "robot.yaml") << YAML::Dump(root) << "\n";
  return dir.string();
}

// The limb whose hip sits in the given corner: the geometry, not the roles, says which it is.
int LimbAtCorner(const RobotModel& model, bool front, bool left) {
  for (int i = 0; i < kNumLimbs; ++i) {
    const Vec3& h = model.limbs[i].hip_pos_B_m;
    if ((h.x() > 0.0) == front && (h.y() > 0.0) == left) return i;
  }
  return -1;
}

// A robot numbered otherwise trots on the same pairs: the offsets follow the limbs' roles,
// not their index. Checked against the hip geometry (diagonal corners together) and against
// the original numbering (each named limb keeps its own cycle in every gait).
TEST(GaitSchedule, OffsetsFollowTheRolesWhenTheLimbsAreNumberedOtherwise) {
  const std::array<int, kNumLimbs> perm = {2, 0, 3, 1};
  const std::string dir = PermutedAlphred2(perm);
  const RobotModel permuted = LoadRobotModel(dir);
  std::filesystem::remove_all(dir);
  for (int k = 0; k < kNumLimbs; ++k) {
    ASSERT_EQ(permuted.limbs[k].name, Alphred2().limbs[perm[k]].name);
    EXPECT_EQ(permuted.roles.Role(k), Roles().Role(perm[k]));
  }
  // The numbering did change what "limb 0 and limb 2" are: they are no longer a diagonal.
  const int fl = LimbAtCorner(permuted, true, true), fr = LimbAtCorner(permuted, true, false),
            hl = LimbAtCorner(permuted, false, true), hr = LimbAtCorner(permuted, false, false);
  ASSERT_EQ(fl, 1);
  ASSERT_EQ(hr, 0);
  ASSERT_EQ(fr, 2);   // limbs 0 and 2 now trot apart: ALPHRED-2's index order would pair them
  ASSERT_EQ(hl, 3);
  const auto pairs = permuted.roles.TrotPairs();
  EXPECT_EQ(pairs[0], (LimbPair{fl, hr}));
  EXPECT_EQ(pairs[1], (LimbPair{fr, hl}));

  const GaitSchedule trot(GaitType::kTrot, permuted.roles, 0.25, 0.25);
  for (int k = 0; k < 500; ++k) {
    const double t = 0.0013 + k * 0.00371;
    const ContactPattern c = trot.Contacts(t);
    EXPECT_EQ(c[fl], c[hr]) << "t = " << t;
    EXPECT_EQ(c[fr], c[hl]) << "t = " << t;
    EXPECT_NE(c[fl], c[fr]) << "t = " << t;   // duty 1/2: one diagonal down at a time
  }
  for (int g = 0; g < kNumGaitTypes; ++g) {
    const auto gait = static_cast<GaitType>(g);
    const GaitSchedule a(gait, Roles(), 0.3, 0.2), b(gait, permuted.roles, 0.3, 0.2);
    for (int k = 0; k < kNumLimbs; ++k) EXPECT_EQ(b.offsets()[k], a.offsets()[perm[k]]) << ToString(gait);
    for (int n = 0; n < 200; ++n) {
      const double t = 0.0017 + n * 0.0113;
      for (int k = 0; k < kNumLimbs; ++k)
        EXPECT_EQ(b.Contact(k, t), a.Contact(perm[k], t)) << ToString(gait) << " limb " << k << " t " << t;
    }
  }
}

TEST(GaitSchedule, RequiresEveryLimbToHaveARole) {
  EXPECT_THROW(GaitSchedule(GaitType::kTrot, LimbRoles{}, 0.25, 0.25), InvariantError);
}

}  // namespace
}  // namespace alphred
