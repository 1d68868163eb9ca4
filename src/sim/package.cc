#include "sim/package.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace alphred::sim {

Vec3 BoxInertia(double m, const std::array<double, 3>& s) {
  // D (5.2) with x, y, z the box's full edges.
  return Vec3(m * (s[1] * s[1] + s[2] * s[2]) / 12.0, m * (s[0] * s[0] + s[2] * s[2]) / 12.0,
              m * (s[0] * s[0] + s[1] * s[1]) / 12.0);
}

PackageParts PackagePartsOf(const PackageConfig& p) {
  PackageParts out;
  const double t = kFacePlateThicknessM;
  out.plate_mass_kg = kFacePlateMassFraction * p.mass_kg;
  out.core_mass_kg = p.mass_kg - 2.0 * out.plate_mass_kg;
  // The core's collision box lies a face travel inside the plates: a plate pushed in slides
  // into it (the two do not collide) and a pad meets only the plate, whatever the flex. With
  // the core just behind the plates, a pad met the core 4 mm in (23 N at the defaults): the
  // face stopped yielding there and the pad's rim contacts on plate and core fought each other.
  out.core_half_size_m = Vec3(p.size_m[0] / 2, std::max(p.size_m[1] / 2 - t - kFaceTravelM, 0.25 * p.size_m[1]), p.size_m[2] / 2);
  out.plate_half_size_m = Vec3(p.size_m[0] / 2, t / 2, p.size_m[2] / 2 - kFacePlateGapM);
  out.plate_centre_y_m = p.size_m[1] / 2 - t / 2;
  const Vec3 h2 = out.plate_half_size_m.cwiseProduct(out.plate_half_size_m) * 4.0;   // full edges squared
  const double mp = out.plate_mass_kg;
  out.plate_inertia_kgm2 = Vec3(mp * (h2[1] + h2[2]), mp * (h2[0] + h2[2]), mp * (h2[0] + h2[1])) / 12.0;
  // Whole = core + 2 (plate + parallel axis along y): the core takes what remains.
  const double d2 = out.plate_centre_y_m * out.plate_centre_y_m;
  const Vec3 plates = 2.0 * (out.plate_inertia_kgm2 + Vec3(mp * d2, 0.0, mp * d2));
  out.core_inertia_kgm2 = BoxInertia(p.mass_kg, p.size_m) - plates;
  const Vec3& I = out.core_inertia_kgm2;
  for (int k = 0; k < 3; ++k)
    if (!(I[k] > 0.0) || I[k] > I[(k + 1) % 3] + I[(k + 2) % 3])
      throw std::invalid_argument("package " + p.name + ": no physical core inertia fits its size");
  out.face_damping_nspm = 2.0 * kFaceDampingRatio * std::sqrt(p.face_stiffness_npm * mp);
  return out;
}

std::string PackageProblem(const PackageConfig& p, double dt_s) {
  const double mp = kFacePlateMassFraction * p.mass_kg;
  const double w_dt = std::sqrt(p.face_stiffness_npm / mp) * dt_s;
  if (w_dt > 0.5) {
    std::ostringstream s;
    s << "face_stiffness_npm: " << p.face_stiffness_npm << " N/m is too stiff for a " << p.mass_kg
      << " kg package at the " << dt_s * 1000 << " ms physics step (its face plate would ring at w dt = " << w_dt
      << " > 0.5); at most " << 0.25 * mp / (dt_s * dt_s) << " N/m";
    return s.str();
  }
  return "";
}

std::string PackageBodyName(const std::string& name) { return "package_" + name; }

std::string PackageXml(const PackageConfig& p, double tc_s, double damping_ratio) {
  const PackageParts parts = PackagePartsOf(p);
  const std::string n = PackageBodyName(p.name);
  std::ostringstream x;
  x.precision(17);
  auto v3 = [&](const Vec3& v) {
    std::ostringstream s;
    s.precision(17);
    s << v[0] << " " << v[1] << " " << v[2];
    return s.str();
  };
  // Contacts: contype 1 / conaffinity 3 touch the terrain (conaffinity 1), the robot (contype 3)
  // and other packages; priority 2 so the package's own friction, torsional friction and
  // solref (the terrain's) rule every contact it makes.
  std::ostringstream geom;
  geom.precision(17);
  geom << " contype=\"1\" conaffinity=\"3\" priority=\"2\" condim=\"4\" friction=\"" << p.friction << " "
       << p.friction * kPackageTorsionArmM << " 0.0001\" solref=\"" << tc_s << " " << damping_ratio
       << "\" solimp=\"" << kPackageImpedanceMin << " " << kPackageImpedanceMax << " 0.001\" rgba=\".75 .6 .4 1\"";
  const double yaw = p.yaw_deg * 3.14159265358979323846 / 180.0;
  x << "    <body name=\"" << n << "\" pos=\"" << p.pos_W_m[0] << " " << p.pos_W_m[1] << " " << p.pos_W_m[2]
    << "\" quat=\"" << std::cos(yaw / 2) << " 0 0 " << std::sin(yaw / 2) << "\">\n"
    << "      <freejoint name=\"" << n << "\"/>\n"
    << "      <inertial pos=\"0 0 0\" mass=\"" << parts.core_mass_kg << "\" diaginertia=\"" << v3(parts.core_inertia_kgm2)
    << "\"/>\n"
    << "      <geom name=\"" << n << "\" type=\"box\" size=\"" << v3(parts.core_half_size_m) << "\"" << geom.str() << "/>\n";
  // The spring pulls the plate out with F_y at q = 0 against the range's upper end: springref
  // F_y / k beyond it.
  for (int side : {+1, -1}) {
    const std::string f = n + (side > 0 ? "_face_p" : "_face_n");
    x << "      <body name=\"" << f << "\" pos=\"0 " << side * parts.plate_centre_y_m << " 0\">\n"
      << "        <joint name=\"" << f << "\" type=\"slide\" axis=\"0 " << side << " 0\" range=\"" << -kFaceTravelM
      << " 0\" stiffness=\"" << p.face_stiffness_npm << "\" springref=\"" << p.face_yield_n / p.face_stiffness_npm
      << "\" damping=\"" << parts.face_damping_nspm << "\" armature=\"0\" solreflimit=\"" << kFaceLimitTimeConstantS
      << " 1\" solimplimit=\"" << kFaceLimitImpedanceMin << " " << kFaceLimitImpedanceMax << " 0.001\"/>\n"
      << "        <inertial pos=\"0 0 0\" mass=\"" << parts.plate_mass_kg << "\" diaginertia=\""
      << v3(parts.plate_inertia_kgm2) << "\"/>\n"
      << "        <geom name=\"" << f << "\" type=\"box\" size=\"" << v3(parts.plate_half_size_m) << "\"" << geom.str()
      << "/>\n"
      << "      </body>\n";
  }
  x << "    </body>\n";
  return x.str();
}

}  // namespace alphred::sim
