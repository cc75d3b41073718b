#include "fem/inp_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "util/errors.hpp"

namespace myofem::fem {
namespace {

/// Writes a deck into the test temp dir, named after the running test.
std::string write_deck(const std::string& text, const std::string& suffix = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string path = ::testing::TempDir() + "myofem_inp_" + info->name() + suffix + "_" + std::to_string(::getpid()) + ".inp";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The 1-based number of the line that text appended to `deck` would start on.
int next_line(const std::string& deck) { return static_cast<int>(std::count(deck.begin(), deck.end(), '\n')) + 1; }

/// A column of 2 cm bricks stacked along z, with shared nodes merged and
/// node ids 10, 20, 30, ... in order of first appearance.
struct Column {
  std::vector<long> node_ids;
  std::vector<std::array<double, 3>> coords;
  std::vector<std::array<long, 20>> elements;  // node ids, C3D20 order
};

Column make_column(int num_bricks) {
  Column column;
  std::map<std::array<int, 3>, long> id_at;
  for (int k = 0; k < num_bricks; ++k) {
    std::array<long, 20> element{};
    for (int i = 0; i < 20; ++i) {
      const auto& xi = hex20::natural_coords[i];
      const std::array<int, 3> p{xi[0], xi[1], xi[2] + 2 * k};
      auto it = id_at.find(p);
      if (it == id_at.end()) {
        it = id_at.emplace(p, 10 * static_cast<long>(column.node_ids.size() + 1)).first;
        column.node_ids.push_back(it->second);
        column.coords.push_back({double(p[0]), double(p[1]), double(p[2])});
      }
      element[i] = it->second;
    }
    column.elements.push_back(element);
  }
  return column;
}

/// *NODE data lines, in assorted spellings of the numbers.
std::string node_lines(const Column& column) {
  std::string out;
  char line[128];
  for (std::size_t n = 0; n < column.node_ids.size(); ++n) {
    const auto& x = column.coords[n];
    if (n % 3 == 0) {
      std::snprintf(line, sizeof line, "%ld, %.6e, %.6e, %.6e\n", column.node_ids[n], x[0], x[1], x[2]);
    } else if (n % 3 == 1) {  // Fortran exponents, spaces around commas
      std::snprintf(line, sizeof line, "  %ld ,  %.3fD+00 , %.3fd0 ,%.1f\n", column.node_ids[n], x[0], x[1], x[2]);
    } else {
      std::snprintf(line, sizeof line, "%ld,%g,%g,%g,\n", column.node_ids[n], x[0], x[1], x[2]);
    }
    out += line;
  }
  return out;
}

/// One element as ccx writes it: id and 15 nodes, a trailing comma, then 5 nodes.
std::string element_lines(long id, const std::array<long, 20>& nodes) {
  std::string out = std::to_string(id);
  for (int i = 0; i < 20; ++i) {
    out += i == 15 ? ",\n" : ", ";
    out += std::to_string(nodes[i]);
  }
  return out + "\n";
}

/// Same, with an arbitrary number of node ids and lines split after `split` entries.
std::string element_lines(long id, const std::vector<long>& nodes, std::size_t split = 16, bool comma = true) {
  std::string out = std::to_string(id);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    out += i + 1 == split ? (comma ? ",\n" : "\n") : ", ";
    out += std::to_string(nodes[i]);
  }
  return out + "\n";
}

std::vector<long> as_vector(const std::array<long, 20>& a) { return std::vector<long>(a.begin(), a.end()); }

/// The header and nodes of a one-brick deck, node ids 10..200.
std::string one_brick_nodes() { return "*NODE\n" + node_lines(make_column(1)); }

std::string one_brick_deck() {
  return one_brick_nodes() + "*ELEMENT, TYPE=C3D20, ELSET=EALL\n" + element_lines(1, make_column(1).elements[0]);
}

struct Failure {
  std::string file;
  int line = -1;
  std::string reason;
};

/// The InputError that reading `path` throws.
Failure read_failure(const std::string& path) {
  try {
    read_inp(path);
  } catch (const InputError& e) {
    return {e.where().file, e.where().line, e.reason()};
  }
  ADD_FAILURE() << "no InputError reading " << path;
  return {};
}

std::vector<int> iota(int n, int first = 0) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), first);
  return v;
}

