// docksim — sonar and range sensors, by ray casting in an OccupancyMap.
//
// Frames: the sensor frame S is mounted on the body B (SNAME: x forward, y starboard, z down) at
// position_B with ZYX angles, R_BS = Rz(yaw) Ry(pitch) Rx(roll). Beams, in S:
//   kMultibeamFan    `beams` beams in the S x-y plane, azimuth a_i (toward +y, starboard,
//                    positive): d_S = (cos a, sin a, 0). A horizontal fan when mounted level.
//   kForwardLooking  `beams` beams in the S x-z plane, elevation e_i (toward +z, down,
//                    positive): d_S = (cos e, 0, sin e). A vertical fan looking ahead, which sees
//                    the seabed in front and the station's vertical profile.
//   kAltimeter       one beam along +z_S (straight down for a level vehicle and zero mount);
//                    beams must be 1, fov is not used.
// Mount angles follow the vehicle's convention: pitch > 0 tilts the boresight up (toward -z).
// A bathymetric swath (fan across-track, looking down) is kMultibeamFan with pitch = -pi/2: its
// fan then lies in the body y-z plane, centre beam along +z_B.
// Fan angles are spread evenly over the field of view, from -fov/2 to +fov/2 with both ends
// included (one beam: along +x_S). A full circle (fov = 2 pi) spaces beams 2 pi / beams apart
// starting at -pi, so no two coincide.
//
// A scan is one range per beam [m]: the OccupancyMap::cast_ray distance from the beam origin
//   p_W + R_WB position_B  along  R_WB d_B,  d_B = R_BS d_S,
// plus Gaussian range noise N(0, range_noise_std^2) on every hit, clipped to [0, max_range].
// A miss reports exactly max_range (no return), without noise. One standard normal is drawn
// per beam, hit or miss, from the caller's Rng only, so the stream advances by the same amount
// whatever the scene. scan() never allocates.
//
// The sensor does not schedule itself: update_rate_hz is for the caller (sample-and-hold every
// update_period() seconds).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "docksim/error.h"
#include "docksim/occupancy_map.h"
#include "docksim/random.h"

namespace docksim {

struct SonarDef {
  enum class Type { kMultibeamFan, kForwardLooking, kAltimeter };

  Type type = Type::kMultibeamFan;
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();  // [m] sensor origin in the body frame
  double roll = 0.0;                    // [rad] mount of S in B, ZYX
  double pitch = 0.0;                   // [rad]
  double yaw = 0.0;                     // [rad]
  int beams = 64;                       // [-] > 0; exactly 1 for kAltimeter
  double fov = 2.0943951023931953;      // [rad] fan width, in (0, 2 pi]; default 120 deg
  double max_range = 20.0;              // [m] > 0
  double range_noise_std = 0.0;         // [m] >= 0
  double update_rate_hz = 10.0;         // [Hz] > 0
  std::optional<SourceLocation> where;  // set: errors are LoadError at this location
  std::string key_path = "sonar";       // dotted key of this def in the scenario
};

SonarDef default_sonar_def();
// Checks def like the Sonar constructor does (same exceptions and messages).
void validate_sonar_def(const SonarDef& def);
// Beam i's fan angle a_i or e_i [rad] (0 for the altimeter) and unit direction in the body
// frame, as a Sonar of this def has them; no map needed (e.g. to draw rays from logged ranges).
// Checks def first.
struct SonarBeams {
  std::vector<double> angles;
  std::vector<Eigen::Vector3d> directions_B;
};
SonarBeams sonar_beams(const SonarDef& def);
// "multibeam_fan", "forward_looking", "altimeter" (and back; nullopt for anything else).
const char* to_string(SonarDef::Type type);
std::optional<SonarDef::Type> sonar_type_from_string(const std::string& name);

class Sonar {
 public:
  // Checks def (std::invalid_argument naming the field and value, or LoadError at def.where):
  // beams <= 0 (or != 1 for an altimeter), fov not in (0, 2 pi], max_range <= 0,
  // range_noise_std < 0, update_rate_hz <= 0, or any non-finite number. Keeps a handle to the
  // map's tree (the OccupancyMap object itself may go away).
  Sonar(SonarDef def, const OccupancyMap& map);

  const SonarDef& def() const { return def_; }
  int beams() const { return def_.beams; }
  double max_range() const { return def_.max_range; }                // [m]
  double update_period() const { return 1.0 / def_.update_rate_hz; }  // [s]
  // Beam i: fan angle a_i or e_i [rad] (0 for the altimeter) and unit direction in the body frame.
  std::span<const double> beam_angles() const { return angles_; }
  std::span<const Eigen::Vector3d> beam_directions_B() const { return directions_B_; }
  // Beam origin in the world for the body at p_W (body origin) with attitude q_WB.
  Eigen::Vector3d origin_W(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB) const;

  // Noisy ranges [m], one per beam (ranges.size() must equal beams()). See the file comment.
  void scan(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB, Rng& rng,
            std::span<double> ranges) const;
  // The same without noise: the map's ranges.
  void scan_noiseless(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB,
                      std::span<double> ranges) const;
  // out_i = clamp(ranges_i / max_range, 0, 1); the spans may be the same memory.
  void normalised(std::span<const double> ranges, std::span<double> out) const;

 private:
  SonarDef def_;
  OccupancyMap map_;
  std::vector<double> angles_;
  std::vector<Eigen::Vector3d> directions_B_;
};

}  // namespace docksim
