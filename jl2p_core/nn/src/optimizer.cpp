#include "jl2p/nn/optimizer.hpp"

#include <cmath>
#include <stdexcept>

namespace jl2p::nn {

template <typename Scalar>
Adam<Scalar>::Adam(std::shared_ptr<const ParameterLayout> layout, const AdamConfig& config)
    : config_(config), learning_rate_(config.learning_rate), m_(layout), v_(layout) {
  if (!(config.learning_rate > 0) || !(config.beta1 >= 0 && config.beta1 < 1) ||
      !(config.beta2 >= 0 && config.beta2 < 1) || !(config.epsilon > 0) ||
      !(config.lr_decay > 0 && config.lr_decay <= 1)) {
    throw std::invalid_argument(
        "Adam: need learning_rate > 0, 0 <= beta1, beta2 < 1, epsilon > 0, 0 < lr_decay <= 1");
  }
}

template <typename Scalar>
void Adam<Scalar>::step(ParameterBuffer<Scalar>& params, const ParameterBuffer<Scalar>& grads,
                        std::string_view only_prefix) {
  if (params.size() != m_.size() || grads.size() != m_.size()) {
    throw std::logic_error("Adam::step: buffers do not match the optimiser's layout");
  }
  ++steps_;
  const double k = static_cast<double>(steps_);
  const Scalar b1 = static_cast<Scalar>(config_.beta1);
  const Scalar b2 = static_cast<Scalar>(config_.beta2);
  const Scalar step_size = static_cast<Scalar>(learning_rate_ / (1.0 - std::pow(config_.beta1, k)));
  const Scalar inv_sqrt_bias2 =
      static_cast<Scalar>(1.0 / std::sqrt(1.0 - std::pow(config_.beta2, k)));
  const Scalar eps = static_cast<Scalar>(config_.epsilon);
  for (const ParameterEntry& e : params.layout().entries()) {
    if (!e.trainable || !e.name.starts_with(only_prefix)) continue;
    auto p = params.flat().segment(e.offset, e.size()).array();
    const auto g = grads.flat().segment(e.offset, e.size()).array();
    auto m = m_.flat().segment(e.offset, e.size()).array();
    auto v = v_.flat().segment(e.offset, e.size()).array();
    m = b1 * m + (1 - b1) * g;
    v = b2 * v + (1 - b2) * g.square();
    p -= step_size * m / (v.sqrt() * inv_sqrt_bias2 + eps);
  }
}

template <typename Scalar>
void Adam<Scalar>::restore(std::int64_t steps, double learning_rate,
                           const ParameterBuffer<Scalar>& m, const ParameterBuffer<Scalar>& v) {
  if (m.size() != m_.size() || v.size() != v_.size() || steps < 0 || !(learning_rate > 0)) {
    throw std::logic_error("Adam::restore: state does not match the optimiser's layout");
  }
  steps_ = steps;
  learning_rate_ = learning_rate;
  m_.flat() = m.flat();
  v_.flat() = v.flat();
}

template <typename Scalar>
double gradient_norm(const ParameterBuffer<Scalar>& grads) {
  return std::sqrt(grads.flat().template cast<double>().squaredNorm());
}

template <typename Scalar>
double clip_gradient_norm(ParameterBuffer<Scalar>& grads, double max_norm) {
  const double norm = gradient_norm(grads);
  const double scale = max_norm / (norm + 1e-6);
  if (scale < 1.0) grads.flat() *= static_cast<Scalar>(scale);
  return norm;
}

template class Adam<float>;
template class Adam<double>;
template double gradient_norm<float>(const ParameterBuffer<float>&);
template double gradient_norm<double>(const ParameterBuffer<double>&);
template double clip_gradient_norm<float>(ParameterBuffer<float>&, double);
template double clip_gradient_norm<double>(ParameterBuffer<double>&, double);

}  // namespace jl2p::nn
