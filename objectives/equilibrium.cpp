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

// The elastic share of a load the contacts hold in more ways than one: of the forces lambda >= 0
// with C lambda = d, the one of least sum of squares (primal active set, Nocedal and Wright,
// Numerical Optimization, 16.5), from a feasible start. With the link rigid and every contact
// equally stiff, a joint that touches without gaps takes this share: the least complementary
// energy (Castigliano), sum lambda_i^2 / (2k). The solution is unique, so it moves continuously
// with the geometry, where NNLS's vertex jumps between contacts at a tie (docs/model.md section 7).
Eigen::VectorXd elastic_share(const Eigen::MatrixXd& C, const Eigen::VectorXd& d, Eigen::VectorXd lambda) {
  const int n = static_cast<int>(C.cols());
  std::vector<bool> fixed(n);  // the working set: forces held at 0
  for (int k = 0; k < n; ++k) {
    fixed[k] = !(lambda[k] > 0.0);
    if (fixed[k]) lambda[k] = 0.0;
  }
  for (int iter = 0; iter < 10 * n + 20; ++iter) {
    std::vector<int> F;
    for (int k = 0; k < n; ++k)
      if (!fixed[k]) F.push_back(k);
    Eigen::MatrixXd CF(C.rows(), static_cast<int>(F.size()));
    for (std::size_t c = 0; c < F.size(); ++c) CF.col(static_cast<int>(c)) = C.col(F[c]);
    // The least-squares forces on the free contacts that balance d: CF^T y, CF CF^T y = d.
    const Eigen::VectorXd y = (CF * CF.transpose()).completeOrthogonalDecomposition().solve(d);
    const Eigen::VectorXd target = CF.transpose() * y;
    double step2 = 0.0, size2 = 1.0;
    for (std::size_t c = 0; c < F.size(); ++c) {
      step2 += (target[c] - lambda[F[c]]) * (target[c] - lambda[F[c]]);
      size2 += lambda[F[c]] * lambda[F[c]];
    }
    if (step2 <= 1e-24 * size2) {
      // At the free contacts' optimum: a held contact that would push (c_k . y > 0) is let go.
      int release = -1;
      double most = 1e-12 * std::sqrt(size2) * (1.0 + C.norm());
      for (int k = 0; k < n; ++k)
        if (fixed[k] && C.col(k).dot(y) > most) {
          most = C.col(k).dot(y);
          release = k;
        }
      if (release < 0) break;
      fixed[release] = false;
      continue;
    }
    // Towards the target, stopped where a force reaches 0 (that contact is then held at 0).
    double alpha = 1.0;
    int blocking = -1;
    for (std::size_t c = 0; c < F.size(); ++c) {
      const double p = target[c] - lambda[F[c]];
      if (p < 0.0 && -lambda[F[c]] / p < alpha) {
        alpha = -lambda[F[c]] / p;
        blocking = F[c];
      }
    }
    for (std::size_t c = 0; c < F.size(); ++c) lambda[F[c]] += alpha * (target[c] - lambda[F[c]]);
    if (blocking >= 0) {
      fixed[blocking] = true;
      lambda[blocking] = 0.0;
    }
  }
  return lambda;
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
    // Every wall the circle touches, not only the nearest: one wedged in a corner (at the
    // transition, where channel 1's floor meets channel 2's wall) presses on both, and which of
    // the two is nearer by a rounding error must not decide what it can bear. A foot shared by two
    // pieces (a vertex) is one touch.
    const Vec2 p = contact_world(c, q);
    const std::size_t first = out.size();
    for (const Wall& w : j.walls)
      for (std::size_t e = 0; e < w.edge_count(); ++e) {
        const PiecePoint r = closest_on_piece(p, w.piece(e));  // an arc's foot is on the arc
        if (!(r.distance > 0.0)) continue;
        const Vec2 n = (1.0 / r.distance) * (p - r.point);
        const double reach = support_distance(c.shape, q.psi, -1.0 * n);
        // Touching: the center is the shape's reach toward the wall away from it.
        if (r.distance - reach > contact_tol) continue;
        bool same = false;
        for (std::size_t k = first; k < out.size() && !same; ++k) same = dot(out[k].normal, n) > 1.0 - 1e-9;
        if (!same) out.push_back({i, n, p - ref, reach});
      }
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
  Eigen::VectorXd x = nnls(A, b);
  const double scale = std::max(1.0, b.norm());
  res.residual = (A * x - b).norm() / scale;
  res.carried = res.residual < 1e-6;
  res.indeterminate = res.active + 1 > 3;
  if (res.carried && res.indeterminate) {
    // The elastic share: the actuator free along t, so the balance across t (its normal in the
    // plane, and the moment) is what the contacts must meet.
    Eigen::MatrixXd P(2, 3);
    P << -t.y, t.x, 0.0, 0.0, 0.0, 1.0;
    const Eigen::VectorXd lambda = elastic_share(P * A.leftCols(res.active), P * b, x.head(res.active));
    const Eigen::Vector3d rest = b - A.leftCols(res.active) * lambda;
    const double mu = t.x * rest[0] + t.y * rest[1];
    const double residual = (rest - mu * Eigen::Vector3d(t.x, t.y, 0.0)).norm() / scale;
    if (residual < 1e-6) {  // else NNLS's, which balances it
      x.head(res.active) = lambda;
      x[res.active] = std::max(mu, 0.0);
      x[res.active + 1] = std::max(-mu, 0.0);
      res.residual = residual;
    }
  }
  res.touching_force.assign(x.data(), x.data() + res.active);
  for (int k = 0; k < res.active; ++k) res.force[idx[k]] += x[k];
  res.actuator = x[res.active] - x[res.active + 1];
  return res;
}

}  // namespace vj
