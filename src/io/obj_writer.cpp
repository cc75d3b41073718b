#include "io/obj_writer.hpp"

#include "util/atomic_file.hpp"
#include "util/number_format.hpp"

namespace myofem::io {

namespace {

constexpr int float_digits = 9;

std::string sanitized(std::string name) {
  for (char& c : name)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
  return name.empty() ? std::string("part") : name;
}

}  // namespace

void write_obj(const std::string& path, const std::string& object_name, const std::vector<ObjPart>& parts) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# myofem: rest surfaces; vertex order is the point caches' order\n";
    out << "o " << sanitized(object_name) << "\n";
    long offset = 1;
    for (const auto& part : parts) {
      out << "g " << sanitized(part.name) << "\n";
      // 9 significant digits: a float prints back to the same float
      for (Eigen::Index i = 0; i < part.vertices.rows(); ++i)
        out << "v " << format_number(part.vertices(i, 0), float_digits) << ' '
            << format_number(part.vertices(i, 1), float_digits) << ' '
            << format_number(part.vertices(i, 2), float_digits) << '\n';
      for (Eigen::Index t = 0; t < part.triangles.rows(); ++t)
        out << "f " << offset + part.triangles(t, 0) << ' ' << offset + part.triangles(t, 1) << ' '
            << offset + part.triangles(t, 2) << '\n';
      offset += static_cast<long>(part.vertices.rows());
    }
  });
}

}  // namespace myofem::io
