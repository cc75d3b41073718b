#include "model/kept_basis.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "model/basis_key.hpp"
#include "util/atomic_file.hpp"
#include "util/errors.hpp"
#include "util/fnv1a.hpp"
#include "util/little_endian.hpp"
#include "util/machine_memory.hpp"
#include "util/number_format.hpp"
#include "util/settings_fields.hpp"

namespace myofem::model {

namespace {

constexpr char magic[8] = {'M', 'Y', 'O', 'F', 'E', 'M', 'R', 'B'};
constexpr std::size_t header_size = 40;
constexpr std::size_t checksum_offset = 16;
constexpr std::size_t size_offset = 24;
constexpr std::size_t checksummed_from = 24;  // from the size on

std::uint64_t checksum(const std::string& bytes) {
  Fnv1a64 hash;
  hash.add_bytes(bytes.data() + checksummed_from, bytes.size() - checksummed_from);
  return hash.value();
}

/// The fields after the header, in the format's order.
class BodyWriter {
 public:
  explicit BodyWriter(std::string& bytes) : m_bytes(bytes), m_out(bytes) {}
  void integer(long long v) { m_out.u64(static_cast<std::uint64_t>(v)); }
  void flag(bool v) { m_out.u32(v ? 1 : 0); }
  void real(double v) { m_out.f64(v); }
  void text(const std::string& v) {
    m_out.u64(v.size());
    m_bytes.append(v);
  }
  void matrix(const Eigen::MatrixXd& m) {
    m_out.u64(static_cast<std::uint64_t>(m.rows()));
    m_out.u64(static_cast<std::uint64_t>(m.cols()));
    for (Eigen::Index i = 0; i < m.size(); ++i) m_out.f64(m.data()[i]);
  }

 private:
  std::string& m_bytes;
  Encoder m_out;
};

class BodyReader {
 public:
  BodyReader(const std::string& bytes, std::size_t offset) : m_bytes(bytes), m_in(bytes, offset) {}
  long long integer() { return static_cast<long long>(m_in.u64()); }
  int count() {
    const long long v = integer();
    if (v < 0 || v > (1LL << 31) - 1) throw std::out_of_range("a count out of range");
    return static_cast<int>(v);
  }
  bool flag() {
    const std::uint32_t v = m_in.u32();
    if (v > 1) throw std::out_of_range("a flag that is neither 0 nor 1");
    return v == 1;
  }
  double real() { return m_in.f64(); }
  std::string text() {
    const std::uint64_t size = m_in.u64();
    if (size > m_in.remaining()) throw std::out_of_range("a string longer than the file");
    const std::size_t at = m_in.offset();
    m_in.skip(static_cast<std::size_t>(size));
    return m_bytes.substr(at, static_cast<std::size_t>(size));
  }
  Eigen::MatrixXd matrix() {
    const std::uint64_t rows = m_in.u64(), cols = m_in.u64();
    if (rows > m_in.remaining() / 8 || (rows > 0 && cols > m_in.remaining() / 8 / rows))
      throw std::out_of_range("a matrix larger than the file");
    Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = m_in.f64();
    return m;
  }
  Eigen::VectorXd vector() {
    const Eigen::MatrixXd m = matrix();
    if (m.cols() != 1) throw std::out_of_range("a vector of several columns");
    return m.col(0);
  }
  std::size_t remaining() const { return m_in.remaining(); }

