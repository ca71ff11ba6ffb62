#pragma once
// `hbm inspect DECK`: what a model deck contains and how fit it is to run.
//
//   counts    elements by type, rigid / deformable, contacts by type, joints by type;
//   mass      by body region (the model folder's manifest.json gives the regions and their
//             targets), total mass and centre of gravity: deformable solids volume x density,
//             deformable shells area x thickness x density, rigid parts their *PART_INERTIA
//             mass (else their elements'), mass elements;
//   time step per deformable element, no mass scaling: solids characteristic length
//             (solid_kernel.hpp: hexahedra V / A_max, tetrahedra the smallest altitude) over
//             the wave speed; shells area / longest side over the plate wave speed
//             (wave_speed.hpp); the 20 controlling elements;
//   quality   hexahedron scaled Jacobian (minimum, 5th percentile, histogram), aspect ratio,
//             warpage, tetrahedron quality, inverted elements (quality.hpp);
//   contacts  the largest initial penetration of each contact (slave nodes inside a
//             master solid, by their distance to the master's exterior surface, or closer than
//             half the thickness to a master shell), and the solver's own view of it
//             (solver_penetration.hpp); initial_penetration_max is the larger of the two;
//             the tied contact's largest slave-to-surface distance instead; free edges in
//             each contact's surfaces;
//   bones     median and largest edge of every rigid shell part (rigid_edges.hpp).

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hbm/core/types.hpp"
#include "hbm/io/keyword/deck.hpp"
#include "hbm/inspect/rigid_edges.hpp"

namespace hbm::inspect {

struct InspectOptions {
  bool penetration = true;
  int n_controlling = 20;
};

struct TimestepEntry {
  std::int64_t element = 0;
  std::int64_t part = 0;
  std::string kind;  // "hexahedron", "tetrahedron", "shell"
  double dt = 0.0, length = 0.0, wave_speed = 0.0;
};

struct RegionEntry {
  std::string name;
  double mass = 0.0, target = 0.0, sd = 0.0;
  double left = 0.0, right = 0.0;  // limbs: each side
};

struct ContactEntry {
  std::int64_t id = 0;
  std::string name, type;
  double penetration_max = 0.0;  // mm (tied: largest slave distance to the surface)
  int penetrating_nodes = 0;
  int slave_nodes = 0;            // nodes checked (both sides of a surface-to-surface contact)
  int free_edges = 0;
  std::int64_t worst_node = 0;
  bool checked = true;            // false: interior contacts (no surfaces to penetrate)
  // The solver's view of the same contact (solver_penetration.hpp); penalty contacts only.
  bool solver_checked = false;
  double solver_penetration_max = 0.0;
  int solver_penetrating_nodes = 0;
  std::int64_t solver_worst_node = 0;
};

struct InspectReport {
  std::map<std::string, long> elements;  // total, rigid, deformable, hexahedra, tetrahedra, ...
  std::map<std::string, int> contacts;   // total and per keyword
  std::map<std::string, int> joints;     // total and per type
  double mass_total = 0.0;
  Vec3 cog = Vec3::Zero();
  std::vector<RegionEntry> regions;
  double timestep_min = 0.0;             // ms, l / c (the LS-DYNA estimate before TSSFAC)
  double timestep_solid_min = 0.0, timestep_shell_min = 0.0;
  double timestep_hbm_min = 0.0;         // with hbm's near-incompressibility factor (core/stable_step.hpp)
  std::vector<TimestepEntry> controlling;
  double hex_sj_min = 1.0, hex_sj_p05 = 1.0;
  std::vector<long> hex_sj_histogram;    // bins [<=0, 0-0.1, ..., 0.9-1]
  double aspect_max = 0.0, aspect_p95 = 0.0, warpage_max = 0.0, warpage_p95 = 0.0;
  double tet_quality_min = 1.0;
  std::vector<long> tet_quality_histogram;
  long inverted = 0;
  std::vector<RigidEdgeEntry> rigid_edges;  // per rigid shell part
  std::vector<ContactEntry> contact_checks;
  double initial_penetration_max = 0.0;
  double tied_gap_max = 0.0;
  int compile_errors = 0, compile_warnings = 0;
  std::vector<std::string> notes;
};

InspectReport inspect_deck(const keyword::Deck& deck, const std::string& manifest_json,
                           const InspectOptions& options = {});

nlohmann::json to_json(const InspectReport& report);
std::string to_text(const InspectReport& report);

}  // namespace hbm::inspect
