#pragma once
/// @file cholmod_huge_pages.hpp
/// CHOLMOD's allocations (SuiteSparse_config's malloc, calloc, realloc)
/// routed through functions that advise blocks from 2 MB to transparent huge
/// pages before their first touch.

namespace myofem::solve {

/// Installs the allocation functions, once, before CHOLMOD's first allocation.
void use_huge_pages_for_large_blocks();

}  // namespace myofem::solve
