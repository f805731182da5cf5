// What a thread keeps from one compile to the next (the node arena's
// blocks, the token vectors): one T per thread, made at first use. After
// the thread's exit has destroyed it, get() is null, so that an owner
// destroyed later still (a static translation unit, say) frees its memory
// instead of handing it to a T that is gone.
#pragma once

namespace cgvk {

template <class T>
class ThreadKept {
 public:
  static T* get() {
    if (gone_) return nullptr;
    thread_local Holder h;
    return &h.value;
  }

 private:
  struct Holder {
    T value;
    ~Holder() { gone_ = true; }
  };
  static inline thread_local bool gone_ = false;  // trivially destructible: readable at any time
};

}  // namespace cgvk
