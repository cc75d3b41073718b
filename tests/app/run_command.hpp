#pragma once
// Runs the real myofem executable as a user would, capturing its exit code,
// standard output and standard error.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace myofem::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The last line of `text` that is not empty (stderr's last message).
inline std::string last_line(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const auto at = text.rfind('\n');
  return at == std::string::npos ? text : text.substr(at + 1);
}

/// A numeric CSV: the header line and the rows.
inline std::vector<std::vector<double>> read_numeric_csv(const std::string& path, std::string& header) {
  std::istringstream in(read_text(path));
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

/// Runs `MYOFEM_EXECUTABLE args` through the shell (args are quoted by the caller).
/// `environment` ("NAME=value ...", shell-quoted) is set for myofem alone.
inline CommandResult run_myofem(const std::string& args, const std::string& scratch_dir,
                                const std::string& environment = "") {
  // names unique to this process and call: ctest runs tests in parallel in one temp dir
  static int call = 0;
  const std::string stem = scratch_dir + "/myofem_" + std::to_string(::getpid()) + "_" + std::to_string(++call);
  const std::string out_file = stem + ".stdout";
  const std::string err_file = stem + ".stderr";
  const std::string command = environment + " '" + MYOFEM_EXECUTABLE + "' " + args + " >'" + out_file +
                              "' 2>'" + err_file + "' </dev/null";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = read_text(out_file);
  result.err = read_text(err_file);
  std::remove(out_file.c_str());
  std::remove(err_file.c_str());
  return result;
}

}  // namespace myofem::testing
