#pragma once
// Binary labelling of an image grid by a minimum s-t cut (Boykov-Kolmogorov, Boost.Graph):
// minimises  sum_p D_p(L_p) + sum_{p,q neighbours} w_pq [L_p != L_q]  over L in {bg, fg}.
// Pixels outside `active` are fixed to background and are not part of the graph; an active
// pixel's edge to such a neighbour becomes part of its foreground cost (the separation it
// pays when labelled foreground), so the result is exact for the full grid.

#include <cstdint>
#include <vector>

namespace packbot::perception {

struct GridCut {
  int width_px = 0;
  int height_px = 0;
  /// Row-major per pixel: 1 when the pixel's label is free, 0 when it is fixed to background.
  std::vector<std::uint8_t> active;
  /// Row-major per pixel, >= 0: the cost of labelling it foreground / background.
  std::vector<float> cost_foreground;
  std::vector<float> cost_background;
  /// Row-major per pixel, >= 0: the weights of its edges to the right, down, down-right and
  /// down-left neighbours (8-connected grid); 0 for no edge. Edges leaving the image are
  /// ignored.
  std::vector<float> weight_right;
  std::vector<float> weight_down;
  std::vector<float> weight_down_right;
  std::vector<float> weight_down_left;
};

/// The labelling of least energy, row-major, 1 = foreground. Throws std::invalid_argument for
/// sizes that do not match or negative or non-finite costs and weights.
std::vector<std::uint8_t> SolveGridCut(const GridCut& problem);

}  // namespace packbot::perception
