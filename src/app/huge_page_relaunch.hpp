#pragma once
/// @file huge_page_relaunch.hpp
/// A command whose model is large re-executes itself, before it has written
/// anything, with glibc's malloc on transparent huge pages.
///
/// Why: on the virtual machines this runs on, the first touch of a 4 KB page
/// costs about 11 us (a 512 MB buffer: 1.4 s of page faults, against 30 ms
/// in 2 MB pages). A 4,515-DOF model touches some 70 MB while it assembles
/// and factorises: 17,000 faults, a sixth of a one-second run. glibc puts
/// its heap on huge pages only when the tunable glibc.malloc.hugetlb=1 is in
/// the environment at start-up, hence the relaunch; Debian's kernels give
/// huge pages to memory that asks for them (THP "madvise" mode). Below the
/// threshold the second start-up (~25 ms) would cost more than it saves.
///
/// MYOFEM_HUGE_PAGES=0 turns it off. The results are the same bits either way.

#include <string>
#include <string_view>

namespace myofem::app {

/// From this many DOFs of the mesh a command relaunches (the 783-DOF bar
/// saves about what the relaunch costs; 4,515 DOF saves 0.15-0.2 s).
constexpr long huge_pages_from_dofs = 2000;

/// The glibc tunables that put malloc's heap on huge pages: hugetlb=1, and
/// blocks up to 32 MB (glibc's largest threshold) from the heap rather than
/// from a mapping of their own, which glibc does not advise.
inline constexpr std::string_view huge_page_tunables = "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432";

/// Whether a process with this environment, kernel THP mode (the contents of
/// /sys/kernel/mm/transparent_hugepage/enabled, e.g. "always [madvise] never")
/// and mesh size gains by relaunching. Null pointers are unset variables.
bool relaunch_pays(long dofs, const char* glibc_tunables, const char* opt_out, std::string_view thp_enabled);

/// GLIBC_TUNABLES with the huge-page tunables appended to what the user set.
std::string tunables_with_huge_pages(const char* glibc_tunables);

/// Remembers argv for relaunch_if_large (main calls it first, with main's argv).
void remember_command_line(char** argv);

/// Whether this process is the relaunched one.
bool relaunched_with_huge_pages();

/// Re-executes this program with the same arguments and the huge-page
/// tunables when relaunch_pays(); returns when it does not, or when the exec
/// fails (nothing is lost: the command goes on with 4 KB pages). Flushes
/// the standard streams first.
void relaunch_if_large(long dofs);

}  // namespace myofem::app
