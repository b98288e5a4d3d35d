#pragma once
// A large array that is written before it is read (no value-initialisation). Natively it
// is mapped with MAP_POPULATE: faulting in a 100 MB table page by page costs far more than
// the BFS that fills it on some virtual machines (0.8 s vs 0.08 s for 80 MB measured here).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>

#ifndef __EMSCRIPTEN__
#include <sys/mman.h>
#endif

namespace weecbs {

template <class T>
class BigBuffer {
 public:
  BigBuffer() = default;
  BigBuffer(const BigBuffer&) = delete;
  BigBuffer& operator=(const BigBuffer&) = delete;
  ~BigBuffer() { release(); }

  void resize(size_t n) {  // contents are unspecified afterwards
    if (n == size_) return;
    release();
    if (n == 0) return;
#ifndef __EMSCRIPTEN__
    void* p = ::mmap(nullptr, n * sizeof(T), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    data_ = static_cast<T*>(p);
#else
    data_ = new T[n];
#endif
    size_ = n;
  }
  T* data() { return data_; }
  const T* data() const { return data_; }
  size_t size() const { return size_; }
  size_t bytes() const { return size_ * sizeof(T); }

 private:
  void release() {
    if (!data_) return;
#ifndef __EMSCRIPTEN__
    ::munmap(data_, size_ * sizeof(T));
#else
    delete[] data_;
#endif
    data_ = nullptr;
    size_ = 0;
  }
  T* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace weecbs
