#include "plan/plan_frame.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace alphred::plan {
namespace {

Eigen::Matrix2d Rot(double yaw) { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }

// Steps of `in` after t_shift, in N and shifted time; those already landed become p0.
void ShiftFoot(const FootSchedule& in, const PlanFrameTransform& X, double t_shift, FootSchedule* out) {
  auto move = [&](const Vec3& p) {
    Vec3 q;
    q << X.Point(p.head<2>()), p.z();
    return q;
  };
  out->p0_P_m = move(in.p0_P_m);
  out->num_steps = 0;
  for (int i = 0; i < in.num_steps; ++i) {
    const PlannedStep& s = in.steps[i];
    if (s.touchdown_s <= t_shift) {
      out->p0_P_m = move(s.p_P_m);
      continue;
    }
    PlannedStep& o = out->steps[out->num_steps++];
    o = s;
    o.liftoff_s = s.liftoff_s - t_shift;
    o.touchdown_s = s.touchdown_s - t_shift;
    o.p_P_m = move(s.p_P_m);
  }
}

}  // namespace

Vec2 PlanFrameTransform::Point(const Vec2& p_O) const { return Rot(yaw_NO_rad) * p_O + p_NO_m; }
Vec2 PlanFrameTransform::Vector(const Vec2& v_O) const { return Rot(yaw_NO_rad) * v_O; }

PlanFrameTransform FrameAt(const Vec2& origin_O_m, double yaw_O_rad) {
  // p_N = R(-yaw) (p_O - origin).
  PlanFrameTransform X;
  X.yaw_NO_rad = -yaw_O_rad;
  X.p_NO_m = -(Rot(-yaw_O_rad) * origin_O_m);
  return X;
}

void TransformPlan(const ComPlan& in, const PlanFrameTransform& X, double t_shift, ComPlan* out) {
  static constexpr double kBinom[5][5] = {{1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0},
                                          {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
  const Eigen::Matrix2d R = Rot(X.yaw_NO_rad);
  out->duration_s = std::max(in.duration_s - t_shift, 0.0);
  out->num_segments = 0;
  for (int k = 0; k < in.num_segments; ++k) {
    const ComPlanSegment& s = in.segments[k];
    if (s.t0_s + s.duration_s <= t_shift && k + 1 < in.num_segments) continue;
    ComPlanSegment& o = out->segments[out->num_segments++];
    o = s;
    const double t0 = std::clamp(t_shift - s.t0_s, 0.0, s.duration_s);   // re-expand about tau = t0
    Eigen::Matrix<double, 2, kNumCoeffs> a;
    for (int i = 0; i < kNumCoeffs; ++i) {
      Vec2 c = Vec2::Zero();
      for (int j = i; j < kNumCoeffs; ++j) c += kBinom[j][i] * s.a.col(j) * std::pow(t0, j - i);
      a.col(i) = R * c;
    }
    a.col(0) += X.p_NO_m;
    o.a = a;
    o.t0_s = s.t0_s + t0 - t_shift;
    o.duration_s = s.duration_s - t0;
  }
  out->num_knots = 0;
  out->knots[out->num_knots++] = {0.0, HeightAt(in.knots.data(), in.num_knots, t_shift).z_m};
  for (int i = 0; i < in.num_knots; ++i) {
    if (in.knots[i].t_s > t_shift) out->knots[out->num_knots++] = {in.knots[i].t_s - t_shift, in.knots[i].z_m};
  }
  for (int f = 0; f < kNumLimbs; ++f) {
    ShiftFoot(in.feet[f], X, t_shift, &out->feet[f]);
    ShiftFoot(in.targets[f], X, t_shift, &out->targets[f]);
  }
  // Foothold indices shift with the folded steps.
  for (int k = 0; k < out->num_segments; ++k) {
    for (int f = 0; f < kNumLimbs; ++f) {
      int landed = 0;
      for (int i = 0; i < in.feet[f].num_steps; ++i) landed += in.feet[f].steps[i].touchdown_s <= t_shift;
      out->segments[k].foothold[f] = std::max(out->segments[k].foothold[f] - landed, 0);
    }
  }
}

}  // namespace alphred::plan
