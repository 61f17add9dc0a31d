// Quasi-static equilibrium of the moving link at a pose (docs/model.md section 7): the non-negative
// contact normal forces that, with the actuator's force along the path, balance a load.
// Unknowns: lambda_i >= 0 for every contact touching a wall (normal from the wall to the contact
// center), and the actuator's force mu t along the path direction t, of either sign. Three
// equations (forces x, y and the moment about the reference point). Solved by non-negative least
// squares (Lawson-Hanson, on Eigen), which says whether the load is carried. With more than three
// unknowns the joint is statically indeterminate, and statics alone cannot say how the contacts
// share the load; the share reported is the elastic one, as equally stiff contacts on a rigid link
// take it: the least sum of squared forces among those that balance the load (the least
// complementary energy). It is unique, so it moves continuously with the geometry; NNLS's own
// answer, a vertex with as few loaded contacts as the load needs, jumped from one pair of
// contacts to another at ties (docs/model.md section 7, "Sharing a load").
#pragma once
#include <array>
#include <vector>

#include "objectives/joint.hpp"

namespace vj {

// A point where a contact touches a wall at pose q: the contact's index, the unit normal from the
// wall toward the contact, the arm from the reference point to the center of the disk that touches
// there (the circle's center, or a point of a rounded polygon's outline pieces: its line of action),
// and that disk's radius, the reach from there to the wall (world frame). A circle touches each wall
// piece within contact_tol (one in a corner touches both walls; a foot two pieces share is one
// touch); a rounded polygon at every point geometry/wall_touch.hpp finds, on
// every wall: a flat face on a flat wall at the two ends of where they overlap, so that it bears a
// moment as a face does. edge_a, edge_b: the polygon edges the point lies on (-1: none).
struct TouchingContact {
  std::size_t index = 0;
  Vec2 normal, arm;
  double reach = 0.0;
  int edge_a = -1, edge_b = -1;
};
struct EquilibriumResult {
  std::vector<double> force;  // per contact (all contacts, 0 if not touching) [load unit]
  double actuator = 0.0;      // the actuator's force along the path [load unit]
  double residual = 0.0;      // |unbalanced force and moment| after the solve, relative to the load's size
  bool carried = false;       // residual below 1e-6: the contacts and the actuator hold the load
  bool indeterminate = false; // more unknowns than equations
  int active = 0;             // touching points (one per touching circle)
  std::vector<TouchingContact> touching;  // those points
  std::vector<double> touching_force;     // the normal force at each [N]; force[i] is contact i's sum
};

// The points at which the contacts' shapes come within contact_tol [length] of a wall at q.
std::vector<TouchingContact> touching_contacts(const Joint& j, const Pose& q, double contact_tol);

// Non-negative least squares (Lawson-Hanson): x >= 0 minimizing |A x - b|; A is 3 x n.
std::vector<double> nonnegative_least_squares(const std::vector<std::array<double, 3>>& columns, const std::array<double, 3>& b);

// force: world frame; moment: counter-clockwise about `point` (moving frame, at pose q).
EquilibriumResult solve_equilibrium(const Joint& j, const Pose& q, Vec2 force, double moment, Vec2 point,
                                    double contact_tol);

}  // namespace vj