const char* const two_brick_tail =
    "*MATERIAL, NAME=MUSCLE\n"
    "*ELASTIC\n"
    "1000., 0.49\n"
    "*DENSITY\n"
    "1.04\n"
    "*SOLID SECTION, ELSET=EALL, MATERIAL=MUSCLE\n"
    "*STEP\n"
    "*STATIC\n"
    "*BOUNDARY\n"
    "NALL, 1, 3, 0.\n"
    "*NODE FILE\n"
    "U\n"
    "*EL PRINT, ELSET=EALL\n"
    "S\n"
    "*END STEP\n";

std::string two_brick_deck(const Column& column) {
  return "** a two-brick column, written by hand\n"
         "*HEADING\n"
         "two bricks, 1.0x (heading text is not data)\n"
         "\n"
         "*Node, NSET=Nall\n" +
         node_lines(column) +
         "**\n"
         "** elements\n"
         "*Element, type=c3d20 , ELSET = Eall\n" +
         element_lines(1, column.elements[0]) + "** between elements\n" + element_lines(2, column.elements[1]) +
         two_brick_tail;
}

void expect_column(const Mesh& mesh, const Column& column) {
  ASSERT_EQ(mesh.num_nodes(), 32);
  ASSERT_EQ(mesh.num_elements(), 2);
  EXPECT_EQ(mesh.node_ids, column.node_ids);
  EXPECT_EQ(mesh.element_ids, (std::vector<long>{1, 2}));
  for (int n = 0; n < mesh.num_nodes(); ++n)
    for (int d = 0; d < 3; ++d) EXPECT_DOUBLE_EQ(mesh.nodes(n, d), column.coords[n][d]) << "node " << n;
  for (int e = 0; e < 2; ++e)
    for (int i = 0; i < 20; ++i) EXPECT_EQ(mesh.node_ids[mesh.elements(e, i)], column.elements[e][i]);
  // element 2's first corner (xi = eta = zeta = -1) sits at z = 1
  const hex20::NodeCoords x = mesh.element_coords(1);
  EXPECT_DOUBLE_EQ(x(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(x(0, 2), 1.0);
}

TEST(InpReader, ReadsTwoBrickDeckWithContinuationsCommentsAndOtherKeywords) {
  const Column column = make_column(2);
  const Mesh mesh = read_inp(write_deck(two_brick_deck(column)));
  expect_column(mesh, column);
  EXPECT_EQ(mesh.node_sets.size(), 1u);
  EXPECT_EQ(mesh.node_sets.at("NALL"), iota(32));
  EXPECT_EQ(mesh.element_sets.size(), 1u);
  EXPECT_EQ(mesh.element_sets.at("EALL"), (std::vector<int>{0, 1}));
}

TEST(InpReader, ToleratesWindowsLineEnds) {
  const Column column = make_column(2);
  std::string deck;
  for (char c : two_brick_deck(column)) deck += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Mesh mesh = read_inp(write_deck(deck));
  expect_column(mesh, column);
  EXPECT_EQ(mesh.node_sets.at("NALL"), iota(32));
}

TEST(InpReader, ReadsC3D20RAndContinuationStyles) {
  const Column column = make_column(3);
  std::string deck = "*node\n" + node_lines(column) + "*ELEMENT,TYPE=C3D20R\n";
  deck += element_lines(5, as_vector(column.elements[0]), 16, false);  // full line of 16, no comma (ccx)
  deck += element_lines(6, as_vector(column.elements[1]), 8, true);    // 8 + 13 entries
  // three lines, the first two ending in a comma
  auto join = [&](int from, int to) {
    std::string out;
    for (int i = from; i < to; ++i) out += (i > from ? ", " : "") + std::to_string(column.elements[2][i]);
    return out;
  };
  deck += "7, " + join(0, 7) + ",\n  " + join(7, 14) + ",\n  " + join(14, 20) + "\n";
  const Mesh mesh = read_inp(write_deck(deck));
  ASSERT_EQ(mesh.num_elements(), 3);
  EXPECT_EQ(mesh.element_ids, (std::vector<long>{5, 6, 7}));
  for (int e = 0; e < 3; ++e)
    for (int i = 0; i < 20; ++i) EXPECT_EQ(mesh.node_ids[mesh.elements(e, i)], column.elements[e][i]);
  EXPECT_TRUE(mesh.element_sets.empty());
  EXPECT_TRUE(mesh.node_sets.empty());
}

TEST(InpReader, ReadsSetsWithGenerateNamesAndAppends) {
  const Column column = make_column(2);  // node ids 10..320, element ids 1, 2
  const std::string deck = "*NODE\n" + node_lines(column) +
                           "*NODE, NSET=extra\n"
                           "1000, 5., 5., 5.\n"
                           "*ELEMENT, TYPE=C3D20, ELSET=first\n" +
                           element_lines(1, column.elements[0]) +
                           "*ELEMENT, TYPE=C3D20\n" + element_lines(2, column.elements[1]) +
                           "*NSET, NSET=Bottom, GENERATE\n"
                           "10, 40, 10\n"
                           "*nset,nset=TOP\n"
                           "320, 310,\n"
                           "300, 320\n"
                           "*NSET, NSET=ends\n"
                           "bottom, Top, 1000\n"
                           "*NSET, NSET=BOTTOM\n"  // appends
                           "90\n"
                           "*NSET, NSET=STEP, GENERATE\n"
                           "10, 1000, 100\n"  // takes the ids that exist: 10, 110, 210, 310
                           "*ELSET, ELSET=all, GENERATE\n"
                           "1, 2\n"
                           "*ELSET, ELSET=COPY\n"
                           "FIRST\n"
                           "*ELSET, ELSET=EMPTY\n";
  const Mesh mesh = read_inp(write_deck(deck));
  ASSERT_EQ(mesh.num_nodes(), 32);
  EXPECT_EQ(mesh.unused_node_ids, (std::vector<long>{1000}));  // no element uses it
  EXPECT_TRUE(mesh.node_sets.at("EXTRA").empty());
  EXPECT_EQ(mesh.node_sets.at("BOTTOM"), (std::vector<int>{0, 1, 2, 3, 8}));
  EXPECT_EQ(mesh.node_sets.at("TOP"), (std::vector<int>{29, 30, 31}));
  EXPECT_EQ(mesh.node_sets.at("ENDS"), (std::vector<int>{0, 1, 2, 3, 29, 30, 31}));  // BOTTOM before the append
  EXPECT_EQ(mesh.node_sets.at("STEP"), (std::vector<int>{0, 10, 20, 30}));
  EXPECT_EQ(mesh.element_sets.at("FIRST"), (std::vector<int>{0}));
  EXPECT_EQ(mesh.element_sets.at("ALL"), (std::vector<int>{0, 1}));
  EXPECT_EQ(mesh.element_sets.at("COPY"), (std::vector<int>{0}));
  EXPECT_TRUE(mesh.element_sets.at("EMPTY").empty());
  EXPECT_EQ(mesh.node_sets.size(), 5u);
  EXPECT_EQ(mesh.element_sets.size(), 4u);
}

TEST(InpReader, SkipsLowerDimensionalBlocksAsGmshWritesThem) {
  const Column column = make_column(1);
  const std::string deck = "*NODE\n" + node_lines(column) +
                           "******* E L E M E N T S *************\n"
                           "*ELEMENT, type=T3D3, ELSET=Line1\n"
                           "101, 10, 90, 20\n"
                           "*ELEMENT, type=CPS8, ELSET=Surface1\n"
                           "102, 10, 20, 30, 40, 90, 100, 110, 120\n"
                           "103, 50, 60, 70, 80, 130, 140, 150, 160\n"
                           "*ELEMENT, type=C3D20, ELSET=Volume1\n" +
                           element_lines(104, column.elements[0]) +
                           "*ELSET,ELSET=Clamp\n"
                           "102, 103, \n"
                           "*ELSET,ELSET=Muscle\n"
                           "Surface1, Volume1, Line1, 102\n"
                           "*ELSET,ELSET=Range, GENERATE\n"
                           "101, 103\n";  // only skipped elements: empty, not an error
  const Mesh mesh = read_inp(write_deck(deck));
  ASSERT_EQ(mesh.num_elements(), 1);
  EXPECT_EQ(mesh.element_ids, (std::vector<long>{104}));
  EXPECT_EQ(mesh.element_sets.count("SURFACE1"), 0u);
  EXPECT_EQ(mesh.element_sets.count("LINE1"), 0u);
  EXPECT_EQ(mesh.element_sets.at("VOLUME1"), (std::vector<int>{0}));
  EXPECT_EQ(mesh.element_sets.at("MUSCLE"), (std::vector<int>{0}));
  EXPECT_TRUE(mesh.element_sets.at("CLAMP").empty());
  EXPECT_TRUE(mesh.element_sets.at("RANGE").empty());
}

TEST(InpReader, DropsNodesThatNoElementUses) {
  // a geometry point (5) and a shell's extra node (7) before, between and
  // after the brick's nodes; without mass or stiffness they would make the
  // system singular
  const Column column = make_column(1);
  const std::string nodes = node_lines(column);
  const std::size_t third_line = nodes.find('\n', nodes.find('\n') + 1) + 1;
  const std::string deck = "*NODE\n5, 9.0, 9.0, 9.0\n" + nodes.substr(0, third_line) + "7, -3.0, 0.0, 0.0\n" +
                           nodes.substr(third_line) + "999, 1.0, 2.0, 3.0\n" +
                           "*ELEMENT, type=CPS3, ELSET=Shell\n50, 7, 10, 20\n"
                           "*ELEMENT, type=C3D20, ELSET=Volume\n" +
                           element_lines(1, column.elements[0]) +
                           "*NSET, NSET=Mixed\n5, 10, 7, 30\n"
                           "*NSET, NSET=Orphans\n5, 7, 999\n"
                           "*NSET, NSET=All, GENERATE\n1, 1000\n";
  const Mesh mesh = read_inp(write_deck(deck));
  ASSERT_EQ(mesh.num_nodes(), 20);
  EXPECT_EQ(mesh.node_ids, column.node_ids);
  EXPECT_EQ(mesh.unused_node_ids, (std::vector<long>{5, 7, 999}));
  for (int n = 0; n < mesh.num_nodes(); ++n)
    for (int d = 0; d < 3; ++d) EXPECT_DOUBLE_EQ(mesh.nodes(n, d), column.coords[n][d]) << "node " << n;
  for (int i = 0; i < 20; ++i) EXPECT_EQ(mesh.node_ids[mesh.elements(0, i)], column.elements[0][i]);
  EXPECT_EQ(mesh.node_sets.at("MIXED"), (std::vector<int>{0, 2}));
  EXPECT_TRUE(mesh.node_sets.at("ORPHANS").empty());
  EXPECT_EQ(mesh.node_sets.at("ALL"), iota(20));
}

TEST(InpReader, ReadsIncludedFiles) {
  const std::string mesh_path = write_deck(one_brick_deck(), "_mesh");
  const std::string name = mesh_path.substr(mesh_path.find_last_of('/') + 1);
  const std::string deck = "*HEADING\nincludes the mesh\n*INCLUDE, INPUT=" + name + "\n*NSET, NSET=A\n10, 20\n";
  const Mesh mesh = read_inp(write_deck(deck));
  EXPECT_EQ(mesh.num_nodes(), 20);
  EXPECT_EQ(mesh.num_elements(), 1);
  EXPECT_EQ(mesh.node_sets.at("A"), (std::vector<int>{0, 1}));
}

TEST(InpReader, ReadsALargeDeckQuickly) {
  // 20 * 71 * 71 = 100,820 nodes, most unused, and one brick
  std::string deck = one_brick_nodes();
  long id = 1000;
  char line[96];
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 71; ++j)
      for (int k = 0; k < 71; ++k) {
        std::snprintf(line, sizeof line, "%ld, %.9e, %.9e, %.9e\n", id++, 0.1 * i, 0.1 * j, 0.1 * k);
        deck += line;
      }
  deck += "*ELEMENT, TYPE=C3D20, ELSET=EALL\n" + element_lines(1, make_column(1).elements[0]);
  deck += "*NSET, NSET=MANY, GENERATE\n10, 90000, 3\n";
  const std::string path = write_deck(deck);
  const auto start = std::chrono::steady_clock::now();
  const Mesh mesh = read_inp(path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(mesh.num_nodes(), 20);  // the rest, which no element uses, are dropped
  EXPECT_EQ(mesh.unused_node_ids.size(), 20u * 71u * 71u);
  EXPECT_EQ(mesh.node_sets.at("MANY"), (std::vector<int>{0, 3, 6, 9, 12, 15, 18}));  // ids 10, 40, ..., 190
  RecordProperty("read_seconds", std::to_string(seconds));
  EXPECT_LT(seconds, 5.0);  // loose: catches quadratic behaviour, not a benchmark
}

// ---- errors: each names the problem and the line of the offending text ----

TEST(InpReader, ErrorCannotOpenFile) {
  const std::string path = ::testing::TempDir() + "myofem_inp_does_not_exist_" + std::to_string(::getpid()) + ".inp";
  const Failure f = read_failure(path);
  EXPECT_EQ(f.file, path);
  EXPECT_EQ(f.line, 0);
  EXPECT_EQ(f.reason, "cannot open file");
}

TEST(InpReader, ErrorElementWithTooFewNodes) {
  std::string deck = one_brick_nodes() + "*ELEMENT, TYPE=C3D20\n";
  const int line = next_line(deck);
  std::vector<long> nodes = as_vector(make_column(1).elements[0]);
  nodes.pop_back();
  deck += element_lines(7, nodes);
  const Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "element 7 has 19 nodes, C3D20 needs 20");
}

TEST(InpReader, ErrorElementCutShortByKeyword) {
  std::string deck = one_brick_nodes() + "*ELEMENT, TYPE=C3D20\n";
  const int line = next_line(deck);
  deck += "7, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150,\n*NSET, NSET=A\n10\n";
  const Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "element 7 has 15 nodes, C3D20 needs 20");
}

