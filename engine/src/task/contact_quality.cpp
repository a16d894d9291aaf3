#include "docksim/contact_quality.h"

#include "docksim/scenario.h"
#include "docksim/station_geometry.h"

namespace docksim {

const char* to_string(ContactZone z) {
  switch (z) {
    case ContactZone::kOutside: return "outside";
    case ContactZone::kMouth: return "mouth";
    case ContactZone::kCone: return "cone";
    case ContactZone::kBore: return "bore";
    case ContactZone::kMap: return "map";
  }
  return "?";
}

ContactClassifier::ContactClassifier(const ScenarioDef& s) {
  const StationFrame f = station_frame(s.station);
  R_SW_ = f.R_WS.transpose();
  p_WS_ = f.p_WS;
  const DockingDef& d = s.station.docking;
  bore_x_ = d.capture.defined() ? d.capture.front_x() : d.goal_S.x() + d.success.x_min;
  if (s.station_mesh_W && s.station.collisions) {  // compile_scenario puts the station first
    geometry_ = std::make_unique<StationGeometry>(*s.station_mesh_W, f);
    station_index_ = 0;
  }
}

ContactClassifier::~ContactClassifier() = default;

ContactZone ContactClassifier::classify(const ContactEvent& e) const {
  if (!geometry_ || e.static_index != station_index_) return ContactZone::kMap;
  const Vec3 n_S = R_SW_ * e.normal_W;
  const Vec3 p_S = R_SW_ * (e.point_W - p_WS_);
  const Vec3 q_S = R_SW_ * (e.axis_point_W - p_WS_);
  if (geometry_->enclosed(q_S)) return p_S.x() >= bore_x_ ? ContactZone::kBore : ContactZone::kCone;
  if (n_S.x() < -0.5 && p_S.x() < bore_x_) return ContactZone::kMouth;
  return ContactZone::kOutside;
}

void accumulate(ContactQuality& q, const State& s, const ContactClassifier& c) {
  for (const ContactEvent& e : s.contact_events) {
    if (q.onsets == 0) q.first_speed = e.speed;
    ++q.onsets;
    ++q.by_zone[static_cast<std::size_t>(c.classify(e))];
  }
  q.time_s += s.contact_time;
  q.max_impulse = std::max(q.max_impulse, s.max_contact_impulse);
}

}  // namespace docksim
