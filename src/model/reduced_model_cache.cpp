// ReducedModel's basis kept across runs ([reduction] basis_cache): read in
// place of the build where its key matches, kept after a build.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "model/kept_basis.hpp"
#include "model/muscle_elements.hpp"
#include "model/reduced_model.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::model {

namespace {

using Clock = std::chrono::steady_clock;

/// The cubature of a kept fit, on the system integrated now.
std::unique_ptr<MuscleCubature> kept_cubature(const solve::CubatureFit& fit, const MuscleSystem& system,
                                              const solve::ReducedBasis& basis, const std::string& path) {
  auto out = std::make_unique<MuscleCubature>();
  out->elements = std::make_unique<MuscleElements>(system);
  const int count = out->elements->num_elements();
  if (fit.rule.weights.size() != fit.rule.elements.size())
    throw InputError(path, 0, "the cubature's elements and weights differ in number");
  for (int e : fit.rule.elements)
    if (e < 0 || e >= count)
      throw InputError(path, 0, "a cubature element " + std::to_string(e) + " of a model of " + std::to_string(count));
  out->cubature = std::make_unique<solve::ReducedCubature>(*out->elements, basis.vectors(), fit.rule);
  out->fit = fit;
  return out;
}

/// Whether `path` names something other than a regular file (a directory, a
/// device, a FIFO, which would block the run): no basis is read from or kept there.
bool not_a_file(const std::string& path) {
  std::error_code error;
  return std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error);
}

}  // namespace

bool ReducedModel::read_kept(const Model& model, const Model::BasisCacheFile& file, const solve::SecondOrderSystem& full,
                             const solve::LinearForceSplit* split) {
  std::error_code missing;
  if (!std::filesystem::exists(file.path, missing)) return false;  // nothing kept yet: built, then kept
  if (not_a_file(file.path)) {
    std::cerr << "warning: " << file.path << ": not a regular file; the basis is built and not kept\n";
    return false;
  }
  const Clock::time_point start = Clock::now();
  try {
    MYOFEM_PROFILE_SCOPE("reduction.read");
    KeptBasis kept = read_kept_basis(file.path, file.key);
    auto refuse = [&](const std::string& why) { throw InputError(file.path, 0, why); };
    const long rows = kept.basis.set.vectors.rows();
    if (rows != full.size())
      refuse("a basis of " + std::to_string(rows) + " DOFs, the model has " + std::to_string(full.size()));
    if (kept.basis.size() < 1) refuse("a basis of no vectors");
    if (kept.linear.has_value() != (split != nullptr))
      refuse(split ? "no linear force split kept, the model has one" : "a linear force split kept, the model has none");
    if (kept.cubature.has_value() != model.reduction->cubature_tolerance.has_value())
      refuse(kept.cubature ? "a cubature kept, the scene asks for none" : "no cubature kept, the scene asks for one");
    m_basis = std::move(kept.basis);
    m_system = std::make_unique<solve::ProjectedSystem>(full, m_basis.vectors(), split, nullptr, &m_basis.set.mass_vectors,
                                                        kept.linear ? &*kept.linear : nullptr);
    if (kept.added_damping.size() > 0) m_system->set_added_damping(std::move(kept.added_damping));
    if (kept.cubature) {
      const auto* muscle = dynamic_cast<const MuscleSystem*>(split);
      if (!muscle) refuse("a cubature kept, the model's system has no muscle split");
      m_cubature = kept_cubature(*kept.cubature, *muscle, m_basis, file.path);
      m_system->set_cubature(m_cubature->cubature.get());
    }
    m_atol_scale = std::move(kept.atol_scale);
    m_summary = std::move(kept.summary);
  } catch (const std::exception& e) {
    // InputError from the file, std::invalid_argument from the systems it does not fit;
    // an out-of-date one (the scene edited, myofem updated) is rebuilt silently
    const auto* input = dynamic_cast<const InputError*>(&e);
    if (!dynamic_cast<const StaleKeptBasis*>(&e))
      std::cerr << "warning: " << file.path << ": " << (input ? input->reason() : std::string(e.what()))
                << "; the basis is rebuilt\n";
    m_system.reset();
    m_cubature.reset();
    m_basis = solve::ReducedBasis{};
    m_atol_scale.resize(0);
    m_summary = ReductionSummary{};
    return false;
  }
  m_summary.read_from = file.path;
  m_summary.read_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (m_summary.cubature)
    profile::add_count("reduction.cubature_elements", m_summary.cubature_kept + m_summary.cubature_exact);
  profile::add_count("reduction.basis_size", m_summary.size);
  return true;
}

void ReducedModel::keep(const Model::BasisCacheFile& file) {
  if (not_a_file(file.path)) return;  // read_kept said so
  MYOFEM_PROFILE_SCOPE("reduction.keep");
  KeptBasis kept;
  kept.key = file.key;
  kept.basis = m_basis;
  if (m_system->uses_split()) kept.linear = m_system->linear_part();
  kept.added_damping = m_system->added_damping();
  kept.atol_scale = m_atol_scale;
  if (m_cubature) kept.cubature = m_cubature->fit;
  kept.summary = m_summary;
  try {
    write_kept_basis(file.path, kept);
    m_summary.kept_in = file.path;
  } catch (const InputError& e) {
    std::cerr << "warning: " << file.path << ": the basis cannot be kept (" << e.reason()
              << "); it is rebuilt at every run\n";
  }
}

}  // namespace myofem::model
