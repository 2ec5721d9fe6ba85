#pragma once
// Which library item a segment is: a random forest (OpenCV ml RTrees) over ItemFeatures,
// trained on segments of rendered scenes whose ground truth is known. OpenCV stays in the
// .cc.
#include <cstdint>
#include <memory>
#include <vector>

namespace packbot::perception {

struct IdentifierOptions {
  int trees = 100;
  int max_depth = 16;
  std::uint64_t seed = 1;
};

class ItemIdentifier {
 public:
  /// Trains on `features` (rows of ItemFeatures) with `labels` (library indices). Throws
  /// std::invalid_argument for no samples, rows of different lengths or mismatched counts.
  static ItemIdentifier Train(const std::vector<std::vector<float>>& features, const std::vector<int>& labels,
                              const IdentifierOptions& options = {});
  ~ItemIdentifier();
  ItemIdentifier(ItemIdentifier&&) noexcept;
  ItemIdentifier& operator=(ItemIdentifier&&) noexcept;

  /// The library index; `votes`, if given, gets the share of trees that voted for it.
  int Identify(const std::vector<float>& features, double* votes = nullptr) const;
  int classes() const { return classes_; }

 private:
  ItemIdentifier();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int classes_ = 0;
  std::size_t dims_ = 0;
};

}  // namespace packbot::perception
