#include "hector/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>

#include "hector/common/error.h"
#include "hector/sim/model_loader.h"
#include "hector/sim/payload.h"

namespace hector::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kTerrainWidth = 2.0;      // m, y extent of ramps and plateaus
constexpr double kRampThickness = 0.1;     // m
constexpr double kGrassSolmix = 1e3;       // floor's solmix weight on wet grass
constexpr double kPileGap = 0.001;         // m, gap left under each loose board at the start

std::string Num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string Vec(double a, double b, double c) { return Num(a) + " " + Num(b) + " " + Num(c); }

std::string QuatY(double angle) {
  return Num(std::cos(0.5 * angle)) + " 0 " + Num(std::sin(0.5 * angle)) + " 0";
}

std::string QuatZ(double angle) {
  return Num(std::cos(0.5 * angle)) + " 0 0 " + Num(std::sin(0.5 * angle));
}

std::string Friction(const TerrainConfig& t) { return Num(t.friction) + " 0.005 0.0001"; }

// a static box on the world body. Its contacts are stiffer than MuJoCo's default (solref
// time constant 0.005 s, not 0.02 s): under a loaded 1 cm capsule foot a default box lets the
// foot sink 1.5 cm, and on an 18 deg ramp up to 4.4 cm, where the capsule's axis enters the
// box and the contact normal flips (the ground pulls the foot in); the floor plane's two
// contacts per capsule keep it at 0.4 cm with the default
void Box(std::ostringstream* xml, const std::string& name, const std::string& pos,
         const std::string& quat, const std::string& half_size, const TerrainConfig& t) {
  *xml << "    <geom name=\"" << name << "\" type=\"box\" pos=\"" << pos << "\" quat=\"" << quat
       << "\" size=\"" << half_size << "\" friction=\"" << Friction(t)
       << "\" condim=\"3\" contype=\"1\" conaffinity=\"1\" solref=\"0.005 1\" material=\"terrain_material\"/>\n";
}

void SlopeXml(const TerrainConfig& t, std::ostringstream* xml) {
  const double th = t.slope_deg * kDegToRad;
  const double run = t.slope_length * std::cos(th);
  const double h = t.slope_length * std::sin(th);
  const double x0 = t.slope_start_x;
  const double half_t = 0.5 * kRampThickness;
  const std::string half = Vec(0.5 * t.slope_length, 0.5 * kTerrainWidth, half_t);
  // up ramp: top surface from (x0, 0) to (x0 + run, h), normal (-sin, 0, cos)
  Box(xml, "terrain_ramp_up",
      Vec(x0 + 0.5 * run + half_t * std::sin(th), 0, 0.5 * h - half_t * std::cos(th)),
      QuatY(-th), half, t);
  // plateau from the floor to h
  const double x1 = x0 + run;
  if (t.plateau_length > 0.0) {
    Box(xml, "terrain_plateau", Vec(x1 + 0.5 * t.plateau_length, 0, 0.5 * h), "1 0 0 0",
        Vec(0.5 * t.plateau_length, 0.5 * kTerrainWidth, 0.5 * h), t);
  }
  // down ramp: top surface from (x2, h) to (x2 + run, 0), normal (sin, 0, cos)
  const double x2 = x1 + t.plateau_length;
  Box(xml, "terrain_ramp_down",
      Vec(x2 + 0.5 * run - half_t * std::sin(th), 0, 0.5 * h - half_t * std::cos(th)),
      QuatY(th), half, t);
}