 private:
  const std::string& m_bytes;
  Decoder m_in;
};

/// The summary's fields in their order, through `field(value)` for each
/// (ints and longs as counts, doubles as reals, the string, the flag).
template <class Summary, class Visit>
void summary_fields(Summary& s, Visit&& field) {
  static_assert(field_count<ReductionSummary>() == 30, "a new ReductionSummary field: keep it here (or say why not)");
  field(s.size);
  field(s.num_modes);
  field(s.num_skipped_modes);
  field(s.num_corrections);
  field(s.num_refinements);
  field(s.num_derivatives);
  field(s.num_dropped);
  field(s.num_training);
  field(s.training_steps);
  field(s.training_seconds);
  field(s.num_damped_modes);
  field(s.highest_mode_hz);
  field(s.linearised_about);
  field(s.equilibrium_iterations);
  field(s.equilibrium_seconds);
  field(s.eigen_seconds);
  field(s.corrections_seconds);
  field(s.derivatives_seconds);
  field(s.total_seconds);
  field(s.cubature);
  field(s.cubature_candidates);
  field(s.cubature_kept);
  field(s.cubature_exact);
  field(s.cubature_rows);
  field(s.cubature_samples);
  field(s.cubature_error);
  field(s.cubature_seconds);
  // not kept: read_from, read_seconds and kept_in say what this run did
}

std::string encode(const KeptBasis& kept) {
  std::string bytes;
  const std::size_t n = static_cast<std::size_t>(kept.basis.set.vectors.rows());
  const std::size_t r = static_cast<std::size_t>(kept.basis.set.vectors.cols());
  bytes.reserve(8 * (2 * n * r + 4 * r * r + 4 * r) + 4096);  // Phi and M Phi, the r x r operators and the rest
  Encoder header(bytes);
  bytes.append(magic, sizeof magic);
  header.u32(kept_basis_version);
  header.u32(static_cast<std::uint32_t>(basis_algorithm_version));
  header.u64(0);  // checksum, filled in below
  header.u64(0);  // size, filled in below
  header.u64(kept.key);
  BodyWriter out(bytes);
  const solve::ReducedBasis& basis = kept.basis;
  out.matrix(basis.set.vectors);
  out.matrix(basis.set.mass_vectors);
  out.matrix(basis.mode_omega2);
  out.integer(basis.num_modes);
  out.integer(basis.num_corrections);
  out.integer(basis.num_derivatives);
  out.integer(basis.num_dropped);
  out.flag(kept.linear.has_value());
  if (kept.linear) {
    out.matrix(kept.linear->stiffness);
    out.matrix(kept.linear->damping);
    out.matrix(kept.linear->constant_force);
  }
  out.matrix(kept.added_damping);
  out.matrix(kept.atol_scale);
  out.flag(kept.cubature.has_value());
  if (kept.cubature) {
    const solve::CubatureFit& fit = *kept.cubature;
    out.integer(static_cast<long long>(fit.rule.elements.size()));
    for (std::size_t k = 0; k < fit.rule.elements.size(); ++k) {
      out.integer(fit.rule.elements[k]);
      out.real(fit.rule.weights[k]);
    }
    for (int v : {fit.num_candidates, fit.num_kept, fit.num_exact, fit.num_samples, fit.num_unphysical}) out.integer(v);
    out.real(fit.relative_error);
  }
  summary_fields(kept.summary, [&](const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, std::string>) out.text(v);
    else if constexpr (std::is_same_v<T, bool>) out.flag(v);
    else if constexpr (std::is_floating_point_v<T>) out.real(v);
    else out.integer(v);
  });
  std::string field;
  Encoder(field).u64(bytes.size());
  bytes.replace(size_offset, 8, field);
  field.clear();
  Encoder(field).u64(checksum(bytes));
  bytes.replace(checksum_offset, 8, field);
  return bytes;
}

KeptBasis decode(const std::string& bytes) {
  KeptBasis kept;
  BodyReader in(bytes, header_size);
  solve::ReducedBasis& basis = kept.basis;
  basis.set.vectors = in.matrix();
  basis.set.mass_vectors = in.matrix();
  basis.mode_omega2 = in.vector();
  basis.num_modes = in.count();
  basis.num_corrections = in.count();
  basis.num_derivatives = in.count();
  basis.num_dropped = in.count();
  const Eigen::Index n = basis.set.vectors.rows(), r = basis.set.vectors.cols();
  if (basis.set.mass_vectors.rows() != n || basis.set.mass_vectors.cols() != r || basis.num_modes != basis.mode_omega2.size() ||
      basis.num_modes + basis.num_corrections + basis.num_derivatives > r)
    throw std::out_of_range("the basis' sizes disagree");
  if (in.flag()) {
    solve::ProjectedLinearPart linear;
    linear.stiffness = in.matrix();
    linear.damping = in.matrix();
    linear.constant_force = in.vector();
    kept.linear = std::move(linear);
  }
  kept.added_damping = in.matrix();
  kept.atol_scale = in.vector();
  if (kept.atol_scale.size() != r || (kept.added_damping.size() > 0 && (kept.added_damping.rows() != r || kept.added_damping.cols() != r)))
    throw std::out_of_range("the reduced operators' sizes disagree with the basis'");
  if (in.flag()) {
    solve::CubatureFit fit;
    const int count = in.count();
    if (static_cast<std::size_t>(count) > in.remaining() / 16) throw std::out_of_range("a cubature larger than the file");
    for (int k = 0; k < count; ++k) {
      fit.rule.elements.push_back(in.count());
      fit.rule.weights.push_back(in.real());
    }
    for (int* v : {&fit.num_candidates, &fit.num_kept, &fit.num_exact, &fit.num_samples, &fit.num_unphysical}) *v = in.count();
    fit.relative_error = in.real();
    kept.cubature = std::move(fit);
  }
  summary_fields(kept.summary, [&](auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, std::string>) v = in.text();
    else if constexpr (std::is_same_v<T, bool>) v = in.flag();
    else if constexpr (std::is_floating_point_v<T>) v = in.real();
    else v = static_cast<T>(in.integer());
  });
  if (in.remaining() != 0) throw std::out_of_range("bytes after the last field");
  return kept;
}

}  // namespace

