// A batch's loss and gradient computed in slices on threads, the gradients summed in slice
// order: what the decoders' training (training_step.cpp) and the parser's (parser_training.cpp)
// share. Private to jl2p_core's model folder.
#pragma once

#include <algorithm>
#include <barrier>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

#include "jl2p/nn/parameters.hpp"

namespace jl2p::model {

// Runs compute(k) for the slices k = 0..slices-1, each on its own thread (slice 0 on the
// caller's). Then, unless `sum` is null, sets *sum to the sum of gradient_of(k) over the slices
// in slice order, each thread adding up its share of the parameters: the same sums one thread
// would make. A slice's exception is rethrown (the first slice's first) once every thread has
// finished; *sum is then unspecified.
template <typename Scalar, typename Compute, typename GradientOf>
void run_slices(nn::Index slices, const Compute& compute, const GradientOf& gradient_of,
                nn::ParameterBuffer<Scalar>* sum) {
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(slices));
  std::barrier computed(static_cast<std::ptrdiff_t>(slices));  // every slice's gradient is ready
  const auto run = [&](nn::Index k) {
    try {
      compute(k);
    } catch (...) {
      errors[static_cast<std::size_t>(k)] = std::current_exception();
    }
    if (sum == nullptr) return;
    computed.arrive_and_wait();
    if (std::any_of(errors.begin(), errors.end(),
                    [](const std::exception_ptr& e) { return e != nullptr; }))
      return;
    const nn::Index size = sum->size();
    const nn::Index first = size * k / slices;
    auto share = sum->flat().segment(first, size * (k + 1) / slices - first);
    share = gradient_of(0).flat().segment(first, share.size());
    for (nn::Index j = 1; j < slices; ++j)
      share += gradient_of(j).flat().segment(first, share.size());
  };
  {
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(slices - 1));
    for (nn::Index k = 1; k < slices; ++k) {
      try {
        pool.emplace_back(run, k);
      } catch (...) {
        // No thread for slices k..: they fail, and leave the barrier so the others do not wait.
        for (nn::Index j = k; j < slices; ++j) {
          errors[static_cast<std::size_t>(j)] = std::current_exception();
          if (sum != nullptr) computed.arrive_and_drop();
        }
        break;
      }
    }
    run(0);
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace jl2p::model
