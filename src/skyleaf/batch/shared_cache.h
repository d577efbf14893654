#pragma once
/// What rows of a batch share (a sky, a weather series), made once on first use and
/// dropped after its last row, so that a long batch holds only what rows still to come
/// need. A value that cannot be made (InputError) fails each row that asks for it, with
/// the same reason, and is not tried again. Internal to the batch layer.
#include "skyleaf/core/error.h"

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace skyleaf {

template <typename T>
class SharedCache {
 public:
  /// One more row will ask for `key`.
  void count_use(const std::string& key) { ++uses_[key]; }
  /// The value of `key`, made by `make` the first time; null with `error` set when it
  /// could not be made.
  const T* get(const std::string& key, const std::function<T()>& make, std::string& error) {
    Entry& e = values_[key];
    if (!e.value && e.error.empty()) {
      try {
        ++made_;
        e.value = std::make_unique<T>(make());
      } catch (const InputError& x) {
        e.error = x.what();
      }
    }
    error = e.error;
    return e.value.get();
  }
  /// A row that asked for `key` is finished.
  void release(const std::string& key) {
    if (--uses_[key] == 0) values_.erase(key);
  }
  std::size_t made() const { return made_; }  ///< distinct values made (or tried)

 private:
  struct Entry {
    std::unique_ptr<T> value;
    std::string error;
  };
  std::map<std::string, std::size_t> uses_;
  std::map<std::string, Entry> values_;
  std::size_t made_ = 0;
};

}  // namespace skyleaf
