#include "app/commands.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/cache_match.hpp"
#include "app/huge_page_relaunch.hpp"
#include "io/trajectory_cache.hpp"
#include "model/dynamics.hpp"
#include "model/frame_clip.hpp"
#include "model/model.hpp"
#include "model/quick_release.hpp"
#include "model/rigid_restraints.hpp"
#include "model/static_equilibrium.hpp"
#include "model/tension_length.hpp"
#include "model/trajectory_sample.hpp"
#include "scene/scene.hpp"
#include "solve/linearised_modes.hpp"
#include "solve/modal_analysis.hpp"
#include "solve/spectrum_summary.hpp"
#include "solve/trajectory.hpp"
#include "util/atomic_file.hpp"
#include "util/errors.hpp"
#include "util/shell_quote.hpp"

namespace myofem::app {

namespace {

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

Eigen::VectorXd body_displacement(const model::MuscleSystem& system, const Eigen::VectorXd& free) {
  return system.full(free);
}

std::string format_number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return buffer;
}

/// Draws a plot with tools/plot_experiment.py (matplotlib); the CSV stays the source of truth.
void plot(const std::string& kind, const std::vector<std::string>& csv_paths, const std::string& plot_path,
          std::ostream& log) {
  if (plot_path.empty()) return;
  // Debian's interpreter has python3-matplotlib; another python3 on PATH may not
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string script = std::string(MYOFEM_SOURCE_DIR) + "/tools/plot_experiment.py";
  std::string command = python + " " + shell_quote(script) + " " + kind + " " + shell_quote(csv_paths.front()) + " " +
                        shell_quote(plot_path);
  for (std::size_t i = 1; i < csv_paths.size(); ++i) command += " " + shell_quote(csv_paths[i]);
  const int status = std::system(command.c_str());
  // the script exits 2 when it could not write the picture (a full device)
  if (status != 0 && WIFEXITED(status) && WEXITSTATUS(status) == 2) throw InputError(plot_path, 0, "write failed");
  if (status != 0) throw InputError(plot_path, 0, "plotting failed (needs python3-matplotlib)");
  log << "wrote " << plot_path << "\n";
}

void print_integrator_stats(const solve::IntegratorStats& s, std::ostream& log) {
  log << "cvode: steps " << s.steps << ", rhs evaluations " << s.rhs_evals << ", linear setups " << s.linear_setups
      << ", factorizations " << s.factorizations << ", jacobian evaluations " << s.jacobian_evals
      << ", newton iterations " << s.newton_iters << ", convergence failures " << s.newton_conv_fails
      << ", error test failures " << s.error_test_fails;
  if (s.stability_order_reductions > 0) log << ", stability order reductions " << s.stability_order_reductions;
  log << "\n";
}

/// Simulates the render clip's frames and writes them as a trajectory cache
/// (nothing on a failure: a cache holds the whole clip or does not exist).
void write_cache(const scene::Scene& scene, const model::Model& model, const std::string& path, bool print_stats,
                 std::ostream& log) {
  const model::Dynamics dynamics(model);
  io::TrajectoryCache cache;
  cache.header = clip_cache_header(scene, model.fibers ? model.fibers->num_fibers() : 0);
  const auto& times = cache.header.frame_times;
  const auto stats = dynamics.integrate(
      scene.simulation.integrator, scene.simulation.duration, 1.0 / scene.render.fps,
      [&](double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
        if (cache.frames.size() < times.size()) cache.frames.push_back(dynamics.sample(t, u, v));
      },
      times.back());
  if (print_stats) print_integrator_stats(stats, log);
  io::write_trajectory_cache(path, cache);
  log << "wrote " << cache.frames.size() << " frames to " << path << "\n";
}

std::string json_vector(const Eigen::Vector3d& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}

double degrees(double radians) { return radians * 180.0 / M_PI; }

std::string joint_json(const model::JointModel& joint) {
  const auto& body = joint.body;
  std::ostringstream out;
  out << "{\"name\": " << json_string(joint.name) << ", \"coupling\": \"" << (joint.dynamic ? "dynamic" : "kinematic")
      << "\", \"hinge\": " << json_vector(body.joint.hinge) << ", \"axis\": " << json_vector(body.joint.axis)
      << ", \"insertion\": " << json_vector(body.insertion)
      << ", \"rest_angle_deg\": " << format_number(degrees(body.joint.rest_angle)) << ", \"limits_deg\": ["
      << format_number(degrees(body.joint.min_angle)) << ", " << format_number(degrees(body.joint.max_angle))
      << "], \"end_nodes\": " << joint.nodes.size();
  if (joint.dynamic)
    out << ", \"mass_g\": " << format_number(body.mass) << ", \"hand_mass_g\": " << format_number(body.hand_mass)
        << ", \"inertia_g_cm2\": " << format_number(body.inertia)
        << ", \"initial_angle_deg\": " << format_number(degrees(joint.initial_angle))
        << ", \"insertion_tendons\": " << joint.tendons.nodes.size();
  out << "}";
  return out.str();
}

/// One JSON object per [[collider]]: what it is and what collides with it.
std::string colliders_json(const scene::Scene& scene) {
  if (scene.colliders.empty()) return "[]";
  std::string out = "[";
  for (std::size_t i = 0; i < scene.colliders.size(); ++i) {
    const auto& c = scene.colliders[i];
    out += i ? ",\n    {" : "\n    {";
    out += "\"name\": " + json_string(c.name) + ", \"shape\": " + json_string(c.distance->shape());
    if (c.num_triangles > 0) out += ", \"triangles\": " + std::to_string(c.num_triangles);
    out += ", \"stiffness\": " + format_number(c.law.stiffness) + ", \"margin_cm\": " + format_number(c.law.margin) +
           ", \"damping\": " + format_number(c.damping) + ", \"nodes\": " + std::to_string(c.nodes.size()) +
           ", \"surfaces\": [";
    for (std::size_t k = 0; k < c.surfaces.size(); ++k)
      out += (k ? ", " : "") + json_string(scene.surfaces[c.surfaces[k]].name);
    out += "]}";
  }
  return out + "\n  ]";
}

/// The deepest penetration into any collider, of nodes or embedded vertices, cm.
double deepest_penetration(const contact::ContactSet& contact, const Eigen::VectorXd& positions) {
  double deepest = 0.0;
  for (const auto& p : contact.penetrations(positions)) deepest = std::max({deepest, p.nodes, p.vertices});
  return deepest;
}

void report_contact(const contact::ContactSet& contact, const Eigen::VectorXd& positions, std::ostream& log) {
  const auto penetrations = contact.penetrations(positions);
  for (std::size_t i = 0; i < penetrations.size(); ++i) {
    const auto& p = penetrations[i];
    log << "contact '" << contact.colliders()[i].name << "': deepest penetration " << format_number(p.nodes)
        << " cm (nodes)";
    if (!contact.colliders()[i].surfaces.empty()) log << ", " << format_number(p.vertices) << " cm (surface vertices)";
    log << ", closest distance " << format_number(p.closest_distance) << " cm\n";
  }
}

}  // namespace