TEST(InpReader, ErrorElementCutShortByEndOfFile) {
  std::string deck = one_brick_nodes() + "*ELEMENT, TYPE=C3D20\n";
  const int line = next_line(deck);
  deck += "8, 10, 20, 30,\n";
  const Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "element 8 has 3 nodes, C3D20 needs 20");
}

TEST(InpReader, ErrorElementWithTooManyNodes) {
  std::string deck = one_brick_nodes() + "*ELEMENT, TYPE=C3D20\n";
  const int line = next_line(deck);
  std::vector<long> nodes = as_vector(make_column(1).elements[0]);
  nodes.push_back(10);
  deck += element_lines(7, nodes);
  const Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "element 7 has 21 nodes, C3D20 needs 20");
}

TEST(InpReader, ErrorElementRefersToUnknownNode) {
  std::string deck = one_brick_nodes() + "*ELEMENT, TYPE=C3D20\n" + element_lines(1, make_column(1).elements[0]);
  const int line = next_line(deck);
  std::vector<long> nodes = as_vector(make_column(1).elements[0]);
  nodes[18] = 999;  // on the continuation line
  deck += element_lines(3, nodes);
  deck += "*NSET, NSET=A\n12345\n";  // a later problem is not the one reported
  const Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "element 3 refers to unknown node 999");
}

