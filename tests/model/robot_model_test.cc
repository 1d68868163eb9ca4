// RobotModel against the MJCF (MuJoCo's compiled model), D's whole-robot numbers, and the
// strict loader's error messages.
#include "model/robot_model.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/check.h"
#include "core/config_error.h"
#include "model/leg_kinematics.h"
#include "testing/mujoco_fixture.h"
#include "tolerances.h"

namespace alphred {
namespace {

using test::MujocoTest;

class RobotModelTest : public MujocoTest {};

TEST_F(RobotModelTest, TotalMassIsDTable41AndMatchesMujoco) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2"));
  Load(p.mjcf_path);
  EXPECT_NEAR(mj_getTotalmass(model_.get()), 17.55, test::kMassTolKg);
  EXPECT_NEAR(p.total_mass_kg, 17.55, test::kMassTolKg);
  EXPECT_NEAR(model_->body_mass[BodyId("body")], p.body_mass_kg, test::kMassTolKg);
  EXPECT_TRUE(std::filesystem::path(p.mjcf_path).is_absolute());
  EXPECT_EQ(p.name, "alphred2");
}

TEST_F(RobotModelTest, HeavyFeetVariantHasHeavyTibiae) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2_heavy_feet"));
  Load(p.mjcf_path);
  EXPECT_NEAR(p.tibia.mass_kg, 2.02, test::kMassTolKg);   // D 4.3.6.3
  for (int i = 0; i < kNumLimbs; ++i) {
    // On a tool limb the 2.02 kg hold the tibia body and its tools (manip_tools_test.cc).
    const std::string n = p.limbs[i].name;
    const bool tools = p.tools() != nullptr && p.tools()->On(i);
    const double m = model_->body_mass[BodyId(n + "_tibia")] +
                     (tools ? model_->body_mass[BodyId(n + "_tool")] + model_->body_mass[BodyId(n + "_pad")] : 0.0);
    EXPECT_NEAR(m, 2.02, test::kMassTolKg) << n;
  }
  EXPECT_NEAR(mj_getTotalmass(model_.get()), p.total_mass_kg, test::kMassTolKg);
}

// Every parameter the controller uses is the one MuJoCo simulates.
TEST_F(RobotModelTest, ParametersEqualTheCompiledMjcf) {
  for (const std::string robot : {"alphred2", "alphred2_heavy_feet"}) {
    const RobotModel p = LoadRobotModel(test::RobotDir(robot));
    Load(p.mjcf_path);
    for (int i = 0; i < kNumLimbs; ++i) {
      const std::string n = p.limbs[i].name;
      EXPECT_EQ(n, "limb" + std::to_string(i + 1));
      const int yaw = BodyId(n + "_yaw_link");
      const Vec3 pos(model_->body_pos[3 * yaw], model_->body_pos[3 * yaw + 1], model_->body_pos[3 * yaw + 2]);
      EXPECT_LT((pos - p.limbs[i].hip_pos_B_m).norm(), test::kFkTolM);
      const mjtNum* qt = model_->body_quat + 4 * yaw;
      const double angle = 2.0 * std::atan2(qt[3], qt[0]);
      EXPECT_NEAR(std::remainder(angle - p.limbs[i].limb_angle_rad, 2 * M_PI), 0.0, test::kIkTolRad);
      const std::array<std::pair<std::string, const LinkInertia*>, 3> links = {
          std::pair{n + "_yaw_link", &p.yaw_link}, std::pair{n + "_femur", &p.femur},
          std::pair{n + "_tibia", &p.tibia}};
      for (const auto& [body, link] : links) {
        // On a tool limb the tibia link is the tibia body with its tools: manip_tools_test.cc.
        if (body == n + "_tibia" && p.tools() != nullptr && p.tools()->On(i)) continue;
        const int b = BodyId(body);
        EXPECT_NEAR(model_->body_mass[b], link->mass_kg, test::kMassTolKg) << body;
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(model_->body_ipos[3 * b + k], link->com_m[k], test::kFkTolM) << body;
          EXPECT_NEAR(model_->body_inertia[3 * b + k], link->inertia_kgm2[k], test::kMassTolKg) << body;
        }
      }
      const auto joints = LimbJoints(i);
      for (int j = 0; j < 3; ++j) {
        const int id = JointId(joints[j]);
        EXPECT_NEAR(model_->jnt_range[2 * id], p.joint_limits.Limb(j).lo_rad, test::kIkTolRad);
        EXPECT_NEAR(model_->jnt_range[2 * id + 1], p.joint_limits.Limb(j).hi_rad, test::kIkTolRad);
        EXPECT_NEAR(model_->dof_armature[model_->jnt_dofadr[id]], p.joint_armature_kgm2, 1e-12);
        EXPECT_NEAR(model_->dof_damping[model_->jnt_dofadr[id]], p.joint_damping_nms, 1e-12);
        const int act = mj_name2id(model_.get(), mjOBJ_ACTUATOR, joints[j].c_str());
        EXPECT_NEAR(model_->actuator_ctrlrange[2 * act + 1], p.actuator.peak_torque_nm, 1e-12);
      }
    }
    EXPECT_NEAR(model_->opt.timestep, p.physics_dt_s, 1e-15);
    EXPECT_NEAR(p.link_lengths.femur_m, model_->body_pos[3 * BodyId("limb1_tibia")], test::kFkTolM);
    EXPECT_NEAR(p.link_lengths.yaw_to_pitch_m, model_->body_pos[3 * BodyId("limb1_femur")], test::kFkTolM);
  }
}

