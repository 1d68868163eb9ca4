// D (5.2) and the payload handed to the MPC against MuJoCo's own composite inertia: a body
// with a box geom attached, built from an XML string, whose composite rigid-body inertia
// (mjData::crb of the tree's root, about the subtree's CoM, world axes) and subtree CoM
// (mjData::subtree_com) MuJoCo computes in mj_forward.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>

#include <mujoco/mujoco.h>

#include "../testing/box_on_body_mjcf.h"
#include "../testing/mujoco_fixture.h"
#include "task/box_inertia.h"
#include "task/payload.h"
#include "tolerances.h"

namespace alphred::task {
namespace {

using test::kExactTol;
using test::kMujocoInertiaTol;

// A model from a string through MuJoCo's virtual file system.
struct MujocoFromString {
  explicit MujocoFromString(const std::string& xml) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "model.xml", static_cast<int>(xml.size())), 0);
    const int i = mj_findFileVFS(vfs.get(), "model.xml");
    std::memcpy(vfs->filedata[i], xml.data(), xml.size());
    char error[1000] = "";
    m = mj_loadXML("model.xml", vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
    EXPECT_NE(m, nullptr) << error;
    if (m) {
      d = mj_makeData(m);
      mj_forward(m, d);
    }
  }
  ~MujocoFromString() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
  int Body(const char* name) const { return mj_name2id(m, mjOBJ_BODY, name); }
  // crb of body b: inertia about the subtree CoM of b's root, world axes, and the mass.
  Mat3 CompositeInertiaW(int b) const {
    const double* c = d->crb + 10 * b;
    Mat3 I;
    I << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
    return I;
  }
  Mat3 Rot(int b) const {
    Mat3 R;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) R(r, k) = d->xmat[9 * b + 3 * r + k];
    return R;
  }
  mjModel* m = nullptr;
  mjData* d = nullptr;
};

using testing::MjcfNumber;
using testing::MjcfVec;

class PayloadMujoco : public testing::StrictMujocoTest {};

TEST_F(PayloadMujoco, BoxInertiaIsMujocosBoxGeomInertia) {
  // D Table 5.1 box 4 with 2 kg, and two others; MuJoCo's box geom takes half sizes.
  for (const auto& [mass, size] : {std::pair{2.0, Vec3(0.31, 0.215, 0.14)}, std::pair{0.4, Vec3(0.48, 0.345, 0.175)},
                                   std::pair{3.0, Vec3(0.16, 0.132, 0.11)}}) {
    const MujocoFromString mj("<mujoco><worldbody><body name='box'><freejoint/><geom type='box' size='" +
                              MjcfVec(0.5 * size) + "' mass='" + MjcfNumber(mass) + "'/></body></worldbody></mujoco>");
    ASSERT_NE(mj.m, nullptr);
    const int b = mj.Body("box");
    const Mat3 I_mj = mj.Rot(b).transpose() * mj.CompositeInertiaW(b) * mj.Rot(b);
    const Vec3 I = BoxInertia(mass, size);
    EXPECT_TRUE(I_mj.isApprox(Mat3(I.asDiagonal()), 1e-12)) << I_mj << "\nvs\n" << I.transpose();
  }
  // And by hand for box 4, 2 kg: m (y^2 + z^2) / 12 etc.
  const Vec3 I4 = BoxInertia(2.0, Vec3(0.31, 0.215, 0.14));
  EXPECT_NEAR(I4.x(), 2.0 * (0.215 * 0.215 + 0.14 * 0.14) / 12.0, kExactTol);
  EXPECT_NEAR(I4.y(), 2.0 * (0.31 * 0.31 + 0.14 * 0.14) / 12.0, kExactTol);
  EXPECT_NEAR(I4.z(), 2.0 * (0.31 * 0.31 + 0.215 * 0.215) / 12.0, kExactTol);
}

