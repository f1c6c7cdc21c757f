#pragma once
// A growing per-step series whose copies share what they have in common: values are kept in chunks
// of kChunk, shared between copies until one of them changes a chunk (copy on write). A timeline
// resumed from an earlier one (timeline_resume.cpp) copies the earlier's series in a few pointer
// copies instead of an hour of simulation steps, and three live timelines cost about one.
//
// Copies may be read from several threads at once; one copy is changed by one thread at a time (a
// chunk shared with another copy is copied before it is changed, so the other never sees it change).

#include <cstddef>
#include <memory>
#include <vector>

namespace hashire::motion {

template <typename T, std::size_t kChunk = 4096>
class SharedSeries {
 public:
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& operator[](std::size_t i) const { return (*chunks_[i / kChunk])[i % kChunk]; }
  const T& back() const { return (*this)[size_ - 1]; }
  // The value to change (its chunk copied first if another series shares it).
  T& mutableAt(std::size_t i) { return owned(i / kChunk)[i % kChunk]; }

  void push_back(const T& value) {
    if (size_ % kChunk == 0) {
      chunks_.push_back(std::make_shared<std::vector<T>>());
      chunks_.back()->reserve(kChunk);
    }
    owned(chunks_.size() - 1).push_back(value);
    ++size_;
  }
  // Keeps the first `count` values (a series never grows by this).
  void truncate(std::size_t count) {
    if (count >= size_) return;
    chunks_.resize((count + kChunk - 1) / kChunk);
    if (count % kChunk != 0) owned(chunks_.size() - 1).resize(count % kChunk);
    size_ = count;
  }
  void resize(std::size_t count, const T& fill = T()) {
    truncate(count);
    while (size_ < count) push_back(fill);
  }

 private:
  std::vector<T>& owned(std::size_t chunk) {
    std::shared_ptr<std::vector<T>>& c = chunks_[chunk];
    // Only this series holds it when the count is 1: nobody else can then take a share of it. (The
    // count is read relaxed: a copy released on another thread meanwhile must not be one whose
    // reads this write could overtake. The timelines resumed from keep their copies until built.)
    if (c.use_count() > 1) {
      auto copy = std::make_shared<std::vector<T>>();
      copy->reserve(kChunk);
      copy->assign(c->begin(), c->end());
      c = std::move(copy);
    }
    return *c;
  }

  std::vector<std::shared_ptr<std::vector<T>>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace hashire::motion