// D (4.63): whole-robot inertia about its CoM, body axes, in the dynamic-mode nominal pose,
// from MuJoCo's per-body inertias (parallel-axis theorem over all bodies).
TEST_F(RobotModelTest, DynamicPoseInertiaIsD463) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2"));
  const LegKinematics& kin = p.kinematics();
  Load(p.mjcf_path);
  std::mt19937 rng(21);
  SetRandomBase(rng);   // any base pose: the result is in body axes
  const ModePose& pose = p.mode_pose(ModePoseId::kDynamic);
  for (int i = 0; i < kNumLimbs; ++i) {
    Vec3 q;
    ASSERT_EQ(kin.InverseKinematics(i, pose.foot_pos_B_m[i], &q), IkStatus::kOk);
    SetLimb(i, q);
  }
  mj_forward(model_.get(), data_.get());
  const Mat3 R_WB = this->R_WB();
  double m = 0.0;
  Vec3 com_W = Vec3::Zero();
  for (int b = 1; b < model_->nbody; ++b) {
    m += model_->body_mass[b];
    com_W += model_->body_mass[b] * Vec3(data_->xipos[3 * b], data_->xipos[3 * b + 1], data_->xipos[3 * b + 2]);
  }
  com_W /= m;
  Mat3 I_W = Mat3::Zero();
  for (int b = 1; b < model_->nbody; ++b) {
    const mjtNum* x = data_->ximat + 9 * b;
    Mat3 R;
    R << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
    const Vec3 I_diag(model_->body_inertia[3 * b], model_->body_inertia[3 * b + 1], model_->body_inertia[3 * b + 2]);
    const Vec3 d = Vec3(data_->xipos[3 * b], data_->xipos[3 * b + 1], data_->xipos[3 * b + 2]) - com_W;
    I_W += R * I_diag.asDiagonal() * R.transpose() +
           model_->body_mass[b] * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
  const Mat3 I_B = R_WB.transpose() * I_W * R_WB;
  const Mat3 I_D = Vec3(0.85, 1.30, 1.13).asDiagonal();
  EXPECT_LT((I_B - I_D).cwiseAbs().maxCoeff(), test::kNominalInertiaTol) << "\n" << I_B;
  EXPECT_LT((p.nominal_inertia_kgm2 - I_D.diagonal()).norm(), 1e-12);
}

TEST(RobotModel, ModePoseLookupByEnum) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2"));
  for (int k = 0; k < kNumModePoses; ++k) {
    EXPECT_EQ(static_cast<int>(kModePoseIds[k]), k);
    EXPECT_EQ(p.mode_pose(kModePoseIds[k]).name, kModePoseNames[k]);   // the key robot.yaml gave it
    EXPECT_STREQ(ToString(kModePoseIds[k]), kModePoseNames[k]);
    EXPECT_EQ(&p.mode_pose(kModePoseIds[k]), &p.modes[k]);
  }
  EXPECT_THROW(p.mode_pose(static_cast<ModePoseId>(5)), InvariantError);
  const ModePose& tripod = p.mode_pose(ModePoseId::kTripod);
  EXPECT_TRUE(tripod.stance[0] && tripod.stance[1] && tripod.stance[2] && !tripod.stance[3]);
  EXPECT_NEAR(p.mode_pose(ModePoseId::kCaster).base_height_m, 0.095, 1e-12);
  EXPECT_NEAR(p.mode_pose(ModePoseId::kDynamic).foot_pos_B_m[1].x(), -0.38, 1e-12);
}

