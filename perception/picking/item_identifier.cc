#include "perception/picking/item_identifier.h"

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <stdexcept>
#include <string>

namespace packbot::perception {

struct ItemIdentifier::Impl {
  cv::Ptr<cv::ml::RTrees> forest;
};

ItemIdentifier::ItemIdentifier() : impl_(std::make_unique<Impl>()) {}
ItemIdentifier::~ItemIdentifier() = default;
ItemIdentifier::ItemIdentifier(ItemIdentifier&&) noexcept = default;
ItemIdentifier& ItemIdentifier::operator=(ItemIdentifier&&) noexcept = default;

ItemIdentifier ItemIdentifier::Train(const std::vector<std::vector<float>>& features,
                                     const std::vector<int>& labels, const IdentifierOptions& o) {
  if (features.empty() || features.size() != labels.size())
    throw std::invalid_argument("identifier: " + std::to_string(features.size()) + " samples and " +
                                std::to_string(labels.size()) + " labels");
  const std::size_t dims = features[0].size();
  cv::Mat X(static_cast<int>(features.size()), static_cast<int>(dims), CV_32F);
  cv::Mat y(static_cast<int>(labels.size()), 1, CV_32S);
  int classes = 0;
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (features[i].size() != dims)
      throw std::invalid_argument("identifier: feature rows differ in length");
    if (labels[i] < 0) throw std::invalid_argument("identifier: negative label");
    for (std::size_t j = 0; j < dims; ++j)
      X.at<float>(static_cast<int>(i), static_cast<int>(j)) = features[i][j];
    y.at<int>(static_cast<int>(i)) = labels[i];
    classes = std::max(classes, labels[i] + 1);
  }
  // OpenCV's forest draws its bootstrap samples from the thread's RNG: seed it for this
  // training (cv::RNG maps a zero seed to a valid state) and put the caller's back after.
  const cv::RNG saved = cv::theRNG();
  cv::theRNG() = cv::RNG(o.seed);
  ItemIdentifier id;
  id.impl_->forest = cv::ml::RTrees::create();
  id.impl_->forest->setMaxDepth(o.max_depth);
  id.impl_->forest->setMinSampleCount(2);
  id.impl_->forest->setActiveVarCount(0);
  id.impl_->forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, o.trees, 0.0));
  id.impl_->forest->train(cv::ml::TrainData::create(X, cv::ml::ROW_SAMPLE, y));
  cv::theRNG() = saved;
  id.classes_ = classes;
  id.dims_ = dims;
  return id;
}

int ItemIdentifier::Identify(const std::vector<float>& features, double* votes) const {
  if (features.size() != dims_)
    throw std::invalid_argument("identifier: " + std::to_string(features.size()) +
                                " features, trained on " + std::to_string(dims_));
  cv::Mat x(1, static_cast<int>(dims_), CV_32F);
  for (std::size_t j = 0; j < dims_; ++j) x.at<float>(0, static_cast<int>(j)) = features[j];
  const int label = static_cast<int>(impl_->forest->predict(x));
  if (votes != nullptr) {
    cv::Mat v;
    impl_->forest->getVotes(x, v, 0);
    // Row 0 holds the class labels, row 1 the votes.
    int total = 0, mine = 0;
    for (int c = 0; c < v.cols; ++c) {
      total += v.at<int>(1, c);
      if (v.at<int>(0, c) == label) mine = v.at<int>(1, c);
    }
    *votes = total > 0 ? static_cast<double>(mine) / total : 0.0;
  }
  return label;
}

}  // namespace packbot::perception
