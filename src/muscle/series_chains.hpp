#pragma once
/// @file series_chains.hpp
/// Fiber segments joined into chains in series. Fibers in series carry one
/// tension, so the force split gives every segment of a chain the same F0.

#include <utility>
#include <vector>

namespace myofem::muscle {

/// Chains of segments (node pairs) in series: two segments are consecutive
/// when they share a node that no other segment touches. A node touched by
/// one segment is a chain's end (the muscle's ends); a node touched by three
/// or more, where fibers branch or merge on an unstructured mesh, ends every
/// chain that meets there, so each chain is a simple path (or a closed loop).
/// Segment orientation does not matter.
/// @param[in] segments node pairs, each a distinct pair
/// @return for each segment, the index of its chain; chains are numbered
///         0, 1, ... in the order of their first segment
std::vector<int> series_chains(const std::vector<std::pair<int, int>>& segments);

}  // namespace myofem::muscle
