#include "app/huge_page_relaunch.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>

namespace myofem::app {

namespace {

// set in the relaunched process only, so that it neither loops nor is unseen
constexpr const char* relaunched_marker = "MYOFEM_RELAUNCHED_WITH_HUGE_PAGES";

char** g_argv = nullptr;
bool g_relaunched = false;

std::string kernel_thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

bool relaunch_pays(long dofs, const char* glibc_tunables, const char* opt_out, std::string_view thp_enabled) {
  if (dofs < huge_pages_from_dofs) return false;
  if (opt_out && std::strcmp(opt_out, "0") == 0) return false;
  // the user's own choice (or ours, already applied) stands
  if (glibc_tunables && std::strstr(glibc_tunables, "glibc.malloc.hugetlb")) return false;
  // "[always]": every mapping has huge pages already; "[never]": none to have
  return thp_enabled.find("[madvise]") != std::string_view::npos;
}

std::string tunables_with_huge_pages(const char* glibc_tunables) {
  std::string tunables = glibc_tunables ? glibc_tunables : "";
  if (!tunables.empty()) tunables += ':';
  return tunables += huge_page_tunables;
}

void remember_command_line(char** argv) {
  g_argv = argv;
  g_relaunched = std::getenv(relaunched_marker) != nullptr;
  // not passed on to the programs this one starts (ffmpeg)
  if (g_relaunched) ::unsetenv(relaunched_marker);
}

bool relaunched_with_huge_pages() { return g_relaunched; }

void relaunch_if_large(long dofs) {
  // small models (most commands) stop here, before the sysfs read
  if (!g_argv || g_relaunched || dofs < huge_pages_from_dofs) return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (!relaunch_pays(dofs, tunables, std::getenv("MYOFEM_HUGE_PAGES"), kernel_thp_mode())) return;
  const std::string previous = tunables ? tunables : "";
  const bool had_tunables = tunables != nullptr;
  if (::setenv("GLIBC_TUNABLES", tunables_with_huge_pages(tunables).c_str(), 1) != 0) return;
  ::setenv(relaunched_marker, "1", 1);
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  ::execv("/proc/self/exe", g_argv);
  // no /proc, or the binary is gone: carry on as we are
  ::unsetenv(relaunched_marker);
  if (had_tunables)
    ::setenv("GLIBC_TUNABLES", previous.c_str(), 1);
  else
    ::unsetenv("GLIBC_TUNABLES");
}

}  // namespace myofem::app
