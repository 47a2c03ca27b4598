#include "turner/sil/mjcf.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "turner/robot/crane_x7.hpp"

namespace turner::sil {
namespace {

// One link of the arm: the joint at the start of the body (offset from the parent along z,
// all rpy 0 in the URDF) and a capsule standing for its shape.
struct Link {
  double offset_z;
  const char* axis;
  double range_min;
  double range_max;
  double mass;
  double radius;
  double length;  // of the capsule, up the link's z
};

// θ1…θ7: URDF joint offsets, axes and limits; link masses from the base (DESIGN §3).
std::array<Link, 7> arm_links() {
  using crane_x7::kAngleMax_rad;
  using crane_x7::kAngleMin_rad;
  return {{
      {0.036, "0 0 1", kAngleMin_rad[0], kAngleMax_rad[0], 0.253, 0.033, 0.064},
      {0.064, "0 -1 0", kAngleMin_rad[1], kAngleMax_rad[1], 0.136, 0.030, 0.065},
      {0.065, "0 0 1", kAngleMin_rad[2], kAngleMax_rad[2], 0.321, 0.028, 0.185},
      {0.185, "0 -1 0", kAngleMin_rad[3], kAngleMax_rad[3], 0.222, 0.026, 0.121},
      {0.121, "0 0 1", kAngleMin_rad[4], kAngleMax_rad[4], 0.207, 0.024, 0.129},
      {0.129, "0 -1 0", kAngleMin_rad[5], kAngleMax_rad[5], 0.140, 0.022, 0.019},
      {0.019, "0 0 1", kAngleMin_rad[6], kAngleMax_rad[6], 0.121, 0.024,
       0.005},  // the hand: kept compact, so it clears the plate as the turner scoops
  }};
}

// Reflected rotor inertia of the geared servos, part of what Table II's J identifies.
constexpr std::array<double, 8> kArmature = {0.008, 0.030, 0.008, 0.015, 0.004, 0.004, 0.004, 0.004};

std::string turner_geoms() {
  const double handle_end = Turner::kHandleStart_m + Turner::kHandleLength_m;
  // The blade body: its x is the blade's length, y its width, z its normal; at the handle's
  // end, rotated about the hand's y so that its length is the handle axis bent by the crank.
  // Its geoms collide with the scene and the object but not with the arm holding it.
  const double phi = -std::numbers::pi / 2 + Turner::kCrank_rad;
  const double half_length = Turner::kBladeLength_m / 2;
  return fmt::format(
      R"(<body name="follower_turner" quat="{mw} 0 {my} 0">
          <geom name="follower_handle" type="capsule" size="0.006" fromto="0 0 {hs} 0 0 {he}" mass="{mh}" rgba="0.08 0.08 0.09 1" contype="0" conaffinity="0"/>
          <body name="follower_turner_blade" pos="0 0 {he}" quat="{qw} 0 {qy} 0">
            <geom name="follower_blade_plate" type="box" size="{hl} {hw} {ht}" pos="{hl} 0 0" mass="{mb}" friction="{mu} 0.005 0.0001" rgba="0.75 0.75 0.78 1" contype="4" conaffinity="1"/>
            <geom name="follower_blade_heel" type="box" size="0.003 {hw} 0.005" pos="0.003 0 0.0055" mass="0" friction="{mu} 0.005 0.0001" rgba="0.7 0.7 0.72 1" contype="4" conaffinity="1"/>
            <site name="follower_blade" pos="{hl} 0 0" size="0.004"/>
          </body>
          </body>
)",
      fmt::arg("hs", Turner::kHandleStart_m), fmt::arg("he", handle_end), fmt::arg("mh", Turner::kMass_kg * 0.5),
      fmt::arg("mw", std::cos(Turner::kMount_rad / 2)), fmt::arg("my", std::sin(Turner::kMount_rad / 2)),
      fmt::arg("qw", std::cos(phi / 2)), fmt::arg("qy", std::sin(phi / 2)), fmt::arg("hl", half_length),
      fmt::arg("hw", Turner::kBladeHalfWidth_m), fmt::arg("ht", Turner::kBladeThickness_m / 2),
      fmt::arg("mb", Turner::kMass_kg * 0.5), fmt::arg("mu", Turner::kFriction));
}

std::string arm(const char* prefix, bool with_turner) {
  const auto links = arm_links();
  // The leader touches nothing; the follower's links collide with the scene (not each other).
  const char* collide = with_turner ? R"(contype="2" conaffinity="1")" : R"(contype="0" conaffinity="0")";
  std::string body = fmt::format(R"(<body name="{p}base" pos="0 0 0">
      <geom type="cylinder" size="0.045 0.018" pos="0 0 0.018" rgba="0.2 0.2 0.22 1" contype="0" conaffinity="0"/>
)",
                                 fmt::arg("p", prefix));
  std::string closing;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Link& l = links[i];
    const double damping = crane_x7::kD[i];
    body += fmt::format(
        R"(<body name="{p}link{n}" pos="0 0 {oz}">
        <joint name="{p}joint{n}" axis="{ax}" limited="true" range="{lo} {hi}" damping="{d}" armature="{a}"/>
        <geom type="capsule" size="{r}" fromto="0 0 0 0 0 {len}" mass="{m}" rgba="0.85 0.85 0.88 1" {col}/>
)",
        fmt::arg("p", prefix), fmt::arg("n", i + 1), fmt::arg("oz", l.offset_z), fmt::arg("ax", l.axis),
        fmt::arg("lo", l.range_min), fmt::arg("hi", l.range_max), fmt::arg("d", damping), fmt::arg("a", kArmature[i]),
        fmt::arg("r", l.radius), fmt::arg("len", l.length), fmt::arg("m", l.mass), fmt::arg("col", collide));
    closing += "</body>\n";
  }
  // θ8: the gripper's driven finger and its mimicking twin (an equality constraint below).
  body += fmt::format(
      R"(<body name="{p}finger_a" pos="-0.012 0 0.024">
          <joint name="{p}joint8" axis="1 0 0" limited="true" range="{lo} {hi}" damping="{d}" armature="{a}"/>
          <geom type="box" size="0.004 0.01 0.02" pos="0 0 0.02" mass="0.03" rgba="0.3 0.3 0.3 1" contype="0" conaffinity="0"/>
        </body>
        <body name="{p}finger_b" pos="0.012 0 0.024">
          <joint name="{p}finger_b" axis="1 0 0" limited="true" range="-1.571 0.087" damping="{d}"/>
          <geom type="box" size="0.004 0.01 0.02" pos="0 0 0.02" mass="0.03" rgba="0.3 0.3 0.3 1" contype="0" conaffinity="0"/>
        </body>
)",
      fmt::arg("p", prefix), fmt::arg("lo", crane_x7::kAngleMin_rad[7]), fmt::arg("hi", crane_x7::kAngleMax_rad[7]),
      fmt::arg("d", crane_x7::kD[7]), fmt::arg("a", kArmature[7]));
  if (with_turner) body += turner_geoms();
  return body + closing + "</body>\n";
}