TEST(RobotModel, ActuatorTorqueSpeedLine) {
  ActuatorParams a;
  a.peak_torque_nm = 32.0;
  a.full_torque_speed_radps = 12.0;
  a.no_load_speed_radps = 28.0;
  EXPECT_DOUBLE_EQ(ActuatorTorqueLimit(a, 0.0, 1.0), 32.0);
  EXPECT_DOUBLE_EQ(ActuatorTorqueLimit(a, -12.0, -1.0), 32.0);
  // Motoring at 20 rad/s: halfway down the line from 12 to 28 rad/s.
  EXPECT_DOUBLE_EQ(ActuatorTorqueLimit(a, 20.0, 1.0), 16.0);
  EXPECT_DOUBLE_EQ(ActuatorTorqueLimit(a, -20.0, -1.0), 16.0);
  EXPECT_DOUBLE_EQ(ActuatorTorqueLimit(a, 24.0, 0.0), 8.0);   // sign 0: motoring, conservative
  // Braking keeps the peak, past no-load too.
  EXPECT_DOUBLE_EQ(ActuatorTorqueLimit(a, 20.0, -1.0), 32.0);
  EXPECT_DOUBLE_EQ(ActuatorTorqueLimit(a, -30.0, 1.0), 32.0);
  // Beyond no-load no motoring torque is left.
  EXPECT_DOUBLE_EQ(ActuatorTorqueLimit(a, 30.0, 1.0), 0.0);
}

