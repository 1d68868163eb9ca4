// The IR scan of D 5.2.3 (manip_scan.h): reach, width, rise, descend, length; the readings and
// what task/scan_geometry.h makes of them.
#include <algorithm>
#include <cmath>
#include <span>

#include "behavior/manip_scan.h"
#include "core/ramp.h"
#include "task/table_5_1.h"

namespace alphred {
namespace {

// D Table 5.1's boxes as sizes, for a dimension the legs cannot reach (D 5.2.3).
std::array<Vec3, task::kTable51.size()> KnownSizes() {
  std::array<Vec3, task::kTable51.size()> out{};
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = Vec3(task::kTable51[i].length_m, task::kTable51[i].width_m, task::kTable51[i].height_m);
  return out;
}
const std::array<Vec3, task::kTable51.size()> kKnownSizes = KnownSizes();

}  // namespace

double ManipScan::MidZ() const { return 0.5 * size_K_m_.z() + params_.tools()->pad_up_m; }

double ManipScan::TopZ() const { return size_K_m_.z() + config_.rise_above_m + params_.tools()->pad_up_m; }

double ManipScan::LengthStartX() const {
  const double ray_dx = params_.ir_sensors()->offset_z_m;   // ray origin ahead of the pad's centre (T's z = e)
  return centre_K_m_.x() - 0.5 * size_K_m_.x() - config_.length_before_m - ray_dx;
}

// Joint space to the pads `standoff_m` off the a-priori faces.
ManipScan::PairMotion ManipScan::StepReach(const ControlInput& in, double elapsed) {
  if (elapsed >= config_.reach_time_s + 0.3) {   // 0.3 s to settle
    Frame(in, &R_MB_, &p_BM_m_);
    Begin(Phase::kWidth, in.t_s);
  }
  return {true, CosineRamp(elapsed / config_.reach_time_s)};
}

// Hold: both sensors read their faces.
ManipScan::PairMotion ManipScan::StepWidth(const ControlInput& in, double elapsed) {
  Record(in, width_sweep_);
  if (elapsed >= config_.width_hold_s) Begin(Phase::kRise, in.t_s);
  return {};
}

// Both pads up until the ray is over the top.
ManipScan::PairMotion ManipScan::StepRise(const ControlInput& in, double elapsed) {
  Record(in, rise_sweep_);
  const double top_z = TopZ();
  const double z = std::min(top_z, MidZ() + config_.rise_speed_mps * elapsed);
  for (Vec3& c : c_K_m_) c.z() = z;
  if (z >= top_z) {
    c_from_K_m_ = c_K_m_;
    Begin(Phase::kDescend, in.t_s);
  }
  return {};
}

// Back to half height, before the near face.
ManipScan::PairMotion ManipScan::StepDescend(const ControlInput& in, double elapsed) {
  const double r = CosineRamp(elapsed / config_.move_time_s);
  for (int side = 0; side < 2; ++side) {
    const Vec3 to(LengthStartX(), c_from_K_m_[side].y(), MidZ());
    c_K_m_[side] = c_from_K_m_[side] + r * (to - c_from_K_m_[side]);
  }
  if (elapsed >= config_.move_time_s + 0.3) Begin(Phase::kLength, in.t_s);
  return {};
}

// Along +X to the far end or the legs' reach; then the scan's result and the clamp.
ManipScan::PairMotion ManipScan::StepLength(const ControlInput& in, double elapsed) {
  Record(in, length_sweep_);
  const double x = std::min(length_end_x_m_, LengthStartX() + config_.length_speed_mps * elapsed);
  for (Vec3& c : c_K_m_) c.x() = x;
  if (x >= length_end_x_m_) {
    Finish();
    if (failure_[0] != '\0') BeginReturn(in);
    else BeginClamp(in);
  }
  return {};
}

void ManipScan::Record(const ControlInput& in, std::array<Sweep, 2>& sweeps) {
  const double period = params_.ir_sensors()->period_s;
  const long tick = static_cast<long>(std::floor(in.t_s / period + 1e-9));
  if (tick == last_tick_) return;   // the sensor holds its reading until its next period
  last_tick_ = tick;
  for (int side = 0; side < 2; ++side) {
    Sweep& w = sweeps[side];
    if (w.n >= kMaxSamples) continue;
    const int limb = limbs_[side];
    Vec3 p_B, d_B;
    RayInBody(limb, in.sensors->q_rad.segment<3>(3 * limb), in.sensors->tool_rad[limb], &p_B, &d_B);
    task::RangeSample& s = w.s[w.n++];
    s.p_KS_m = R_MB_ * (p_B - p_BM_m_);
    s.d_K = R_MB_ * d_B;
    s.range_m = in.sensors->ir_range_m[limb];
    s.valid = std::isfinite(s.range_m) && s.range_m >= 0.0;
    ++count_[side];
  }
}

void ManipScan::Finish() {
  const auto span = [](const Sweep& w) { return std::span<const task::RangeSample>(w.s.data(), w.n); };
  width_ = task::EstimateWidth(span(width_sweep_[0]), span(width_sweep_[1]), scan_params_);
  if (width_.status == task::ScanStatus::kOk) {
    // The top: both sides' edges, averaged where both found it.
    const task::EdgeScan l = task::FindFaceEdge(span(rise_sweep_[0]), width_.left_face_y_m, 2, true, scan_params_);
    const task::EdgeScan r = task::FindFaceEdge(span(rise_sweep_[1]), width_.right_face_y_m, 2, true, scan_params_);
    top_ = l.status == task::ScanStatus::kOk ? l : r;
    if (l.status == task::ScanStatus::kOk && r.status == task::ScanStatus::kOk) top_.edge_m = 0.5 * (l.edge_m + r.edge_m);
    // Near and far ends along X, from the left sensor (the right one where the left saw none).
    for (int side = 0; side < 2; ++side) {
      const Sweep& w = length_sweep_[side];
      const double face_y = side == 0 ? width_.left_face_y_m : width_.right_face_y_m;
      const task::EdgeScan n = task::FindFaceEdge(span(w), face_y, 0, false, scan_params_);
      if (n.status != task::ScanStatus::kOk) continue;
      near_ = n;
      far_ = task::FindFaceEdge(span(w).subspan(n.last_hit), face_y, 0, true, scan_params_);
      break;
    }
  }
  result_ = task::CombineScan(width_, top_, near_, far_);
  if (!result_.measured[0] && task::DeduceFromKnownSizes(kKnownSizes, config_.known_size_tol_m, &result_) &&
      near_.status == task::ScanStatus::kOk)
    result_.centre_K_m.x() = near_.edge_m + 0.5 * result_.size_m.x();   // from the near end
  if (!result_.measured[1]) failure_ = "the scan did not see both clamped faces";
}

}  // namespace alphred
