#pragma once
// Model: everything compile derives from a Deck, fixed for the whole run.
//
// Made once by model::compile(const Deck&) and used only as `const Model&` afterwards
// (many threads share it). LS-DYNA ids are turned into dense indices here; messages
// print the ids again. Everything the time loop changes lives in State (state.hpp).
// Arrays are `object_field`; per-node vectors are [3*node + k].

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "hbm/contact/contact_model.hpp"
#include "hbm/core/types.hpp"
#include "hbm/materials/block_io.hpp"
#include "hbm/materials/mat_001_elastic.hpp"
#include "hbm/materials/mat_006_viscoelastic.hpp"
#include "hbm/materials/mat_009_null.hpp"
#include "hbm/materials/mat_020_rigid.hpp"
#include "hbm/materials/mat_024_piecewise_linear_plasticity.hpp"
#include "hbm/materials/mat_057_low_density_foam.hpp"
#include "hbm/materials/mat_077_ogden_rubber.hpp"
#include "hbm/materials/mat_083_fu_chang_foam.hpp"
#include "hbm/materials/mat_181_simplified_rubber.hpp"
#include "hbm/model/curve.hpp"
#include "hbm/model/table.hpp"
#include "hbm/model/joint.hpp"
#include "hbm/model/structural.hpp"

