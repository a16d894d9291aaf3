// docksim figures — the colours of a figure, shared by its static part (scene_builder.cpp), its
// time-dependent part (figure_time.cpp) and its legend (figure_legend.cpp). Linear RGBA as written.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "docksim/render.h"
#include "docksim/scene_builder.h"

namespace docksim::figure_detail {

inline const Eigen::Vector4f kStation{0.80f, 0.82f, 0.84f, 1.f};
inline const Eigen::Vector4f kHull{1.0f, 0.78f, 0.22f, 1.f};  // signal yellow
inline const Eigen::Vector4f kFins{0.16f, 0.18f, 0.21f, 1.f};
inline const Eigen::Vector4f kRegion{0.25f, 0.95f, 0.55f, 0.26f};
inline const Eigen::Vector4f kRegionLine{0.35f, 0.95f, 0.60f, 0.85f};
inline const Eigen::Vector4f kGoalZone{0.60f, 1.00f, 0.45f, 0.50f};
inline const Eigen::Vector4f kGoalZoneLine{0.75f, 1.00f, 0.55f, 1.f};
inline const Eigen::Vector4f kSeabed{0.14f, 0.26f, 0.33f, 1.f};      // decorative seabed
inline const Eigen::Vector4f kSeabedGrid{0.24f, 0.38f, 0.45f, 1.f};
inline const Eigen::Vector4f kMapSeabed{0.42f, 0.38f, 0.27f, 1.f};   // the scenario's seabed
inline const Eigen::Vector4f kMapSeabedGrid{0.55f, 0.50f, 0.36f, 1.f};
inline const Eigen::Vector4f kObstacle{0.78f, 0.42f, 0.26f, 1.f};    // rust
inline const Eigen::Vector4f kDocked{0.25f, 0.92f, 0.35f, 1.f};
inline const Eigen::Vector4f kFailed{0.95f, 0.18f, 0.18f, 1.f};
inline const Eigen::Vector4f kContact{1.0f, 0.30f, 0.85f, 0.9f};     // magenta
inline const Eigen::Vector4f kSonarHit{1.0f, 0.32f, 0.16f, 1.0f};
inline const Eigen::Vector4f kSonarMiss{0.55f, 0.75f, 0.85f, 0.45f};
inline const Eigen::Vector4f kBannerDocked{0.13f, 0.55f, 0.22f, 0.92f};
inline const Eigen::Vector4f kBannerFailed{0.70f, 0.12f, 0.12f, 0.92f};
inline const Eigen::Vector4f kBannerRunning{0.25f, 0.32f, 0.38f, 0.92f};

// [px] radius of a contact disc: area proportional to the impulse, 4 px at 10 N s, 1.5..16 px.
float contact_radius_px(double impulse_Ns);

// Legend lines of the static part of a figure (station, region, success zone, map, workspace,
// current) and of the time-dependent part (paths, markers, vehicle, sonar, contacts).
std::vector<LegendEntry> static_legend(const ScenarioDef& s, const RenderScene& scene, bool map_seabed);
std::vector<LegendEntry> moving_legend(const ScenarioDef& s, const std::vector<TrajectoryData>& trajectories,
                                       const FigureOptions& o, bool sonar_drawn, bool sonar_recomputed,
                                       bool contacts_drawn);

}  // namespace docksim::figure_detail
