// docksim — how an episode touched the station: contact onsets, time in contact, the hardest
// hit, the speed at the first contact, and where on the station each contact began.
//
// Where (ContactZone), from the contact point p and the normal n (from the station towards the
// vehicle) of each onset and q, the point of the hull's axis nearest p (inside the vehicle; its
// side of a thin wall even when Bullet reports p on the wall's far face), in the station frame S:
//   bore     q is enclosed laterally by the station mesh (rays from q along +-y_S and +-z_S
//            all hit it: inside a tube, a cone, a garage) and p is at or behind the front of the
//            capture volume (x_p >= its x_min; without one, the front of the paper box)
//   cone     enclosed, in front of that: the funnel that guides the nose in
//   mouth    not enclosed, on a surface facing the approach (n_x < -0.5) in front of the
//            capture volume: the entrance rim
//   outside  any other contact with the station: its outer walls, its back
//   map      a map obstacle or the seabed
// This is a geometric rule, exact for funnel- and garage-like stations whose opening faces
// -x_S; for other shapes read it as "inside the station's opening or not".
#pragma once

#include <array>
#include <cmath>
#include <memory>

#include "docksim/state.h"

namespace docksim {

struct ScenarioDef;
class StationGeometry;

enum class ContactZone { kOutside, kMouth, kCone, kBore, kMap };
inline constexpr int kContactZones = 5;
const char* to_string(ContactZone z);

struct ContactQuality {
  int onsets = 0;                  // contact onsets (a touch after none in the previous substep)
  double time_s = 0.0;             // [s] time in contact (substeps ending in contact, times h)
  double max_impulse = 0.0;        // [N s] largest contact impulse of one substep: the momentum
                                   // change the station gave the hull (how hard it was hit)
  double first_speed = NAN;        // [m/s] vehicle speed entering the substep of the first onset
  std::array<int, kContactZones> by_zone{};  // onsets per ContactZone
  int zone(ContactZone z) const { return by_zone[static_cast<std::size_t>(z)]; }
  int inside() const { return zone(ContactZone::kMouth) + zone(ContactZone::kCone) + zone(ContactZone::kBore); }
};

// Classifies contact onsets of one scenario (holds the station mesh in S; built once per env).
class ContactClassifier {
 public:
  explicit ContactClassifier(const ScenarioDef& s);
  ~ContactClassifier();
  ContactZone classify(const ContactEvent& e) const;

 private:
  std::unique_ptr<StationGeometry> geometry_;  // null: the station is not a collision body
  int station_index_ = -1;                     // Model::static_meshes index of the station
  double bore_x_ = 0.0;                        // [m] S: front of the capture volume
  Mat3 R_SW_ = Mat3::Identity();
  Vec3 p_WS_ = Vec3::Zero();
};

// Adds one control step of the simulator's contact record (State::contact_events etc.).
void accumulate(ContactQuality& q, const State& s, const ContactClassifier& c);

}  // namespace docksim
