#pragma once
// The deck's unit system (card A.3) and its factors to SI. ATB itself only echoes the A.3 names
// and computes in whatever consistent system the deck uses; the names tell the converter which
// one that is: length IN./FT./M./CM./MM., force LB./N./KN., time SEC./MSEC. (case and a trailing
// dot do not matter). Angles on cards are degrees. Weights become masses through the deck's G.

#include "deck/deck.h"

namespace atb::deck {

class DeckUnits {
public:
    // Throws InputError at card A.3 for a unit name it does not know.
    explicit DeckUnits(const ACards& a);

    double length() const { return m_length_m; }
    double force() const { return m_force_N; }
    double time() const { return m_time_s; }
    double torque() const { return m_force_N * m_length_m; }
    double velocity() const { return m_length_m / m_time_s; }
    double acceleration() const { return m_length_m / (m_time_s * m_time_s); }
    // 1 g of the deck (A.3 G, or |GRAVTY|) in m/s^2.
    double getG() const { return m_g_deck * acceleration(); }
    // mass = WEIGHT / G, in kg.
    double calcMass(double weight) const { return weight * m_force_N / getG(); }
    // PHI in force * time^2 * length -> kg m^2.
    double inertia() const { return m_force_N * m_time_s * m_time_s * m_length_m; }
    // B.4 K_n in torque / deg^n -> N m / rad^n.
    double springPerDegree(int power) const;
    // B.5 C_v in torque * time / deg -> N m s / rad.
    double viscousPerDegree() const;
    // deg/time -> rad/s.
    double angularVelocityFromDegrees() const;

private:
    double m_length_m = 1, m_force_N = 1, m_time_s = 1;
    double m_g_deck = 1;  // in deck length / time^2
};

// Degrees -> radians.
double toRadians(double degrees);
Vector3 toRadians(const Vector3& degrees);

Vector3 scale(const Vector3& v, double factor);

}  // namespace atb::deck
