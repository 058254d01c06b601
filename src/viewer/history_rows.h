#pragma once
// HistoryRows: the rows of a history's samples seen as a sequence of rows (each row lives once,
// inside its sample): index, iterate, or copy into a vector of rows.
#include <cstddef>
#include <vector>

#include "viewer/scene_adapter.h"

namespace ambient::viewer {

class HistoryRows {
 public:
  using Row = std::vector<double>;
  explicit HistoryRows(const std::vector<Sample>& samples) : samples_(&samples) {}

  // an iterator over the samples that yields their rows
  class iterator {
   public:
    explicit iterator(std::vector<Sample>::const_iterator it) : it_(it) {}
    const Row& operator*() const { return it_->row; }
    iterator& operator++() {
      ++it_;
      return *this;
    }
    bool operator==(const iterator& o) const { return it_ == o.it_; }
    bool operator!=(const iterator& o) const { return it_ != o.it_; }

   private:
    std::vector<Sample>::const_iterator it_;
  };

  size_t size() const { return samples_->size(); }
  bool empty() const { return samples_->empty(); }
  const Row& operator[](size_t i) const { return (*samples_)[i].row; }
  const Row& front() const { return samples_->front().row; }
  const Row& back() const { return samples_->back().row; }
  iterator begin() const { return iterator(samples_->begin()); }
  iterator end() const { return iterator(samples_->end()); }
  // a copy of every row
  operator std::vector<Row>() const {
    std::vector<Row> out;
    out.reserve(size());
    for (const Sample& s : *samples_) out.push_back(s.row);
    return out;
  }

 private:
  const std::vector<Sample>* samples_;
};

}  // namespace ambient::viewer