std::string actuators(const char* prefix) {
  std::string out;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    out += fmt::format(R"(<motor name="{p}motor{n}" joint="{p}joint{n}" ctrllimited="true" ctrlrange="{lo} {hi}"/>
)",
                       fmt::arg("p", prefix), fmt::arg("n", i + 1), fmt::arg("lo", -crane_x7::kStallTorque[i]),
                       fmt::arg("hi", crane_x7::kStallTorque[i]));
  }
  return out;
}

// Objects as the DESIGN notes found to slide, be scooped and be carried in MuJoCo 2.2.2: a
// rigid body whose contact surface is a ring of horizontal capsules (the rounded bottom
// edge a 1 mm blade can get under) and a few spheres inside it, with a visual-only shape.
std::string object_geoms(const ObjectSpec& o) {
  const bool egg = o.kind == ObjectKind::fried_egg;
  const double edge = o.kind == ObjectKind::hamburger_steak ? 0.004 : (egg ? 0.002 : 0.0025);
  constexpr int kSegments = 12;
  const int inner_count = 4;
  const double geom_mass = o.mass_kg / (kSegments + inner_count);
  // The egg's white is irregular: its edge radius varies around it.
  auto radius_at = [&](double a) {
    return egg ? o.radius_m * (1.0 + 0.12 * std::sin(3 * a) + 0.06 * std::cos(5 * a + 1.0)) : o.radius_m;
  };
  std::string g;
  // Rendered under the scene's lights these fall inside the paper's HSV range (V < 180).
  const char* colour = o.kind == ObjectKind::pancake ? "0.52 0.355 0.10 1"
                       : egg                         ? "0.97 0.97 0.94 1"
                                                     : "0.42 0.26 0.07 1";
  for (int k = 0; k < kSegments; ++k) {
    const double a0 = 2 * std::numbers::pi * k / kSegments;
    const double a1 = 2 * std::numbers::pi * (k + 1) / kSegments;
    const double r0 = radius_at(a0) - edge;
    const double r1 = radius_at(a1) - edge;
    g += fmt::format(
        R"(<geom type="capsule" size="{e}" fromto="{x0:.5f} {y0:.5f} 0 {x1:.5f} {y1:.5f} 0" mass="{m:.6f}" friction="{mu} 0.005 0.0001" rgba="{c}" group="3"/>
)",
        fmt::arg("e", edge), fmt::arg("x0", r0 * std::cos(a0)), fmt::arg("y0", r0 * std::sin(a0)),
        fmt::arg("x1", r1 * std::cos(a1)), fmt::arg("y1", r1 * std::sin(a1)), fmt::arg("m", geom_mass),
        fmt::arg("mu", o.friction), fmt::arg("c", colour));
  }
  for (int k = 0; k < inner_count; ++k) {
    const double r = k == 0 ? 0.0 : 0.5 * o.radius_m;
    const double a = 2 * std::numbers::pi * k / 3;
    g += fmt::format(
        R"(<geom type="sphere" size="{e}" pos="{x:.5f} {y:.5f} 0" mass="{m:.6f}" friction="{mu} 0.005 0.0001" rgba="{c}" group="3"/>
)",
        fmt::arg("e", edge), fmt::arg("x", r * std::cos(a)), fmt::arg("y", r * std::sin(a)), fmt::arg("m", geom_mass),
        fmt::arg("mu", o.friction), fmt::arg("c", colour));
  }
  // What the cameras see.
  const double half_thickness = o.thickness_m / 2;
  const double visual_z = half_thickness - edge;
  if (egg) {
    for (int k = 0; k < kSegments; ++k) {
      const double a = 2 * std::numbers::pi * (k + 0.5) / kSegments;
      const double r = 0.55 * radius_at(a);
      g += fmt::format(
          R"(<geom type="ellipsoid" size="{sx:.4f} {sy:.4f} {h}" pos="{x:.5f} {y:.5f} {z}" euler="0 0 {a:.4f}" mass="0" contype="0" conaffinity="0" rgba="0.97 0.97 0.94 1"/>
)",
          fmt::arg("sx", 0.5 * radius_at(a)), fmt::arg("sy", 0.3 * radius_at(a)), fmt::arg("h", half_thickness),
          fmt::arg("x", r * std::cos(a)), fmt::arg("y", r * std::sin(a)), fmt::arg("z", visual_z), fmt::arg("a", a));
    }
    g += fmt::format(
        R"(<geom type="ellipsoid" size="0.017 0.017 0.007" pos="0.004 -0.003 {z}" mass="0" contype="0" conaffinity="0" rgba="0.62 0.40 0.04 1"/>
)",
        fmt::arg("z", visual_z + 0.002));
  } else {
    g += fmt::format(
        R"(<geom type="cylinder" size="{r} {h}" pos="0 0 {z}" mass="0" contype="0" conaffinity="0" rgba="{c}"/>
)",
        fmt::arg("r", o.radius_m), fmt::arg("h", half_thickness), fmt::arg("z", visual_z), fmt::arg("c", colour));
  }
  return g;
}

}  // namespace

