// The kept basis' file (model/kept_basis.hpp): every number read back is the
// one written, bit for bit, and a file that is truncated, corrupted, of
// another format or algorithm version, of another key or not a kept basis
// at all is refused with why.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "frog_sag_scene.hpp"
#include "model/basis_key.hpp"
#include "model/dynamics.hpp"
#include "model/kept_basis.hpp"
#include "scene/scene.hpp"
#include "util/errors.hpp"

using namespace myofem;

namespace {

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/kept_basis_" + std::to_string(::getpid()) + "_" + name + ".basis";
}

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& generator) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(generator) * std::pow(10.0, normal(generator) * 5);
  return m;
}

/// A kept basis of random numbers over many decades (n = 50, r = 7), with every optional part.
model::KeptBasis sample(bool with_parts) {
  std::mt19937 generator(17);
  model::KeptBasis kept;
  kept.key = 0x0123456789abcdefULL;
  const int n = 50, r = 7;
  kept.basis.set.vectors = random_matrix(n, r, generator);
  kept.basis.set.mass_vectors = random_matrix(n, r, generator);
  kept.basis.mode_omega2 = random_matrix(3, 1, generator);
  kept.basis.num_modes = 3;
  kept.basis.num_corrections = 2;
  kept.basis.num_derivatives = 1;
  kept.basis.num_dropped = 4;
  kept.atol_scale = random_matrix(r, 1, generator);
  if (with_parts) {
    kept.linear = solve::ProjectedLinearPart{random_matrix(r, r, generator), random_matrix(r, r, generator),
                                             random_matrix(r, 1, generator)};
    kept.added_damping = random_matrix(r, r, generator);
    solve::CubatureFit fit;
    fit.rule = {{0, 4, 9, 30}, {0.5, 1.0, 1e-17, 3.25e9}};
    fit.num_candidates = 40;
    fit.num_kept = 3;
    fit.num_exact = 1;
    fit.num_samples = 61;
    fit.num_unphysical = 2;
    fit.relative_error = 0.0098765;
    kept.cubature = fit;
  }
  model::ReductionSummary& s = kept.summary;
  s.size = r;
  s.num_modes = 3;
  s.num_skipped_modes = 5;
  s.training_steps = 1234567890123LL;
  s.highest_mode_hz = 37.741440422912345;
  s.linearised_about = "the static equilibrium at t = 0";
  s.total_seconds = 38.25;
  s.cubature = with_parts;
  s.cubature_error = 0.0098765;
  s.read_from = "not kept";  // what a run did, not what the file holds
  return kept;
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// The reason read_kept_basis gives for `path`, or "" when it reads.
std::string refusal(const std::string& path, std::uint64_t key) {
  try {
    model::read_kept_basis(path, key);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    return e.reason();
  }
  return "";
}

/// Whether read_kept_basis refuses `path` as out of date (rebuilt silently)
/// rather than as damaged (rebuilt with a warning).
bool out_of_date(const std::string& path, std::uint64_t key) {
  try {
    model::read_kept_basis(path, key);
  } catch (const model::StaleKeptBasis&) {
    return true;
  } catch (const InputError&) {
  }
  return false;
}

}  // namespace

TEST(KeptBasis, ReadsBackEveryNumberBitForBit) {
  for (bool with_parts : {false, true}) {
    const model::KeptBasis kept = sample(with_parts);
    const std::string path = temp(with_parts ? "parts" : "plain");
    model::write_kept_basis(path, kept);
    const model::KeptBasis got = model::read_kept_basis(path, kept.key);
    EXPECT_EQ(got.key, kept.key);
    EXPECT_TRUE(same_bits(got.basis.set.vectors, kept.basis.set.vectors));
    EXPECT_TRUE(same_bits(got.basis.set.mass_vectors, kept.basis.set.mass_vectors));
    EXPECT_TRUE(same_bits(got.basis.mode_omega2, kept.basis.mode_omega2));
    EXPECT_EQ(got.basis.num_modes, 3);
    EXPECT_EQ(got.basis.num_corrections, 2);
    EXPECT_EQ(got.basis.num_derivatives, 1);
    EXPECT_EQ(got.basis.num_dropped, 4);
    EXPECT_TRUE(same_bits(got.atol_scale, kept.atol_scale));
    ASSERT_EQ(got.linear.has_value(), with_parts);
    ASSERT_EQ(got.cubature.has_value(), with_parts);
    if (with_parts) {
      EXPECT_TRUE(same_bits(got.linear->stiffness, kept.linear->stiffness));
      EXPECT_TRUE(same_bits(got.linear->damping, kept.linear->damping));
      EXPECT_TRUE(same_bits(got.linear->constant_force, kept.linear->constant_force));
      EXPECT_TRUE(same_bits(got.added_damping, kept.added_damping));
      EXPECT_EQ(got.cubature->rule.elements, kept.cubature->rule.elements);
      EXPECT_EQ(got.cubature->rule.weights, kept.cubature->rule.weights);
      EXPECT_EQ(got.cubature->num_candidates, 40);
      EXPECT_EQ(got.cubature->num_unphysical, 2);
      EXPECT_EQ(got.cubature->relative_error, kept.cubature->relative_error);
    } else {
      EXPECT_EQ(got.added_damping.size(), 0);
    }
    EXPECT_EQ(got.summary.size, 7);
    EXPECT_EQ(got.summary.num_skipped_modes, 5);
    EXPECT_EQ(got.summary.training_steps, 1234567890123LL);
    EXPECT_EQ(got.summary.highest_mode_hz, kept.summary.highest_mode_hz);
    EXPECT_EQ(got.summary.linearised_about, kept.summary.linearised_about);
    EXPECT_EQ(got.summary.total_seconds, 38.25);
    EXPECT_EQ(got.summary.cubature, with_parts);
    EXPECT_TRUE(got.summary.read_from.empty());
    std::remove(path.c_str());
  }
}

