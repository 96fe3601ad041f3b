// ScratchSlot: scratch memory the solvers that deform a surface keep between calls, shared by the surface's copies.
#pragma once

#include <memory>
#include <mutex>

namespace linea::bspline {

// What a solver keeps in a slot (charline::Workspace): buffers only, never
// a result; every call overwrites what it reads.
class SolverScratch {
 public:
  virtual ~SolverScratch() = default;
};

// The slot a BSplineSurface and every copy made from it share (see
// BSplineSurface::keep_scratch). A call borrows the content through a
// Lease for its whole duration. The C API's rule of one thread per handle
// (docs/c-api.md) means the calls on one handle never overlap, so the lease
// is always granted there; a slot can still be reached from two threads
// when a handle is cloned (the clone's history shares surfaces with the
// original), and then the second call simply runs without the kept buffers.
class ScratchSlot {
 public:
  // Holds the slot's lock while it lives, or nothing when another thread
  // holds it (or there is no slot): held() tells which.
  class Lease {
   public:
    explicit Lease(ScratchSlot* slot)
        : slot_(slot != nullptr && slot->lock_.try_lock() ? slot : nullptr) {}
    ~Lease() {
      if (slot_ != nullptr) slot_->lock_.unlock();
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;

    bool held() const { return slot_ != nullptr; }
    // The content, made on first use; T must be the one type its users put
    // there. Only while held().
    template <typename T>
    T& content() {
      if (!slot_->content_) slot_->content_ = std::make_unique<T>();
      return static_cast<T&>(*slot_->content_);
    }

   private:
    ScratchSlot* slot_;
  };

 private:
  std::mutex lock_;
  std::unique_ptr<SolverScratch> content_;
};

}  // namespace linea::bspline
