#pragma once
// Units of the plant (the thesis' own units): length in inches, force in pounds
// (lbf), moment in inch-pounds, angle in radians, time in seconds. Mass enters only as inertia
// in lb·in·s² (weight / 386.09 in/s²). Every quantity in host_sim/plant is in these units unless
// its name says otherwise (…_deg, …_counts, …_volts).

namespace mitpar::plant {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGravity = 386.088;  // in/s², converts weight (lb) to mass (lb·s²/in)

constexpr double deg_to_rad(double deg) {
    return deg * kPi / 180.0;
}
constexpr double rad_to_deg(double rad) {
    return rad * 180.0 / kPi;
}

}  // namespace mitpar::plant