std::string world_mjcf(const ObjectSpec& object) {
  const double rim = HotPlate::kRimHeight_m;
  // Elliptic friction cones: a pyramid holds only μ/√2 along its diagonals, and the put tilts
  // the turner diagonally across the world's axes (toward the tray), where a pancake slid
  // down a blade tilted well within its friction angle.
  return fmt::format(
      R"(<mujoco model="turner_sil">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="0.002" gravity="0 0 -9.81" impratio="10" cone="elliptic">
    <flag multiccd="enable"/>
  </option>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0"/>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.5 0.5 0.5" specular="0 0 0"/>
  </visual>
  <default>
    <geom condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.9 0.95 0.001"/>
  </default>
  <worldbody>
    <light pos="0.3 -0.1 1.2" dir="0 0 -1" diffuse="0.35 0.35 0.35" specular="0 0 0" castshadow="false"/>
    <geom name="table" type="plane" size="1.5 1.5 0.01" rgba="0.42 0.45 0.5 1" contype="1" conaffinity="2"/>
    <body name="hot_plate" pos="{px} {py} 0">
      <geom name="plate_surface" type="box" size="{phx} {phy} {pz2}" pos="0 0 {pz2}" rgba="0.12 0.12 0.13 1" friction="{mup} 0.005 0.0001" contype="1" conaffinity="2"/>
      <geom type="box" size="0.004 {phyr} {rh}" pos="{phxr} 0 {rz}" rgba="0.2 0.2 0.21 1" contype="1" conaffinity="2"/>
      <geom type="box" size="0.004 {phyr} {rh}" pos="-{phxr} 0 {rz}" rgba="0.2 0.2 0.21 1" contype="1" conaffinity="2"/>
      <geom type="box" size="{phxr} 0.004 {rh}" pos="0 {phyr} {rz}" rgba="0.2 0.2 0.21 1" contype="1" conaffinity="2"/>
      <geom type="box" size="{phxr} 0.004 {rh}" pos="0 -{phyr} {rz}" rgba="0.2 0.2 0.21 1" contype="1" conaffinity="2"/>
    </body>
    <body name="tray" pos="{tx} {ty} 0">
      <geom name="tray_surface" type="box" size="{thx} {thy} {tz2}" pos="0 0 {tz2}" rgba="0.78 0.80 0.84 1" friction="0.8 0.005 0.0001" contype="1" conaffinity="2"/>
      <geom type="box" size="0.003 {thy} {tlh}" pos="{thx} 0 {tlz}" rgba="0.7 0.72 0.76 1" contype="1" conaffinity="2"/>
      <geom type="box" size="0.003 {thy} {tlh}" pos="-{thx} 0 {tlz}" rgba="0.7 0.72 0.76 1" contype="1" conaffinity="2"/>
      <geom type="box" size="{thx} 0.003 {tlh}" pos="0 {thy} {tlz}" rgba="0.7 0.72 0.76 1" contype="1" conaffinity="2"/>
      <geom type="box" size="{thx} 0.003 {tlh}" pos="0 -{thy} {tlz}" rgba="0.7 0.72 0.76 1" contype="1" conaffinity="2"/>
    </body>
    <camera name="plate_camera" pos="{gx} {gy} {pcz}" xyaxes="0 -1 0 1 0 0" fovy="32"/>
    <camera name="tray_camera" pos="{tx} {ty} {tcz}" xyaxes="0 -1 0 1 0 0" fovy="32"/>
    <body name="object" pos="{px} {py} 0.2">
      <freejoint name="object"/>
      {object}
    </body>
    {follower}
  </worldbody>
  <equality>
    <joint joint1="follower_finger_b" joint2="follower_joint8" polycoef="0 -1 0 0 0"/>
  </equality>
  <actuator>
    {fa}
  </actuator>
</mujoco>
)",
      fmt::arg("px", HotPlate::kCenterX_m), fmt::arg("py", HotPlate::kCenterY_m), fmt::arg("phx", HotPlate::kHalfX_m),
      fmt::arg("phy", HotPlate::kHalfY_m), fmt::arg("phxr", HotPlate::kHalfX_m + 0.004),
      fmt::arg("phyr", HotPlate::kHalfY_m + 0.004), fmt::arg("pcz", HotPlate::kSurfaceZ_m + 0.55),
      fmt::arg("gx", kGridCenterX_m), fmt::arg("gy", kGridCenterY_m), fmt::arg("tcz", Tray::kSurfaceZ_m + 0.50),
      fmt::arg("pz2", HotPlate::kSurfaceZ_m / 2), fmt::arg("rh", (HotPlate::kSurfaceZ_m + rim) / 2),
      fmt::arg("rz", (HotPlate::kSurfaceZ_m + rim) / 2), fmt::arg("mup", object.friction),
      fmt::arg("tx", Tray::kCenterX_m), fmt::arg("ty", Tray::kCenterY_m), fmt::arg("thx", Tray::kHalfX_m),
      fmt::arg("thy", Tray::kHalfY_m), fmt::arg("tz2", Tray::kSurfaceZ_m / 2),
      fmt::arg("tlh", (Tray::kSurfaceZ_m + Tray::kLipHeight_m) / 2),
      fmt::arg("tlz", (Tray::kSurfaceZ_m + Tray::kLipHeight_m) / 2), fmt::arg("object", object_geoms(object)),
      fmt::arg("follower", arm(mjcf_names::kFollowerPrefix, true)),
      fmt::arg("fa", actuators(mjcf_names::kFollowerPrefix)));
}

std::string leader_mjcf() {
  // The same options as the world's, so that both arms step alike; nothing here collides.
  return fmt::format(
      R"(<mujoco model="turner_sil_leader">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="0.002" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>
  <worldbody>
    {leader}
  </worldbody>
  <equality>
    <joint joint1="leader_finger_b" joint2="leader_joint8" polycoef="0 -1 0 0 0"/>
  </equality>
  <actuator>
    {la}
  </actuator>
</mujoco>
)",
      fmt::arg("leader", arm(mjcf_names::kLeaderPrefix, false)), fmt::arg("la", actuators(mjcf_names::kLeaderPrefix)));
}

mjModel* load_mjcf(const std::string& xml) {
  constexpr const char* kName = "turner_sil.xml";
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot create the in-memory model file");
  }
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo rejected the SIL world model: ") + error);
  return m;
}

}  // namespace turner::sil