namespace hbm::model {

using materials::kBlockWidth;

// ---------------------------------------------------------------- materials
enum class MaterialLaw : std::uint8_t {
  Unsupported = 0,  // read (density, title) but not simulated: `hbm check` only
  Elastic = 1,
  Viscoelastic = 6,
  Null = 9,
  Rigid = 20,
  PiecewiseLinearPlasticity = 24,
  LowDensityFoam = 57,
  OgdenRubber = 77,
  FuChangFoam = 83,
  SimplifiedRubber = 181,
};

using MaterialParams =
    std::variant<materials::ElasticParams, materials::RigidParams, materials::ViscoelasticParams,
                 materials::NullParams, materials::PiecewiseLinearPlasticityParams,
                 materials::LowDensityFoamParams, materials::OgdenRubberParams, materials::FuChangFoamParams,
                 materials::SimplifiedRubberParams>;

struct Material {
  MaterialId id;
  std::string title;
  std::string keyword;         // "*MAT_ELASTIC" as written (messages)
  MaterialLaw law = MaterialLaw::Elastic;
  double density = 0.0;
  MaterialParams params;
  int n_history = 0;           // history variables per integration point
  double wave_speed = 0.0;     // initial stable wave speed (time step estimate, contact)
  double bulk_modulus = 0.0;   // for contact stiffness
  double shear_modulus = 0.0;  // small-strain shear modulus: hourglass stiffness (IHQ 4, 5)
  double step_factor = 1.0;    // solid time step factor for near incompressibility (solid_step_factor)
  bool uses_deformation_gradient = false;  // the law takes F from the element (hyperelastic, foams)
  bool bulk_viscosity = true;  // false: the law turns the element's bulk viscosity off (foam BVFLAG = 0)
};

// ---------------------------------------------------------------- parts
enum class SolidFormulation : std::uint8_t {
  HexOnePoint = 1,          // ELFORM 1: uniform strain hexahedron, Flanagan-Belytschko
  HexSelectiveReduced = 2,  // ELFORM 2: 2x2x2 deviatoric, one-point volumetric
  TetOnePoint = 10,         // ELFORM 10: constant strain tetrahedron
};

struct Hourglass {
  int type = 1;              // IHQ 1..5 (0 resolved to *CONTROL_HOURGLASS)
  double coefficient = 0.1;  // QM
};

struct BulkViscosity {
  double q1 = 1.5;   // quadratic coefficient
  double q2 = 0.06;  // linear coefficient
};

struct Part {
  PartId id;
  std::string title;
  SectionId section;
  std::string section_keyword = "SECTION_SOLID";
  int elform = 1;                // section ELFORM as given
  MaterialIndex material = kNone;
  Hourglass hourglass;
  BulkViscosity bulk_viscosity;
  bool rigid = false;
  BodyIndex body = kNone;        // rigid body holding this part
  int file = 0, line = 0;        // *PART card location
};

// ---------------------------------------------------------------- element blocks
// One formulation and one part, at most kBlockWidth elements. conn[node][lane].
struct SolidBlock {
  SolidFormulation formulation = SolidFormulation::HexOnePoint;
  PartIndex part = kNone;
  MaterialIndex material = kNone;
  int n = 0;                     // lanes in use
  int element_begin = 0;         // first index into Model::solid_element_id
  int color = 0;                 // blocks of one colour share no node
  int n_points = 1;              // integration points (8 for ELFORM 2)
  std::array<std::array<NodeIndex, kBlockWidth>, 8> conn{};  // unused lanes repeat lane 0
  std::array<double, kBlockWidth> volume0{};                 // initial element volume
  std::array<double, kBlockWidth> root_volume0{};            // cube root of volume0
  std::vector<double> gradient0;  // [3][4][W] b0 / V0 of the initial geometry, only for
                                  // tetrahedra with laws that use F (uses_deformation_gradient)
};

// ---------------------------------------------------------------- rigid bodies
struct RigidBody {
  PartIndex lead_part = kNone;       // part named in messages and rbdout
  std::vector<PartIndex> parts;      // all merged parts (lead first)
  bool nodal = false;                // *CONSTRAINED_NODAL_RIGID_BODY
  std::int64_t nodal_id = 0;         // its PID
  double mass = 0.0;
  Vec3 com0 = Vec3::Zero();          // centre of mass at t = 0
  Mat3 inertia0 = Mat3::Zero();      // inertia tensor about com0, global axes, t = 0
  Mat3 axes0 = Mat3::Identity();     // principal axes (columns), body frame -> global at t = 0
  Vec3 principal = Vec3::Zero();     // principal moments
  int node_begin = 0, node_count = 0;  // range in Model::body_node / body_node_offset
  std::uint8_t translation_fixed = 0;  // global directions fixed (bit k)
  std::uint8_t rotation_fixed = 0;     // global rotations fixed (bit k)
  Vec3 v0 = Vec3::Zero();            // initial velocity of com
  Vec3 omega0 = Vec3::Zero();        // initial angular velocity (global)
};

// ---------------------------------------------------------------- boundary conditions
struct NodalConstraint {  // *BOUNDARY_SPC, *NODE TC/RC
  NodeIndex node = kNone;
  std::uint8_t mask = 0;  // bits 0-2 translations, 3-5 rotations
  double birth = 0.0, death = 1e20;
};

enum class MotionKind : std::uint8_t { Velocity = 0, Acceleration = 1, Displacement = 2 };

struct PrescribedMotion {
  NodeIndex node = kNone;    // node (or kNone for a rigid body)
  BodyIndex body = kNone;    // rigid body (or kNone)
  int dof = 1;               // 1-3 translation, 5-7 rotation (LS-DYNA DOF codes), 4/8 along vector
  Vec3 direction = Vec3::Zero();  // unit direction for DOF 4/8 (and the axis of 1-3/5-7)
  MotionKind kind = MotionKind::Velocity;
  CurveIndex curve = kNone;
  double scale = 1.0;
  double birth = 0.0, death = 1e28;
  std::int64_t id = 0;       // keyword _ID or 0
};

struct BodyLoad {  // *LOAD_BODY_X/Y/Z: base acceleration, bodies feel -a
  int direction = 0;          // 0 x, 1 y, 2 z
  CurveIndex curve = kNone;
  double scale = 1.0;
};

struct RigidBodyLoad {  // *LOAD_RIGID_BODY: force or moment at the centre of mass
  BodyIndex body = kNone;
  int dof = 1;                        // 1-3 force along x, y, z; 5-7 moment about x, y, z
  CurveIndex curve = kNone;
  double scale = 1.0;                 // SF
  CoordinateIndex system = kNone;     // CID: axes of the direction (kNone: global)
};

// ---------------------------------------------------------------- rigid walls
struct RigidWall {
  std::int64_t id = 0;
  std::vector<NodeIndex> nodes;   // secondary nodes
  Vec3 point = Vec3::Zero();      // tail of the normal
  Vec3 normal = Vec3::UnitZ();    // unit outward normal
  bool finite = false;
  Vec3 edge_l = Vec3::UnitX();    // unit edge vector l (finite walls)
  double length_l = 0.0, length_m = 0.0;
  bool moving = false;
  double mass = 0.0, v0 = 0.0;
  double friction = 0.0;          // FRIC (0 frictionless, 1 stick)
  double birth = 0.0, death = 1e20;
};

// ---------------------------------------------------------------- output requests
struct OutputRequests {
  double glstat_dt = 0.0, matsum_dt = 0.0, nodout_dt = 0.0, rbdout_dt = 0.0, rwforc_dt = 0.0;
  double jntforc_dt = 0.0;  // *DATABASE_JNTFORC
  double d3plot_dt = 0.0;
  double rcforc_dt = 0.0, sleout_dt = 0.0;  // *DATABASE_RCFORC, *DATABASE_SLEOUT
  std::vector<NodeIndex> history_nodes;  // *DATABASE_HISTORY_NODE (in input order, unique)
  std::vector<std::string> history_node_labels;
};

// ---------------------------------------------------------------- controls
struct Controls {
  double end_time = 0.0;
  std::int64_t end_cycle = 0;
  double dt_min_factor = 0.0;     // DTMIN: stop when dt < DTMIN * initial dt
  double end_energy = 0.0;        // ENDENG: stop when the energy ratio changes by more than this percentage
  double end_mass = 0.0;          // ENDMAS: stop when added mass exceeds it (percent)
  bool no_solution = false;       // NOSOL
  double dt_init = 0.0;           // DTINIT
  double tssfac = 0.9;
  double dt2ms = 0.0;             // mass-scaling step (LS-DYNA sign convention)
  CurveIndex dt_max_curve = kNone;  // LCTM
  BulkViscosity bulk_viscosity;   // *CONTROL_BULK_VISCOSITY
  bool bulk_viscosity_shells = false;
  Hourglass hourglass;            // *CONTROL_HOURGLASS
  double energy_ratio_limit = 10.0;  // blow-up guard when ENDENG is not given
};

struct Model {
  std::string title;
  std::vector<std::string> files;  // deck files, for messages
  std::string listing;             // compile's echo of the interpreted input (defaults filled in)