void run_info(const std::string& scene_path, std::ostream& out) {
  const scene::Scene scene = scene::load_scene(scene_path);
  const model::Model model = model::build_model(scene, 0.0, model::ModelParts::summary);
  const fem::ElasticBody& body = *model.body;
  const int num_fibers = model.fibers ? model.fibers->num_fibers() : 0;
  out << "{\n"
      << "  \"scene\": " << json_string(scene_path) << ",\n"
      << "  \"nodes\": " << scene.mesh.num_nodes() << ",\n"
      << "  \"unused_nodes\": " << scene.mesh.unused_node_ids.size() << ",\n"
      << "  \"elements\": " << scene.mesh.num_elements() << ",\n"
      << "  \"dofs\": " << scene.mesh.num_dofs() << ",\n"
      << "  \"free_dofs\": " << body.dofs().num_free() << ",\n"
      << "  \"fibers\": " << num_fibers << ",\n"
      << "  \"tendons\": " << model.tendons.num_tendons() << ",\n"
      << "  \"surfaces\": " << scene.surfaces.size() << ",\n"
      << "  \"colliders\": " << colliders_json(scene) << ",\n"
      << "  \"material\": " << json_string(std::string(choice_name(scene.material_model))) << ",\n"
      << "  \"mass_g\": " << format_number(body.total_mass()) << ",\n"
      // the clip `render` draws, so that a farm can split it without simulating
      << "  \"frames\": " << model::frame_clip(scene).size() << ",\n"
      << "  \"fps\": " << format_number(scene.render.fps);
  if (model.joint) out << ",\n  \"joint\": " << joint_json(*model.joint);
  out << "\n}\n";
}

