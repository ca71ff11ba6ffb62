#pragma once
// The rib cage: twelve ribs per side (cortical shell tube 0.75 mm with a trabecular core,
// a rigid rib head for the costovertebral joint), costal cartilage to the sternum (ribs
// 1-7) or to the cartilage above (8-10), short tips on the floating ribs (11-12), the
// sternum (cortical shell box around a trabecular core) and the rigid clavicles.
//
// Every component lies in the rib layer just inside the cavity wall C of the trunk
// (trunk_geometry.hpp): the outer edge of each rib and cartilage on C, which is the inner
// surface of the thoracic flesh they are tied to; the viscera keep `kRibLayer` inside C.
//
// Rib placement follows the estimate of skeleton-geometry.md 2.2 (rib plane through the
// rib head from descent, azimuth and roll angles, E); the rib runs along the intersection
// of that plane with C for the Holcombe (2016) male centroid length (S/C) of the rib.

#include <array>
#include <vector>

#include "hbm/body/body_model.hpp"
#include "hbm/body/trunk_geometry.hpp"

namespace hbm::body {

inline constexpr double kRibLayer = 13.0;  // depth of the rib layer inside C (mm)
inline constexpr int kGapLevels = 240, kGapAngles = 360;

struct RibCage {
  std::vector<int> tie_nodes;          // slave nodes of the tied contact (outer edge of ribs and cartilage)
  std::vector<std::vector<int>> tie_groups;  // [tie node]: the nodes that move with it onto the flesh (its section)
  // Cartilage ends tied to their partner: the end sections of 1-7 (on the sternum's lateral
  // face) and the tip node of 8-10 (on the cartilage above).
  std::vector<int> cartilage_end_nodes;
  // The segments those ends lie on (main segments of the tie besides the flesh); their nodes
  // are main nodes and so are not tied to the flesh themselves.
  std::vector<std::array<int, 4>> joint_master;
  // Coverage of the rib layer by rib-cage parts on a (level, angle) grid, 0..1, for the
  // viscera gap: [iu * kGapAngles + it], iu over [0, 1], it over [-pi, pi).
  std::vector<double> coverage;
  struct RibInfo {
    int number = 0, side = 0;
    std::string head_body;             // rigid body of the rib head
    Vec3 head_joint = Vec3::Zero();    // costovertebral joint centre
    std::vector<int> outer_nodes;      // outer-edge node per station (rib then cartilage)
    double length = 0.0;               // rib centroid length as built
    Vec3 end = Vec3::Zero();           // costochondral junction
    double half_breadth = 0.0;         // largest |y| of the rib centroid
  };
  std::vector<RibInfo> ribs;
  std::array<Vec3, 2> clavicle_lateral;  // lateral clavicle ends (acromioclavicular joint)
  std::array<std::vector<Vec3>, 2> clavicle_path;  // clavicle centre lines (outside C, in the flesh)
  double clavicle_radius = 5.5;
  std::array<std::vector<int>, 2> sternum_attachment;  // sternum nodes held by each clavicle
  int sternum_mid_node = -1, sternum_upper_node = -1, sternum_lower_node = -1;
};

RibCage build_ribcage(BodyModel& model, const TrunkGeometry& trunk, const Skeleton& skeleton);

// The viscera's inward offset from C at level u and angle theta: kRibLayer where the rib
// cage lies (within 10 mm of a rib, cartilage or the sternum, intercostal spaces included),
// more where a node of the cage lies deeper (its depth + 2 mm), 0.5 mm elsewhere, blended
// over about 15 mm.
double viscera_gap(const RibCage& cage, double u, double theta);

}  // namespace hbm::body
