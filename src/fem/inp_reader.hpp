#pragma once
/// @file inp_reader.hpp
/// Reader for Abaqus/CalculiX input decks (.inp), as written by CalculiX,
/// Abaqus and Gmsh. Only the mesh is read: nodes, 20-node brick elements and
/// node/element sets; every other keyword is skipped.

#include <string>

#include "fem/mesh.hpp"

namespace myofem::fem {

/// Reads the nodes, C3D20/C3D20R elements, *NSET and *ELSET of an Abaqus/CalculiX deck.
///
/// - Keywords and parameters are case-insensitive; `**` lines are comments.
/// - *NODE [, NSET=name]: lines `id, x, y, z` (z is required).
/// - *ELEMENT, TYPE=C3D20 | C3D20R [, ELSET=name]: `id, n1, ..., n20`, continued
///   on the next line after a trailing comma (or after a full line of 16
///   entries, as CalculiX reads it). Lower-dimensional types Gmsh writes for
///   physical groups (T3D*, CPS*, S8*, ...) are skipped, as are references to
///   their ids or ELSET names in *ELSET; other solid types are an error.
/// - *NSET, NSET=name [, GENERATE] and *ELSET, ELSET=name [, GENERATE]: ids or
///   names of sets defined earlier; with GENERATE `first, last[, step]`, which
///   takes the existing ids in the range (it must match at least one).
///   Repeating a set appends to it. Names are stored upper case.
/// - *INCLUDE, INPUT=file is read in place (relative to the including file).
///
/// Node and element order, and their ids, are those of the file; nodes used
/// by no element are kept.
/// @param[in] path the deck
/// @return the mesh, with sets as sorted unique 0-based indices
/// @throws InputError with the file and 1-based line of the offending text
///   (line 0 when it concerns the whole file, e.g. "cannot open file")
Mesh read_inp(const std::string& path);

}  // namespace myofem::fem
