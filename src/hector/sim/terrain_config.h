// Terrain description of a scenario (YAML key `terrain`), plain data without MuJoCo so that
// scenario files can name it; sim/terrain.h turns it into a MuJoCo scene.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::sim {

/// Kind of ground (terrain.type): a flat floor, an up-plateau-down ramp, stacks of loose boards
/// across the path (slats), loose randomly placed slats, a tilting plate under one foot, or wet
/// grass (a low-friction, slightly soft floor with loose random slats on it).
enum class TerrainType { kFlat, kSlope, kSlats, kRandomSlats, kSeesaw, kWetGrass };
inline constexpr EnumName<TerrainType> kTerrainTypeNames[] = {
    {TerrainType::kFlat, "flat"},
    {TerrainType::kSlope, "slope"},
    {TerrainType::kSlats, "slats"},
    {TerrainType::kRandomSlats, "random_slats"},
    {TerrainType::kSeesaw, "seesaw"},
    {TerrainType::kWetGrass, "wet_grass"}};
/// Name table of TerrainType (common/visit.h).
constexpr std::span<const EnumName<TerrainType>> EnumNames(TerrainType) {
  return kTerrainTypeNames;
}

/// The foot standing on the seesaw plate (terrain.seesaw_side): left is +y, right is -y.
enum class SeesawSide { kLeft, kRight };
inline constexpr EnumName<SeesawSide> kSeesawSideNames[] = {{SeesawSide::kLeft, "left"},
                                                            {SeesawSide::kRight, "right"}};
/// Name table of SeesawSide (common/visit.h).
constexpr std::span<const EnumName<SeesawSide>> EnumNames(SeesawSide) { return kSeesawSideNames; }

/// Tilt axis of the seesaw plate (terrain.seesaw_axis): pitch about W y, roll about W x.
enum class SeesawAxis { kPitch, kRoll };
inline constexpr EnumName<SeesawAxis> kSeesawAxisNames[] = {{SeesawAxis::kPitch, "pitch"},
                                                            {SeesawAxis::kRoll, "roll"}};
/// Name table of SeesawAxis (common/visit.h).
constexpr std::span<const EnumName<SeesawAxis>> EnumNames(SeesawAxis) { return kSeesawAxisNames; }

/// Kind of scene object (terrain.objects[].type): a static table, or a conveyor (a plate on a
/// slide joint along W x, driven at a constant belt speed).
enum class SceneObjectType { kTable, kConveyor };
inline constexpr EnumName<SceneObjectType> kSceneObjectTypeNames[] = {
    {SceneObjectType::kTable, "table"}, {SceneObjectType::kConveyor, "conveyor"}};
/// Name table of SceneObjectType (common/visit.h).
constexpr std::span<const EnumName<SceneObjectType>> EnumNames(SceneObjectType) {
  return kSceneObjectTypeNames;
}

/// A scene object the payload experiments need (issue #15): a box, axis-aligned in W. Only
/// payloads touch it (its geom's contype/conaffinity bits leave the robot out: the hands reach
/// over the table without counting as a body contact, and the feet never step on it).
/// The conveyor is a plate on a slide joint along W x, driven by a velocity servo at `speed`
/// (an actuator with an affine bias, no control input), so what rests on it is carried by
/// friction at the belt speed: a mocap plate would move kinematically but contacts with mocap
/// bodies see no body velocity, so friction would not carry the load.
struct SceneObject {
  SceneObjectType type = SceneObjectType::kTable;
  Vec3 position = Vec3(0.5, 0.0, 0.5);   // m, W: centre of the top surface
  Vec3 size = Vec3(0.4, 0.6, 0.5);       // m, full length (x), width (y), height (z)
  double speed = 0.1;                    // m/s, conveyor belt speed along W x
  double friction = 1.0;                 // sliding friction of the top

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("type", &type, "scene object: table | conveyor");
    a->Visit("position", &position, "centre of the top surface, W [m]", Range{-100, 100});
    a->Visit("size", &size, "full length (x), width (y), height (z) [m]", Range{0.01, 20});
    a->Visit("speed", &speed, "conveyor belt speed along W x [m/s]", Range{-5, 5});
    a->Visit("friction", &friction, "sliding friction of the top", Range{0.01, 5});
  }
};

