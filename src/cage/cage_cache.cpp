#include "cage/cage_cache.hpp"

#include <fstream>
#include <sstream>

#include "cage/deck_writer.hpp"
#include "fem/inp_reader.hpp"
#include "util/atomic_file.hpp"
#include "util/errors.hpp"
#include "util/file_hash.hpp"
#include "util/fnv1a.hpp"
#include "util/number_format.hpp"

namespace myofem::cage {

namespace {

std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

std::uint64_t cage_key(const CageJob& job) {
  Fnv1a64 hash;
  hash.add(std::string("myofem cage"));
  hash.add(cage_algorithm_version);
  add_file_bytes(hash, job.surface);
  hash.add(job.unit.name);
  hash.add(job.options.bricks ? 1 : 0);
  if (job.options.bricks)
    for (int d = 0; d < 3; ++d) hash.add((*job.options.bricks)[d]);
  hash.add(job.options.margin_fraction);
  hash.add(job.options.min_section_quality);
  hash.add(job.attachments.size());
  for (const AttachmentSpec& bone : job.attachments) {
    add_file_bytes(hash, bone.file);
    hash.add(bone.file);  // the node set is named after it
    hash.add(bone.distance ? *bone.distance : -1.0);
  }
  return hash.value();
}

std::string cache_key_line(std::uint64_t key) {
  return "** myofem cage key " + format_hex(key);
}

CachedCage cached_cage(const CageJob& job, const std::string& cache_path) {
  CachedCage out;
  const std::string key = cache_key_line(cage_key(job));
  if (first_line(cache_path) == key) {
    out.mesh = fem::read_inp(cache_path);
    out.mesh.source_file = cache_path;
    return out;
  }
  const CagedMuscle muscle = run_cage_job(job);
  out.mesh = muscle.cage.mesh;
  // the mesh as its deck holds it: this load and the next see the same numbers
  round_to_deck(out.mesh);
  out.mesh.source_file = cache_path;
  out.rebuilt = true;
  out.warnings = muscle.cage.warnings;
  try {
    write_file_atomically(cache_path, [&](std::ostream& file) {
      // the key without its "** ", which write_deck puts before every comment
      write_deck(out.mesh, {key.substr(3), "the cage of " + job.surface + ", made by [mesh] generator = \"cage\"; rebuilt when the surface or the options change"},
                 muscle_set, file);
    });
  } catch (const InputError& e) {
    out.warnings.push_back(cache_path + ": the cage cannot be kept (" + e.reason() + "); it is rebuilt at every load");
  }
  return out;
}

}  // namespace myofem::cage