TEST(KeptBasis, RefusesAFileThatIsNotTheOneWritten) {
  const model::KeptBasis kept = sample(true);
  const std::string path = temp("damaged");
  model::write_kept_basis(path, kept);
  const std::string bytes = read_bytes(path);
  ASSERT_EQ(refusal(path, kept.key), "");

  EXPECT_NE(refusal(path, kept.key + 1).find("kept for another model"), std::string::npos);
  EXPECT_TRUE(out_of_date(path, kept.key + 1));
  EXPECT_FALSE(out_of_date(path, kept.key));

  for (std::size_t size : {std::size_t{0}, std::size_t{7}, std::size_t{20}, bytes.size() / 2, bytes.size() - 1}) {
    write_bytes(path, bytes.substr(0, size));
    const std::string why = refusal(path, kept.key);
    EXPECT_TRUE(why.find("truncated") != std::string::npos || why.find("not a myofem kept basis") != std::string::npos)
        << size << ": " << why;
  }
  write_bytes(path, bytes + "x");
  EXPECT_NE(refusal(path, kept.key).find("truncated or damaged"), std::string::npos);

  // one bit of one entry of Phi
  std::string flipped = bytes;
  flipped[bytes.size() / 3] = static_cast<char>(flipped[bytes.size() / 3] ^ 0x10);
  write_bytes(path, flipped);
  EXPECT_NE(refusal(path, kept.key).find("corrupted kept basis"), std::string::npos);
  EXPECT_FALSE(out_of_date(path, kept.key));

  std::string other = bytes;
  other[8] = 9;  // format version
  write_bytes(path, other);
  EXPECT_NE(refusal(path, kept.key).find("format version 9"), std::string::npos);
  other = bytes;
  other[12] = static_cast<char>(model::basis_algorithm_version + 1);
  write_bytes(path, other);
  EXPECT_NE(refusal(path, kept.key).find("basis algorithm version " + std::to_string(model::basis_algorithm_version + 1)),
            std::string::npos);
  EXPECT_TRUE(out_of_date(path, kept.key));

  write_bytes(path, "MYOFEMTC and the rest of a trajectory cache");
  EXPECT_NE(refusal(path, kept.key).find("not a myofem kept basis"), std::string::npos);
  std::remove(path.c_str());
  EXPECT_NE(refusal(path, kept.key).find("cannot open"), std::string::npos);
}

// what a read basis sets its projection up from: the linear part the build projected, taken as it is
TEST(KeptBasis, AProjectionGivenItsLinearPartEvaluatesAsTheOneThatMadeIt) {
  const scene::Scene scene = scene::load_scene(testing_support::write_scene(
      "frog.toml", testing_support::frog_sag("linear", "duration = 0.5",
                                             "[reduction]\nmodes = 8\nmodal_derivatives = 2\nbasis_cache = false\n")));
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  const model::Dynamics dynamics(model);
  const solve::ProjectedSystem& built = dynamics.reduced()->system();
  const solve::ReducedBasis& basis = dynamics.reduced()->basis();
  const solve::ProjectedLinearPart linear = built.linear_part();
  const solve::ProjectedSystem given(built.full(), basis.vectors(), &dynamics.muscle(), nullptr, &basis.set.mass_vectors,
                                     &linear);
  const int r = built.size();
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(r, -0.02, 0.03), p = Eigen::VectorXd::LinSpaced(r, 0.5, -0.4);
  Eigen::VectorXd f_built(r), f_given(r);
  built.force(0.1, q, p, f_built);
  given.force(0.1, q, p, f_given);
  EXPECT_TRUE(same_bits(f_built, f_given));
  Eigen::MatrixXd k_built, d_built, k_given, d_given;
  built.dense_tangents(0.1, q, p, k_built, d_built);
  given.dense_tangents(0.1, q, p, k_given, d_given);
  EXPECT_TRUE(same_bits(k_built, k_given));
  EXPECT_TRUE(same_bits(d_built, d_given));
  // a linear part of another basis' size is refused
  solve::ProjectedLinearPart short_part = linear;
  short_part.constant_force.conservativeResize(r - 1);
  EXPECT_THROW(solve::ProjectedSystem(built.full(), basis.vectors(), &dynamics.muscle(), nullptr, nullptr, &short_part),
               std::invalid_argument);
}
