// System identification of an equivalent mechanical model of sloshing (one spring-mass per mode)
// from the wall force and moment of a particle run, by variable projection (Golub & Pereyra 1973,
// SIAM J. Numer. Anal. 10:413; the model as in Abramson 1966, NASA SP-106, ch. 6).
#pragma once

#include <span>
#include <vector>

namespace cargodyn::cargo {

/// One run of one compartment along one horizontal tank direction e, uniformly sampled.
/// The liquid is taken to start from rest: every mode has q = q' = 0 at the first sample, so a
/// record cut out of the middle of a motion must begin while the liquid is still.
struct ModalRecord {
    double dt = 0.0;                   ///< sample interval [s]
    std::vector<double> acceleration;  ///< tank acceleration a(t) along e [m/s^2, tank frame]
    /// Sloshing part of the wall force along e: measured force minus the rigid-body force
    /// -m a(t) of the whole liquid [N].
    std::vector<double> force;
    /// Sloshing part of the moment about the liquid's centre of gravity, about the horizontal
    /// axis normal to e: +y for e = x, -x for e = y [N m]. Empty: no heights are fitted.
    std::vector<double> moment;
    double gravity = 9.80665;  ///< gravity magnitude g [m/s^2]
};

/// One identified mode: q'' + 2 zeta omega q' + omega^2 q = -a, force -m q'',
/// moment -height m q'' + m g q.
struct FittedMode {
    double frequency;      ///< natural angular frequency omega [rad/s]
    double damping_ratio;  ///< zeta [-], in (0, 0.5)
    double mass;           ///< sloshing mass m [kg]
    double height;         ///< of the mass above the centre of gravity [m]; NaN without moments
};

/// The identified modes and how much of the record they leave unexplained.
struct ModalFit {
    std::vector<FittedMode> modes;  ///< in the order of the initial frequencies
    double force_residual;          ///< RMS(force - model) / RMS(force) over all records [-]
    double moment_residual;         ///< the same for the moment [-]; NaN without moments
};

/// Fit one mode per entry of `initial_frequencies` [rad/s] (the theory's values start the search)
/// to `records` of the same compartment and direction, which share the parameters (a free decay
/// and a swept sine, say). Each mode's frequency is first scanned within +-30 % of its initial
/// value, then all frequencies and damping ratios are refined together by Levenberg-Marquardt;
/// the masses are a linear least-squares fit to the force and the heights to the moment.
/// Throws SimulationError for empty or inconsistent records, a mode above the Nyquist frequency,
/// a fit that does not converge, modes that cannot be told apart, or a negative mass.
ModalFit fit_modes(std::span<const ModalRecord> records,
                   std::span<const double> initial_frequencies);

}  // namespace cargodyn::cargo
