// The settings vocabulary: an enum's words, a struct's field count, and the
// integrator options' one list of fields.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "util/choices.hpp"
#include "util/integrator_options.hpp"
#include "util/settings_fields.hpp"

namespace {

using namespace myofem;

enum class Colour { red, green, blue };
constexpr auto choices_of(Colour) {
  return Choices<Colour, 3>{{{{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}}}};
}

TEST(Choices, NameParseAndListing) {
  EXPECT_EQ(choice_name(Colour::green), "green");
  EXPECT_EQ(choices_of(Colour{}).parse("blue"), Colour::blue);
  EXPECT_FALSE(choices_of(Colour{}).parse("Blue").has_value());  // words are exact
  EXPECT_FALSE(choices_of(Colour{}).parse("").has_value());
  EXPECT_EQ(choices_of(Colour{}).listing(), "\"red\", \"green\" or \"blue\"");
  EXPECT_EQ((Choices<Colour, 1>{{{{Colour::red, "red"}}}}.listing()), "\"red\"");
  EXPECT_EQ((Choices<Colour, 2>{{{{Colour::red, "a"}, {Colour::blue, "b"}}}}.listing()), "\"a\" or \"b\"");
}

struct Scalars {
  double a = 0.0;
  int b = 1;
  bool c = false;
  Colour d = Colour::red;
};
struct Members {
  std::string name;
  std::vector<int> nodes;
  std::optional<Eigen::Vector3d> axis;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::shared_ptr<const Scalars> shared;
  Scalars nested;  // an aggregate member counts once
  std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
  std::optional<bool> flag;
  int method() const { return b; }
  int b = 0;
};

TEST(SettingsFields, FieldCountCountsEveryDataMember) {
  EXPECT_EQ(field_count<Scalars>(), 4u);
  EXPECT_EQ(field_count<Members>(), 9u);
}

/// Counts the fields a visit names, and their names' uniqueness.
struct FieldNames {
  std::vector<std::string> names;
  template <class T>
  void operator()(const char* name, const T&, FieldRole) {
    names.emplace_back(name);
  }
};

TEST(IntegratorOptions, TheFieldListNamesEveryField) {
  FieldNames visited;
  const IntegratorOptions options;
  visit_fields(options, visited);
  // a field added to the struct and not to visit_fields fails here
  EXPECT_EQ(visited.names.size(), field_count<IntegratorOptions>());
  EXPECT_EQ(std::set<std::string>(visited.names.begin(), visited.names.end()).size(), visited.names.size());
}

/// Fields added to the fingerprint later must default to zero, so that the
/// fingerprint of a scene that does not set them stays what it was.
struct AddedLaterAreZero {
  template <class T>
  void operator()(const char* name, const T& field, FieldRole role) const {
    if (role == FieldRole::added_later) {
      if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
        EXPECT_TRUE(field == T{}) << name;
      } else {
        ADD_FAILURE() << name << ": added_later is for numbers, flags and choices";
      }
    }
  }
};

TEST(IntegratorOptions, FieldsAddedLaterDefaultToZero) {
  const IntegratorOptions options;
  visit_fields(options, AddedLaterAreZero{});
}

// code that builds options directly gets the scene's defaults (the scene
// holds this struct; see tests/scene for a scene without [simulation])
TEST(IntegratorOptions, DefaultsAreTheSceneDefaults) {
  const IntegratorOptions options;
  EXPECT_EQ(choice_name(options.method), "bdf");
  EXPECT_EQ(choice_name(options.linear_solver), "reduced");
  EXPECT_EQ(choice_name(options.newton_matrix), "symmetric");
  EXPECT_EQ(options.rtol, 1e-6);
  EXPECT_EQ(options.atol, 1e-8);
}

}  // namespace
