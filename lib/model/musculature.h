#pragma once
// Muscles as plain data: path points on segments and the Freivalds/Hatze parameters, in SI.

#include <optional>
#include <string>
#include <vector>

#include "model/muscle_variant.h"
#include "model/vector3.h"

namespace atb {

// The shortest rest length a muscle may have (given, or its path length in the posture): a
// shorter one is an input error, not a muscle (its strains, and so its forces, would blow up).
constexpr double kMinRestLength_m = 1e-3;

// The F.8.C card's motor-unit parameters, as the user gives them (percent and seconds).
struct MotorUnitSettings {
    double ftyp1_percent = 50;  // FTYP1: share of Type I (slow) motor units
    double fmu_percent = 100;   // FMU: share of motor units recruited (the command)
    double rectim_s = 0.1;      // RECTIM: time to recruit 100 % of the units
    double del_s = 0;           // DEL: delay before recruitment starts
};

// A point fixed in a segment frame. The segment name "ground" fixes it in Ground.
struct PathPoint {
    std::string segment;
    Vector3 p_S_m{};
};

// The side of the body a muscle file's points are published for, or a muscle is simulated on.
enum class Side { Right, Left };

struct MuscleSpec {
    std::string id;       // <muscle>[_<section>]_<r|l>, e.g. biceps_brachii_short_head_r
    std::string muscle;   // e.g. biceps_brachii
    std::string section;  // e.g. short_head; may be empty
    std::string side;     // "r" or "l"
    std::string group;    // functional group for reciprocal inhibition, e.g. elbow_flexors
    std::string region;   // musculature file region, e.g. elbow
    double fscale_N = 0;  // FSCALE: maximum isometric force
    // A multiplier on FSCALE set through muscle_parameters (layered like the others); the loader
    // folds it into fscale_N once every layer is applied, so it is 1 afterwards.
    double fscale_factor = 1;
    std::vector<PathPoint> path;  // origin, via points, insertion
    MotorUnitSettings motor_units;
    MuscleVariant variant = MuscleVariant::Freivalds;
    std::optional<double> rest_length_m;  // default: path length in the initial posture
    std::optional<double> pre_strain;     // e' : l0 = l_initial / (1 + e')
    bool start_recruited = false;  // start at the steady state of the command instead of at rest
    std::optional<double> latch_release_s;  // clasp-knife latch release time; none = never
    double clasp_knife_rate_per_s = 50;     // F/FSCALE rise that trips the reflex (report IV.C)
    std::string note;                       // data caveats shown to the user
};

// A functional group whose voluntary recruitment inhibits the commands of its antagonists.
struct MuscleGroup {
    std::string name;
    std::vector<std::string> antagonists;
};

struct Musculature {
    std::vector<MuscleSpec> muscles;
    std::vector<MuscleGroup> groups;
};

}  // namespace atb
