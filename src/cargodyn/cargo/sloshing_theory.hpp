// Linear sloshing theory for the equivalent mechanical model of a liquid: the first modes of a
// rectangular tank (potential flow, exact) and the transverse mode of a horizontal circular
// cylinder (Ritz solution), as a spring-mass per mode. Reference: docs/models/reduced_liquid.md
// (Abramson, NASA SP-106, 1966, ch. 6; Dodge, SwRI 2000, ch. 3; Budiansky 1960; McIver 1989).
//
// A mode is a point mass m_n that moves along one horizontal tank axis relative to the tank, on a
// spring of stiffness m_n w_n^2, at the height h_n above the liquid's centre of gravity. Its
// weight acts where the mass is, so the moment of a displaced mass is part of the model (the
// heights below are the ones that go with that: the potential-flow wall and floor pressures of
// the mode have the same force and moment).
#pragma once

#include "cargodyn/cargo/reduced_parameters.hpp"

#include <vector>

namespace cargodyn::cargo {

/// The first `modes` antisymmetric modes of liquid of mass `mass` [kg] and depth `depth` [m] in
/// a rectangular tank of length `length` [m] along the excitation, gravity `g` [m/s^2]. With
/// k_n = (2n-1) pi / L: w_n^2 = g k_n tanh(k_n h), m_n / m = 8 tanh(k_n h) / ((2n-1)^3 pi^3 h / L),
/// h_n = h/2 - (2 / k_n) tanh(k_n h / 2). Under a steady acceleration a the masses move by
/// a / w_n^2 and their static moment sum m_n / w_n^2 tends to m L^2 / (12 h g), the moment of
/// the surface tilted by a/g: 98.6 % of it with one mode (96 / pi^4, whatever the depth), 99.8 %
/// with two.
std::vector<SloshMode> rectangular_tank_modes(double length, double depth, double mass, int modes,
                                              double g);

/// The transverse (first) mode of liquid of mass `mass` in a horizontal circular cylinder of
/// radius `radius` [m] filled to depth `depth` [m]: w_1^2 R / g and m_1 / m interpolated
/// (linearly in h/D) in the Ritz values at h/D = 0.2 ... 0.8 (Budiansky 1960, McIver 1989).
/// The mode is the pendulum hinged on the tank axis, of length g / w_1^2, written as the
/// spring-mass at its bob: h_1 = (axis height above the liquid's centre) - g / w_1^2.
/// Throws ScenarioError outside h/D in [0.2, 0.8], where the table gives nothing, unless
/// `extrapolate` (a fit's starting guess only): then the table's end segments go on linearly.
SloshMode circular_cylinder_transverse_mode(double radius, double depth, double mass, double g,
                                            bool extrapolate = false);

/// The first `modes` longitudinal modes of a horizontal circular cylinder compartment of
/// `length` [m] along its axis, filled to `depth`: an approximation, the rectangular tank's modes
/// for the equivalent depth h_e = A / b (section area A of the liquid over the free surface's
/// width b, the shallow-water wave speed's depth), the heights moved to the segment's centre.
/// No closed theory exists; a fitted model (cargodyn fit-reduced) replaces it.
std::vector<SloshMode> circular_cylinder_longitudinal_modes(double radius, double length, double depth,
                                                            double mass, int modes, double g);

/// The fill depth [m] of a horizontal circular cylinder of `radius` whose liquid takes the area
/// fraction `fill` in (0, 1) of the section.
double circular_fill_depth(double radius, double fill);

/// Height of the centre of a circular segment of depth `depth` below the circle's centre [m]
/// (positive: below the axis).
double circular_segment_centre_depth(double radius, double depth);

}  // namespace cargodyn::cargo