TEST(InpReader, ErrorNotANumber) {
  std::string deck = "*NODE\n1, 0., 0., 0.\n";
  const int line = next_line(deck);
  deck += "2, 1.0x, 0., 0.\n";
  Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "not a number: '1.0x'");

  f = read_failure(write_deck("*NODE\n1, 0., , 0.\n", "_empty"));
  EXPECT_EQ(f.line, 2);
  EXPECT_EQ(f.reason, "not a number: ''");

  f = read_failure(write_deck("*NODE\n1, abc, 0., 0.\n", "_abc"));
  EXPECT_EQ(f.reason, "not a number: 'abc'");

  deck = one_brick_nodes() + "*ELEMENT, TYPE=C3D20\n";
  const int element_line = next_line(deck);
  deck += "1, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150,\n160, 170, 18O, 190, 200\n";
  f = read_failure(write_deck(deck, "_integer"));
  EXPECT_EQ(f.line, element_line + 1);
  EXPECT_EQ(f.reason, "not an integer: '18O'");
}

TEST(InpReader, ErrorUnknownSetNames) {
  std::string deck = one_brick_deck() + "*NSET, NSET=A\n10\n";
  int line = next_line(deck);
  deck += "*NSET, NSET=B\n10, foo\n";
  Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line + 1);
  EXPECT_EQ(f.reason, "unknown node set 'FOO' in *NSET");

  deck = one_brick_deck();
  line = next_line(deck);
  deck += "*ELSET, ELSET=B\nEALL, Bar\n";
  f = read_failure(write_deck(deck, "_elset"));
  EXPECT_EQ(f.line, line + 1);
  EXPECT_EQ(f.reason, "unknown element set 'BAR' in *ELSET");
}

