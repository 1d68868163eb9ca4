#include "qp/stagewise_qp.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/check.h"
#include "core/config_error.h"

namespace alphred::qp {

void StagewiseQp::Resize(int nx_in, int horizon_in) {
  ALPHRED_CHECK(nx_in >= 0 && nx_in <= kMaxNx, "nx above kMaxNx");
  ALPHRED_CHECK(horizon_in >= 0 && horizon_in <= kMaxHorizon, "horizon above kMaxHorizon");
  nx = nx_in;
  horizon = horizon_in;
  x0.setZero(nx);
}

void StagewiseQp::ResizeStage(int k, int nu, int ng) {
  ALPHRED_CHECK(k >= 0 && k < horizon, "stage index outside the horizon");
  ALPHRED_CHECK(nu >= 0 && nu <= kMaxNu && ng >= 0 && ng <= kMaxNg, "stage size above capacity");
  QpStage& s = stages[k];
  s.A.setZero(nx, nx);
  s.B.setZero(nx, nu);
  s.b.setZero(nx);
  s.Q.setZero(nx, nx);
  s.q.setZero(nx);
  s.R.setZero(nu, nu);
  s.r.setZero(nu);
  s.lbu.setConstant(nu, -kInf);
  s.ubu.setConstant(nu, kInf);
  s.D.setZero(ng, nu);
  s.d.setZero(ng);
}

int StagewiseQp::TotalInputs() const {
  int n = 0;
  for (int k = 0; k < horizon; ++k) n += stages[k].nu();
  return n;
}

void StagewiseSolution::Resize(const StagewiseQp& qp) {
  x[0] = qp.x0;
  for (int k = 0; k < qp.horizon; ++k) {
    const QpStage& s = qp.stages[k];
    x[k + 1].setZero(qp.nx);
    u[k].setZero(s.nu());
    pi[k].setZero(qp.nx);
    lam_lbu[k].setZero(s.nu());
    lam_ubu[k].setZero(s.nu());
    lam_d[k].setZero(s.ng());
  }
}

namespace {

template <class M>
bool AllFinite(const M& m) {
  return m.allFinite();
}

std::string StageKey(int k, const char* field) {
  return "stage " + std::to_string(k) + ": " + field;
}

}  // namespace

void ValidateStagewiseQp(const StagewiseQp& qp, const std::string& where) {
  if (qp.nx < 0 || qp.nx > kMaxNx) throw ConfigError(where, "nx", "must be in [0, 13]");
  if (qp.horizon < 0 || qp.horizon > kMaxHorizon) {
    throw ConfigError(where, "horizon", "must be in [0, " + std::to_string(kMaxHorizon) + "]");
  }
  if (qp.x0.size() != qp.nx || !AllFinite(qp.x0)) {
    throw ConfigError(where, "x0", "must have nx finite entries");
  }
  for (int k = 0; k < qp.horizon; ++k) {
    const QpStage& s = qp.stages[k];
    const int nx = qp.nx, nu = s.nu(), ng = s.ng();
    auto need = [&](bool ok, const char* field) {
      if (!ok) throw ConfigError(where, StageKey(k, field), "wrong size or non-finite entries");
    };
    need(s.A.rows() == nx && s.A.cols() == nx && AllFinite(s.A), "A");
    need(s.B.rows() == nx && AllFinite(s.B), "B");
    need(s.b.size() == nx && AllFinite(s.b), "b");
    need(s.Q.rows() == nx && s.Q.cols() == nx && AllFinite(s.Q), "Q");
    need(s.q.size() == nx && AllFinite(s.q), "q");
    need(s.R.rows() == nu && s.R.cols() == nu && AllFinite(s.R), "R");
    need(s.r.size() == nu && AllFinite(s.r), "r");
    need(s.lbu.size() == nu && !s.lbu.array().isNaN().any() && (s.lbu.array() < kInf).all(),
         "lbu");
    need(s.ubu.size() == nu && !s.ubu.array().isNaN().any() && (s.ubu.array() > -kInf).all(),
         "ubu");
    need(s.D.cols() == nu && AllFinite(s.D), "D");
    need(s.d.size() == ng && !s.d.array().isNaN().any() && (s.d.array() > -kInf).all(), "d");
  }
}

double StagewiseObjective(const StagewiseQp& qp, const StagewiseSolution& sol) {
  double j = 0.0;
  for (int k = 0; k < qp.horizon; ++k) {
    const QpStage& s = qp.stages[k];
    const auto& x = sol.x[k + 1];
    const auto& u = sol.u[k];
    j += 0.5 * x.dot(s.Q * x) + s.q.dot(x) + 0.5 * u.dot(s.R * u) + s.r.dot(u);
  }
  return j;
}

void Rollout(const StagewiseQp& qp, StagewiseSolution& sol) {
  sol.x[0] = qp.x0;
  for (int k = 0; k < qp.horizon; ++k) {
    const QpStage& s = qp.stages[k];
    sol.x[k + 1].noalias() = s.A * sol.x[k];
    sol.x[k + 1].noalias() += s.B * sol.u[k];
    sol.x[k + 1] += s.b;
  }
}

void ComputeCostates(const StagewiseQp& qp, StagewiseSolution& sol) {
  for (int k = qp.horizon - 1; k >= 0; --k) {
    const QpStage& s = qp.stages[k];
    sol.pi[k].noalias() = s.Q * sol.x[k + 1];
    sol.pi[k] += s.q;
    if (k + 1 < qp.horizon) sol.pi[k].noalias() += qp.stages[k + 1].A.transpose() * sol.pi[k + 1];
  }
}

KktResiduals EvaluateKkt(const StagewiseQp& qp, const StagewiseSolution& sol) {
  KktResiduals res;
  auto upd = [](double& acc, double v) { acc = std::max(acc, std::isnan(v) ? kInf : v); };
  for (int k = 0; k < qp.horizon; ++k) {
    const QpStage& s = qp.stages[k];
    const auto& u = sol.u[k];
    StateVector dyn = sol.x[k + 1] - s.A * sol.x[k] - s.B * u - s.b;
    upd(res.dynamics, dyn.size() ? dyn.cwiseAbs().maxCoeff() : 0.0);

    // dL/du_k = R u + r + B' pi_k + lam_ubu - lam_lbu + D' lam_d.
    InputVector gu = s.R * u + s.r + s.B.transpose() * sol.pi[k] + sol.lam_ubu[k] -
                     sol.lam_lbu[k] + s.D.transpose() * sol.lam_d[k];
    upd(res.stationarity, gu.size() ? gu.cwiseAbs().maxCoeff() : 0.0);
    // dL/dx_{k+1} = Q x + q - pi_k + A_{k+1}' pi_{k+1}.
    StateVector gx = s.Q * sol.x[k + 1] + s.q - sol.pi[k];
    if (k + 1 < qp.horizon) gx += qp.stages[k + 1].A.transpose() * sol.pi[k + 1];
    upd(res.stationarity, gx.size() ? gx.cwiseAbs().maxCoeff() : 0.0);

    for (int i = 0; i < s.nu(); ++i) {
      if (std::isfinite(s.lbu[i])) {
        upd(res.constraints, s.lbu[i] - u[i]);
        upd(res.complementarity, std::abs(sol.lam_lbu[k][i] * (u[i] - s.lbu[i])));
      } else {
        upd(res.complementarity, std::abs(sol.lam_lbu[k][i]));
      }
      if (std::isfinite(s.ubu[i])) {
        upd(res.constraints, u[i] - s.ubu[i]);
        upd(res.complementarity, std::abs(sol.lam_ubu[k][i] * (s.ubu[i] - u[i])));
      } else {
        upd(res.complementarity, std::abs(sol.lam_ubu[k][i]));
      }
      upd(res.dual_sign, -sol.lam_lbu[k][i]);
      upd(res.dual_sign, -sol.lam_ubu[k][i]);
    }
    for (int i = 0; i < s.ng(); ++i) {
      const double row = s.D.row(i).dot(u);
      if (std::isfinite(s.d[i])) {
        upd(res.constraints, row - s.d[i]);
        upd(res.complementarity, std::abs(sol.lam_d[k][i] * (s.d[i] - row)));
      } else {
        upd(res.complementarity, std::abs(sol.lam_d[k][i]));
      }
      upd(res.dual_sign, -sol.lam_d[k][i]);
    }
  }
  return res;
}

namespace {

void WriteNumber(std::ostream& os, double v) {
  if (std::isinf(v)) {
    os << (v > 0 ? " inf" : " -inf");
    return;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, " %.17g", v);
  os << buf;
}

template <class M>
void WriteMatrix(std::ostream& os, const char* name, const M& m) {
  os << name << ' ' << m.rows() << ' ' << m.cols();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) WriteNumber(os, m(i, j));
  }
  os << '\n';
}