// a loose board: a free body with one box geom. `full_size` is the full length (x), width (y)
// and thickness (z) in the body frame. models/hector_common.xml sets inertiafromgeom="false"
// for the robot, and that compiler setting also applies to bodies generated here (SPEC section
// 13): the inertia is given explicitly, that of a solid box, I_xx = m (w^2 + t^2) / 12 etc.
void LooseBox(std::ostringstream* xml, const std::string& name, const std::string& pos,
              const std::string& quat, const Vec3& full_size, double mass,
              const TerrainConfig& t) {
  const double xx = full_size[0] * full_size[0];
  const double yy = full_size[1] * full_size[1];
  const double zz = full_size[2] * full_size[2];
  *xml << "    <body name=\"" << name << "\" pos=\"" << pos << "\" quat=\"" << quat
       << "\">\n      <freejoint/>\n      <inertial pos=\"0 0 0\" mass=\"" << Num(mass)
       << "\" diaginertia=\""
       << Vec(mass * (yy + zz) / 12.0, mass * (xx + zz) / 12.0, mass * (xx + yy) / 12.0)
       << "\"/>\n      <geom type=\"box\" size=\""
       << Vec(0.5 * full_size[0], 0.5 * full_size[1], 0.5 * full_size[2]) << "\" friction=\""
       << Friction(t) << "\" condim=\"3\" contype=\"1\" conaffinity=\"1\" solref=\""
       << Num(t.board_solref[0]) << " " << Num(t.board_solref[1])
       << "\" material=\"terrain_material\"/>\n"
       << "    </body>\n";
}

// the paper's slat terrains are wooden boards laid on the ground, and "all wood slat terrains
// are unstable": each slat is a stack of loose boards (free bodies), not a fixed step
void SlatsXml(const TerrainConfig& t, std::ostringstream* xml) {
  for (std::size_t i = 0; i < t.slat_heights.size(); ++i) {
    const double h = t.slat_heights[i];
    const double x = t.slats_start_x + static_cast<double>(i) * t.slat_spacing;
    const int boards = SlatBoardCount(t, h);
    const double thick = h / boards;
    const Vec3 size(t.slat_depth, t.slat_width, thick);
    const double mass = t.slat_board_mass.value_or(t.slat_board_density * size.prod());
    for (int k = 0; k < boards; ++k) {
      const double z = (k + 0.5) * thick + (k + 1) * kPileGap;
      LooseBox(xml, "terrain_slat_" + std::to_string(i) + "_board_" + std::to_string(k),
               Vec(x + 0.5 * t.slat_depth, 0, z), "1 0 0 0", size, mass, t);
    }
  }
}

void RandomSlatsXml(const TerrainConfig& t, std::ostringstream* xml) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(t.random_seed) * 0x9E3779B97F4A7C15ULL + 7);
  std::uniform_real_distribution<double> ux(t.random_x_min, t.random_x_max);
  std::uniform_real_distribution<double> uy(-t.random_y_half_width, t.random_y_half_width);
  std::uniform_real_distribution<double> uyaw(-std::numbers::pi, std::numbers::pi);
  const double len = t.random_slat_size[0];
  const double wid = t.random_slat_size[1];
  const double thick = t.random_slat_size[2];
  // x, y centre, half extents of the footprint's bounding box along W x, y, layer in the pile
  struct Placed {
    double x, y, ex, ey;
    int layer;
  };
  std::vector<Placed> placed;
  for (int i = 0; i < t.random_slat_count; ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    const double yaw = uyaw(rng);
    const double c = std::abs(std::cos(yaw));
    const double s = std::abs(std::sin(yaw));
    Placed p{x, y, 0.5 * (c * len + s * wid), 0.5 * (s * len + c * wid), 0};
    // a slat whose footprint overlaps earlier ones is laid on top of the highest of them (a
    // loose pile; it drops at most a few mm when the boxes only overlap as bounding boxes)
    for (const Placed& q : placed) {
      if (std::abs(p.x - q.x) < p.ex + q.ex && std::abs(p.y - q.y) < p.ey + q.ey) {
        p.layer = std::max(p.layer, q.layer + 1);
      }
    }
    placed.push_back(p);
    const double z = 0.5 * thick + p.layer * (thick + kPileGap) + kPileGap;
    LooseBox(xml, "terrain_slat_" + std::to_string(i), Vec(x, y, z), QuatZ(yaw),
             t.random_slat_size, t.random_slat_mass, t);
  }
}

double SeesawSign(const TerrainConfig& t) {
  return t.seesaw_side == SeesawSide::kLeft ? 1.0 : -1.0;
}