TEST(InpReader, ErrorSetRefersToUnknownIds) {
  std::string deck = one_brick_deck() + "*NSET, NSET=A\n";
  int line = next_line(deck);
  deck += "10, 20, 999\n";
  Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "*NSET refers to unknown node 999");

  deck = one_brick_deck() + "*ELSET, ELSET=B\n";
  line = next_line(deck);
  deck += "1, 77\n";
  f = read_failure(write_deck(deck, "_elset"));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "*ELSET refers to unknown element 77");

  deck = one_brick_deck() + "*NSET, NSET=C, GENERATE\n";
  line = next_line(deck);
  deck += "1000, 2000\n";
  f = read_failure(write_deck(deck, "_generate"));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "*NSET GENERATE range 1000, 2000 matches no node");
}

TEST(InpReader, ErrorBadGenerateLines) {
  std::string deck = one_brick_deck() + "*NSET, NSET=A, GENERATE\n";
  const int line = next_line(deck);
  Failure f = read_failure(write_deck(deck + "10, 5\n"));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "bad GENERATE range 10, 5");
  f = read_failure(write_deck(deck + "10, 50, 0\n", "_step"));
  EXPECT_EQ(f.reason, "GENERATE step must be positive");
  f = read_failure(write_deck(deck + "10, 20, 30, 40\n", "_count"));
  EXPECT_EQ(f.reason, "GENERATE needs first, last[, step]");
}

