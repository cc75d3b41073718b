#include "io/obj_writer.hpp"

#include <cstdio>

#include "util/atomic_file.hpp"

namespace myofem::io {

namespace {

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
    char line[128];
    for (const auto& part : parts) {
      out << "g " << sanitized(part.name) << "\n";
      // %.9g: a float prints back to the same float
      for (Eigen::Index i = 0; i < part.vertices.rows(); ++i) {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", part.vertices(i, 0), part.vertices(i, 1), part.vertices(i, 2));
        out << line;
      }
      for (Eigen::Index t = 0; t < part.triangles.rows(); ++t) {
        std::snprintf(line, sizeof line, "f %ld %ld %ld\n", offset + part.triangles(t, 0), offset + part.triangles(t, 1),
                      offset + part.triangles(t, 2));
        out << line;
      }
      offset += static_cast<long>(part.vertices.rows());
    }
  });
}

}  // namespace myofem::io
