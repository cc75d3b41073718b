#include "scene/scene_fingerprint.hpp"

#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "util/fnv1a.hpp"

namespace myofem::scene {

namespace {

/// Bumped whenever a field's hashed form changes (not when a field is
/// added later: FieldRole::added_later keeps the caches written before).
constexpr int fingerprint_layout = 3;  // 2: the [joint]; 3: the [[collider]]s

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

struct NoVisit {
  template <class T>
  void operator()(const char*, const T&, FieldRole) const {}
};
/// Whether T lists its fields (visit_fields, found by argument-dependent lookup).
template <class T, class = void>
struct has_fields : std::false_type {};
template <class T>
struct has_fields<T, std::void_t<decltype(visit_fields(std::declval<const T&>(), NoVisit{}))>> : std::true_type {};

/// Hashes the fields a settings struct lists, in its order, by their roles.
class FingerprintVisitor {
 public:
  explicit FingerprintVisitor(Fnv1a64& hash) : m_hash(hash) {}

  template <class T>
  void operator()(const char* name, const T& field, FieldRole role) const {
    switch (role) {
      case FieldRole::trajectory:
        add(field);
        break;
      case FieldRole::trajectory_if_present:
        if constexpr (is_optional<T>::value) {
          if (field) add(*field);
        } else {
          throw std::logic_error(std::string("fingerprint: ") + name + " is not optional");
        }
        break;
      case FieldRole::added_later:
        // its zero value is its default: where it differs, its name and its
        // value (a flag's name alone) enter after what layout 3 hashed
        if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
          if (field != T{}) {
            m_hash.add(std::string(name));
            if constexpr (!std::is_same_v<T, bool>) add(field);
          }
        } else if constexpr (is_vector<T>::value || is_optional<T>::value) {
          // a list only when it has items, an optional only when present
          const bool present = [&] {
            if constexpr (is_vector<T>::value) return !field.empty();
            else return field.has_value();
          }();
          if (present) {
            m_hash.add(std::string(name));
            add(field);
          }
        } else {
          throw std::logic_error(std::string("fingerprint: ") + name +
                                 " is added later but not a number, choice, list or optional");
        }
        break;
      case FieldRole::derived:
      case FieldRole::presentation:
        break;
    }
  }

 private:
  template <class T>
  void add(const T& value) const {
    if constexpr (std::is_enum_v<T>) {
      m_hash.add(std::string(choice_name(value)));  // the scene's word, as the settings were strings
    } else if constexpr (std::is_arithmetic_v<T>) {
      m_hash.add(value);
    } else if constexpr (is_optional<T>::value) {
      m_hash.add(value.has_value());
      if (value) add(*value);
    } else if constexpr (is_vector<T>::value) {
      m_hash.add(value.size());
      for (const auto& item : value) add(item);
    } else if constexpr (has_fields<T>::value) {
      visit_fields(value, *this);
    } else {
      add_other(value);
    }
  }

  // what layout 3 hashed otherwise than by its fields or its word
  void add(const MassMatrix& value) const { m_hash.add(value == MassMatrix::lumped); }
  void add(const Coupling& value) const { m_hash.add(value == Coupling::dynamic); }
  void add(const FiberDirection& value) const { m_hash.add(static_cast<int>(value)); }
  void add(const FiberForceSplit& value) const { m_hash.add(static_cast<int>(value)); }
  /// The fixed DOFs, whatever sets name them.
  void add(const std::vector<FixedSet>& sets) const { add(fixed_dofs(sets)); }

  /// A type with no hashed form (the role says it is never hashed).
  template <class T>
  void add_other(const T&) const {
    throw std::logic_error("fingerprint: a field of a type that has no hashed form is marked as hashed");
  }
  void add_other(const std::string& text) const { m_hash.add(text); }
  void add_other(const Eigen::Vector3d& v) const {
    for (int d = 0; d < 3; ++d) m_hash.add(v[d]);
  }
  void add_other(const fem::Mesh& mesh) const {
    m_hash.add(mesh.num_nodes());
    for (int n = 0; n < mesh.num_nodes(); ++n)
      for (int d = 0; d < 3; ++d) m_hash.add(mesh.nodes(n, d));
    m_hash.add(mesh.num_elements());
    for (int e = 0; e < mesh.num_elements(); ++e)
      for (int k = 0; k < fem::hex20::num_nodes; ++k) m_hash.add(mesh.elements(e, k));
  }
  // structs of other libraries, field by field
  void add_other(const fem::MaterialConstants& m) const {
    static_assert(field_count<fem::MaterialConstants>() == 3, "a new material constant: hash it here");
    m_hash.add(m.youngs_modulus);
    m_hash.add(m.poisson_ratio);
    m_hash.add(m.density);
  }
  void add_other(const contact::PenaltyLaw& law) const {
    static_assert(field_count<contact::PenaltyLaw>() == 2, "a new penalty law field: hash it here");
    m_hash.add(law.stiffness);
    m_hash.add(law.margin);
  }

  Fnv1a64& m_hash;
};

}  // namespace

std::uint64_t trajectory_fingerprint(const Scene& scene) {
  Fnv1a64 hash;
  hash.add(fingerprint_layout);
  visit_fields(scene, FingerprintVisitor(hash));
  return hash.value();
}

}  // namespace myofem::scene