TEST(InpReader, ErrorDuplicateIds) {
  std::string deck = "*NODE\n12, 0., 0., 0.\n";
  const int line = next_line(deck);
  deck += "12, 1., 0., 0.\n";
  Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "duplicate node id 12");

  deck = one_brick_deck();
  const int element_line = next_line(deck);
  deck += element_lines(1, make_column(1).elements[0]);
  f = read_failure(write_deck(deck, "_element"));
  EXPECT_EQ(f.line, element_line);
  EXPECT_EQ(f.reason, "duplicate element id 1");
}

TEST(InpReader, ErrorNoC3D20Elements) {
  const std::string path =
      write_deck(one_brick_nodes() + "*ELEMENT, TYPE=CPS8, ELSET=S\n1, 10, 20, 30, 40, 90, 100, 110, 120\n");
  const Failure f = read_failure(path);
  EXPECT_EQ(f.file, path);
  EXPECT_EQ(f.line, 0);
  EXPECT_EQ(f.reason, "no C3D20 elements in the file");
}

TEST(InpReader, ErrorUnsupportedElementType) {
  std::string deck = one_brick_nodes();
  const int line = next_line(deck);
  deck += "*Element, Type=c3d8, ELSET=E\n1, 10, 20, 30, 40, 50, 60, 70, 80\n";
  Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, line);
  EXPECT_EQ(f.reason, "element type C3D8 is not supported (need C3D20 or C3D20R)");

  f = read_failure(write_deck(one_brick_nodes() + "*ELEMENT, ELSET=E\n", "_no_type"));
  EXPECT_EQ(f.line, next_line(one_brick_nodes()));
  EXPECT_EQ(f.reason, "*ELEMENT needs TYPE=");
}

TEST(InpReader, ErrorTwoDimensionalNodes) {
  std::string deck = "*HEADING\n2D\n*NODE, NSET=NALL\n1, 0., 0.\n";
  Failure f = read_failure(write_deck(deck));
  EXPECT_EQ(f.line, 4);
  EXPECT_EQ(f.reason, "node 1 has no z coordinate, a 3D mesh is needed");
}

TEST(InpReader, ErrorInIncludedFileNamesThatFile) {
  const std::string bad = write_deck("*NODE\n1, 0., 0., 0.\n1, 0., 0., 1.\n", "_mesh");
  const std::string name = bad.substr(bad.find_last_of('/') + 1);
  Failure f = read_failure(write_deck("*HEADING\n*INCLUDE, INPUT=" + name + "\n"));
  EXPECT_TRUE(std::filesystem::equivalent(f.file, bad)) << f.file;
  EXPECT_EQ(f.line, 3);
  EXPECT_EQ(f.reason, "duplicate node id 1");

  const std::string main = write_deck("*HEADING\n*INCLUDE, INPUT=no_such_file.inp\n", "_missing");
  f = read_failure(main);
  EXPECT_EQ(f.file, main);
  EXPECT_EQ(f.line, 2);
  EXPECT_NE(f.reason.find("no_such_file.inp' cannot be opened"), std::string::npos) << f.reason;
}

TEST(InpReader, ErrorDirectoryOrNotADeck) {
  // an ifstream never opened does not test false: a directory once read as an empty deck
  const std::string dir = ::testing::TempDir();
  Failure f = read_failure(dir);
  EXPECT_EQ(f.file, dir);
  EXPECT_EQ(f.reason, "is a directory, not a mesh deck");

  f = read_failure(write_deck("# an OBJ surface\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(f.reason, "no *NODE and no C3D20 *ELEMENT: not an Abaqus/CalculiX .inp deck");
}

}  // namespace
}  // namespace myofem::fem
