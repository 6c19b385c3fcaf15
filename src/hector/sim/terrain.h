// Terrain scenes (SPEC section 10: flat, slope, stacked slats, random loose slats, seesaw, wet
// grass). Slats of every kind are loose boards (free bodies), as the paper's wooden slats are;
// everything else (floor, ramps, plateau, pads, the seesaw plate) is static terrain.
// MuJoCo 2.2.2 has no mjSpec, so a scene is MJCF text holding the robot file (its <include>s
// expanded here, because 2.2.2 looks for includes nested in a VFS file on disk) plus the floor
// and the terrain; it is loaded through a VFS holding the models/ folder (SPEC section 13). The robot's keyframes are taken from the robot file alone and padded with the
// scene's default qpos for the terrain's own degrees of freedom (loose slats), because MuJoCo
// rejects keyframes whose size does not match the scene.
//
// Every terrain geom is on the world body or on a body whose name starts with "terrain"; the
// plant counts contacts with these as ground contacts, and measures the trunk height above the
// static ones only (the scenario fall check: never above a loose board).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"
#include "hector/model/robot_model.h"
#include "hector/sim/mujoco_util.h"
#include "hector/sim/payload_config.h"
#include "hector/sim/terrain_config.h"

namespace hector::sim {

/// A keyframe of the scene (full scene qpos, nq).
struct Keyframe {
  std::string name;
  std::vector<double> qpos;
};

/// Prescribed motion of a mocap plate: tilt(t) = amplitude sin(2 pi f t) about `axis_W`
/// through `pivot_W`.
struct SeesawMotion {
  std::string body = "terrain_seesaw";
  Vec3 pivot_W = Vec3::Zero();
  Vec3 axis_W = Vec3::UnitX();
  double amplitude = 0.0;  // rad
  double frequency_hz = 0.0;
};

/// A loaded scene: the model, the robot's RobotModel (built from the robot file alone, so it
/// keeps the robot's "stand" keyframe), the robot keyframes sized for the scene, terrain
/// motion, and how much the ground under the feet is raised at the start (added to keyframe
/// trunk heights).
struct Scene {
  ModelPtr model;
  model::RobotModel robot;
  std::vector<Keyframe> keyframes;
  std::optional<SeesawMotion> seesaw;
  double start_height_offset = 0.0;  // m
  std::vector<PayloadSpec> payloads;  // the payload bodies in the model (payload.h)
};

/// Number of loose boards a slat stack of height `height` [m] is made of:
/// round(height / terrain.slat_board_thickness), at least 1. Each board is height / count thick.
int SlatBoardCount(const TerrainConfig& terrain, double height);

/// W x [m] of the end of the terrain field, for the crossing criterion (SPEC section 10,
/// "crosses"): slope, the foot of the down ramp; slats, the back edge of the last slat;
/// random slats and wet grass, random_x_max plus half a slat length (the furthest a slat
/// centred in the area reaches); none for flat ground and the seesaw (and for slats without
/// any slat).
std::optional<double> TerrainFieldEndX(const TerrainConfig& terrain);

/// Contact bit of the scene objects (terrain.objects): their geoms have contype 0 and this
/// conaffinity, the payloads' geoms contype 1 | kObjectContactBit; the robot's (contype 1)
/// and the floor's never meet them.
inline constexpr int kObjectContactBit = 2;

/// Body (conveyor) or geom (table) name of scene object i: object_<type>_<i>.
std::string SceneObjectName(const SceneObject& object, int i);

/// MJCF text of the scene: the robot plus floor and terrain. The robot is
/// <include file="robot_file"/>, or, when `robot_inner` is given, that text (the children of
/// the robot's <mujoco> element) pasted in place. `add_floor` false when the robot file
/// already has a floor. `objects_xml` (MJCF sections, e.g. PayloadSceneXml) is added after
/// the terrain.
std::string TerrainSceneXml(const TerrainConfig& terrain, const std::string& robot_file,
                            bool add_floor = true, const std::string& robot_inner = "",
                            const std::string& objects_xml = "");

/// Replaces every <include file="..."/> in MJCF text by the children of the included file's
/// <mujoco> element (recursively; files relative to `dir`).
std::string ExpandIncludes(const std::string& xml, const std::string& dir, int depth = 0);

/// Builds and loads the scene for `robot_file` (a file name inside `models_dir`, default the
/// repository's models/), with the payload bodies of `payloads` (payload.h). Throws
/// ConfigError on bad input.
Scene BuildScene(const TerrainConfig& terrain, const std::string& robot_file,
                 const std::string& models_dir = "",
                 const std::vector<PayloadSpec>& payloads = {});

/// Loads MJCF text through a VFS holding every file of `dir` (recursively), with the files of
/// `overrides` (name, contents) replacing or adding files. ConfigError names `name`.
ModelPtr LoadModelWithFiles(const std::string& xml, const std::string& name,
                            const std::string& dir,
                            const std::vector<std::pair<std::string, std::string>>& overrides);

/// Removes every <keyframe>...</keyframe> section from MJCF text.
std::string StripKeyframes(const std::string& xml);

}  // namespace hector::sim
