#include "testing/box_on_body_mjcf.h"

#include <sstream>

#include <mujoco/mujoco.h>

#include "testing/mujoco_fixture.h"
#include "testing/mujoco_from_string.h"

namespace alphred::testing {

std::string MjcfNumber(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

std::string MjcfVec(const Vec3& v) { return MjcfNumber(v.x()) + " " + MjcfNumber(v.y()) + " " + MjcfNumber(v.z()); }

std::string MjcfQuat(const Mat3& R) {
  const Eigen::Quaterniond q(R);
  return MjcfNumber(q.w()) + " " + MjcfNumber(q.x()) + " " + MjcfNumber(q.y()) + " " + MjcfNumber(q.z());
}

std::string BoxOnBodyMjcf(const BoxOnBody& s) {
  return "<mujoco><worldbody><body name='body' pos='" + MjcfVec(s.p_WB_m) + "' quat='" + MjcfQuat(s.R_WB) +
         "'><freejoint/><inertial pos='" + MjcfVec(s.p_BC_m) + "' quat='" + MjcfQuat(s.R_BP) + "' mass='" +
         MjcfNumber(s.body_mass_kg) + "' diaginertia='" + MjcfVec(s.inertia_P_kgm2) + "'/><body name='box' pos='" +
         MjcfVec(s.p_BK_m) + "' quat='" + MjcfQuat(s.R_BK) + "'><geom type='box' size='" + MjcfVec(0.5 * s.box_size_m) +
         "' mass='" + MjcfNumber(s.box_mass_kg) + "'/></body></body></worldbody></mujoco>";
}

MujocoComposite CompositeOf(const BoxOnBody& scene) {
  MujocoComposite out;
  const ModelPtr m = LoadModelFromString(BoxOnBodyMjcf(scene), &out.error);
  if (!m) return out;
  const DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "body");
  const double* c = d->crb + 10 * b;
  out.inertia_W_kgm2 << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
  out.crb_mass_kg = c[9];
  out.subtree_mass_kg = m->body_subtreemass[b];
  out.com_W_m = Vec3(d->subtree_com[3 * b], d->subtree_com[3 * b + 1], d->subtree_com[3 * b + 2]);
  out.ok = true;
  return out;
}

}  // namespace alphred::testing