void run_static(const std::string& scene_path, const std::string& csv_path, std::ostream& log) {
  if (!csv_path.empty()) check_writable(csv_path);
  const scene::Scene scene = scene::load_scene(scene_path);
  relaunch_if_large(scene.mesh.num_dofs());
  const model::Model model = model::build_model(scene, 0.0);
  // a rigid motion nothing holds makes the equilibrium singular: refused before any solve
  model::require_held(scene, model);
  const fem::ElasticBody& body = *model.body;
  // muscle forces or large deformation: Newton, ramping the loads and the t = 0 activation
  const double activation = model.activation ? (*model.activation)(0.0) : 0.0;
  // a dynamic [joint]'s body hangs on the muscle; a kinematic one follows its end
  std::optional<double> joint_angle;
  Eigen::VectorXd free_u;
  if (model.joint && model.joint->dynamic) {
    model::JointedEquilibrium equilibrium = model::jointed_static_equilibrium(model, activation);
    free_u = std::move(equilibrium.displacement);
    joint_angle = equilibrium.angle;
  } else {
    free_u = model::static_equilibrium(model, activation);
  }
  const Eigen::VectorXd u = body.dofs().expand(free_u);
  if (model.joint && !joint_angle) joint_angle = model::follow_angle(*model.joint_spec, scene.mesh.nodes, u);

  const auto& mesh = scene.mesh;
  int largest = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (u.segment<3>(3 * n).stableNorm() > u.segment<3>(3 * largest).stableNorm()) largest = n;
  log << "static: " << mesh.num_nodes() << " nodes, " << body.dofs().num_free()
      << " free dofs; largest displacement " << format_number(u.segment<3>(3 * largest).stableNorm())
      << " cm at node " << mesh.node_ids[largest] << "\n";
  if (joint_angle)
    log << "static: [joint] '" << model.joint->name << "' at " << format_number(*joint_angle * 180.0 / M_PI)
        << " deg (" << (model.joint->dynamic ? "held by the muscle" : "following the muscle's end") << ")\n";
  if (model.contact) {
    const auto& nodes = mesh.nodes;
    report_contact(*model.contact, Eigen::Map<const Eigen::VectorXd>(nodes.data(), nodes.size()) + u, log);
  }

  if (csv_path.empty()) return;
  write_file_atomically(csv_path, [&](std::ostream& csv) {
    csv << "node,x,y,z,ux,uy,uz\n";
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      csv << mesh.node_ids[n];
      for (int d = 0; d < 3; ++d) csv << ',' << format_number(mesh.nodes(n, d));
      for (int d = 0; d < 3; ++d) csv << ',' << format_number(u[3 * n + d]);
      csv << '\n';
    }
  });
}

