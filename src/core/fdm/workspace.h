// Workspace: the FDM solver's large scratch buffers, kept between calls and grown only when too small.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace linea::fdm {

// Buffers of doubles that a solve would otherwise allocate afresh every
// time: at 50 x 50 some megabytes, which the allocator gives back to the
// system between calls and the next call faults in again page by page.
// Held by one caller at a time (a character-line call takes it from the
// surface's scratch slot, see bspline::ScratchSlot), it keeps them. It is
// scratch only: every user writes what it then reads, so no result depends
// on what an earlier call left here.
class Workspace {
 public:
  // A block of doubles aligned as Eigen's packets need (its product kernel
  // stores packets into the panels it packs). Its content is unspecified
  // (not even zeroed: growing costs no pass over the memory). A buffer that
  // must grow is replaced only once the new block is allocated, so when
  // that fails nothing has changed.
  class Buffer {
   public:
    std::size_t size() const { return size_; }
    double* data() { return data_; }
    const double* data() const { return data_; }
    // Room for at least n doubles.
    double* at_least(std::size_t n) { return grow(n, 0); }
    // Room for at least n doubles, keeping the first `keep` (<= size()).
    double* grow(std::size_t n, std::size_t keep) {
      if (n <= size_) return data_;
      constexpr std::size_t align = EIGEN_MAX_ALIGN_BYTES > 16 ? EIGEN_MAX_ALIGN_BYTES : 16;
      constexpr std::size_t pad = align / sizeof(double);
      std::unique_ptr<double[]> block(new double[n + pad]);
      auto address = reinterpret_cast<std::uintptr_t>(block.get());
      address = (address + align - 1) / align * align;
      double* aligned = reinterpret_cast<double*>(address);
      std::copy_n(data_, std::min(keep, size_), aligned);
      block_ = std::move(block);
      data_ = aligned;
      size_ = n;
      return data_;
    }

   private:
    std::unique_ptr<double[]> block_;
    double* data_ = nullptr;  // inside block_, aligned
    std::size_t size_ = 0;
  };

  Buffer responses;       // Responses: nl x capacity kept solves
  Buffer responses_gram;  // Responses: their capacity x capacity Gram matrix
  Buffer right_sides;     // Responses: the nl x k right-hand sides of one batch of solves
  std::vector<double> sweep;  // solve_in_sweeps: the permuted block of one sweep
};

}  // namespace linea::fdm