/// Terrain description (YAML key `terrain`). Lengths in m, x forward from the robot's start.
struct TerrainConfig {
  TerrainType type = TerrainType::kFlat;
  double friction = 1.0;       // sliding friction of the floor and terrain geoms
  // slope: up ramp, plateau, down ramp
  double slope_deg = 18.0;
  double slope_start_x = 0.8;  // m, foot of the up ramp
  double slope_length = 1.5;   // m, along each ramp surface
  double plateau_length = 1.0; // m
  // slats: one stack of loose boards across the path per height
  std::vector<double> slat_heights{0.02, 0.04, 0.06};  // m, height of each stack
  double slats_start_x = 0.6;  // m, front edge of the first slat
  double slat_depth = 0.15;    // m, along x
  double slat_width = 1.2;     // m, along y
  double slat_spacing = 0.6;   // m, front edge to front edge
  // m, nominal board thickness: a stack of height h has round(h / thickness) boards (at least
  // one), each h / count thick
  double slat_board_thickness = 0.02;
  double slat_board_density = 600.0;     // kg/m^3, board mass = density x volume (wood)
  std::optional<double> slat_board_mass; // kg per board; set: replaces the density
  // random loose slats (free bodies)
  int random_slat_count = 12;
  int random_seed = 0;
  double random_x_min = 0.5;   // m
  double random_x_max = 3.0;   // m
  double random_y_half_width = 0.4;  // m
  Vec3 random_slat_size{0.5, 0.05, 0.02};  // m, full length, width, thickness
  double random_slat_mass = 0.3;           // kg
  // wet grass: the floor's contact softness (MuJoCo solref: time constant [s], damping
  // ratio; solimp: dmin, dmax, width [m]). The floor dominates the mix with the robot's and
  // the slats' geoms (its solmix is raised). Sinkage under the 16 kg humanoid: see
  // docs/terrain.md
  Vec2 grass_solref{0.03, 1.0};
  Vec3 grass_solimp{0.9, 0.95, 0.001};
  // loose boards (slats, random slats): contact solref (time constant [s], damping ratio).
  // MuJoCo's default (0.02 s, 1): the logs show loaded 1 cm capsule feet pulled into the boards
  // at times (downward normal forces of 50-320 N), as on default ramp boxes, but boards as
  // stiff as the static boxes (0.005 s) cost the controller more falls than they save
  // (docs/terrain.md)
  Vec2 board_solref{0.02, 1.0};
  // seesaw: a mocap plate under one foot tilting about its top centre, on a pad; a pad of the same height under
  // the other foot
  SeesawSide seesaw_side = SeesawSide::kLeft;
  SeesawAxis seesaw_axis = SeesawAxis::kPitch;
  double seesaw_amplitude_deg = 5.0;
  double seesaw_frequency_hz = 0.5;
  double seesaw_foot_y = 0.1;              // m, |y| of the plate and pad centres
  Vec3 seesaw_plate_size{0.4, 0.16, 0.02}; // m, full length (x), width (y), thickness
  // scene objects (table, conveyor) on any terrain, named object_<type>_<index>
  std::vector<SceneObject> objects;

  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("type", &type, "terrain kind");
    a->Visit("friction", &friction, "sliding friction of floor and terrain", Range{0.01, 5});
    a->Visit("slope_deg", &slope_deg, "ramp angle [deg]", Range{0, 45});
    a->Visit("slope_start_x", &slope_start_x, "start of the up ramp [m]", Range{-100, 100});
    a->Visit("slope_length", &slope_length, "length of each ramp surface [m]", Range{0.1, 100});
    a->Visit("plateau_length", &plateau_length, "length of the top [m]", Range{0, 100});
    a->Visit("slat_heights", &slat_heights, "heights of the slats [m]", Range{0.001, 0.5});
    a->Visit("slats_start_x", &slats_start_x, "front edge of the first slat [m]",
             Range{-100, 100});
    a->Visit("slat_depth", &slat_depth, "slat size along x [m]", Range{0.01, 5});
    a->Visit("slat_width", &slat_width, "slat size along y [m]", Range{0.01, 10});
    a->Visit("slat_spacing", &slat_spacing, "slat pitch along x [m]", Range{0.01, 10});
    a->Visit("slat_board_thickness", &slat_board_thickness,
             "nominal thickness of the loose boards a slat is stacked from [m]",
             Range{0.001, 0.5});
    a->Visit("slat_board_density", &slat_board_density, "board density [kg/m^3]",
             Range{1, 20000});
    a->Visit("slat_board_mass", &slat_board_mass, "mass per board [kg] (none: from density)",
             Range{0.001, 100});
    a->Visit("random_slat_count", &random_slat_count, "number of loose slats", Range{0, 200});
    a->Visit("random_seed", &random_seed, "seed of the slat layout", Range{0, 2147483647.0});
    a->Visit("random_x_min", &random_x_min, "slat area start [m]", Range{-100, 100});
    a->Visit("random_x_max", &random_x_max, "slat area end [m]", Range{-100, 100});
    a->Visit("random_y_half_width", &random_y_half_width, "slat area half width [m]",
             Range{0, 100});
    a->Visit("random_slat_size", &random_slat_size, "slat length, width, thickness [m]",
             Range{0.001, 5});
    a->Visit("random_slat_mass", &random_slat_mass, "slat mass [kg]", Range{0.001, 100});
    a->Visit("grass_solref", &grass_solref,
             "wet grass floor solref: time constant [s], damping ratio", Range{0.001, 10});
    a->Visit("grass_solimp", &grass_solimp, "wet grass floor solimp: dmin, dmax, width [m]",
             Range{0.0001, 0.9999});
    a->Visit("board_solref", &board_solref,
             "loose boards' contact solref: time constant [s], damping ratio", Range{0.001, 10});
    a->Visit("seesaw_side", &seesaw_side, "foot on the seesaw");
    a->Visit("seesaw_axis", &seesaw_axis, "tilt axis (pitch: about y, roll: about x)");
    a->Visit("seesaw_amplitude_deg", &seesaw_amplitude_deg, "tilt amplitude [deg]",
             Range{0, 45});
    a->Visit("seesaw_frequency_hz", &seesaw_frequency_hz, "tilt frequency [Hz]", Range{0, 20});
    a->Visit("seesaw_foot_y", &seesaw_foot_y, "|y| of plate and pad centres [m]",
             Range{0, 1});
    a->Visit("seesaw_plate_size", &seesaw_plate_size, "plate length, width, thickness [m]",
             Range{0.001, 5});
    a->Visit("objects", &objects,
             "scene objects only payloads touch: [{type: table | conveyor, position (top "
             "centre), size, speed, friction}]");
  }
};

}  // namespace hector::sim