namespace {

/// What `modes` linearises: a line for the header.
std::string linearisation_summary(const scene::Scene& scene, const model::Model& model, const ModesRequest& request,
                                  double activation) {
  std::string what = request.elastic_only ? "the elastic body alone (no fibers, tendons, contact, loads)"
                     : request.time       ? "the model `simulate` integrates, about its state at t = " +
                                          format_number(*request.time) + " s"
                                          : "the model `simulate` integrates, about the static equilibrium";
  if (!request.elastic_only) {
    if (model.fibers) what += ", fibers at activation " + format_number(activation);
    if (model.tendons.num_tendons() > 0) what += ", " + std::to_string(model.tendons.num_tendons()) + " tendons";
    if (model.contact) what += ", contact";
    if (model.operators->nonlinear) what += ", " + std::string(choice_name(scene.material_model)) + " elasticity";
    if (model.joint)
      what += model.joint->dynamic ? ", with the [joint]'s body on its hinge (its angle one more DOF)"
                                   : " (the kinematic [joint] only follows the muscle: left out)";
  }
  return what;
}

std::string hz_or_nan(double omega) { return std::isfinite(omega) ? format_number(omega / (2.0 * M_PI)) : "nan"; }

/// The state `modes` linearises about: free displacements and velocities, cm, cm/s.
struct LinearisationPoint {
  double time = 0.0;
  Eigen::VectorXd displacement, velocity;
  std::string at_rest_because;  ///< why the rest state stands in for the equilibrium, if it does
};

/// The state `simulate` reaches at `time` (its dense output there): the
/// muscle's, or with `with_joint` the whole state, the joint's angle last.
LinearisationPoint simulated_state(const scene::Scene& scene, const model::Model& model, double time, bool with_joint) {
  const model::Dynamics dynamics(model);
  LinearisationPoint point;
  dynamics.integrate(scene.simulation.integrator, time, time,
                     [&](double t, const Eigen::VectorXd& state, const Eigen::VectorXd& velocity) {
                       point.time = t;
                       point.displacement = with_joint ? state : dynamics.muscle_part(state);
                       point.velocity = with_joint ? velocity : dynamics.muscle_part(velocity);
                     });
  return point;
}

}  // namespace