// A robot folder in a temporary directory with robot.yaml edited by `edit`.
class BadRobotYaml : public ::testing::Test {
 protected:
  std::string MakeRobot(const std::string& from, const std::string& to) {
    namespace fs = std::filesystem;
    const fs::path src = test::RobotDir("alphred2");
    dir_ = fs::temp_directory_path() /
           ("alphred_model_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(dir_);
    fs::copy_file(src / "alphred2.xml", dir_ / "alphred2.xml", fs::copy_options::overwrite_existing);
    std::ifstream in(src / "robot.yaml");
    std::stringstream buf;
    buf << in.rdbuf();
    std::string text = buf.str();
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    std::ofstream(dir_ / "robot.yaml") << text;
    return dir_.string();
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
  int counter_ = 0;
};

struct BadCase {
  std::string from, to, key;
};

TEST_F(BadRobotYaml, ErrorsNameFileAndKey) {
  const std::vector<BadCase> cases = {
      {"foot_radius_m: 0.02", "foot_radius_m: 0.02\nfoot_radius_mm: 20", "foot_radius_mm"},  // unknown
      {"foot_radius_m: 0.02\n", "", "foot_radius_m"},                                        // missing
      {"peak_torque_nm: 32", "peak_torque_nm: lots", "actuator.peak_torque_nm"},             // type
      {"peak_torque_nm: 32", "peak_torque_nm: 32\n  stall_torque_nm: 40", "actuator.stall_torque_nm"},
      {"femur: {mass_kg: 0.4", "femur: {colour: red, mass_kg: 0.4", "links.femur.colour"},
      {"femur: {mass_kg: 0.4", "femur: {mass_kgs: 0.4", "links.femur.mass_kg"},  // misspelt
      {"gear_ratio: 10", "gear_ratio: -10", "actuator.gear_ratio"},                        // range
      {"stance: [1, 1, 1, 0]", "stance: [1, 1, 2, 0]", "modes.tripod.stance"},
      {"  hip_yaw: [", "  hip_yaw: [1.7, ", "joint_limits_rad.hip_yaw"},                  // lo > hi
      {"limb_angle_rad: 0.785398163397}", "limb_angle_rad: 0.785398163397, colour: red}", "limbs[0].colour"},
      {"  caster:\n", "  pronk:\n", "modes.caster"},                                       // missing mode
      {"mjcf: alphred2.xml", "mjcf: missing.xml", "mjcf"},
      {"role: front_left", "role: front_middle", "limbs[0].role"},                      // unknown role
      {"role: front_left", "role: hind_left", "limbs[0].role"},                         // not where the hip is
      {"biped_stance: [front_left, hind_right]", "biped_stance: [front_left, front_right]",
       "limb_pairs.biped_stance"},                                                       // not the biped pose's feet
      {"manipulation: [hind_left, front_right]", "manipulation: [hind_left, hind_left]",
       "limb_pairs.manipulation"},
      {"leg_kinematics: hip_yaw_pitch_knee", "leg_kinematics: hip_roll", "leg_kinematics"},
      {"transmission: belt_knee", "transmission: chain", "transmission"},
      {"force: 0.000001}", "force: 0}", "mpc_weights.force"},
      {"velocity: [0.27, 0.27, 0]", "velocity: [0.27, -0.27, 0]", "mpc_weights.velocity"},
      {"torque_nm: 12}", "torque_nm: 12, colour: red}", "extras.wings.colour"},
      {"wings: {limbs: [front_left, hind_right]", "wings: {limbs: [front_left, front_right]",
       "extras.wings.limbs"},                                                            // not the biped stance pair
      {"wings: {limbs: [front_left, hind_right]", "wings: {limbs: [front_left, back_right]",
       "extras.wings.limbs"},                                                            // unknown role
      {"deployed_rad: 1.5708", "deployed_rad: 2", "extras.wings.deployed_rad"},       // outside range_rad
      {"inner_m: 0.072", "inner_m: 0.2", "extras.wings.inner_m"},                     // beyond the capsule's end
      {"radius_m: 0.02, inner_m", "inner_m", "extras.wings.radius_m"},                // missing
      {"  casters: {count: 4", "  casters: {count: 0", "extras.casters.count"},
  };
  for (const BadCase& c : cases) {
    const std::string dir = MakeRobot(c.from, c.to);
    try {
      LoadRobotModel(dir);
      ADD_FAILURE() << "no error for key " << c.key;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(dir + "/robot.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << e.what();
    }
    TearDown();
  }
}

// The limbs' roles are the corners their hips sit in, and the pairs are the modes' ones.
TEST(RobotModel, RolesAndPairsMatchTheGeometryAndTheModes) {
  for (const std::string robot : {"alphred2", "alphred2_heavy_feet"}) {
    const RobotModel p = LoadRobotModel(test::RobotDir(robot));
    const LimbRoles& r = p.roles;
    for (int i = 0; i < kNumLimbs; ++i) {
      const Vec3& h = p.limbs[i].hip_pos_B_m;
      EXPECT_EQ(IsFront(r.Role(i)), h.x() > 0.0) << robot << " limb " << i;
      EXPECT_EQ(IsLeft(r.Role(i)), h.y() > 0.0) << robot << " limb " << i;
      EXPECT_EQ(r.Limb(r.Role(i)), i);
    }
    EXPECT_EQ(r.Limb(LimbRole::kFrontLeft), 0);   // limb1 at +45 deg
    EXPECT_EQ(r.Limb(LimbRole::kHindRight), 2);
    const auto trot = r.TrotPairs();
    for (const LimbPair& pair : trot) {
      // A trot pair is a diagonal: its hips are opposite through the body centre.
      EXPECT_LT((p.limbs[pair[0]].hip_pos_B_m + p.limbs[pair[1]].hip_pos_B_m).norm(), 1e-12);
    }
    const ModePose& biped = p.mode_pose(ModePoseId::kBiped);
    for (int k = 0; k < 2; ++k) {
      EXPECT_TRUE(biped.stance[r.biped_stance[k]]);
      EXPECT_FALSE(biped.stance[r.manipulation[k]]);
    }
    EXPECT_EQ(p.kinematics_kind(), LegKinematicsKind::kHipYawPitchKnee);
    EXPECT_EQ(p.transmission, Transmission::kBeltKnee);
  }
}

// The optional extras are the MJCF's: wing bodies and joints, caster geoms, IR sites.
TEST_F(RobotModelTest, ExtrasEqualTheCompiledMjcf) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2"));
  Load(p.mjcf_path);
  ASSERT_NE(p.wings(), nullptr);
  ASSERT_NE(p.casters(), nullptr);
  ASSERT_NE(p.ir_sensors(), nullptr);
  const Wings& w = *p.wings();
  for (int i = 0; i < kNumLimbs; ++i) {
    // Wings on the biped stance pair only (D 5.1); the manipulation pair has none.
    const bool stance = i == p.roles.biped_stance[0] || i == p.roles.biped_stance[1];
    EXPECT_EQ(w.On(i), stance);
    EXPECT_EQ(mj_name2id(model_.get(), mjOBJ_BODY, (p.limbs[i].name + "_wing_a").c_str()) >= 0, stance);
    for (const char* side : {"_wing_a", "_wing_b"}) {
      if (!w.On(i)) break;
      const std::string n = p.limbs[i].name + side;
      const int b = BodyId(n);
      // The capsule: radius and far end as robot.yaml says.
      const int g = mj_name2id(model_.get(), mjOBJ_GEOM, n.c_str());
      ASSERT_GE(g, 0) << n;
      EXPECT_EQ(model_->geom_type[g], mjGEOM_CAPSULE);
      EXPECT_NEAR(model_->geom_size[3 * g], w.radius_m, 1e-12);
      EXPECT_NEAR(model_->geom_size[3 * g + 1], 0.5 * (w.ContactHalfSpan() - w.inner_m), 1e-9);
      EXPECT_NEAR(model_->body_mass[b], w.link.mass_kg, test::kMassTolKg) << n;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(model_->body_ipos[3 * b + k], w.link.com_m[k], test::kFkTolM) << n;
        EXPECT_NEAR(model_->body_inertia[3 * b + k], w.link.inertia_kgm2[k], test::kMassTolKg) << n;
      }
      const int j = JointId(n);
      EXPECT_NEAR(model_->jnt_range[2 * j], w.range.lo_rad, test::kIkTolRad);
      EXPECT_NEAR(model_->jnt_range[2 * j + 1], w.range.hi_rad, test::kIkTolRad);
      const int a = mj_name2id(model_.get(), mjOBJ_ACTUATOR, n.c_str());
      EXPECT_NEAR(model_->actuator_forcerange[2 * a + 1], w.torque_nm, 1e-12);
    }
    // IR sensors on the manipulation tools only (D 5.1; tests/model/manip_tools_test.cc).
    const int site = mj_name2id(model_.get(), mjOBJ_SITE, (p.limbs[i].name + "_ir").c_str());
    EXPECT_EQ(site >= 0, p.ir_sensors()->On(i)) << i;
  }
  int casters = 0;
  for (int g = 0; g < model_->ngeom; ++g) {
    const char* name = mj_id2name(model_.get(), mjOBJ_GEOM, g);
    if (name == nullptr || std::string(name).rfind(p.casters()->geom_prefix, 0) != 0) continue;
    ++casters;
    EXPECT_NEAR(model_->geom_size[3 * g], p.casters()->radius_m, 1e-12) << name;
  }
  EXPECT_EQ(casters, p.casters()->count);
}

// A robot without extras: code asks and gets none; the limbs' mass is the links' alone.
TEST_F(BadRobotYaml, ExtrasAreOptional) {
  const RobotModel with = LoadRobotModel(test::RobotDir("alphred2"));
  std::ifstream in(std::filesystem::path(test::RobotDir("alphred2")) / "robot.yaml");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const auto at = text.find("# Optional parts");
  ASSERT_NE(at, std::string::npos);
  const std::string dir = MakeRobot(text.substr(at), "");
  const RobotModel without = LoadRobotModel(dir);
  EXPECT_EQ(without.wings(), nullptr);
  EXPECT_EQ(without.casters(), nullptr);
  EXPECT_EQ(without.ir_sensors(), nullptr);
  EXPECT_EQ(without.tools(), nullptr);
  EXPECT_EQ(without.magnet(), nullptr);
  // Without the extras the wings' (two winged feet) and the caster balls' mass is the body's.
  EXPECT_NEAR(without.body_mass_kg - with.body_mass_kg,
              2 * 2.0 * with.wings()->link.mass_kg + with.casters()->count * with.casters()->ball_mass_kg, 1e-12);
}

// The transmission the model names maps like the belt-knee formulas (or not at all).
TEST(RobotModel, TransmissionIsTheBeltKnee) {
  const RobotModel p = LoadRobotModel(test::RobotDir("alphred2"));
  const Vec3 q(0.3, -0.7, 1.1), tau(2.0, -3.0, 5.0);
  const Mat3 T = MotorTransmission();
  EXPECT_LT((p.JointToMotorAngles(q) - T * q).norm(), 1e-15);
  EXPECT_LT((p.MotorToJointTorques(tau) - T.transpose() * tau).norm(), 1e-15);
  EXPECT_LT((p.JointToMotorTorques(T.transpose() * tau) - tau).norm(), 1e-14);
}

}  // namespace
}  // namespace alphred