TEST_F(PayloadMujoco, CombinedBodyIsMujocosCompositeInertia) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 20; ++n) {
    // A robot body (any CoM and full inertia) carrying a box at any pose; the whole lot at a
    // random world pose, so world and body axes differ. The robot's inertia goes to MuJoCo as
    // principal moments and axes (its fullinertia runs an iterative eigen-decomposition that
    // is good to ~1e-7 only).
    mpc::SrbBody robot;
    robot.params.mass_kg = 17.55 + 2.0 * u(rng);
    const Mat3 Q = Eigen::AngleAxisd(u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    const Vec3 I_principal(0.85 + 0.1 * u(rng), 1.3 + 0.1 * u(rng), 1.13 + 0.1 * u(rng));
    const Mat3 I_R = Q * I_principal.asDiagonal() * Q.transpose();
    robot.params.inertia_kgm2 = I_R.diagonal();
    robot.params.inertia_products_kgm2 = Vec3(I_R(0, 1), I_R(0, 2), I_R(1, 2));
    robot.p_BC_m = n == 0 ? Vec3::Zero() : Vec3(0.02 * u(rng), 0.02 * u(rng), 0.03 * u(rng));
    PackageOnBody box;
    box.mass_kg = 0.2 + 3.0 * std::abs(u(rng));
    box.size_m = Vec3(0.16 + 0.3 * std::abs(u(rng)), 0.13 + 0.2 * std::abs(u(rng)), 0.1 + 0.17 * std::abs(u(rng)));
    box.p_BK_m = Vec3(0.1 * u(rng), 0.05 * u(rng), 0.1 + 0.1 * std::abs(u(rng)));   // on the back
    box.R_BK = Eigen::AngleAxisd(0.5 * u(rng), n % 2 ? Vec3::UnitZ() : Vec3(u(rng), u(rng), 1.0).normalized())
                   .toRotationMatrix();
    const Mat3 R_WB = Eigen::AngleAxisd(u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    const Vec3 p_WB(u(rng), u(rng), 0.5);
    const testing::BoxOnBody scene{p_WB, R_WB, robot.params.mass_kg, robot.p_BC_m, Q, I_principal,
                                   box.mass_kg, box.size_m, box.p_BK_m, box.R_BK};
    const testing::MujocoComposite mj = testing::CompositeOf(scene);
    ASSERT_TRUE(mj.ok) << mj.error;
    const mpc::SrbBody combined = AddPackage(robot, box);
    EXPECT_NEAR(combined.params.mass_kg, mj.crb_mass_kg, kExactTol);
    const Vec3 c_B_mj = R_WB.transpose() * (mj.com_W_m - p_WB);
    EXPECT_TRUE((combined.p_BC_m - c_B_mj).cwiseAbs().maxCoeff() < kMujocoInertiaTol) << combined.p_BC_m.transpose()
                                                                                       << " vs " << c_B_mj.transpose();
    const Mat3 I_B_mj = R_WB.transpose() * mj.inertia_W_kgm2 * R_WB;
    const Mat3 I_B = combined.params.InertiaMatrix();
    EXPECT_LT((I_B - I_B_mj).cwiseAbs().maxCoeff(), kMujocoInertiaTol) << I_B << "\nvs MuJoCo\n" << I_B_mj;
    worst = std::max(worst, (I_B - I_B_mj).cwiseAbs().maxCoeff());
    EXPECT_TRUE(mpc::IsValidSrbBody(combined));
  }
  std::printf("[figure] payload inertia vs MuJoCo composite inertia (crb), 20 random bodies: max |diff| %.1e kg m^2\n",
              worst);
}

TEST(Payload, NoPackageLeavesTheRobotAsItIs) {
  mpc::SrbBody robot;
  robot.params.mass_kg = 17.55;
  robot.params.inertia_kgm2 = Vec3(0.85, 1.3, 0.677);
  PackageOnBody none;   // zero mass, zero size
  const mpc::SrbBody out = AddPackage(robot, none);
  EXPECT_EQ(out.params.mass_kg, robot.params.mass_kg);
  EXPECT_EQ(out.params.inertia_kgm2, robot.params.inertia_kgm2);
  EXPECT_EQ(out.params.inertia_products_kgm2, Vec3::Zero());
  EXPECT_EQ(out.p_BC_m, Vec3::Zero());
}

TEST(Payload, BoxCentredAboveTheCoMByHand) {
  // m_R = 17.55 at the origin, box 4 with 2 kg centred h = 0.17 m above: c = m_K h / m on z;
  // about c, Ixx = Ixx_R + m_R c^2 + I_K,xx + m_K (h - c)^2, no products.
  mpc::SrbBody robot;
  robot.params.mass_kg = 17.55;
  robot.params.inertia_kgm2 = Vec3(0.85, 1.3, 0.677);
  PackageOnBody box{2.0, Vec3(0.31, 0.215, 0.14), Vec3(0, 0, 0.17), Mat3::Identity()};
  const mpc::SrbBody out = AddPackage(robot, box);
  const double m = 19.55, c = 2.0 * 0.17 / m, h = 0.17;
  EXPECT_NEAR(out.p_BC_m.z(), c, kExactTol);
  EXPECT_NEAR(out.params.inertia_kgm2.x(), 0.85 + 17.55 * c * c + 2.0 * (0.215 * 0.215 + 0.14 * 0.14) / 12 + 2.0 * (h - c) * (h - c), kExactTol);
  EXPECT_NEAR(out.params.inertia_kgm2.y(), 1.3 + 17.55 * c * c + 2.0 * (0.31 * 0.31 + 0.14 * 0.14) / 12 + 2.0 * (h - c) * (h - c), kExactTol);
  EXPECT_NEAR(out.params.inertia_kgm2.z(), 0.677 + 2.0 * (0.31 * 0.31 + 0.215 * 0.215) / 12, kExactTol);
  EXPECT_LT(out.params.inertia_products_kgm2.cwiseAbs().maxCoeff(), kExactTol);
}

}  // namespace
}  // namespace alphred::task