void run_modes(const ModesRequest& request, std::ostream& out) {
  if (!request.csv_path.empty()) check_writable(request.csv_path);
  const std::string& scene_path = request.scene_path;
  const scene::Scene scene = scene::load_scene(scene_path);
  relaunch_if_large(scene.mesh.num_dofs());
  const model::Model model = model::build_model(scene, request.time.value_or(0.0));
  const fem::ElasticBody& body = *model.body;
  // a dynamic [joint]'s body is part of the motion: its angle is one more DOF
  const bool with_joint = model.joint && model.joint->dynamic && !request.elastic_only;
  const int n = body.dofs().num_free() + (with_joint ? 1 : 0);
  if (request.count >= n)
    throw InputError(scene_path, 0, "--count " + std::to_string(request.count) + ": the model has only " +
                                        std::to_string(n) + " free DOFs");
  const bool damped = request.damped || request.spectrum;
  if (damped && n > solve::max_dense_modal_dofs)
    throw InputError(scene_path, 0, "--damped/--spectrum: the damped eigenproblem is solved densely, for at most " +
                                        std::to_string(solve::max_dense_modal_dofs) + " free DOFs; this model has " +
                                        std::to_string(n));
  if (request.activation && !model.fibers)
    throw InputError(scene_path, 0, "--activation: the scene has no [muscle] fibers to activate");
  if (request.activation && request.time)
    throw InputError(scene_path, 0, "--activation and --time: at --time the activation is the scene's");
  if (request.elastic_only && (request.activation || request.time))
    throw InputError(scene_path, 0, "--elastic: the body alone is linearised at rest (no --activation or --time)");
  const double activation = request.activation ? *request.activation
                            : model.activation ? (*model.activation)(request.time.value_or(0.0))
                                               : 0.0;

  // the elastic body alone: its Rayleigh damping, no fibers, tendons, contact or loads
  model::MuscleSystem muscle_system =
      request.elastic_only ? model::MuscleSystem(body, *model.operators, std::nullopt, {},
                                                 muscle::Activation(muscle::PiecewiseLinear::constant(0.0)))
      : request.time ? model.system()
                     : model.system_with_activation(activation);
  std::optional<model::JointedMuscleSystem> jointed;
  if (with_joint) jointed.emplace(model.jointed(std::move(muscle_system)));
  const solve::SecondOrderSystem& system =
      jointed ? static_cast<const solve::SecondOrderSystem&>(*jointed) : muscle_system;
  // free-free modes are legitimate: the motions nothing holds are zero modes
  const auto free_motions = model::free_rigid_motions(model, request.elastic_only);
  int num_rigid = 0;
  for (const auto& motions : free_motions) num_rigid += motions.count();
  LinearisationPoint point;
  if (request.time) {
    point = simulated_state(scene, model, *request.time, with_joint);
  } else {
    point.displacement = Eigen::VectorXd::Zero(n);
    point.velocity = Eigen::VectorXd::Zero(n);
    if (num_rigid > 0 && !request.elastic_only && !model::is_linear_elastic(model)) {
      // no equilibrium to find: a load along a free motion has none, and one
      // without is not unique
      point.at_rest_because = model::free_motions_phrase(model, free_motions);
    } else if (!request.elastic_only && !model::is_linear_elastic(model)) {
      try {
        if (jointed) {
          const model::JointedEquilibrium equilibrium = model::jointed_static_equilibrium(model, activation);
          point.displacement << equilibrium.displacement, equilibrium.angle - model.joint->initial_angle;
        } else {
          point.displacement = model::static_equilibrium(model, activation);
        }
      } catch (const SolverError& e) {
        // a body nothing holds against its loads (free, under gravity) has no
        // equilibrium: its modes about the rest state are still meaningful
        point.at_rest_because = e.what();
      }
    }
  }
  solve::LinearisedModes modes =
      solve::linearised_modes(system, point.time, point.displacement, point.velocity, request.count, damped);
  const int num_zero = solve::zero_rigid_modes(modes, num_rigid);
  const Eigen::VectorXd hz = modes.undamped_hz();

  // the plain listing keeps the contract's format (mode frequency_hz rows):
  // what was linearised goes to stderr there, to the annotated listing otherwise
  std::ostream& notes = damped ? out : std::cerr;
  notes << "# modes of " << linearisation_summary(scene, model, request, activation) << "; " << n << " free DOFs\n";
  if (!point.at_rest_because.empty())
    notes << "# no static equilibrium (" << point.at_rest_because << "): linearised about the rest state instead\n";
  if (num_rigid > 0) {
    notes << "# " << num_rigid << " rigid-body mode" << (num_rigid > 1 ? "s" : "") << ": "
          << model::free_motions_phrase(model, free_motions) << "; ";
    if (num_zero > 0)
      notes << "mode" << (num_zero > 1 ? "s 1-" + std::to_string(num_zero) : std::string(" 1")) << " at frequency 0";
    if (num_zero < std::min(num_rigid, request.count))
      notes << (num_zero > 0 ? ", " : "") << std::min(num_rigid, request.count) - num_zero
            << " resisted by the linearisation (tension)";
    notes << "\n";
  }
  if (modes.stiffness_asymmetry > 1e-12)
    notes << "# K = -df/du is not symmetric (|K - K^T|/|K| = " << format_number(modes.stiffness_asymmetry)
        << "): frequency_hz is of its symmetric part; the damped columns use K itself\n";
  if (damped)
    out << "# frequency_hz: K phi = w^2 M phi; natural_hz |lambda|/2pi, damped_hz Im(lambda)/2pi and damping_ratio "
           "-Re(lambda)/|lambda| of (lambda^2 M + lambda D + K) phi = 0 (overdamped: the real pair's); nan: unpaired\n";
  out << (damped ? "mode frequency_hz natural_hz damped_hz damping_ratio\n" : "mode frequency_hz\n");
  auto row = [&](int i, char separator) {
    std::string line = std::to_string(i + 1) + separator + format_number(hz[i]);
    if (damped) {
      const solve::DampedMode& d = modes.damped[static_cast<std::size_t>(i)];
      line += separator + hz_or_nan(d.natural_omega) + separator + hz_or_nan(d.damped_omega) + separator +
              (std::isnan(d.damping_ratio) ? std::string("nan") : format_number(d.damping_ratio));
    }
    return line + '\n';
  };
  for (int i = 0; i < hz.size(); ++i) out << row(i, ' ');
  if (request.spectrum) solve::print_spectrum(modes.eigenvalues, out);
  if (request.csv_path.empty()) return;
  write_file_atomically(request.csv_path, [&](std::ostream& csv) {
    csv << (damped ? "mode,frequency_hz,natural_hz,damped_hz,damping_ratio\n" : "mode,frequency_hz\n");
    for (int i = 0; i < hz.size(); ++i) csv << row(i, ',');
  });
}