void write_kept_basis(const std::string& path, const KeptBasis& kept) {
  const std::string bytes = encode(kept);
  write_file_atomically(path, [&](std::ostream& file) { file.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

KeptBasis read_kept_basis(const std::string& path, std::uint64_t key) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, "cannot open the kept basis");
  std::string bytes(header_size, '\0');
  file.read(bytes.data(), static_cast<std::streamsize>(header_size));
  bytes.resize(static_cast<std::size_t>(file.gcount()));
  if (file.bad()) throw InputError(path, 0, "cannot read the kept basis");
  if (bytes.size() < sizeof magic || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    throw InputError(path, 0, "not a myofem kept basis (no MYOFEMRB magic)");
  if (bytes.size() < header_size)
    throw InputError(path, 0, "truncated kept basis: " + std::to_string(bytes.size()) + " bytes, shorter than its header");
  Decoder in(bytes, sizeof magic);
  const std::uint32_t version = in.u32(), algorithm = in.u32();
  if (version != kept_basis_version)
    throw InputError(path, 0, "kept basis format version " + std::to_string(version) + "; this myofem reads version " +
                                  std::to_string(kept_basis_version));
  if (algorithm != static_cast<std::uint32_t>(basis_algorithm_version))
    throw StaleKeptBasis(path, 0, "kept by basis algorithm version " + std::to_string(algorithm) + "; this myofem builds version " +
                                  std::to_string(basis_algorithm_version));
  const std::uint64_t stored_checksum = in.u64(), stated_size = in.u64(), stored_key = in.u64();
  if (stated_size < header_size || stated_size > usable_memory_bytes())
    throw InputError(path, 0, "damaged kept basis: its header says " + std::to_string(stated_size) + " bytes");
  constexpr std::size_t piece = 1 << 20;  // a header claiming more than there is costs only what is there
  while (bytes.size() < stated_size && file) {
    const std::size_t at = bytes.size();
    bytes.resize(at + static_cast<std::size_t>(std::min<std::uint64_t>(piece, stated_size - at)));
    file.read(bytes.data() + at, static_cast<std::streamsize>(bytes.size() - at));
    bytes.resize(at + static_cast<std::size_t>(file.gcount()));
  }
  if (file.bad()) throw InputError(path, 0, "cannot read the kept basis");
  const bool longer = bytes.size() == stated_size && file.peek() != std::ifstream::traits_type::eof();
  if (bytes.size() != stated_size || longer)
    throw InputError(path, 0, "truncated or damaged kept basis: " +
                                  (longer ? std::string("more") : std::to_string(bytes.size())) + " bytes, its header says " +
                                  std::to_string(stated_size));
  if (checksum(bytes) != stored_checksum)
    throw InputError(path, 0, "corrupted kept basis: the checksum does not match its contents");
  if (stored_key != key)
    throw StaleKeptBasis(path, 0, "kept for another model (key " + format_hex(stored_key) + ", this scene's " +
                                  format_hex(key) + ")");
  try {
    KeptBasis kept = decode(bytes);
    kept.key = stored_key;
    return kept;
  } catch (const std::out_of_range& e) {
    throw InputError(path, 0, std::string("inconsistent kept basis: ") + e.what());
  }
}

}  // namespace myofem::model
