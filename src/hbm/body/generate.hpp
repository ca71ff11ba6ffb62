#pragma once
// `hbm build m50`: the simplified 50th-percentile male seated occupant, generated from the
// tables of anthropometry.cpp, skeleton.cpp, materials.cpp and joints.cpp (sources cited
// there) and written as an LS-DYNA keyword deck with a manifest (docs/body_model.md).
//
// Units mm, ms, kg, kN, GPa. Frame: the VIVA+ 50M seated frame, x forward, y to the
// occupant's left, z up; origin about the mid-point of the hip joint centres (H-point at
// (3.9, 0, 3.7) mm). The generator is deterministic: the same options give the same bytes.

#include <filesystem>
#include <string>
#include <vector>

#include "hbm/body/body_model.hpp"
#include "hbm/body/deck_assembly.hpp"
#include "hbm/body/mass.hpp"
#include "hbm/body/measure.hpp"

namespace hbm::body {

struct GenerateOptions {
  double mesh_size = 9.0;  // target flesh element edge (mm); 3 gives the detailed-model density
  unsigned seed = 0;       // recorded only: the M50 model has no random input
  bool refine_bones = true;  // rigid bone shells subdivided to about 5 mm (bone_surface.hpp)
};

struct GenerateReport {
  double seconds = 0.0;
  int n_nodes = 0, n_hex = 0, n_tet = 0, n_shell = 0, n_beam = 0, n_discrete = 0;
  int n_deformable = 0, n_rigid = 0;
  std::vector<RegionMass> regions;
  std::vector<Measure> measures;
  double total_mass = 0.0;
  std::vector<std::string> notes;
};

BodyModel generate_m50(const GenerateOptions& options, GenerateReport* report = nullptr);

// The model folder in memory: the decks of its files and the manifest.json text.
struct ModelFiles {
  ModelDecks decks;
  std::string manifest;
};
ModelFiles model_files(const BodyModel& model, const GenerateOptions& options, const GenerateReport& report);

// Writes DIR/main.k (with nodes.k, elements.k, parts.k, contacts.k, joints.k, sensors.k)
// and DIR/manifest.json.
void write_m50(const BodyModel& model, const GenerateOptions& options, const GenerateReport& report,
               const std::filesystem::path& dir);

}  // namespace hbm::body