  // nodes
  int n_nodes = 0;
  std::vector<std::int64_t> node_id;        // [n] LS-DYNA id
  std::vector<double> node_x0;              // [3n] initial coordinates
  std::vector<double> node_mass;            // [n] lumped mass (deformable elements and mass elements)
  std::vector<BodyIndex> node_body;         // [n] rigid body of the node or kNone
  std::vector<double> node_v0;              // [3n] initial velocity

  // parts, materials, curves
  std::vector<Part> parts;
  std::vector<Material> materials;
  std::vector<Curve> curves;
  std::vector<Table> tables;  // *DEFINE_TABLE, *DEFINE_TABLE_2D (table.hpp), input order

  // every solid element as read (deformable and rigid), for surfaces and output
  std::vector<std::int64_t> solid_id;          // [n_all_solids] LS-DYNA id, input order
  std::vector<PartIndex> solid_part;           // [n_all_solids]
  std::vector<NodeIndex> solid_nodes;          // [8*n_all_solids] N1..N8 (tetrahedra: N1..N4 then N4 repeated)
  std::vector<std::uint8_t> solid_kind;        // [n_all_solids] distinct corner count: 4 tetrahedron, 8 hexahedron ...

  // deformable solid elements in blocks
  std::vector<std::int64_t> solid_element_id;  // [n_solid] in block order
  std::vector<SolidBlock> solid_blocks;
  std::vector<std::int32_t> solid_color_begin;  // [n_colors+1] CSR into solid_color_block
  std::vector<std::int32_t> solid_color_block;  // block indices, colour after colour, increasing

  // mass elements (already in node_mass; kept for mass summaries)
  std::vector<NodeIndex> mass_element_node;
  std::vector<double> mass_element_mass;

  // rigid bodies
  std::vector<RigidBody> bodies;
  std::vector<NodeIndex> body_node;     // nodes of each body (RigidBody::node_begin/count)
  std::vector<double> body_node_offset; // [3*i] node position minus com0 in the principal frame

  // boundary conditions and loads
  std::vector<NodalConstraint> constraints;
  std::vector<PrescribedMotion> motions;
  std::vector<BodyLoad> body_loads;
  std::vector<char> body_load_part;    // [n_parts] 1 when the part feels body loads (*LOAD_BODY_PARTS)
  std::vector<char> node_body_load;    // [n] 1 when the node feels body loads
  std::vector<char> body_body_load;    // [n_bodies] 1 when the rigid body feels body loads
  std::vector<RigidWall> walls;

  // joints, joint stiffnesses, local coordinate systems, rigid-body loads (model/joint.hpp)
  std::vector<CoordinateSystem> coordinate_systems;  // *DEFINE_COORDINATE_NODES/_SYSTEM/_VECTOR, input order
  std::vector<Joint> joints;                         // *CONSTRAINED_JOINT_<type>, input order
  std::vector<JointStiffness> joint_stiffnesses;     // *CONSTRAINED_JOINT_STIFFNESS_<option>, input order
  std::vector<RigidBodyLoad> rigid_body_loads;       // *LOAD_RIGID_BODY

  // contacts: penalty interfaces, tied interfaces, interior contact (contact/contact_model.hpp)
  contact::ContactModel contact;

  // shells, beams, discrete elements, seat belts, cross sections (model/structural.hpp)
  std::vector<double> node_inertia;        // [n] lumped rotational inertia (0: the node has no rotational DOF)
  std::vector<NodeIndex> rotational_nodes; // free nodes (no rigid body) with rotational inertia, increasing
  ShellElements shells;
  BeamElements beams;
  DiscreteElements discretes;
  BeltSystem belts;
  StructuralOutput structural_output;      // elout, deforc, sbtout, secforc, element histories

  OutputRequests output;
  Controls controls;

  double total_mass() const;
  NodeIndex find_node(std::int64_t id) const;  // kNone when absent (binary search on a sorted copy)
  std::vector<std::pair<std::int64_t, NodeIndex>> node_lookup;  // sorted (id, index)
};

}  // namespace hbm::model
