#include "objectives/equilibrium.hpp"

#include "geometry/wall_piece.hpp"

#include "objectives/work_meter.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "geometry/distance.hpp"
#include "geometry/wall_touch.hpp"

namespace vj {

namespace {

// Lawson-Hanson non-negative least squares: min |A x - b| subject to x >= 0.
Eigen::VectorXd nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(A.cols());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(n, false);
  const double tol = 1e-12 * (1.0 + A.norm() * b.norm());
  for (int outer = 0; outer < 3 * n + 10; ++outer) {
    const Eigen::VectorXd w = A.transpose() * (b - A * x);
    int best = -1;
    for (int k = 0; k < n; ++k)
      if (!passive[k] && w[k] > tol && (best < 0 || w[k] > w[best])) best = k;
    if (best < 0) break;
    passive[best] = true;
    for (int inner = 0; inner < 3 * n + 10; ++inner) {
      std::vector<int> P;
      for (int k = 0; k < n; ++k)
        if (passive[k]) P.push_back(k);
      Eigen::MatrixXd Ap(A.rows(), P.size());
      for (std::size_t c = 0; c < P.size(); ++c) Ap.col(c) = A.col(P[c]);
      const Eigen::VectorXd z = Ap.completeOrthogonalDecomposition().solve(b);
      bool ok = true;
      for (std::size_t c = 0; c < P.size(); ++c) ok = ok && z[c] > 0.0;
      if (ok) {
        x.setZero();
        for (std::size_t c = 0; c < P.size(); ++c) x[P[c]] = z[c];
        break;
      }
      double alpha = 1.0;
      for (std::size_t c = 0; c < P.size(); ++c)
        if (z[c] <= 0.0) alpha = std::min(alpha, x[P[c]] / (x[P[c]] - z[c]));
      for (std::size_t c = 0; c < P.size(); ++c) x[P[c]] += alpha * (z[c] - x[P[c]]);
      for (std::size_t c = 0; c < P.size(); ++c)
        if (x[P[c]] <= 1e-15) { passive[P[c]] = false; x[P[c]] = 0.0; }
    }
  }
  return x;
}

}  // namespace

std::vector<double> nonnegative_least_squares(const std::vector<std::array<double, 3>>& columns, const std::array<double, 3>& b) {
  Eigen::MatrixXd A(3, static_cast<int>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c) A.col(static_cast<int>(c)) << columns[c][0], columns[c][1], columns[c][2];
  const Eigen::VectorXd x = nnls(A, Eigen::Vector3d(b[0], b[1], b[2]));
  return std::vector<double>(x.data(), x.data() + x.size());
}

namespace {

// A rounded polygon's touches on every wall edge (geometry/wall_touch.hpp).
void touching_points(const Joint& j, std::size_t i, const Pose& q, double contact_tol, std::vector<TouchingContact>& out) {
  const Contact& c = j.contacts[i];
  charge_work(wall_edges(j.walls) * shape_work_factor(c.shape));
  const Vec2 ref{q.x, q.y}, center = contact_world(c, q);
  std::vector<WallTouch> touches;
  for (const Wall& w : j.walls)
    for (std::size_t e = 0; e < w.edge_count(); ++e) {
      require_straight(w.piece(e));
      touch_wall_edge(c.shape, center, q.psi, w.edge_start(e), w.edge_end(e), contact_tol, touches);
    }
  for (const WallTouch& t : touches) out.push_back({i, t.normal, t.center - ref, t.reach, t.edge_a, t.edge_b});
}

}  // namespace

std::vector<TouchingContact> touching_contacts(const Joint& j, const Pose& q, double contact_tol) {
  std::vector<TouchingContact> out;
  const Vec2 ref{q.x, q.y};
  const long long edges = wall_edges(j.walls);
  for (std::size_t i = 0; i < j.contacts.size(); ++i) {
    const Contact& c = j.contacts[i];
    if (!std::holds_alternative<Circle>(c.shape)) {
      touching_points(j, i, q, contact_tol, out);
      continue;
    }
    charge_work(edges);
    const Vec2 p = contact_world(c, q);
    Vec2 best_n{0, 0};
    double best = kInf;
    for (const Wall& w : j.walls)
      for (std::size_t e = 0; e < w.edge_count(); ++e) {
        const PiecePoint r = closest_on_piece(p, w.piece(e));  // an arc's foot is on the arc
        if (r.distance < best) {
          best = r.distance;
          best_n = r.distance > 0.0 ? (1.0 / r.distance) * (p - r.point) : Vec2{0, 0};
        }
      }
    // Touching: the center is the shape's reach toward the wall away from it.
    if (best - support_distance(c.shape, q.psi, -1.0 * best_n) <= contact_tol && norm(best_n) > 0.5)
      out.push_back({i, best_n, p - ref, support_distance(c.shape, q.psi, -1.0 * best_n)});
  }
  return out;
}

EquilibriumResult solve_equilibrium(const Joint& j, const Pose& q, Vec2 force, double moment, Vec2 point,
                                    double contact_tol) {
  EquilibriumResult res;
  res.force.assign(j.contacts.size(), 0.0);
  const Vec2 ref{q.x, q.y};
  charge_work(kEquilibriumWork);
  res.touching = touching_contacts(j, q, contact_tol);
  std::vector<int> idx;
  std::vector<Vec2> normals, arms;
  for (const TouchingContact& t : res.touching) {
    idx.push_back(static_cast<int>(t.index));
    normals.push_back(t.normal);
    arms.push_back(t.arm);
  }
  res.active = static_cast<int>(idx.size());
  const Vec2 t = q.x <= 0.0 ? Vec2{1.0, 0.0} : Vec2{std::cos(j.theta), std::sin(j.theta)};
  const int n = res.active + 2;  // lambdas, mu+, mu-
  Eigen::MatrixXd A(3, n);
  for (int k = 0; k < res.active; ++k) A.col(k) << normals[k].x, normals[k].y, cross(arms[k], normals[k]);
  A.col(res.active) << t.x, t.y, 0.0;
  A.col(res.active + 1) << -t.x, -t.y, 0.0;
  const Vec2 load_at = contact_world(Contact{"load", point, 0.0}, q);
  Eigen::Vector3d b(-force.x, -force.y, -(cross(load_at - ref, force) + moment));
  const Eigen::VectorXd x = nnls(A, b);
  res.touching_force.assign(x.data(), x.data() + res.active);
  for (int k = 0; k < res.active; ++k) res.force[idx[k]] += x[k];
  res.actuator = x[res.active] - x[res.active + 1];
  const double scale = std::max(1.0, b.norm());
  res.residual = (A * x - b).norm() / scale;
  res.carried = res.residual < 1e-6;
  res.indeterminate = res.active + 1 > 3;
  return res;
}

}  // namespace vj
