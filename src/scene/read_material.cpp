#include <string>

#include "scene/table_readers.hpp"

namespace myofem::scene {

void read_material(TableReader& table, MaterialModel& model, fem::MaterialConstants& constants) {
  const auto models = choices_of(model);
  const std::string word = table.string("model", std::string(models.name(model)));
  if (const auto known = models.parse(word))
    model = *known;
  else
    table.fail("model", "unknown material model '" + word + "' (known: linear, corotational, neo_hookean)");
  constants.youngs_modulus = table.positive_number("youngs_modulus");
  constants.poisson_ratio = table.required_number("poisson_ratio");
  if (!(constants.poisson_ratio < 0.5) || !(constants.poisson_ratio > -1.0))
    table.fail("poisson_ratio", "must lie in (-1, 0.5)");
  constants.density = table.positive_number("density");
}

}  // namespace myofem::scene