constexpr const char* kHeader = "alphred_stagewise_qp 1";

class Reader {
 public:
  Reader(std::istream& is, const std::string& path) : is_(is), path_(path) {}

  std::string Word(const std::string& key) {
    std::string w;
    if (!(is_ >> w)) throw ConfigError(path_, key, "unexpected end of file");
    return w;
  }
  int Int(const std::string& key, int lo, int hi) {
    const std::string w = Word(key);
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(w.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || v < lo || v > hi) {
      throw ConfigError(path_, key, "expected an integer in [" + std::to_string(lo) + ", " +
                                        std::to_string(hi) + "], got '" + w + "'");
    }
    return static_cast<int>(v);
  }
  double Number(const std::string& key) {
    const std::string w = Word(key);
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (*end != '\0' || std::isnan(v)) {
      throw ConfigError(path_, key, "expected a number, got '" + w + "'");
    }
    return v;
  }
  template <class M>
  void Matrix(const std::string& key, Eigen::Index rows, Eigen::Index cols, M& m) {
    if (Word(key) != key.substr(key.rfind(' ') + 1)) {
      throw ConfigError(path_, key, "field name expected here");
    }
    const int r = Int(key + " rows", 0, 1000), c = Int(key + " cols", 0, 1000);
    if (r != rows || c != cols) {
      throw ConfigError(path_, key, "expected " + std::to_string(rows) + "x" +
                                        std::to_string(cols) + ", got " + std::to_string(r) +
                                        "x" + std::to_string(c));
    }
    for (Eigen::Index i = 0; i < rows; ++i) {
      for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = Number(key);
    }
  }

