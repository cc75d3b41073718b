#include "app/experiment_plot.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "util/errors.hpp"
#include "util/shell_quote.hpp"

namespace myofem::app {

void plot_experiment(const std::string& kind, const std::vector<std::string>& csv_paths, const std::string& plot_path,
                     std::ostream& log) {
  if (plot_path.empty()) return;
  // Debian's interpreter has python3-matplotlib; another python3 on PATH may not
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string script = std::string(MYOFEM_SOURCE_DIR) + "/tools/plot_experiment.py";
  std::string command = python + " " + shell_quote(script) + " " + kind + " " + shell_quote(csv_paths.front()) + " " +
                        shell_quote(plot_path);
  for (std::size_t i = 1; i < csv_paths.size(); ++i) command += " " + shell_quote(csv_paths[i]);
  const int status = std::system(command.c_str());
  // the script exits 2 when it could not write the picture (a full device)
  if (status != 0 && WIFEXITED(status) && WEXITSTATUS(status) == 2) throw InputError(plot_path, 0, "write failed");
  if (status != 0) throw InputError(plot_path, 0, "plotting failed (needs python3-matplotlib)");
  log << "wrote " << plot_path << "\n";
}

}  // namespace myofem::app
