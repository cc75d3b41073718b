// Output files are written whole or not at all, and the write does not
// replace what is not a plain file: a symlink stays a link (the file it names
// gets the content), a FIFO stays a FIFO (the content streams through it, as
// into /dev/null or /dev/stdout, which a rename once turned into files).

#include "util/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "util/errors.hpp"

namespace fs = std::filesystem;
using myofem::check_writable;
using myofem::install_file;
using myofem::InputError;
using myofem::temporary_for;
using myofem::write_file_atomically;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// What a reader of the FIFO `path` receives while `act` writes into it.
std::string through_fifo(const fs::path& path, const std::function<void()>& act) {
  std::string received;
  std::thread reader([&] { received = read(path); });
  act();
  reader.join();
  return received;
}

bool is_named_pipe(const fs::path& path) {
  struct stat s {};
  return ::lstat(path.c_str(), &s) == 0 && S_ISFIFO(s.st_mode);
}

}  // namespace

TEST(AtomicFile, WholeOrNothing) {
  const fs::path dir = fresh_dir("whole");
  const fs::path file = dir / "out.csv";
  write_file_atomically(file.string(), [](std::ostream& out) { out << "a,b\n1,2\n"; });
  EXPECT_EQ(read(file), "a,b\n1,2\n");
  EXPECT_THROW(write_file_atomically(file.string(),
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read(file), "a,b\n1,2\n");  // the old content, whole
  for (const auto& entry : fs::directory_iterator(dir)) EXPECT_EQ(entry.path().filename(), "out.csv");
}

TEST(AtomicFile, ASymlinkStaysALinkAndItsFileGetsTheContent) {
  const fs::path dir = fresh_dir("symlink");
  fs::create_directories(dir / "real");
  std::ofstream(dir / "real" / "data.csv") << "old";
  fs::create_symlink(dir / "real" / "data.csv", dir / "link.csv");
  write_file_atomically((dir / "link.csv").string(), [](std::ostream& out) { out << "new"; });
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.csv")));
  EXPECT_EQ(read(dir / "real" / "data.csv"), "new");
  // and the temporary went beside the file, not the link
  EXPECT_EQ(fs::path(temporary_for((dir / "link.csv").string(), ".mp4")).parent_path(), dir / "real");
}

TEST(AtomicFile, AFifoStaysAFifoAndTheContentStreamsThrough) {
  const fs::path dir = fresh_dir("fifo");
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  check_writable(fifo.string());  // its directory need not take files
  const std::string received = through_fifo(
      fifo, [&] { write_file_atomically(fifo.string(), [](std::ostream& out) { out << "row 1\nrow 2\n"; }); });
  EXPECT_EQ(received, "row 1\nrow 2\n");
  EXPECT_TRUE(is_named_pipe(fifo));

  // a finished file (ffmpeg's movie) is copied in, and its temporary removed
  const std::string temporary = temporary_for(fifo.string(), ".mp4");
  EXPECT_NE(fs::path(temporary).parent_path(), dir);  // in the temporary directory, not beside the FIFO
  std::ofstream(temporary) << "movie bytes";
  EXPECT_EQ(through_fifo(fifo, [&] { install_file(temporary, fifo.string()); }), "movie bytes");
  EXPECT_TRUE(is_named_pipe(fifo));
  EXPECT_FALSE(fs::exists(temporary));
}

TEST(AtomicFile, InstallReplacesAFileAndCheckRefusesAMissingDirectory) {
  const fs::path dir = fresh_dir("install");
  const fs::path target = dir / "clip.mp4";
  std::ofstream(target) << "old";
  const std::string temporary = temporary_for(target.string(), ".mp4");
  EXPECT_EQ(fs::path(temporary).parent_path(), dir);
  std::ofstream(temporary) << "new";
  install_file(temporary, target.string());
  EXPECT_EQ(read(target), "new");
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_THROW(check_writable((dir / "missing" / "x.csv").string()), InputError);
  EXPECT_THROW(check_writable(dir.string()), InputError);
}