 private:
  std::istream& is_;
  const std::string& path_;
};

}  // namespace

void SaveStagewiseQp(const StagewiseQp& qp, const std::string& path) {
  std::ofstream os(path);
  if (!os) throw ConfigError(path, "", "cannot open for writing");
  os << kHeader << '\n' << "nx " << qp.nx << " horizon " << qp.horizon << '\n';
  WriteMatrix(os, "x0", qp.x0);
  for (int k = 0; k < qp.horizon; ++k) {
    const QpStage& s = qp.stages[k];
    os << "stage " << k << " nu " << s.nu() << " ng " << s.ng() << '\n';
    WriteMatrix(os, "A", s.A);
    WriteMatrix(os, "B", s.B);
    WriteMatrix(os, "b", s.b);
    WriteMatrix(os, "Q", s.Q);
    WriteMatrix(os, "q", s.q);
    WriteMatrix(os, "R", s.R);
    WriteMatrix(os, "r", s.r);
    WriteMatrix(os, "lbu", s.lbu);
    WriteMatrix(os, "ubu", s.ubu);
    WriteMatrix(os, "D", s.D);
    WriteMatrix(os, "d", s.d);
  }
  os.flush();
  if (!os) throw ConfigError(path, "", "write failed");
}

void LoadStagewiseQp(const std::string& path, StagewiseQp& qp) {
  std::ifstream is(path);
  if (!is) throw ConfigError(path, "", "cannot open for reading");
  std::string header;
  std::getline(is, header);
  if (header != kHeader) throw ConfigError(path, "header", "expected '" + std::string(kHeader) + "'");
  Reader rd(is, path);
  if (rd.Word("nx") != "nx") throw ConfigError(path, "nx", "field name expected here");
  const int nx = rd.Int("nx", 0, kMaxNx);
  if (rd.Word("horizon") != "horizon") throw ConfigError(path, "horizon", "field name expected");
  const int horizon = rd.Int("horizon", 0, kMaxHorizon);
  qp.Resize(nx, horizon);
  rd.Matrix("x0", nx, 1, qp.x0);
  for (int k = 0; k < horizon; ++k) {
    const std::string p = "stage " + std::to_string(k);
    if (rd.Word(p) != "stage" || rd.Int(p, k, k) != k || rd.Word(p + ": nu") != "nu") {
      throw ConfigError(path, p, "stage header expected");
    }
    const int nu = rd.Int(p + ": nu", 0, kMaxNu);
    if (rd.Word(p + ": ng") != "ng") throw ConfigError(path, p + ": ng", "field name expected");
    const int ng = rd.Int(p + ": ng", 0, kMaxNg);
    qp.ResizeStage(k, nu, ng);
    QpStage& s = qp.stages[k];
    rd.Matrix(p + ": A", nx, nx, s.A);
    rd.Matrix(p + ": B", nx, nu, s.B);
    rd.Matrix(p + ": b", nx, 1, s.b);
    rd.Matrix(p + ": Q", nx, nx, s.Q);
    rd.Matrix(p + ": q", nx, 1, s.q);
    rd.Matrix(p + ": R", nu, nu, s.R);
    rd.Matrix(p + ": r", nu, 1, s.r);
    rd.Matrix(p + ": lbu", nu, 1, s.lbu);
    rd.Matrix(p + ": ubu", nu, 1, s.ubu);
    rd.Matrix(p + ": D", ng, nu, s.D);
    rd.Matrix(p + ": d", ng, 1, s.d);
  }
  std::string extra;
  if (is >> extra) throw ConfigError(path, "end", "trailing content '" + extra + "'");
  ValidateStagewiseQp(qp, path);
}

}  // namespace alphred::qp
