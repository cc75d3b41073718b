#pragma once
/// @file deck_writer.hpp
/// Writes a mesh as a CalculiX/Abaqus input deck of C3D20 bricks, the form
/// fem::read_inp and ccx read: *NODE, *ELEMENT, TYPE=C3D20, ELSET=<name>
/// (each element's 20 node ids on two lines, 15 then 5, as ccx writes
/// them), and an *NSET per node set.
///
/// ccx reads a number from at most its first 20 characters (a longer one in
/// exponent form loses its exponent), so each coordinate is printed in the
/// shortest form that reads back exactly, or else the most precise that fits
/// in 20 characters (16 significant digits at worst). deck_number gives the
/// value a reader then gets, so a mesh can be rounded to its deck first.

#include <ostream>
#include <string>
#include <vector>

#include "fem/mesh.hpp"

namespace myofem::cage {

/// The text of a coordinate in a deck: at most 20 characters.
std::string deck_text(double value);
/// The value a reader gets from deck_text(value).
double deck_number(double value);
/// Every node coordinate replaced by its deck_number: the mesh as read back from its deck.
void round_to_deck(fem::Mesh& mesh);

/// @param[in] mesh nodes (cm), elements, node sets (the element set of the
///   *ELEMENT block is `element_set`; other element sets are written as *ELSET)
/// @param[in] comments lines written first, each after "** "
/// @param[in] element_set the name the *ELEMENT block gives its elements
/// @param[out] out the deck
void write_deck(const fem::Mesh& mesh, const std::vector<std::string>& comments, const std::string& element_set,
                std::ostream& out);

}  // namespace myofem::cage
