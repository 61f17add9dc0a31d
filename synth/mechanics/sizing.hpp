// From loads to contact sizes (docs/model.md section 7): the peak normal force of each contact over
// poses along the desired path and over the load cases, the Hertz line-contact pressure it makes,
// and the smallest radius that keeps that pressure and the pin's shear stress within the
// allowables.
#pragma once
#include <string>
#include <vector>

#include "objectives/joint.hpp"
#include "synth/spec/spec.hpp"

namespace vj {

// Effective modulus of two bodies in contact: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 [MPa].
double effective_modulus(const Material& a, const Material& b);
// Peak Hertz pressure of a cylinder of radius R [mm] on a flat, line load F' [N/mm]:
// p_max = sqrt(F' E* / (pi R)) [MPa] (Johnson, Contact Mechanics, eq. 4.45).
double hertz_line_pressure(double load_per_length, double e_star, double radius);
// Half-width of that contact, b = sqrt(4 F' R / (pi E*)) [mm].
double hertz_half_width(double load_per_length, double e_star, double radius);
// Smallest radius for a peak contact force F [N]: Hertz within the allowable pressure (the lower
// of pin's and link's), and pin shear F / (pi R^2) within the pin's allowable shear.
double min_radius_for_force(double force, const Spec& s);

// What one contact bears over the poses and load cases, and what that asks of its size. A circle
// meets a flat wall by Hertz at its radius. A rounded polygon (geometry/wall_touch.hpp) meets it at
// a rounded corner, by Hertz at its rounding radius, or along a flat face pressed flat on the
// wall, which spreads its load over the length they overlap: pressure F / (length x thickness).
// Its pin shears over its section (geometry/wall_touch.hpp, section_area).
struct ContactLoad {
  std::string name;
  double peak_force = 0.0;            // the contact's whole normal force, its largest [N]
  double peak_pressure = 0.0;         // the larger of the two below [MPa]
  double peak_hertz_pressure = 0.0;   // Hertz at the circle, or at the most loaded rounded corner [MPa]
                                      // (0 for radius or rounding 0: a point contact is not rated)
  double peak_face_pressure = 0.0;    // a flat face's load over its length and the thickness [MPa]
  double face_length = 0.0;           // the length of the face at that pressure [mm] (0: no face bore load)
  double peak_shear = 0.0;            // pin shear, peak_force over the section [MPa]
  double min_radius = 0.0;            // the least radius (circle) or rounding radius (rounded polygon)
                                      // its loads allow: Hertz at it, and the pin's shear [mm]
  std::string governs;                // the check nearest its allowable: "hertz", "face_pressure" or
                                      // "shear" ("" when the contact bears no load)
  std::string worst_case;             // load case of the peak force
};

struct LoadReport {
  std::vector<ContactLoad> contacts;
  int settled = 0;                  // poses where the link moves (turns, shifts) before it bears
                                    // some load case: checked where that case takes it
  bool carried = true;              // every case carried at every pose sampled
  std::string failure;              // the first case and pose that was not, said for people
  std::string failed_case;          // that case's name
  double shortfall = 0.0;           // the largest unbalanced share of a load case over the poses
                                    // (equilibrium residual, relative to the load's size; 0 when
                                    // carried): how far from carried, for the search's violation
  bool indeterminate = false;       // some pose statically indeterminate (see equilibrium.hpp)
  int poses = 0;
};

// Samples `n` poses along the desired path over the joint's window. Where the link is free to
// move at a pose (`profile`, the slice evaluation, shows it turn by more than 1e-8 rad or shift
// near there), each load case is checked where it takes the link (synth/mechanics/settled_pose.hpp),
// not at the desired pose: a case that turns it to the rotation limit, or moves it off, is not
// carried. Without a profile the loads are taken at the desired poses, as given.
struct Evaluation;
LoadReport analyse_loads(const Joint& j, const Spec& s, const Evaluation* profile, int n = 25);

}  // namespace vj