void SeesawXml(const TerrainConfig& t, std::ostringstream* xml) {
  const double y = SeesawSign(t) * t.seesaw_foot_y;
  const Vec3& size = t.seesaw_plate_size;
  const std::string half = Vec(0.5 * size[0], 0.5 * size[1], 0.5 * size[2]);
  // plate: mocap body whose frame is the pivot at the centre of its top surface
  *xml << "    <body name=\"terrain_seesaw\" mocap=\"true\" pos=\"" << Vec(0, y, size[2])
       << "\">\n      <geom name=\"terrain_seesaw_plate\" type=\"box\" pos=\""
       << Vec(0, 0, -0.5 * size[2]) << "\" size=\"" << half << "\" friction=\"" << Friction(t)
       << "\" condim=\"3\" contype=\"1\" conaffinity=\"1\" material=\"terrain_material\"/>\n    </body>\n";
  // a fixed pad of the same height under the other foot
  Box(xml, "terrain_pad", Vec(0, -y, 0.5 * size[2]), "1 0 0 0", half, t);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "", "cannot read file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the children of the root <mujoco> element of MJCF text
std::string MujocoInner(const std::string& text, const std::string& where) {
  // the first <mujoco that is not inside a comment
  std::size_t open = std::string::npos;
  for (std::size_t pos = 0;;) {
    const std::size_t candidate = text.find("<mujoco", pos);
    const std::size_t comment = text.find("<!--", pos);
    if (comment != std::string::npos && comment < candidate) {
      const std::size_t comment_end = text.find("-->", comment);
      if (comment_end == std::string::npos) break;
      pos = comment_end + 3;
      continue;
    }
    open = candidate;
    break;
  }
  const std::size_t close = text.rfind("</mujoco>");
  if (open == std::string::npos || close == std::string::npos) {
    throw ConfigError(where, 0, "", "no <mujoco> root element");
  }
  open = text.find('>', open);
  if (open == std::string::npos || open > close) {
    throw ConfigError(where, 0, "", "bad <mujoco> element");
  }
  return text.substr(open + 1, close - open - 1);
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

void PutFile(mjVFS* vfs, const std::string& name, const std::string& contents,
             const std::string& where) {
  if (mj_findFileVFS(vfs, name.c_str()) >= 0) mj_deleteFileVFS(vfs, name.c_str());
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(contents.size())) != 0) {
    throw ConfigError(where, 0, "", "cannot add " + name + " to the MuJoCo VFS");
  }
  const int idx = mj_findFileVFS(vfs, name.c_str());
  std::copy(contents.begin(), contents.end(), static_cast<char*>(vfs->filedata[idx]));
}

}  // namespace

int SlatBoardCount(const TerrainConfig& terrain, double height) {
  return std::max(1, static_cast<int>(std::lround(height / terrain.slat_board_thickness)));
}

std::optional<double> TerrainFieldEndX(const TerrainConfig& t) {
  switch (t.type) {
    case TerrainType::kFlat:
    case TerrainType::kSeesaw:
      return std::nullopt;
    case TerrainType::kSlope: {
      const double run = t.slope_length * std::cos(t.slope_deg * kDegToRad);
      return t.slope_start_x + 2.0 * run + t.plateau_length;
    }
    case TerrainType::kSlats:
      if (t.slat_heights.empty()) return std::nullopt;
      return t.slats_start_x + static_cast<double>(t.slat_heights.size() - 1) * t.slat_spacing +
             t.slat_depth;
    case TerrainType::kRandomSlats:
    case TerrainType::kWetGrass:
      return t.random_x_max + 0.5 * t.random_slat_size[0];
  }
  return std::nullopt;
}

