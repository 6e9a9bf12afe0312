// The cart-table model of walking (Kajita et al. 2003, "Biped walking pattern generation by using
// preview control of zero-moment point"), with the whole body's angular momentum: the floor's
// centre of pressure p of a body whose centre of mass c moves with acceleration c'' and whose
// angular momentum about c changes at the rate L' is (moments about p, no horizontal moment at
// the floor)
//
//   p_x = c_x - c_z c''_x / (c''_z + g) - L'_y / (m (c''_z + g)).
//
// Given p (under the feet), c_z, c''_z and L'_y, the forward CM path that produces p solves
// c_x - h c''_x = q with h = c_z / (c''_z + g) and q = p_x + L'_y / (m (c''_z + g)): an unstable
// equation whose one periodic solution is found harmonic by harmonic over a gait cycle.
#pragma once

#include <vector>

namespace kw {

// One gait cycle of samples, frame k at time k * dt, k = 0 .. n-1; the next cycle repeats it
// advanced by `advance` along the axis.
struct CartTableCycle {
  double dt = 1.0 / 30;                       // s between samples
  double advance = 0.0;                       // m: the path at k + n is the path at k plus this
  std::vector<double> cop;                    // desired centre of pressure along the axis, m
  std::vector<double> height;                 // CM height above the floor, m
  std::vector<double> vertical_acceleration;  // c''_z, m/s^2
  std::vector<double> moment_rate;  // L' about the CM's horizontal axis normal to the axis,
                                    // divided by the mass (m^2/s^2), signed so that a positive
                                    // value moves p forward; empty: none
};

struct CartTableOptions {
  int iterations = 30;  // fixed-point passes for the varying height / (c''_z + g)
};

// The CM path along the axis, n samples, whose cart-table centre of pressure (with the discrete
// second differences of the samples, as reference_dynamics measures it) is `cop`.
std::vector<double> solve_cart_table(const CartTableCycle& cycle,
                                     const CartTableOptions& options = {});

// The cart-table centre of pressure of a CM path over one cycle (the inverse of
// solve_cart_table; for tests and diagnostics).
std::vector<double> cart_table_cop(const CartTableCycle& cycle, const std::vector<double>& cm);

}  // namespace kw
