#pragma once
// An owning pointer that copies what it points to: a copy of the owner is a deep copy. The pointee
// is copied by its clone() when it has one (a polymorphic type), else by its copy constructor. The
// executive uses it so that a whole case can be copied at a branch point (the shared ride, mc).
#include <memory>
#include <utility>

namespace chutesim {

template <class T>
class DeepPtr {
 public:
  DeepPtr() = default;
  explicit DeepPtr(std::unique_ptr<T> p) : m_p(std::move(p)) {}
  DeepPtr(const DeepPtr& other) : m_p(other.m_p ? copyOf(*other.m_p) : nullptr) {}
  DeepPtr(DeepPtr&&) noexcept = default;
  DeepPtr& operator=(const DeepPtr& other) {
    if (this != &other) m_p = other.m_p ? copyOf(*other.m_p) : nullptr;
    return *this;
  }
  DeepPtr& operator=(DeepPtr&&) noexcept = default;
  ~DeepPtr() = default;

  T* get() const { return m_p.get(); }
  T* operator->() const { return m_p.get(); }
  T& operator*() const { return *m_p; }
  explicit operator bool() const { return m_p != nullptr; }

 private:
  static std::unique_ptr<T> copyOf(const T& t) {
    if constexpr (requires { t.clone(); }) {
      return t.clone();
    } else {
      return std::make_unique<T>(t);
    }
  }
  std::unique_ptr<T> m_p;
};

}  // namespace chutesim