std::string ExpandIncludes(const std::string& xml, const std::string& dir, int depth) {
  if (depth > 20) throw ConfigError(dir, 0, "", "<include> nested too deeply");
  std::string out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t begin = xml.find("<include", pos);
    if (begin == std::string::npos) break;
    // an <include> mentioned inside a comment is text
    const std::size_t comment = xml.find("<!--", pos);
    if (comment != std::string::npos && comment < begin) {
      const std::size_t comment_end = xml.find("-->", comment);
      if (comment_end == std::string::npos) break;
      out += xml.substr(pos, comment_end + 3 - pos);
      pos = comment_end + 3;
      continue;
    }
    const std::size_t end = xml.find('>', begin);
    const std::size_t q1 = xml.find("file=\"", begin);
    if (end == std::string::npos || q1 == std::string::npos || q1 > end) {
      throw ConfigError(dir, 0, "", "malformed <include> element");
    }
    const std::size_t q2 = xml.find('"', q1 + 6);
    const std::string file = xml.substr(q1 + 6, q2 - q1 - 6);
    const std::string path = (std::filesystem::path(dir) / file).string();
    out += xml.substr(pos, begin - pos);
    out += ExpandIncludes(MujocoInner(ReadFile(path), path), dir, depth + 1);
    pos = end + 1;
  }
  out += xml.substr(pos);
  return out;
}

std::string StripKeyframes(const std::string& xml) {
  std::string out = xml;
  for (;;) {
    const std::size_t begin = out.find("<keyframe");
    if (begin == std::string::npos) break;
    const std::size_t open_close = out.find('>', begin);
    if (open_close == std::string::npos) break;
    std::size_t end = std::string::npos;
    if (out[open_close - 1] == '/') {
      end = open_close + 1;  // <keyframe/>
    } else {
      const std::size_t end_tag = out.find("</keyframe>", open_close);
      if (end_tag == std::string::npos) break;
      end = end_tag + std::string("</keyframe>").size();
    }
    out.erase(begin, end - begin);
  }
  return out;
}

std::string SceneObjectName(const SceneObject& object, int i) {
  return "object_" + std::string(EnumToName(object.type)) + "_" + std::to_string(i);
}

namespace {

// tables (static world geoms) and conveyors (plates on a driven slide joint), and the
// conveyors' velocity servos: force = kv (speed - v) through an affine bias
void SceneObjectsXml(const TerrainConfig& terrain, std::ostringstream* world,
                     std::ostringstream* actuators) {
  constexpr double kPlateMass = 50.0;  // kg, conveyor plate
  constexpr double kServoGain = 5000.0;  // N s/m: time constant kPlateMass / kServoGain
  for (std::size_t i = 0; i < terrain.objects.size(); ++i) {
    const SceneObject& o = terrain.objects[i];
    const std::string name = SceneObjectName(o, static_cast<int>(i));
    const Vec3 c = o.position - Vec3(0.0, 0.0, 0.5 * o.size.z());
    std::ostringstream geom;
    geom.precision(17);
    geom << "type=\"box\" size=\"" << 0.5 * o.size.x() << " " << 0.5 * o.size.y() << " "
         << 0.5 * o.size.z() << "\" contype=\"0\" conaffinity=\"" << kObjectContactBit
         << "\" condim=\"3\" friction=\"" << o.friction << " 0.005 0.0001\"";
    if (o.type == SceneObjectType::kTable) {
      *world << "    <geom name=\"" << name << "\" pos=\"" << c.x() << " " << c.y() << " "
             << c.z() << "\" " << geom.str() << " rgba=\"0.6 0.5 0.35 1\"/>\n";
    } else {
      *world << "    <body name=\"" << name << "\" pos=\"" << c.x() << " " << c.y() << " "
             << c.z() << "\">\n"
             << "      <joint name=\"" << name << "\" type=\"slide\" axis=\"1 0 0\"/>\n"
             << "      <inertial pos=\"0 0 0\" mass=\"" << kPlateMass
             << "\" diaginertia=\"1 1 1\"/>\n"
             << "      <geom name=\"" << name << "\" " << geom.str()
             << " rgba=\"0.25 0.25 0.25 1\"/>\n    </body>\n";
      *actuators << "    <general name=\"" << name << "\" joint=\"" << name
                 << "\" gainprm=\"0\" biastype=\"affine\" biasprm=\""
                 << kServoGain * o.speed << " 0 " << -kServoGain << "\"/>\n";
    }
  }
}

}  // namespace