void run_tension_length(const std::string& scene_path, const std::string& csv_path, const std::string& plot_path,
                        int num_lengths, std::ostream& log) {
  for (const std::string* path : {&csv_path, &plot_path})
    if (!path->empty()) check_writable(*path);
  const scene::Scene scene = scene::load_scene(scene_path);
  if (!scene.muscle) throw InputError(scene_path, 0, "tension-length needs a [muscle] table");
  if (scene.tendons.size() < 2) throw InputError(scene_path, 0, "tension-length needs two [[tendon]] groups (bone and clamp)");
  relaunch_if_large(scene.mesh.num_dofs());
  const model::Model model = model::build_model(scene, 0.0);
  model::require_held(scene, model);
  std::vector<double> lengths;
  for (int i = 0; i < num_lengths; ++i) lengths.push_back(0.5 + 1.1 * i / (num_lengths - 1));
  lengths.push_back(1.0);
  const auto points = model::run_tension_length(model.system(), model.measured_tendon, lengths, model.max_isometric_force);
  log << "length_norm  fiber_passive  fiber_active  passive_dyn  total_dyn  active_dyn\n";
  for (const auto& p : points) {
    char line[200];
    std::snprintf(line, sizeof line, "%8.4f %12.4f %13.4f %12.5g %10.5g %11.5g\n", p.length_norm,
                  p.fiber_length_passive_norm, p.fiber_length_active_norm, p.passive_force, p.total_force, p.active_force);
    log << line;
  }
  write_file_atomically(csv_path, [&](std::ostream& csv) {
    csv << "length_norm,fiber_length_passive_norm,fiber_length_active_norm,passive_force_dyn,total_force_dyn,active_force_dyn\n";
    for (const auto& p : points)
      csv << format_number(p.length_norm) << ',' << format_number(p.fiber_length_passive_norm) << ','
          << format_number(p.fiber_length_active_norm) << ',' << format_number(p.passive_force) << ','
          << format_number(p.total_force) << ',' << format_number(p.active_force) << '\n';
  });
  plot("tension-length", {csv_path}, plot_path, log);
}

namespace {

void write_csv(const scene::Scene& scene, const model::Model& model, const model::Dynamics& dynamics,
               const std::vector<int>& set_nodes, const std::string& csv_path, const std::string& displacements_path,
               bool print_stats, std::ostream& log) {
  const model::MuscleSystem& system = dynamics.muscle();
  std::ostringstream rows;
  rows << "time_s,force_dyn,activation" << (dynamics.has_joint() ? ",elbow_angle_deg" : "")
       << (set_nodes.empty() ? "" : ",ux,uy,uz") << (model.contact ? ",penetration_cm" : "") << "\n";
  // every node's displacement per output row (--displacements)
  std::ostringstream nodal_rows;
  if (!displacements_path.empty()) {
    nodal_rows << "time_s";
    for (int n = 0; n < scene.mesh.num_nodes(); ++n) {
      const std::string id = std::to_string(scene.mesh.node_ids[n]);
      nodal_rows << ",ux_" << id << ",uy_" << id << ",uz_" << id;
    }
    nodal_rows << '\n';
  }
  auto write = [&] {
    if (!csv_path.empty()) write_file_atomically(csv_path, [&](std::ostream& csv) { csv << rows.str(); });
    if (!displacements_path.empty())
      write_file_atomically(displacements_path, [&](std::ostream& csv) { csv << nodal_rows.str(); });
  };
  try {
    const auto stats = dynamics.integrate(
        scene.simulation.integrator, scene.simulation.duration, scene.simulation.output_interval,
        [&](double t, const Eigen::VectorXd& state, const Eigen::VectorXd& rate) {
          const Eigen::VectorXd u = dynamics.muscle_part(state);
          const double force = model.measured_tendon >= 0
                                   ? system.muscle_force(model.measured_tendon, t, u, dynamics.muscle_part(rate))
                                   : 0.0;
          rows << format_number(t) << ',' << format_number(force) << ',' << format_number(system.activation()(t));
          if (dynamics.has_joint()) rows << ',' << format_number(degrees(dynamics.joint_angle(state)));
          if (!displacements_path.empty()) {
            const Eigen::VectorXd full = body_displacement(system, u);
            nodal_rows << format_number(t);
            for (Eigen::Index i = 0; i < full.size(); ++i) nodal_rows << ',' << format_number(full[i]);
            nodal_rows << '\n';
          }
          if (!set_nodes.empty()) {
            const Eigen::VectorXd full = body_displacement(system, u);
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (int n : set_nodes) mean += full.segment<3>(3 * n);
            mean /= static_cast<double>(set_nodes.size());
            rows << ',' << format_number(mean.x()) << ',' << format_number(mean.y()) << ',' << format_number(mean.z());
          }
          if (model.contact) rows << ',' << format_number(deepest_penetration(*model.contact, system.positions(u)));
          rows << '\n';
        });
    if (print_stats) print_integrator_stats(stats, log);
  } catch (const SolverError&) {
    write();
    throw;
  }
  write();
}

}  // namespace

