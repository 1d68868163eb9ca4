#include "app/report_manip.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "behavior/caster_mode.h"
#include "task/grasp_feasibility.h"
#include "task/table_5_1.h"

namespace alphred::app {
namespace {

std::string Fmt(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

constexpr double kDeg = 180.0 / std::numbers::pi;

}  // namespace

std::string ManipulationSection(const RobotModel& robot, const Simulation* pick_run) {
  if (robot.tools() == nullptr) return "";
  std::string d =
      "\n## Manipulation (D chapter 5)\n\n"
      "D Table 5.1's boxes through the belly pick-up's geometry check (src/task/grasp_feasibility.h,\n"
      "docs/manipulation.md): both pads flush on the clamped faces' centres with every joint in its\n"
      "range, the box in front of the faced limb and again on the back. A box not graspable across its\n"
      "width is tried turned 90 deg (pads on its ends).";
  // The pick's own check: its study, and the faced limb's parked foot where pick_box4's pick
  // found it (the box's near face must clear it); without that run, the pads alone.
  const CasterMode* caster =
      pick_run != nullptr
          ? dynamic_cast<const CasterMode*>(pick_run->stack().machine().mode_behavior(LocomotionMode::kCaster))
          : nullptr;
  const bool have_foot = caster != nullptr && caster->manipulation_tasks().count() > 0 &&
                         std::isfinite(caster->manipulation_tasks().faced_foot_far_u_m(0)) &&
                         caster->manipulation_tasks().faced_foot_far_u_m(0) > 0.0;
  const double foot_far_u_m =
      have_foot ? caster->manipulation_tasks().faced_foot_far_u_m(0) : -std::numeric_limits<double>::infinity();
  d += have_foot ? " The box's near face must also clear the faced limb's parked foot, whose far edge stood " +
                       Fmt("%.3f", foot_far_u_m) + " m out in scenarios/pick_box4.yaml's pick.\n\n"
                 : std::string("\n\n");
  d += "| box | size (cm) | verdict | front window (m) | hip yaw needed, front / back (deg) |\n"
       "| --- | --- | --- | --- | --- |\n";
  const double limit_deg = robot.joint_limits.hip_yaw.hi_rad * kDeg;
  const task::GraspStudy study = task::BellyGraspStudy(robot);
  for (const task::Table51Box& b : task::kTable51) {
    const task::GraspChoice c =
        task::ChooseBellyGrasp(robot, Vec3(b.length_m, b.width_m, b.height_m), study, foot_far_u_m);
    const bool ok = c.check.verdict == task::GraspVerdict::kGraspable;
    d += "| " + std::to_string(b.number) + " | " + Fmt("%.1f", 100 * b.length_m) + " x " + Fmt("%.1f", 100 * b.width_m) +
         " x " + Fmt("%.1f", 100 * b.height_m) + " | " +
         (ok ? std::string(c.turned ? "graspable, turned 90 deg" : "graspable") : "refused: " + std::string(c.check.reason)) +
         " | " + (ok ? Fmt("%.3f", c.check.front_d_min_m) + "-" + Fmt("%.3f", c.check.front_d_max_m) : "-") + " | " +
         Fmt("%.1f", c.check.front_yaw_needed_rad * kDeg) + " / " +
         (c.check.back_yaw_needed_rad < 3.0 ? Fmt("%.1f", c.check.back_yaw_needed_rad * kDeg) : "-") + " |\n";
  }
  d += "\nHip-yaw range: +-" + Fmt("%.0f", limit_deg) + " deg (D Table 2.1).\n";
  if (pick_run != nullptr) {
    if (caster != nullptr && caster->manipulation_tasks().count() > 0) {
      const TaskRecord& r = caster->manipulation_tasks().record(0);
      d += "\nscenarios/pick_box4.yaml: the pick ended " + std::string(ToString(r.status)) + ": " + r.reason + " (" +
           (pick_run->metrics().fell ? "fell" : "no fall") + ").\n";
      const ManipTaskDesk& desk = caster->manipulation_tasks();
      if (desk.scanned(0) && !pick_run->scenario().packages.empty()) {
        // The scan (D 5.2.3) in K: X along the heading, Y across the pads, Z up; the truth in
        // the package's axes, which pick_box4 aligns with K (not turned).
        const task::BoxScan& b = desk.scan(0);
        const auto& truth = pick_run->scenario().packages[0].size_m;
        const auto how = [&](int a) { return std::string(b.measured[a] ? "scanned" : (b.deduced[a] ? "deduced" : "unknown")); };
        d += "\n| dimension | estimate (cm) | truth (cm) | source |\n| --- | --- | --- | --- |\n";
        const char* names[3] = {"along the heading (X)", "across the pads (Y)", "height (Z)"};
        for (int a = 0; a < 3; ++a)
          d += std::string("| ") + names[a] + " | " + Fmt("%.2f", 100 * b.size_m[a]) + " | " + Fmt("%.2f", 100 * truth[a]) +
               " | " + how(a) + " |\n";
        d += "\nAuto-clamp (D 5.2.1): yaw torque cap at the flex " + Fmt("%.2f", desk.clamp_torque_nm(0)) +
             " N m; clamping force by D (5.1) " + Fmt("%.1f", desk.clamp_force_n(0)[0]) + " / " +
             Fmt("%.1f", desk.clamp_force_n(0)[1]) + " N (the faces yield at " +
             Fmt("%.0f", pick_run->scenario().packages[0].face_yield_n) + " N).\n";
      }
    }
  }
  return d;
}

}  // namespace alphred::app