std::string TerrainSceneXml(const TerrainConfig& terrain, const std::string& robot_file,
                            bool add_floor, const std::string& robot_inner,
                            const std::string& objects_xml) {
  std::ostringstream xml;
  xml << "<mujoco model=\"hector_terrain_" << EnumToName(terrain.type) << "\">\n";
  if (robot_inner.empty()) {
    xml << "  <include file=\"" << robot_file << "\"/>\n";
  } else {
    xml << "  <!-- robot: " << robot_file << " (includes expanded, keyframes removed) -->\n"
        << robot_inner << "\n";
  }
  xml << "  <asset>\n    <material name=\"terrain_material\" rgba=\"0.55 0.45 0.32 1\"/>\n"
      << "  </asset>\n";
  xml << "  <worldbody>\n";
  if (add_floor) {
    xml << "    <geom name=\"floor\" type=\"plane\" size=\"50 50 0.05\" rgba=\"0.3 0.4 0.5 1\""
        << " friction=\"" << Friction(terrain) << "\" condim=\"3\" contype=\"1\" conaffinity=\"1\"/>\n";
  }
  switch (terrain.type) {
    case TerrainType::kFlat:
      break;
    case TerrainType::kSlope:
      SlopeXml(terrain, &xml);
      break;
    case TerrainType::kSlats:
      SlatsXml(terrain, &xml);
      break;
    case TerrainType::kRandomSlats:
    case TerrainType::kWetGrass:
      RandomSlatsXml(terrain, &xml);
      break;
    case TerrainType::kSeesaw:
      SeesawXml(terrain, &xml);
      break;
  }
  std::ostringstream actuators;
  SceneObjectsXml(terrain, &xml, &actuators);
  xml << "  </worldbody>\n";
  if (!actuators.str().empty()) xml << "  <actuator>\n" << actuators.str() << "  </actuator>\n";
  xml << objects_xml << "</mujoco>\n";
  return xml.str();
}

ModelPtr LoadModelWithFiles(const std::string& xml, const std::string& name,
                            const std::string& dir,
                            const std::vector<std::pair<std::string, std::string>>& overrides) {
  InstallMujocoErrorHandlers();
  // mjVFS is about 2 MB: keep it off the stack
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (!dir.empty()) {
    if (!std::filesystem::is_directory(dir)) {
      throw ConfigError(dir, 0, "", "models folder does not exist");
    }
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      const std::string rel = std::filesystem::relative(entry.path(), dir).string();
      mj_addFileVFS(vfs.get(), dir.c_str(), rel.c_str());
    }
  }
  for (const auto& [file, contents] : overrides) PutFile(vfs.get(), file, contents, name);
  const std::string main_name = "hector_generated_scene.xml";
  PutFile(vfs.get(), main_name, xml, name);
  char error[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(main_name.c_str(), vfs.get(), error, sizeof(error));
  } catch (const MujocoError& e) {
    throw ConfigError(name, 0, "", e.what());
  }
  if (m == nullptr) throw ConfigError(name, 0, "", std::string("MJCF error: ") + error);
  return ModelPtr(m);
}

