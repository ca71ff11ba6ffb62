// The generated M50 occupant model (`hbm build m50`, src/hbm/body): targets of issue 7 on a
// coarse build (25 mm flesh elements, for speed): total and region masses, stature and
// seated dimensions, counts, mesh quality, time step, initial penetrations; the manifest's
// ids exist in the deck; the written deck re-reads to the same mesh; two builds give the
// same bytes. A picture renders.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hbm/body/generate.hpp"
#include "hbm/inspect/inspect.hpp"
#include "hbm/inspect/mesh_view.hpp"
#include "hbm/io/keyword/reader.hpp"
#include "hbm/io/keyword/writer.hpp"
#include "hbm/render/deck_picture.hpp"

namespace hbm::body {
namespace {

constexpr double kCoarse = 25.0;

struct Built {
  GenerateReport report;
  BodyModel model{kCoarse};
  ModelFiles files;
  std::filesystem::path dir;
  keyword::Deck reread;
  nlohmann::json manifest;
  inspect::InspectReport inspect;
};

std::string text_of(const keyword::Deck& deck) {
  std::ostringstream out;
  keyword::write_deck(deck, out);
  return out.str();
}

const Built& coarse() {
  static const Built* built = [] {
    auto* b = new Built;
    GenerateOptions options;
    options.mesh_size = kCoarse;
    b->model = generate_m50(options, &b->report);
    b->files = model_files(b->model, options, b->report);
    b->dir = std::filesystem::temp_directory_path() / ("hbm_body_test_" + std::to_string(::getpid()));
    write_m50(b->model, options, b->report, b->dir);
    Diagnostics diagnostics;
    b->reread = keyword::read_deck(b->dir / "main.k", diagnostics);
    EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.format_all();
    b->manifest = nlohmann::json::parse(b->files.manifest);
    b->inspect = inspect::inspect_deck(b->reread, b->files.manifest);
    return b;
  }();
  return *built;
}

// One build at the default 9 mm mesh, shared by the tests that need its resolution.
struct Fine {
  GenerateOptions options;  // 9 mm
  GenerateReport report;
  BodyModel model{9.0};
};

const Fine& fine() {
  static const Fine* built = [] {
    auto* f = new Fine;
    f->model = generate_m50(f->options, &f->report);
    return f;
  }();
  return *built;
}

const Measure& measure(const std::string& name, const GenerateReport& report = coarse().report) {
  for (const Measure& m : report.measures)
    if (m.name == name) return m;
  throw std::runtime_error("no measure " + name);
}

TEST(M50Model, TotalMassWithinOnePercentOfTheSheet) {
  const Built& b = coarse();
  EXPECT_NEAR(b.report.total_mass, 76.8, 0.768);
  // The deck (as re-read and summed by inspect) carries the same mass.
  EXPECT_NEAR(b.inspect.mass_total, b.report.total_mass, 0.002 * b.report.total_mass);
}

TEST(M50Model, RegionMassesWithinOneStandardDeviation) {
  const Built& b = coarse();
  ASSERT_EQ(b.inspect.regions.size(), 10u);
  int within = 0;
  for (const inspect::RegionEntry& r : b.inspect.regions) {
    EXPECT_GT(r.sd, 0.0) << r.name;
    within += std::abs(r.mass - r.target) <= r.sd;
  }
  EXPECT_GE(within, 8);
}

// Every dimension within 1 % of the sheet (issue 7) at the default 9 mm mesh: the 25 mm test
// mesh moves the flesh surfaces by up to 10 mm (buttock-knee length +1.8 % there). Targets
// are the ANSUR II matched-subset means (anthropometry-m50.md section 3), retyped here.
TEST(M50Model, StatureAndSeatedDimensions) {
  const GenerateReport& r = fine().report;
  const std::pair<const char*, double> sheet[] = {
      {"stature", 1753.0},          {"sitting_height", 915.2},      {"eye_height_sitting", 801.3},
      {"knee_height_sitting", 550.9}, {"popliteal_height", 431.7},   {"buttock_knee_length", 610.6},
      {"hip_breadth_sitting", 363.7}};
  for (const auto& [name, target] : sheet) EXPECT_NEAR(measure(name, r).value, target, 0.01 * target) << name;
  // The ankle height (sole to ankle centre, lateral malleolus height 71.9 +- 5.3 mm) is no
  // target of its own but a link of the stature chain above: within half its SD. (The
  // 9 mm foot's toe tip lies 4.7 mm deeper than its heel and sets it at 72.7 mm, +1.05 %.)
  EXPECT_NEAR(measure("ankle_height", r).value, 71.9, 0.5 * 5.3);
  // The coarse mesh keeps stature and sitting height (its other dimensions move with the
  // flesh's element size).
  EXPECT_NEAR(measure("stature").value, 1753.0, 17.53);
  EXPECT_NEAR(measure("sitting_height").value, 915.2, 9.152);
}

// Riener and Edrich (1999) passive moments (N m = kN mm; deg: ankle plantarflexion, knee
// and hip flexion positive), retyped from joints.md section 2 independently of joints.cpp.
double published_knee(double a, double k, double h) {
  return std::exp(1.800 - 0.0460 * a - 0.0352 * k + 0.0217 * h) - std::exp(-3.971 - 0.0004 * a + 0.0495 * k - 0.0128 * h) -
         4.820 + std::exp(2.220 - 0.150 * k);
}
double published_ankle(double a, double k) {
  return std::exp(2.1016 - 0.0843 * a - 0.0176 * k) - std::exp(-7.9763 + 0.1949 * a + 0.0008 * k) - 1.792;
}

// A curve's value at x by linear interpolation, as the solver reads *DEFINE_CURVE.
double curve_at(const std::vector<std::pair<double, double>>& c, double x) {
  for (std::size_t i = 1; i < c.size(); ++i)
    if (x <= c[i].first) return c[i - 1].second + (c[i].second - c[i - 1].second) * (x - c[i - 1].first) / (c[i].first - c[i - 1].first);
  return c.back().second;
}

// The knee and ankle stiffness curves (*CONSTRAINED_JOINT_STIFFNESS_GENERALIZED: angle from
// the initial configuration, resisting moment) give no moment in the seated posture, the
// model's reference configuration, so that the legs stay at rest; away from it they follow
// the published law's change with the anatomical angle: M(d) = -(M_RE(phi0 + d) - M_RE(phi0)).
TEST(M50Model, KneeAndAnklePassiveMomentsAreZeroInTheSeatedPosture) {
  // The retyped law reproduces the published tables (joints-riener-edrich-curves.csv).
  EXPECT_NEAR(published_knee(0.0, 30.0, 90.0), 10.091, 1e-3);
  EXPECT_NEAR(published_knee(0.0, 90.0, 0.0), -6.188, 1e-3);
  EXPECT_NEAR(published_ankle(-20.0, 90.0), 7.266, 1e-3);
  EXPECT_NEAR(published_ankle(10.0, 0.0), 1.726, 1e-3);
  const Built& b = coarse();
  auto landmark_at = [&](const std::string& name) {
    const auto& a = b.manifest.at("landmarks").at(name).at("xyz");
    return Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  };
  auto angle = [](const Vec3& u, const Vec3& v) { return std::acos(u.normalized().dot(v.normalized())) * 180.0 / kPi; };
  auto joint = [&](const std::string& name) -> const Joint& {
    for (const Joint& j : b.model.joints)
      if (j.name == name) return j;
    throw std::runtime_error("no joint " + name);
  };
  const Vec3 torso = landmark_at("C7_T1") - landmark_at("h_point");
  for (const std::string side : {"right", "left"}) {
    const Vec3 hip = landmark_at("hip_" + side), knee = landmark_at("knee_" + side), ankle = landmark_at("ankle_" + side);
    const double knee0 = angle(knee - hip, ankle - knee), hip0 = 180.0 - angle(torso, knee - hip);
    EXPECT_NEAR(knee0, 55.8, 0.5) << "the VIVA+ seated knee flexion (joints.md)";
    const auto& kc = joint("knee_" + side).stiffness.moment[0];
    EXPECT_NEAR(curve_at(kc, 0.0), 0.0, 1e-12) << side;
    for (double phi : {30.0, 90.0}) {
      const double expected = -(published_knee(0.0, phi, hip0) - published_knee(0.0, knee0, hip0));
      EXPECT_NEAR(curve_at(kc, deg(phi - knee0)), expected, 1e-6) << side << " knee " << phi;
    }
    EXPECT_GT(curve_at(kc, deg(90.0 - knee0)), 0.0) << "more flexion is resisted";
    // The foot is built at a neutral ankle (0 deg).
    const auto& ac = joint("ankle_" + side).stiffness.moment[0];
    EXPECT_NEAR(curve_at(ac, 0.0), 0.0, 1e-12) << side;
    for (double phi : {-10.0, 20.0}) {
      const double expected = -(published_ankle(phi, knee0) - published_ankle(0.0, knee0));
      EXPECT_NEAR(curve_at(ac, deg(phi)), expected, 1e-6) << side << " ankle " << phi;
    }
  }
}

TEST(M50Model, CountsContactsAndJoints) {
  const inspect::InspectReport& r = coarse().inspect;
  EXPECT_EQ(r.contacts.at("total"), 11);
  EXPECT_EQ(r.contacts.at("CONTACT_AUTOMATIC_SINGLE_SURFACE"), 4);
  EXPECT_EQ(r.contacts.at("CONTACT_AUTOMATIC_SURFACE_TO_SURFACE"), 5);
  EXPECT_EQ(r.contacts.at("CONTACT_TIED_NODES_TO_SURFACE"), 1);
  EXPECT_EQ(r.contacts.at("CONTACT_INTERIOR"), 1);
  EXPECT_EQ(r.joints.at("REVOLUTE"), 8);   // wrists, elbows, knees, ankles
  EXPECT_GE(r.joints.at("SPHERICAL"), 5);  // glenohumeral, hips, C7/T1, ...
  EXPECT_GE(r.joints.at("stiffness"), 4);  // knees and ankles at least
  EXPECT_GT(r.elements.at("hexahedra"), r.elements.at("tetrahedra"));
  EXPECT_GT(r.elements.at("shells"), 0);
  EXPECT_GE(r.elements.at("beams"), 4);  // femur and tibia load cells
  EXPECT_GT(r.elements.at("discrete"), 0);
  EXPECT_EQ(r.elements.at("mass"), 1);   // the brain
  EXPECT_EQ(r.elements.at("deformable") + r.elements.at("rigid"),
            r.elements.at("solids") + r.elements.at("shells"));
}

TEST(M50Model, QualityAndTimeStep) {
  const inspect::InspectReport& r = coarse().inspect;
  EXPECT_EQ(r.inverted, 0);
  EXPECT_GE(r.hex_sj_min, 0.2);
  EXPECT_GE(r.hex_sj_p05, 0.5);
  EXPECT_GE(r.timestep_min, 2.8e-3);  // ms, no mass scaling
}

// Initial penetrations at the default 9 mm mesh (the target is about that model; the 25 mm
// test mesh leaves the pelvis layers and the clavicle skin too little room). Target: 0.1 mm
// in every contact, as inspect's geometry and as the solver sees it (docs/inspect.md).
TEST(M50Model, InitialPenetrationsAtTheDefaultMesh) {
  const GenerateOptions& options = fine().options;
  const GenerateReport& report = fine().report;
  const BodyModel& model = fine().model;
  const ModelFiles files = model_files(model, options, report);
  const auto dir = std::filesystem::temp_directory_path() / ("hbm_body_test_9_" + std::to_string(::getpid()));
  write_m50(model, options, report, dir);
  Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck(dir / "main.k", diagnostics);
  ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.format_all();
  const inspect::InspectReport r = inspect::inspect_deck(deck, files.manifest);
  std::filesystem::remove_all(dir);
  int solver_checked = 0;
  for (const inspect::ContactEntry& c : r.contact_checks) {
    if (!c.checked || c.type.find("TIED") != std::string::npos) continue;
    EXPECT_LE(c.penetration_max, 0.1) << c.name << " (geometry)";
    EXPECT_TRUE(c.solver_checked) << c.name;
    solver_checked += c.solver_checked;
    EXPECT_LE(c.solver_penetration_max, 0.1) << c.name << " (solver)";
  }
  EXPECT_EQ(solver_checked, 9) << "every penalty contact";
}

// The smallest time step at the default 9 mm mesh (issue 7: at least 2.8 us with no mass
// scaling), as LS-DYNA estimates it (l/c) and as hbm's solver takes it, with its
// near-incompressibility factor (core/stable_step.hpp): the neck flesh under the occiput
// set the latter at 2.753 us before the neck core's slope was limited (head_neck.cpp).
TEST(M50Model, TimeStepAtTheDefaultMesh) {
  const Fine& f = fine();
  const ModelFiles files = model_files(f.model, f.options, f.report);
  const auto dir = std::filesystem::temp_directory_path() / ("hbm_body_test_9dt_" + std::to_string(::getpid()));
  write_m50(f.model, f.options, f.report, dir);
  Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck(dir / "main.k", diagnostics);
  ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.format_all();
  inspect::InspectOptions options;
  options.penetration = false;
  const inspect::InspectReport r = inspect::inspect_deck(deck, files.manifest, options);
  std::filesystem::remove_all(dir);
  EXPECT_GE(r.timestep_min, 2.8e-3);
  EXPECT_GE(r.timestep_hbm_min, 2.8e-3);
}

TEST(M50Model, ManifestIdsExistInTheDeck) {
  const Built& b = coarse();
  const inspect::MeshView v = inspect::make_view(b.reread, b.files.manifest);
  std::set<std::int64_t> elements, joint_ids, contact_ids;
  for (const auto* list : {&v.solids, &v.shells, &v.beams, &v.discretes})
    for (const auto& e : *list) elements.insert(e.id);
  for (const keyword::Keyword& kw : b.reread.keywords) {
    if (!kw.spec) continue;
    const bool joint = kw.spec->name.rfind("CONSTRAINED_JOINT_", 0) == 0 && kw.spec->name.find("STIFFNESS") == std::string::npos;
    const bool contact = kw.spec->name.rfind("CONTACT_", 0) == 0;
    for (std::size_t i = 0; i < kw.n_cards(); ++i)
      if (kw.card(i).name() == "id") (joint ? joint_ids : contact_ids).insert(kw.card(i).integer(0));
    if (contact && kw.spec->name == "CONTACT_INTERIOR") contact_ids.insert(static_cast<std::int64_t>(contact_ids.size()) + 1);
  }
  for (const auto& p : b.manifest.at("parts")) EXPECT_TRUE(v.part_index.count(p.at("id").get<std::int64_t>())) << p.dump();
  for (const auto& [name, l] : b.manifest.at("landmarks").items())
    EXPECT_TRUE(v.node_index.count(l.at("node").get<std::int64_t>())) << name;
  for (const auto& j : b.manifest.at("joints")) {
    EXPECT_TRUE(joint_ids.count(j.at("id").get<std::int64_t>())) << j.at("name");
    for (const auto& n : j.at("nodes")) EXPECT_TRUE(v.node_index.count(n.get<std::int64_t>())) << j.at("name");
  }
  for (const auto& s : b.manifest.at("sensors")) {
    for (const auto& n : s.at("nodes")) EXPECT_TRUE(v.node_index.count(n.get<std::int64_t>())) << s.at("name");
    if (s.contains("element")) {
      EXPECT_TRUE(elements.count(s.at("element").get<std::int64_t>())) << s.at("name");
    }
  }
  EXPECT_EQ(b.manifest.at("contacts").size(), 11u);
  for (const auto& c : b.manifest.at("contacts")) {
    const std::int64_t id = c.at("id").get<std::int64_t>();
    EXPECT_TRUE(contact_ids.count(id) || c.at("type") == "*CONTACT_INTERIOR") << c.at("name");
  }
  // Units and frame are stated.
  EXPECT_EQ(b.manifest.at("units").at("length"), "mm");
  EXPECT_EQ(b.manifest.at("frame").at("h_point").size(), 3u);
}

TEST(M50Model, WrittenDeckRereadsToTheSameMesh) {
  const Built& b = coarse();
  const inspect::MeshView read = inspect::make_view(b.reread);
  const inspect::MeshView built = inspect::make_view(merged_deck(b.files.decks));
  ASSERT_EQ(read.x.size(), b.model.mesh.nodes.size());
  ASSERT_EQ(read.x.size(), built.x.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < read.x.size(); ++i) {
    ASSERT_EQ(read.node_id[i], built.node_id[i]);
    worst = std::max(worst, (read.x[i] - b.model.mesh.nodes[i]).norm());
  }
  EXPECT_LT(worst, 1e-3);  // written with 16-wide coordinates
  ASSERT_EQ(read.solids.size(), built.solids.size());
  ASSERT_EQ(read.shells.size(), built.shells.size());
  ASSERT_EQ(read.beams.size(), built.beams.size());
  ASSERT_EQ(read.discretes.size(), built.discretes.size());
  for (std::size_t e = 0; e < read.solids.size(); ++e) {
    ASSERT_EQ(read.solids[e].id, built.solids[e].id);
    ASSERT_EQ(read.solids[e].n, built.solids[e].n);
  }
  for (std::size_t e = 0; e < read.shells.size(); ++e) ASSERT_EQ(read.shells[e].n, built.shells[e].n);
  EXPECT_EQ(read.parts.size(), built.parts.size());
  EXPECT_EQ(read.contacts.size(), 11u);
}

TEST(M50Model, TwoBuildsGiveTheSameBytes) {
  const Built& b = coarse();
  GenerateOptions options;
  options.mesh_size = kCoarse;
  GenerateReport report;
  const BodyModel again = generate_m50(options, &report);
  const ModelFiles files = model_files(again, options, report);
  ASSERT_EQ(files.decks.files.size(), b.files.decks.files.size());
  for (std::size_t f = 0; f < files.decks.files.size(); ++f)
    EXPECT_EQ(text_of(files.decks.files[f].second), text_of(b.files.decks.files[f].second)) << files.decks.files[f].first;
  EXPECT_EQ(files.manifest, b.files.manifest);
  // And the written files are those bytes.
  std::ifstream in(b.dir / "nodes.k", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), text_of(b.files.decks.files[1].second));
}

TEST(M50Model, InspectJsonHasTheRequiredKeys) {
  const nlohmann::json j = inspect::to_json(coarse().inspect);
  for (const char* key : {"mass_total", "cog", "elements", "contacts", "joints", "timestep_min", "regions", "quality",
                          "initial_penetration_max"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"total", "rigid", "deformable", "hexahedra", "tetrahedra", "shells"})
    EXPECT_TRUE(j.at("elements").contains(key)) << key;
  EXPECT_TRUE(j.at("contacts").contains("total"));
  for (const char* key : {"hex_scaled_jacobian_min", "hex_scaled_jacobian_p05", "inverted"})
    EXPECT_TRUE(j.at("quality").contains(key)) << key;
  EXPECT_EQ(j.at("cog").size(), 3u);
  for (const auto& r : j.at("regions"))
    for (const char* key : {"name", "mass", "target", "sd"}) EXPECT_TRUE(r.contains(key)) << key;
  // The centre of gravity of the seated occupant lies above the seat, in the mid-plane.
  EXPECT_NEAR(coarse().inspect.cog.y(), 0.0, 5.0);
}

TEST(M50Model, PictureShowsTheBodyInRegionColours) {
  const Built& b = coarse();
  render::DeckPictureOptions options;
  options.view = render::View::Iso;
  options.width = options.height = 300;
  const render::Image image = render::render_deck(b.reread, b.files.manifest, options);
  ASSERT_EQ(image.rgb.size(), 3u * 300 * 300);
  std::set<int> colours;
  long painted = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    const int c = (image.rgb[i] << 16) | (image.rgb[i + 1] << 8) | image.rgb[i + 2];
    if (c != 0xffffff) ++painted;
    colours.insert(c >> 4);
  }
  EXPECT_GT(painted, 300L * 300 / 10);
  EXPECT_GT(colours.size(), 20u);
}

}  // namespace
}  // namespace hbm::body