void run_simulate(const std::string& scene_path, const std::string& csv_path, const std::string& nset,
                  const std::string& cache_path, bool print_stats, std::ostream& log,
                  const std::string& displacements_path) {
  for (const std::string* path : {&csv_path, &displacements_path, &cache_path})
    if (!path->empty()) check_writable(*path);
  const scene::Scene scene = scene::load_scene(scene_path);
  std::vector<int> set_nodes;
  if (!nset.empty()) {
    const std::vector<int>* set = scene.mesh.find_node_set(nset);
    if (!set) throw InputError(scene_path, 0, "--nset: unknown node set '" + nset + "'");
    set_nodes = *set;
  }
  relaunch_if_large(scene.mesh.num_dofs());
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  const model::Dynamics dynamics(model);
  if (!csv_path.empty() || !displacements_path.empty())
    write_csv(scene, model, dynamics, set_nodes, csv_path, displacements_path, print_stats, log);
  if (!cache_path.empty()) write_cache(scene, model, cache_path, print_stats, log);
}

void run_quick_release(const std::string& scene_path, const std::string& csv_path, const std::string& plot_path,
                       bool print_stats, std::ostream& log) {
  for (const std::string* path : {&csv_path, &plot_path})
    if (!path->empty()) check_writable(*path);
  const scene::Scene scene = scene::load_scene(scene_path);
  if (!scene.muscle) throw InputError(scene_path, 0, "quick-release needs a [muscle] table");
  if (scene.tendons.size() < 2) throw InputError(scene_path, 0, "quick-release needs two [[tendon]] groups (bone and clamp)");
  relaunch_if_large(scene.mesh.num_dofs());
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  model::QuickReleaseProtocol protocol;
  const scene::QuickReleaseSpec spec = scene.quick_release.value_or(scene::QuickReleaseSpec{});
  protocol.release_time = spec.release_time;
  protocol.shortening = spec.shortening;
  protocol.release_duration = spec.release_duration;
  protocol.duration = scene.simulation.duration;
  protocol.output_interval = scene.simulation.output_interval;

  auto run = [&](const model::MuscleSystem& system, const std::string& path, const char* label) {
    solve::IntegratorStats stats;
    const auto samples = model::run_quick_release(system, model.measured_tendon, protocol,
                                                  scene.simulation.integrator, &stats);
    if (print_stats) {
      log << label << ": ";
      print_integrator_stats(stats, log);
    }
    write_file_atomically(path, [&](std::ostream& csv) {
      csv << "time_s,force_dyn,length_norm\n";
      for (const auto& s : samples)
        csv << format_number(s.time) << ',' << format_number(s.force) << ',' << format_number(s.length_norm) << '\n';
    });
    log << "wrote " << path << "\n";
  };
  run(model.system(), csv_path, "with force-velocity");

  // the same without force-velocity, for comparison (the paper's plucked string)
  std::string stem = csv_path;
  if (stem.size() > 4 && stem.substr(stem.size() - 4) == ".csv") stem.resize(stem.size() - 4);
  const std::string no_fv_path = stem + "_no_force_velocity.csv";
  muscle::FiberProperties properties = model.fibers->properties();
  properties.force_velocity = false;
  const model::MuscleSystem no_fv(*model.body, *model.operators, muscle::FiberBundle(model.fibers->fibers(), properties),
                                  model.tendons, *model.activation);
  run(no_fv, no_fv_path, "without force-velocity");
  plot("quick-release", {csv_path, no_fv_path}, plot_path, log);
}

}  // namespace myofem::app