Scene BuildScene(const TerrainConfig& terrain, const std::string& robot_file,
                 const std::string& models_dir, const std::vector<PayloadSpec>& payloads) {
  const std::string dir =
      models_dir.empty() ? std::filesystem::path(ModelPath(robot_file)).parent_path().string()
                         : models_dir;
  const std::string robot_path = (std::filesystem::path(dir) / robot_file).string();
  // the robot alone: its keyframes, and whether it brings its own floor
  const ModelPtr robot = LoadModelFile(robot_path);
  const bool has_floor = mj_name2id(robot.get(), mjOBJ_GEOM, "floor") >= 0;

  // MuJoCo 2.2.2 resolves an <include> nested in a VFS file on disk, relative to the working
  // directory: expand the robot's includes here. Its keyframes are removed and re-added,
  // sized for the scene.
  const std::string robot_inner =
      StripKeyframes(ExpandIncludes(MujocoInner(ReadFile(robot_path), robot_path), dir, 0));
  Scene scene;
  const std::string scene_name =
      "terrain scene (" + std::string(EnumToName(terrain.type)) + ", " + robot_file + ")";
  scene.robot = BuildRobotModel(*robot, robot_path);
  const std::string objects = PayloadSceneXml(payloads, PayloadHandBodies(robot.get()));
  scene.model = LoadModelWithFiles(
      TerrainSceneXml(terrain, robot_file, !has_floor, robot_inner, objects), scene_name, dir, {});
  scene.payloads = payloads;
  mjModel* m = scene.model.get();

  // the robot comes first in the scene, so its qpos is the scene's prefix: check it
  for (int j = 0; j < robot->njnt; ++j) {
    const char* a = mj_id2name(robot.get(), mjOBJ_JOINT, j);
    const char* b = mj_id2name(m, mjOBJ_JOINT, j);
    const bool same_name = (a == nullptr && b == nullptr) ||
                           (a != nullptr && b != nullptr && std::string(a) == b);
    if (!same_name || robot->jnt_qposadr[j] != m->jnt_qposadr[j]) {
      throw InvariantError("terrain scene: robot joints are not the scene's first joints");
    }
  }
  for (int k = 0; k < robot->nkey; ++k) {
    Keyframe key;
    key.name = mj_id2name(robot.get(), mjOBJ_KEY, k) ? mj_id2name(robot.get(), mjOBJ_KEY, k) : "";
    key.qpos.assign(m->qpos0, m->qpos0 + m->nq);
    std::copy(robot->key_qpos + k * robot->nq, robot->key_qpos + (k + 1) * robot->nq,
              key.qpos.begin());
    scene.keyframes.push_back(std::move(key));
  }

  // contact friction is the larger of the two geoms': make robot-terrain contacts use
  // terrain.friction by lowering robot geoms above it
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  if (floor >= 0) m->geom_friction[3 * floor] = terrain.friction;
  // wet grass: a softer floor; its solmix dominates the mix with every geom touching it
  if (terrain.type == TerrainType::kWetGrass) {
    if (floor < 0) throw ConfigError(scene_name, 0, "terrain.type", "wet_grass needs a floor");
    m->geom_solref[mjNREF * floor] = terrain.grass_solref[0];
    m->geom_solref[mjNREF * floor + 1] = terrain.grass_solref[1];
    for (int k = 0; k < 3; ++k) m->geom_solimp[mjNIMP * floor + k] = terrain.grass_solimp[k];
    m->geom_solmix[floor] = kGrassSolmix;
    // drawn plain green, so a picture tells it from the hard floor
    m->geom_matid[floor] = -1;
    const float green[4] = {0.25f, 0.42f, 0.2f, 1.0f};
    std::copy(green, green + 4, m->geom_rgba + 4 * floor);
  }
  const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (trunk >= 0 && b != 0 && m->body_rootid[b] == m->body_rootid[trunk]) {
      m->geom_friction[3 * g] = std::min(m->geom_friction[3 * g], terrain.friction);
    }
  }

  if (terrain.type == TerrainType::kSeesaw) {
    SeesawMotion motion;
    motion.pivot_W = Vec3(0, SeesawSign(terrain) * terrain.seesaw_foot_y,
                          terrain.seesaw_plate_size[2]);
    motion.axis_W = terrain.seesaw_axis == SeesawAxis::kPitch ? Vec3::UnitY() : Vec3::UnitX();
    motion.amplitude = terrain.seesaw_amplitude_deg * kDegToRad;
    motion.frequency_hz = terrain.seesaw_frequency_hz;
    scene.seesaw = motion;
    scene.start_height_offset = terrain.seesaw_plate_size[2];
  }
  return scene;
}

}  // namespace hector::sim
